#include "planning/planning_grip.hpp"

#include <stdexcept>

#include "core/yaml_strict.hpp"

namespace codrive::planning {

double PlanningGrip::forStack(const std::string& stack) const {
  if (stack == "full") return full_1;
  if (stack == "baseline") return baseline_1;
  throw std::invalid_argument("unknown stack '" + stack + "' (full or baseline)");
}

PlanningGrip loadPlanningGrip(const std::string& path) {
  core::YamlSection root(core::loadYamlFile(path), path, "");
  PlanningGrip g;
  auto s = root.section("planning_grip");
  // above 1 would promise grip the identified model does not have
  g.full_1 = s.number("full_1", 0.5, 1.0);
  g.baseline_1 = s.number("baseline_1", 0.5, 1.0);
  s.finish();
  for (const char* other : {"horizon", "cost", "soft_constraints", "low_speed", "solver", "emergency", "grip_observer"})
    if (root.has(other)) root.skip(other);
  root.finish();
  return g;
}

model::VehicleParams withPlanningGrip(model::VehicleParams p, double share_1) {
  p.ellipse_lambda *= share_1;
  return p;
}

}  // namespace codrive::planning
