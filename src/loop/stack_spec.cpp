#include "loop/stack_spec.hpp"

#include <stdexcept>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::sim {

bool plansAlike(const StackSpec& a, const StackSpec& b) {
  return a.torque_vectoring == b.torque_vectoring && a.planning_grip_1 == b.planning_grip_1 &&
         a.track_margin_m == b.track_margin_m;
}

bool& aidSwitch(StackAids& aids, const std::string& aid) {
  if (aid == "grip_observer") return aids.grip_observer;
  if (aid == "adaptive_delay_shift") return aids.adaptive_delay_shift;
  if (aid == "yaw_gain_schedule") return aids.yaw_gain_schedule;
  if (aid == "cautious_start") return aids.cautious_start;
  throw std::invalid_argument("unknown aid '" + aid + "'");
}

bool aidOn(const StackAids& aids, const std::string& aid) {
  StackAids copy = aids;
  return aidSwitch(copy, aid);
}

const core::SettingsTable<StackSpec>& stackSettingsTable() {
  using S = StackSpec;
  static const core::SettingsTable<S> table = {
      {"llc", [](S& s) -> auto& { return s.llc; }},
      {"aids.grip_observer", [](S& s) -> auto& { return s.aids.grip_observer; }},
      {"aids.adaptive_delay_shift", [](S& s) -> auto& { return s.aids.adaptive_delay_shift; }},
      {"aids.yaw_gain_schedule", [](S& s) -> auto& { return s.aids.yaw_gain_schedule; }},
      {"aids.cautious_start", [](S& s) -> auto& { return s.aids.cautious_start; }},
      // above 1 would promise grip the identified model does not have
      {"planning_grip_1", "1", 0.5, 1.0, [](S& s) -> auto& { return s.planning_grip_1; }},
      {"track_margin_m", "m", 0.0, 5.0, [](S& s) -> auto& { return s.track_margin_m; }},
  };
  return table;
}

std::vector<StackSpec> loadStacks(const std::string& path) { return stacksFrom(core::loadYamlFile(path), path); }

std::vector<StackSpec> stacksFrom(const YAML::Node& root_node, const std::string& path) {
  if (!root_node.IsMap()) throw InputError(path, root_node.Mark().line + 1, "a stacks file is a map of stacks by name");
  core::YamlSection root(root_node, path, "");
  std::vector<StackSpec> stacks;
  for (const auto& entry : root_node) {
    StackSpec s;
    s.name = entry.first.as<std::string>();
    const int line = entry.first.Mark().line + 1;
    if (s.name.empty() || s.name.find_first_of(" ,/\\\t") != std::string::npos)
      throw InputError(path, line, "stack name '" + s.name + "' must be non-empty without spaces, commas or slashes");
    auto st = root.section(s.name);
    core::loadSettings(stackSettingsTable(), st, s);
    if (s.llc != "paper" && s.llc != "baseline")
      throw InputError(path, st.lineOf("llc"), "'" + s.name + ".llc' must be paper or baseline, got '" + s.llc + "'");
    s.baseline_llc = s.llc == "baseline";
    s.torque_vectoring = !s.baseline_llc;
    if (s.baseline_llc && (s.aids.adaptive_delay_shift || s.aids.yaw_gain_schedule))
      throw InputError(path, st.lineOf("aids"),
                       "'" + s.name + "': the baseline LLC has no delay shift and a fixed yaw gain; "
                       "adaptive_delay_shift and yaw_gain_schedule need llc: paper");
    if (s.aids.cautious_start && !s.aids.grip_observer)
      throw InputError(path, st.lineOf("aids"),
                       "'" + s.name + "': cautious_start needs grip_observer (nothing else raises the grip it starts with)");
    st.finish();
    stacks.push_back(s);
  }
  root.finish();
  if (stacks.empty()) throw InputError(path, 1, "no stack defined");
  return stacks;
}

StackSpec loadStack(const std::string& path, const std::string& name) { return stackNamed(loadStacks(path), name, path); }

StackSpec stackNamed(const std::vector<StackSpec>& stacks, const std::string& name, const std::string& path) {
  std::string names;
  for (const StackSpec& s : stacks) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  // an ablation of a stack of the file: "<stack>-<aid>"
  for (const StackSpec& s : stacks)
    for (const char* aid : kAidNames)
      if (name == s.name + "-" + aid && aidOn(s.aids, aid)) return withoutAid(s, aid);
  throw InputError(path, 0, "no stack '" + name + "' (the file's stacks: " + names +
                                "; an ablation is <stack>-<aid>, of an aid the stack has)");
}

StackSpec withoutAid(StackSpec stack, const std::string& aid) {
  aidSwitch(stack.aids, aid) = false;
  if (aid == "grip_observer") stack.aids.cautious_start = false;
  stack.name += "-" + aid;
  return stack;
}

std::vector<StackSpec> ablations(const StackSpec& stack) {
  std::vector<StackSpec> out;
  for (const char* aid : kAidNames)
    if (aidOn(stack.aids, aid)) out.push_back(withoutAid(stack, aid));
  return out;
}

}  // namespace codrive::sim
