#include "planning/grip_observer.hpp"

#include <algorithm>
#include <cmath>

#include "core/yaml_strict.hpp"

namespace codrive::planning {

GripCorrectionSettings loadGripObserverSettings(const std::string& path) {
  core::YamlSection root(core::loadYamlFile(path), path, "");
  auto g = root.section("grip_observer");
  GripObserverSettings common;
  common.enabled = true;  // the file holds the tuning; a stack switches it (config/stacks.yaml aids)
  common.memory_s = g.number("memory_s", 0.01, 1000.0);
  common.min_weight_s = g.number("min_weight_s", 0.0, 100.0);
  auto direction = [&](const char* key) {
    GripObserverSettings s = common;
    auto d = g.section(key);
    s.active_above_mps2 = d.number("active_above_mps2", 0.1, 100.0);
    s.max_factor_1 = d.number("max_factor_1", 1.0, 10.0);
    d.finish();
    return s;
  };
  GripCorrectionSettings s;
  s.braking = direction("braking");
  s.lateral = direction("lateral");
  g.finish();
  for (const char* other : {"horizon", "cost", "soft_constraints", "low_speed", "solver", "emergency"})
    if (root.has(other)) root.skip(other);
  root.finish();
  return s;
}

GripObserver::GripObserver(const GripObserverSettings& settings) : settings_(settings) {}

void GripObserver::reset() {
  planned_ = achieved_ = weight_s_ = 0.0;
  factor_ = 1.0;
}

void GripObserver::update(double dt_s, double planned_mps2, double measured_mps2) {
  if (!settings_.enabled || !std::isfinite(dt_s) || dt_s <= 0.0 || !std::isfinite(planned_mps2) ||
      !std::isfinite(measured_mps2))
    return;
  const double keep = std::exp(-std::min(dt_s, 1.0) / settings_.memory_s);
  planned_ *= keep;
  achieved_ *= keep;
  weight_s_ *= keep;
  // the window holds every tick where the plan or the car is near the limit, so a response that
  // lags the plan counts its ramp out as well as its ramp in
  const double planned = std::max(planned_mps2, 0.0), achieved = std::max(measured_mps2, 0.0);
  if (planned > settings_.active_above_mps2 || achieved > settings_.active_above_mps2) {
    planned_ += planned * dt_s;
    achieved_ += achieved * dt_s;
    weight_s_ += dt_s;
  }
  if (weight_s_ < settings_.min_weight_s) return;
  const double ratio = planned_ / std::max(achieved_, planned_ / settings_.max_factor_1);
  factor_ = std::clamp(ratio, 1.0, settings_.max_factor_1);
}

}  // namespace codrive::planning
