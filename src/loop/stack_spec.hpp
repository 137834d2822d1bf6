#pragma once
// The stacks a closed loop can race (config/stacks.yaml): a ladder from the paper's baseline to
// codrive's full stack. A stack is the paper's LLC or its baseline's (vazquez2020), with or
// without torque vectoring, plus codrive's aids beyond the paper, each switchable, and its own
// tuning: the share of the model's grip it plans with and the room it keeps from the edges.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"

namespace codrive::sim {

/// codrive's additions beyond the paper; the paper's stacks have none of them.
struct StackAids {
  bool grip_observer = false;         ///< MPC-Curv's online correction of the model's grip
  bool adaptive_delay_shift = false;  ///< the LLC's delay shift follows the measured delays
  bool yaw_gain_schedule = false;     ///< the LLC's yaw gain falls with latency and speed
  /// the first corners at a share of the model's grip, raised by the grip observer as the car
  /// shows it follows (a surface nothing is known of); needs grip_observer
  bool cautious_start = false;
  bool any() const { return grip_observer || adaptive_delay_shift || yaw_gain_schedule || cautious_start; }
};

/// The aids' names as the configuration and `study --ablate` write them.
inline constexpr const char* kAidNames[] = {"grip_observer", "adaptive_delay_shift", "yaw_gain_schedule",
                                            "cautious_start"};

struct StackSpec {
  std::string name;                ///< e.g. "full"; names a stack's outputs
  std::string llc = "paper";       ///< "paper" or "baseline", as the file names it
  bool baseline_llc = false;       ///< llc is the baseline's (held first input, predicted start state)
  /// M_tv in TRO and MPC-Curv: the paper's LLC tracks it, the baseline's plans without it
  bool torque_vectoring = true;
  StackAids aids;
  double planning_grip_1 = 1.0;    ///< share of the model's usable grip (friction_ellipse.lambda_1)
  double track_margin_m = 0.6;     ///< room kept free at each edge of the map
};

/// The keys of one stack's section of a stacks file.
const core::SettingsTable<StackSpec>& stackSettingsTable();

/// Whether two stacks plan alike (the same TRO problem: M_tv, grip share and margin), so one TRO
/// line serves both.
bool plansAlike(const StackSpec& a, const StackSpec& b);

/// One aid's switch by name (std::invalid_argument for an unknown name).
bool& aidSwitch(StackAids& aids, const std::string& aid);
bool aidOn(const StackAids& aids, const std::string& aid);

/// Every stack of a stacks file, in the file's order. Strict like every configuration file:
/// unknown, duplicate or missing keys, values out of range, and an aid the stack's LLC does not
/// have (the baseline LLC has no delay shift to adapt and a fixed yaw gain) raise InputError
/// naming the file, line and key.
std::vector<StackSpec> loadStacks(const std::string& path);
/// The stack `name` of the file (InputError naming the file and its stacks when absent).
StackSpec loadStack(const std::string& path, const std::string& name);
/// The same from a stacks file already read (`path` names it in errors).
std::vector<StackSpec> stacksFrom(const YAML::Node& doc, const std::string& path);
/// The stack `name` of `stacks`, read from `path` (InputError naming the file and its stacks when absent).
StackSpec stackNamed(const std::vector<StackSpec>& stacks, const std::string& name, const std::string& path);
/// `stack` without `aid`, named "<stack>-<aid>" (study --ablate); without the grip observer also
/// without the cautious start that it raises.
StackSpec withoutAid(StackSpec stack, const std::string& aid);
/// The stacks `stack` without each of its aids in turn (empty when it has none).
std::vector<StackSpec> ablations(const StackSpec& stack);

}  // namespace codrive::sim
