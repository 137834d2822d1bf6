// The declarative settings table: one row per key drives loading (every key required, known, in
// its range; an open lower bound; whole numbers whole; nested sections finished) and the echo of
// the values in effect under the same keys.
#include "core/settings_table.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace codrive::core {
namespace {

struct Tuning {
  double gain_1 = 0.0;
  double time_s = 0.0;
  int stages_1 = 0;
  bool enabled = false;
  std::string name;
  double inner_m = 0.0;
};

const SettingsTable<Tuning>& table() {
  using S = Tuning;
  static const SettingsTable<S> t = {
      {"a.gain_1", "1", 0.0, 10.0, [](S& s) -> auto& { return s.gain_1; }},
      {"a.time_s", "s", 0.0, 1.0, LowerBound::kExclusive, [](S& s) -> auto& { return s.time_s; }},
      {"a.stages_1", "1", 1, 100, [](S& s) -> auto& { return s.stages_1; }},
      {"a.enabled", [](S& s) -> auto& { return s.enabled; }},
      {"b.name", [](S& s) -> auto& { return s.name; }},
      {"b.c.inner_m", "m", -1.0, 1.0, [](S& s) -> auto& { return s.inner_m; }},
  };
  return t;
}

const char* kGood =
    "a:\n  gain_1: 2.5\n  time_s: 0.5\n  stages_1: 40\n  enabled: true\n"
    "b:\n  name: x\n  c:\n    inner_m: -0.25\n";

Tuning load(const std::string& text) {
  YamlSection root(parseYamlText(text, "t.yaml"), "t.yaml", "");
  Tuning s;
  loadSettings(table(), root, s);
  root.finish();
  return s;
}

/// The message and line of the error loading `text`.
std::pair<std::string, int> refusal(const std::string& text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return {e.message(), e.line()};
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return {"", 0};
}

std::string edited(const std::string& from, const std::string& to) {
  std::string text = kGood;
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(SettingsTable, LoadsEveryKindIntoItsMember) {
  const Tuning s = load(kGood);
  EXPECT_EQ(s.gain_1, 2.5);
  EXPECT_EQ(s.time_s, 0.5);
  EXPECT_EQ(s.stages_1, 40);
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.inner_m, -0.25);
}

TEST(SettingsTable, TheEchoHoldsEveryKeyUnderItsSectionsWithTheValueInEffect) {
  Tuning s = load(kGood);
  s.stages_1 = 12;  // as a run changed it
  const nlohmann::json j = settingsJson(table(), s);
  EXPECT_EQ(j.at("a").at("gain_1"), 2.5);
  EXPECT_EQ(j.at("a").at("stages_1"), 12);
  EXPECT_TRUE(j.at("a").at("stages_1").is_number_integer());
  EXPECT_EQ(j.at("a").at("enabled"), true);
  EXPECT_EQ(j.at("b").at("name"), "x");
  EXPECT_EQ(j.at("b").at("c").at("inner_m"), -0.25);
  EXPECT_EQ(settingKeys(table()).size(), 6u);
  EXPECT_EQ(j.at("a").size() + j.at("b").size(), 6u);  // a's four, b's name and its section c
}

TEST(SettingsTable, RefusesWhatTheRowsDoNotAllowNamingKeyAndLine) {
  EXPECT_EQ(refusal(edited("gain_1: 2.5", "gain_1: 12")), std::make_pair(
      std::string("'a.gain_1' = 12 is outside the physical range [0, 10]"), 2));
  // an open lower bound: a time constant of zero is refused, the upper end allowed
  EXPECT_NE(refusal(edited("time_s: 0.5", "time_s: 0")).first.find("(0, 1]"), std::string::npos);
  EXPECT_EQ(load(edited("time_s: 0.5", "time_s: 1")).time_s, 1.0);
  EXPECT_NE(refusal(edited("stages_1: 40", "stages_1: 40.9")).first.find("whole number"), std::string::npos);
  EXPECT_NE(refusal(edited("enabled: true", "enabled: 2")).first.find("true or false"), std::string::npos);
  // unknown in a table's section, also a nested one; missing: at the section's header
  EXPECT_EQ(refusal(edited("    inner_m: -0.25\n", "    inner_m: -0.25\n    outer_m: 1\n")),
            std::make_pair(std::string("unknown key 'b.c.outer_m'"), 10));
  EXPECT_EQ(refusal(edited("  c:\n", "  d: 1\n  c:\n")), std::make_pair(std::string("unknown key 'b.d'"), 8));
  EXPECT_EQ(refusal(edited("  stages_1: 40\n", "")), std::make_pair(std::string("missing key 'a.stages_1'"), 1));
  EXPECT_EQ(refusal(edited("    inner_m: -0.25\n", "    {}\n")).second, 8);
}

TEST(SettingsTable, ASectionNoRowNamesIsLeftToTheCaller) {
  const std::string text = std::string(kGood) + "other:\n  x: 1\n";
  YamlSection root(parseYamlText(text, "t.yaml"), "t.yaml", "");
  Tuning s;
  loadSettings(table(), root, s);
  EXPECT_THROW(root.finish(), InputError);  // unknown at the top level unless the caller skips it
}

}  // namespace
}  // namespace codrive::core
