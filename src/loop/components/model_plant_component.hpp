#pragma once
// The planning model as the plant (--plant model), at 1 kHz: the idealised check of MPC-Curv on
// its own model, no mismatch, no LLC and no delays. It applies the newest plan's first input
// (dF_M, ddelta, M_tv) as it is, integrates the bicycle model in the plane (the curvilinear
// model at zero curvature: s -> X, n -> Y, mu -> psi) by one RK4 step per period, holds F_M and
// delta within the model's limits, and publishes the exact state both as the estimate (the
// controller sees the truth, at once) and on the truth link (observers).
#include "model/bicycle_model.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

class ModelPlantComponent final : public Component {
 public:
  struct Links {
    Receiver<PlanMessage>& plan;
    Sender<VehicleState>& estimate;
    Sender<PlantReport>& truth;
  };
  /// Places the model at rest at the pose and publishes that state as the one before the start.
  ModelPlantComponent(const model::VehicleParams& params, const model::LowSpeedBlend& low_speed, double x_m,
                      double y_m, double psi_rad, double period_s, Links links);
  void step(double t_s) override;

 private:
  /// [q; X]: the model's state with (n, mu) read as (Y, psi), and the position X.
  using Planar = Eigen::Matrix<double, model::kNx + 1, 1>;
  Planar rate(const Planar& y, const model::Input& u) const;
  void publish(double t_s, const model::Input& u);

  model::VehicleParams p_;
  model::LowSpeedBlend low_speed_;
  double period_s_;
  Links links_;
  Planar y_ = Planar::Zero();
};

}  // namespace codrive::sim
