#include "planning/mpc_start.hpp"

#include "planning/state_predictor.hpp"

namespace codrive::planning {

namespace X = model::X;

MpcEstimate mpcStart(const model::VehicleParams& vehicle, const MpcSettings& settings, const track::ReferencePath& track,
                     const MpcPlan& prev, bool have_plan, double t_s, const MeasuredState& measured,
                     const LatencyPrediction& latency) {
  MpcEstimate e;
  e.t_s = t_s;
  e.s_m = measured.s_m;
  e.x = measured.x;
  // F_M continued from the previous plan, one stage on
  e.x(X::kFm) = have_plan ? prev.x[1](X::kFm) * (1.0 / settings.time_scaling) +
                                prev.x[0](X::kFm) * (1.0 - 1.0 / settings.time_scaling)
                          : 0.0;
  if (!latency.predict) return e;
  // measured at its stamp, acted on computation_s from now: start from the model's state then.
  // F_M and delta are the planner's own commands (held by the LLC): continued from the previous
  // plan, so the new plan starts from the command in force when it acts, not from a steering
  // angle that lags it by the actuator's dead time and response
  PredictedState from;
  from.t_s = measured.t_s;
  from.s_m = e.s_m;
  from.x = e.x;
  from.x(X::kFm) = planLiftedStateAt(prev, from.t_s, X::kFm, e.x(X::kFm));  // prev: empty at first
  from.x(X::kDelta) = planLiftedStateAt(prev, from.t_s, X::kDelta, e.x(X::kDelta));
  PredictorSettings ps;
  ps.low_speed = settings.low_speed;
  const PredictedState to = predictState(
      vehicle, ps, [&track](double s) { return track.curvature(s); }, prev, from, t_s + latency.computation_s);
  e.t_s = to.t_s;
  e.s_m = to.s_m;
  e.x = to.x;
  return e;
}

}  // namespace codrive::planning
