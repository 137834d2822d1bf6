#pragma once
// Forward prediction of the measured state over the known latency, the way the paper's baseline
// (vazquez2020) handled its delays: the estimate is measured at t_from (its time stamp, before
// the MPC tick) and the MPC's first input acts at t_to (after its computation time), so the MPC
// starts from the planning model's state at t_to, integrated from the estimate with the inputs
// of the previous plan. Only the baseline uses it; the full stack shifts its targets in the LLC.
#include <functional>

#include "model/bicycle_model.hpp"
#include "planning/mpc_curv.hpp"

namespace codrive::planning {

struct PredictorSettings {
  double step_s = 0.005;        ///< RK2 step; the latency (about 15 ms) in a few steps
  model::LowSpeedBlend low_speed{};
};

/// Progress s along the centre line and the reduced state at one time.
struct PredictedState {
  double t_s = 0.0;
  double s_m = 0.0;
  model::State x = model::State::Zero();
};

/// The previous plan's input u at time t_s (zero-order hold per stage); zero outside the plan,
/// which holds F_M and delta and applies no M_tv.
model::Input planInputAt(const MpcPlan& plan, double t_s);
/// The previous plan's lifted state (model::X::kFm or kDelta: the planner's own commands) at time
/// t_s, linear within a stage (its rate is an input); fallback outside the plan.
double planLiftedStateAt(const MpcPlan& plan, double t_s, int state_index, double fallback);

/// Integrates x_dot = f(x, u(t); kappa(s)) and s_dot from `from` to t_to_s with the previous
/// plan's inputs (an empty plan: zero inputs). t_to_s <= from.t_s returns `from` unchanged.
PredictedState predictState(const model::VehicleParams& vehicle, const PredictorSettings& settings,
                            const std::function<double(double)>& curvature_of_s, const MpcPlan& previous,
                            const PredictedState& from, double t_to_s);

}  // namespace codrive::planning
