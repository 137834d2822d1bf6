// The stacks file (config/stacks.yaml): the paper's two stacks have none of codrive's aids, the
// full stack all of them; each aid can be switched off alone; the file is read strictly.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/error.hpp"
#include "loop/stack_spec.hpp"
#include "support/expect_input_error.hpp"
#include "support/temp_dir.hpp"
#include "support/sim_test_util.hpp"

namespace codrive::sim {
namespace {

std::string shippedFile() { return test::dataPath("config/stacks.yaml"); }

std::string shippedText() {
  std::ifstream in(shippedFile());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The shipped file with `from` replaced by `to` (the first match), written to this process's
/// temporary directory (each call over the last); returns its path and sets `line` to the
/// 1-based line of the change.
std::string editedFile(const std::string& from, const std::string& to, int& line) {
  std::string text = shippedText();
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("not in the shipped file: " + from);
  text.replace(at, from.size(), to);
  line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  static const codrive::test::TempDir dir("stack_spec");
  return dir.write("stacks.yaml", text);
}

void expectRefused(const std::string& path, int line, const std::string& word) {
  codrive::test::expectInputError([](const std::string& p) { return loadStacks(p); }, path, line, word);
}

TEST(StackSpec, TheShippedLadderIsThePapersTwoStacksAndCodrivesAids) {
  const std::vector<StackSpec> stacks = loadStacks(shippedFile());
  std::vector<std::string> names;
  for (const StackSpec& s : stacks) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"baseline", "paper", "full", "baseline+aids"}));

  const StackSpec baseline = loadStack(shippedFile(), "baseline");
  EXPECT_TRUE(baseline.baseline_llc);
  EXPECT_FALSE(baseline.torque_vectoring) << "the paper's baseline has no M_tv";
  EXPECT_FALSE(baseline.aids.any());
  const StackSpec paper = loadStack(shippedFile(), "paper");
  EXPECT_FALSE(paper.baseline_llc);
  EXPECT_TRUE(paper.torque_vectoring);
  EXPECT_FALSE(paper.aids.any()) << "the paper's full stack exactly: none of codrive's aids";
  const StackSpec full = loadStack(shippedFile(), "full");
  for (const char* aid : kAidNames) EXPECT_TRUE(aidOn(full.aids, aid)) << aid;
  const StackSpec base_aids = loadStack(shippedFile(), "baseline+aids");
  EXPECT_TRUE(base_aids.baseline_llc);
  EXPECT_TRUE(base_aids.aids.grip_observer) << "the grip observer is MPC-level: the baseline may have it";
  for (const StackSpec& s : stacks) {
    EXPECT_GT(s.planning_grip_1, 0.5) << s.name;
    EXPECT_LE(s.planning_grip_1, 1.0) << s.name << ": never more grip than the identified model's";
    EXPECT_GE(s.track_margin_m, 0.0) << s.name;
  }
}

TEST(StackSpec, AnAblationIsTheStackWithoutOneAid) {
  const StackSpec full = loadStack(shippedFile(), "full");
  const std::vector<StackSpec> ablated = ablations(full);
  ASSERT_EQ(ablated.size(), std::size(kAidNames));
  for (std::size_t k = 0; k < ablated.size(); ++k) {
    EXPECT_EQ(ablated[k].name, std::string("full-") + kAidNames[k]);
    const std::string off = kAidNames[k];
    for (const std::string aid : kAidNames) {
      // the cautious start rides on the grip observer: without it, it goes too
      const bool needs_off = aid == off || (off == "grip_observer" && aid == "cautious_start");
      EXPECT_EQ(aidOn(ablated[k].aids, aid), !needs_off) << off << ": " << aid;
    }
    EXPECT_EQ(ablated[k].planning_grip_1, full.planning_grip_1) << "an ablation keeps the stack's tuning";
    EXPECT_TRUE(plansAlike(ablated[k], full));
  }
  const StackSpec by_name = loadStack(shippedFile(), "full-grip_observer");
  EXPECT_FALSE(by_name.aids.grip_observer);
  EXPECT_TRUE(by_name.aids.adaptive_delay_shift);
  EXPECT_TRUE(ablations(loadStack(shippedFile(), "paper")).empty());
  EXPECT_FALSE(plansAlike(full, loadStack(shippedFile(), "baseline"))) << "the baseline's TRO has no M_tv";
}

TEST(StackSpec, AnUnknownStackNamesTheFilesStacks) {
  try {
    loadStack(shippedFile(), "fast");
    FAIL() << "accepted an unknown stack";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), shippedFile());
    EXPECT_NE(std::string(e.what()).find("baseline, paper, full, baseline+aids"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadStack(shippedFile(), "paper-grip_observer"), InputError) << "paper has no aid to take away";
}

TEST(StackSpec, BadFilesNameTheirLine) {
  int line = 0;
  std::string path = editedFile("  planning_grip_1: 1.0", "  planning_grip_1: 1.2", line);
  expectRefused(path, line, "planning_grip_1");
  path = editedFile("  llc: baseline", "  llc: fast", line);
  expectRefused(path, line, "llc");
  path = editedFile("{grip_observer: false, adaptive_delay_shift: false", "{grip_observer: false, adaptive_delay: false",
                    line);
  expectRefused(path, line, "adaptive_delay");
  // the baseline LLC has no delay shift to adapt
  path = editedFile("{grip_observer: false, adaptive_delay_shift: false", "{grip_observer: false, adaptive_delay_shift: true",
                    line);
  expectRefused(path, line, "baseline LLC");
  // a cautious start nothing would raise
  path = editedFile("{grip_observer: false, adaptive_delay_shift: false, yaw_gain_schedule: false, cautious_start: false}",
                    "{grip_observer: false, adaptive_delay_shift: false, yaw_gain_schedule: false, cautious_start: true}",
                    line);
  expectRefused(path, line, "cautious_start needs grip_observer");
  path = editedFile("  track_margin_m: 0.6\n", "", line);
  expectRefused(path, line - 4, "track_margin_m");  // a missing key: at its section's header
}

}  // namespace
}  // namespace codrive::sim
