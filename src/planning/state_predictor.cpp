#include "planning/state_predictor.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::planning {

namespace X = model::X;

namespace {
/// Stage of the plan that holds t_s, -1 outside.
int stageAt(const MpcPlan& plan, double t_s) {
  if (plan.u.empty() || !(plan.dt_s > 0.0)) return -1;
  const double q = (t_s - plan.t0_s) / plan.dt_s;
  if (!(q >= 0.0) || q >= static_cast<double>(plan.u.size())) return -1;
  return static_cast<int>(std::floor(q));
}
}  // namespace

model::Input planInputAt(const MpcPlan& plan, double t_s) {
  const int k = stageAt(plan, t_s);
  return k < 0 ? model::Input::Zero() : plan.u[k];
}

double planLiftedStateAt(const MpcPlan& plan, double t_s, int i, double fallback) {
  const int k = stageAt(plan, t_s);
  if (k < 0 || plan.x.size() < plan.u.size() + 1) return fallback;
  const double w = (t_s - plan.t0_s) / plan.dt_s - k;
  return (1.0 - w) * plan.x[k](i) + w * plan.x[k + 1](i);
}

PredictedState predictState(const model::VehicleParams& p, const PredictorSettings& settings,
                            const std::function<double(double)>& kappa_of, const MpcPlan& previous,
                            const PredictedState& from, double t_to_s) {
  PredictedState y = from;
  if (!(t_to_s > from.t_s)) return y;
  const int steps = std::max(1, static_cast<int>(std::ceil((t_to_s - from.t_s) / settings.step_s - 1e-9)));
  const double h = (t_to_s - from.t_s) / steps;
  auto rate = [&](double s, const model::State& x, const model::Input& u, double* s_dot) {
    const double kappa = kappa_of(s);
    *s_dot = model::progressRate(x, kappa);
    return model::timeDerivative<double>(p, x, u, kappa, settings.low_speed);
  };
  for (int i = 0; i < steps; ++i) {
    // the input of the stage the step starts in (explicit midpoint: RK2, as the MPC's stages)
    const model::Input u = planInputAt(previous, y.t_s + 0.5 * h);
    double sd1 = 0.0, sd2 = 0.0;
    const model::State k1 = rate(y.s_m, y.x, u, &sd1);
    const model::State xm = y.x + 0.5 * h * k1;
    const model::State k2 = rate(y.s_m + 0.5 * h * sd1, xm, u, &sd2);
    y.x += h * k2;
    y.s_m += h * sd2;
    y.t_s += h;
  }
  y.t_s = t_to_s;
  return y;
}

}  // namespace codrive::planning
