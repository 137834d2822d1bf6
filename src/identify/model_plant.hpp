#pragma once
// The planning bicycle model as an identification plant: the commanded wheel torques become
// F_M and M_tv (TorqueConversion); F_M and the steering angle (within the model's rack limit)
// reach their commands linearly over the step through the model's own rate inputs, so they are
// continuous as a real car's are; the model is integrated with RK4 (as the closed loop's model
// plant does). Its logs satisfy the planning model's equations exactly, so a fit on them must
// return the parameters it was built with.
#include "identify/plant.hpp"
#include "model/bicycle_model.hpp"

namespace codrive::identify {

class ModelPlant final : public Plant {
 public:
  explicit ModelPlant(const model::VehicleParams& params);
  void reset(double vx_mps) override;
  void step(const ActuatorCommand& cmd, double dt_s) override;
  LogSample measured() const override { return truth(); }  ///< no estimator: the model's own state
  LogSample truth() const override;
  double time_s() const override { return t_s_; }
  double torqueMax_nm() const override { return 0.5 * p_.fm_max_n * p_.wheel_radius_m; }
  double steeringMax_rad() const override { return p_.delta_max_rad; }
  double wheelRadius_m() const override { return p_.wheel_radius_m; }
  const TorqueConversion& conversion() const override { return conversion_; }
  double mass_kg() const override { return p_.mass_kg; }

 private:
  model::VehicleParams p_;
  TorqueConversion conversion_;
  model::State x_ = model::State::Zero();
  double mtv_nm_ = 0.0;
  double t_s_ = 0.0;
};

/// One RK4 step of the planning model under input u (dF_M, ddelta, M_tv held over the step; the
/// path states n, mu are irrelevant on a flat plane at zero curvature and are left out).
model::State stepPlanningModel(const model::VehicleParams& p, const model::State& x, const model::Input& u, double h_s);

}  // namespace codrive::identify
