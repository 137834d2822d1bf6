// The strict YAML access of every configuration loader: keys that are not names (a list, a
// map or null as a key) are bad input naming the file and the key's line, not a yaml-cpp
// exception escaping (found by fuzzing the vehicle, MPC and study loaders).
#include "core/yaml_strict.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "support/temp_dir.hpp"

namespace codrive::core {
namespace {

/// Writes `text` to `name` in this process's own temporary directory; returns its path.
std::string writeTemp(const std::string& name, const std::string& text) {
  static const test::TempDir dir("yaml_strict");
  return dir.write(name, text);
}

/// Reads `text` as a file with a section `a` holding `b` and `c`; returns the error's line.
int errorLine(const std::string& name, const std::string& text, const std::string& needle) {
  const std::string path = writeTemp(name, text);
  try {
    YamlSection root(loadYamlFile(path), path, "");
    YamlSection a = root.section("a");
    a.number("b", 0.0, 10.0);
    a.finish();
    root.finish();
    ADD_FAILURE() << "accepted " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.what();
    return e.line();
  }
  return -1;
}

TEST(YamlStrict, KeysThatAreNotNamesAreBadInput) {
  EXPECT_EQ(errorLine("top_list.yaml", "? [a, b]\n: 1\n", "the top level' is not a name"), 1);
  EXPECT_EQ(errorLine("top_map.yaml", "a:\n  b: 1\n{x: 1}: 2\n", "the top level' is not a name"), 3);
  EXPECT_EQ(errorLine("nested.yaml", "a:\n  b: 1\n  ? [c]\n  : 2\n", "'a' is not a name"), 3);
  EXPECT_EQ(errorLine("null.yaml", "a:\n  b: 1\n  ~: 2\n", "'a' is not a name"), 3);
}

TEST(YamlStrict, WellFormedFileReadsAndUnknownKeysStillFail) {
  const std::string ok = writeTemp("ok.yaml", "a:\n  b: 2.5\n");
  YamlSection root(loadYamlFile(ok), ok, "");
  YamlSection a = root.section("a");
  EXPECT_DOUBLE_EQ(a.number("b", 0.0, 10.0), 2.5);
  EXPECT_NO_THROW(a.finish());
  EXPECT_NO_THROW(root.finish());
  EXPECT_EQ(errorLine("unknown.yaml", "a:\n  b: 1\n  c: 2\n", "unknown key 'a.c'"), 3);
}

TEST(YamlStrict, AWholeNumberKeyRefusesAFraction) {
  const std::string path = writeTemp("integer.yaml", "horizon:\n  stages_1: 40.9\n  substeps_1: 3\n  big_1: 1e3\n");
  YamlSection root(loadYamlFile(path), path, "");
  YamlSection h = root.section("horizon");
  EXPECT_EQ(h.integer("substeps_1", 1, 10), 3);
  EXPECT_EQ(h.integer("big_1", 1, 1000), 1000);
  try {
    h.integer("stages_1", 2, 400);
    ADD_FAILURE() << "40.9 read as a whole number";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.message().find("'horizon.stages_1' must be a whole number, not 40.9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace codrive::core
