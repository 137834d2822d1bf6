#include "loop/components/model_plant_component.hpp"

#include <algorithm>

#include "model/rk4.hpp"

namespace codrive::sim {

namespace X = model::X;
namespace U = model::U;
using model::kNx;

ModelPlantComponent::ModelPlantComponent(const model::VehicleParams& params, const model::LowSpeedBlend& low_speed,
                                         double x_m, double y_m, double psi_rad, double period_s, Links links)
    : p_(params), low_speed_(low_speed), period_s_(period_s), links_(links) {
  y_(kNx) = x_m;
  y_(X::kN) = y_m;
  y_(X::kMu) = psi_rad;
  publish(0.0, model::Input::Zero());
}

ModelPlantComponent::Planar ModelPlantComponent::rate(const Planar& y, const model::Input& u) const {
  const model::State q = y.head<kNx>();
  Planar d;
  d << model::timeDerivative<double>(p_, q, u, 0.0, low_speed_), model::progressRate<double>(q, 0.0);
  return d;
}

void ModelPlantComponent::step(double t_s) {
  // the plan's first input acts at once (before the first plan: none)
  const PlanMessage* plan = links_.plan.receive(t_s);
  const model::Input u = plan ? plan->first_input : model::Input::Zero();
  y_ = model::rk4([&](const Planar& y) { return rate(y, u); }, y_, period_s_);
  y_(X::kFm) = std::clamp(y_(X::kFm), p_.fm_min_n, p_.fm_max_n);
  y_(X::kDelta) = std::clamp(y_(X::kDelta), -p_.delta_max_rad, p_.delta_max_rad);
  publish(t_s + period_s_, u);
}

void ModelPlantComponent::publish(double t_s, const model::Input& u) {
  // the IMU's specific force under the input in force: v_x' - r v_y, v_y' + r v_x
  const Planar d = rate(y_, u);
  VehicleState s;
  s.t_s = t_s;
  s.x_m = y_(kNx);
  s.y_m = y_(X::kN);
  s.psi_rad = y_(X::kMu);
  s.vx_mps = y_(X::kVx);
  s.vy_mps = y_(X::kVy);
  s.r_radps = y_(X::kR);
  s.ax_mps2 = d(X::kVx) - s.r_radps * s.vy_mps;
  s.ay_mps2 = d(X::kVy) + s.r_radps * s.vx_mps;
  s.delta_rad = y_(X::kDelta);
  s.ddelta_radps = d(X::kDelta);
  links_.estimate.send(t_s, s);
  PlantReport report;
  report.t_s = t_s;
  report.truth = s;
  report.outputs.ax_mps2 = s.ax_mps2;
  report.outputs.ay_mps2 = s.ay_mps2;
  report.applied.steering_rad = s.delta_rad;
  links_.truth.send(t_s, report);
}

}  // namespace codrive::sim
