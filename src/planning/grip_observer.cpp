#include "planning/grip_observer.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "planning/emergency_settings.hpp"
#include "planning/mpc_settings.hpp"

namespace codrive::planning {

GripCorrectionSettings loadGripObserverSettings(const std::string& path) {
  return gripObserverSettingsFrom(core::loadYamlFile(path), path);
}

const core::SettingsTable<GripCorrectionSettings>& gripObserverSettingsTable() {
  using S = GripCorrectionSettings;
  static const core::SettingsTable<S> table = {
      {"grip_observer.memory_s", "s", 0.01, 1000.0, [](S& s) -> auto& { return s.braking.memory_s; }},
      {"grip_observer.min_weight_s", "s", 0.0, 100.0, [](S& s) -> auto& { return s.braking.min_weight_s; }},
      {"grip_observer.active_share_1", "1", 0.1, 1.0, [](S& s) -> auto& { return s.braking.active_share_1; }},
      {"grip_observer.recovery_per_s", "1/s", 0.0, 10.0, [](S& s) -> auto& { return s.braking.recovery_per_s; }},
      {"grip_observer.braking.dead_band_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.braking.dead_band_1; }},
      {"grip_observer.braking.max_factor_1", "1", 1.0, 10.0, [](S& s) -> auto& { return s.braking.max_factor_1; }},
      {"grip_observer.lateral.dead_band_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.lateral.dead_band_1; }},
      {"grip_observer.lateral.max_factor_1", "1", 1.0, 10.0, [](S& s) -> auto& { return s.lateral.max_factor_1; }},
      {"grip_observer.tyre.memory_s", "s", 0.1, 1000.0, [](S& s) -> auto& { return s.tyre.memory_s; }},
      {"grip_observer.tyre.min_weight_s", "s", 0.0, 100.0, [](S& s) -> auto& { return s.tyre.min_weight_s; }},
      {"grip_observer.tyre.active_share_1", "1", 0.05, 1.0, [](S& s) -> auto& { return s.tyre.active_share_1; }},
      {"grip_observer.tyre.max_long_share_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.tyre.max_long_share_1; }},
      {"grip_observer.tyre.min_speed_mps", "m/s", 1.0, 100.0, [](S& s) -> auto& { return s.tyre.min_speed_mps; }},
      {"grip_observer.tyre.threshold_ratio_1", "1", 0.1, 1.5, [](S& s) -> auto& { return s.tyre.threshold_ratio_1; }},
      {"grip_observer.cautious_start_share_1", "1", 0.1, 1.0, [](S& s) -> auto& { return s.cautious_start_share_1; }},
  };
  return table;
}

GripCorrectionSettings gripObserverSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  GripCorrectionSettings s;
  core::loadSettings(gripObserverSettingsTable(), root, s);
  // the file holds the tuning; a stack switches the observers (config/stacks.yaml aids)
  s.braking.enabled = s.lateral.enabled = s.tyre.enabled = true;
  for (GripObserverSettings* d : {&s.lateral}) {  // what both directions share
    d->memory_s = s.braking.memory_s;
    d->min_weight_s = s.braking.min_weight_s;
    d->active_share_1 = s.braking.active_share_1;
    d->recovery_per_s = s.braking.recovery_per_s;
  }
  s.tyre.max_factor_1 = s.lateral.max_factor_1;  // the same bound on the same lambda
  s.cautious_start_factor_1 = 1.0 / s.cautious_start_share_1;
  if (s.cautious_start_factor_1 > s.lateral.max_factor_1)
    throw InputError(path, root.section("grip_observer").lineOf("cautious_start_share_1"),
                     "grip_observer.cautious_start_share_1 below 1 / lateral.max_factor_1: a start the factor "
                     "could never hold");
  core::skipSectionsOf(mpcSettingsTable(), root);        // MPC-Curv's
  core::skipSectionsOf(emergencySettingsTable(), root);  // the safety layer's
  root.finish();
  return s;
}

double gripLimit_mps2(const model::VehicleParams& p, double vx_mps) {
  const double fn_n = p.mass_kg * model::VehicleParams::kGravity_mps2 + p.lift_coeff_ns2pm2 * vx_mps * vx_mps;
  const double l = p.wheelbase_m();
  const double d = (p.tyre_front.d_1 * p.lr_m + p.tyre_rear.d_1 * p.lf_m) / l;  // load-weighted peak
  return p.ellipse_lambda * d * fn_n / p.mass_kg;
}

GripObserver::GripObserver(const GripObserverSettings& settings) : settings_(settings) { reset(); }

void GripObserver::reset() {
  planned_ = planned_model_ = achieved_ = weight_s_ = 0.0;
  factor_ = settings_.enabled ? std::clamp(settings_.start_factor_1, 1.0, settings_.max_factor_1) : 1.0;
}

void GripObserver::update(double dt_s, double planned_mps2, double measured_mps2, double plan_limit_mps2,
                          double plan_factor_1) {
  if (!settings_.enabled || !std::isfinite(dt_s) || dt_s <= 0.0 || !std::isfinite(planned_mps2) ||
      !std::isfinite(measured_mps2) || !std::isfinite(plan_limit_mps2))
    return;
  dt_s = std::min(dt_s, 1.0);
  const double keep = std::exp(-dt_s / settings_.memory_s);
  planned_ *= keep;
  planned_model_ *= keep;
  achieved_ *= keep;
  weight_s_ *= keep;
  // the window holds every tick where the plan or the car is near the limit, so a response that
  // lags the plan counts its ramp out as well as its ramp in
  const double planned = std::max(planned_mps2, 0.0), achieved = std::max(measured_mps2, 0.0);
  const double active_above = settings_.active_share_1 * plan_limit_mps2;
  const bool counts = planned > active_above || achieved > active_above;
  if (counts) {
    planned_ += planned * dt_s;
    planned_model_ += planned * (std::isfinite(plan_factor_1) ? plan_factor_1 : factor_) * dt_s;
    achieved_ += achieved * dt_s;
    weight_s_ += dt_s;
  }
  if (weight_s_ < settings_.min_weight_s || !counts) return;
  // planned over achieved as the plans were made: the car's shortfall. Against the factor the
  // plans were made with, not the one in force: the window holds plans of earlier factors
  const double shortfall = planned_ / std::max(achieved_, 1e-9 * planned_);
  if (shortfall > 1.0 + settings_.dead_band_1)
    factor_ = planned_model_ / std::max(achieved_, planned_model_ / settings_.max_factor_1);  // plan what it did
  else
    factor_ *= std::exp(-settings_.recovery_per_s * dt_s);  // following it: probe for more
  factor_ = std::clamp(factor_, 1.0, settings_.max_factor_1);
}

}  // namespace codrive::planning
