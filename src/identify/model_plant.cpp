#include "identify/model_plant.hpp"

#include <algorithm>
#include <cmath>

#include "model/rk4.hpp"

namespace codrive::identify {

namespace X = model::X;
namespace U = model::U;

model::State stepPlanningModel(const model::VehicleParams& p, const model::State& x, const model::Input& u, double h_s) {
  auto f = [&](const model::State& s) {
    model::State d = model::timeDerivative<double>(p, s, u, 0.0);
    d(X::kN) = d(X::kMu) = 0.0;  // path states unused (flat plane, zero curvature)
    return d;
  };
  return model::rk4(f, x, h_s);
}

ModelPlant::ModelPlant(const model::VehicleParams& params) : p_(params) {
  conversion_.wheel_radius_m = p_.wheel_radius_m;
  conversion_.track_width_m = p_.track_width_m;
}

void ModelPlant::reset(double vx_mps) {
  x_ = model::State::Zero();
  x_(X::kVx) = vx_mps;
  mtv_nm_ = 0.0;
  t_s_ = 0.0;
}

void ModelPlant::step(const ActuatorCommand& cmd, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;
  const double steer = std::isfinite(cmd.steering_rad) ? cmd.steering_rad : 0.0;
  const double delta_cmd = std::clamp(steer, -p_.delta_max_rad, p_.delta_max_rad);
  const double fm_cmd = std::clamp(conversion_.motorForce_n(cmd.torque_nm), p_.fm_min_n, p_.fm_max_n);
  mtv_nm_ = conversion_.yawMoment_nm(cmd.torque_nm);
  model::Input u;
  u(U::kDFm) = (fm_cmd - x_(X::kFm)) / dt_s;
  u(U::kDDelta) = (delta_cmd - x_(X::kDelta)) / dt_s;
  u(U::kMtv) = mtv_nm_;
  x_ = stepPlanningModel(p_, x_, u, dt_s);
  x_(X::kFm) = fm_cmd;  // exact already up to rounding
  x_(X::kDelta) = delta_cmd;
  t_s_ += dt_s;
}

LogSample ModelPlant::truth() const {
  model::Input u = model::Input::Zero();
  u(U::kMtv) = mtv_nm_;
  const model::State d = model::timeDerivative<double>(p_, x_, u, 0.0);
  LogSample l;
  l.t_s = t_s_;
  l.vx_mps = x_(X::kVx);
  l.vy_mps = x_(X::kVy);
  l.r_radps = x_(X::kR);
  l.ax_mps2 = d(X::kVx) - x_(X::kR) * x_(X::kVy);
  l.ay_mps2 = d(X::kVy) + x_(X::kR) * x_(X::kVx);
  l.delta_rad = x_(X::kDelta);
  l.fm_n = x_(X::kFm);
  l.mtv_nm = mtv_nm_;
  return l;
}

}  // namespace codrive::identify
