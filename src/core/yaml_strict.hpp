#pragma once
// Strict YAML access for configuration files: every key is known, appears once, holds a finite
// number in its physical range; errors name the file, the line and the key.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

namespace codrive::core {

/// Whether v lies in [lo, hi], or (lo, hi] when above_lo; and that range as text, "[lo, hi]".
bool inPhysicalRange(double v, double lo, double hi, bool above_lo);
std::string physicalRangeText(double lo, double hi, bool above_lo);

/// Loads a YAML file; missing file, directory, empty file or syntax error -> InputError.
YAML::Node loadYamlFile(const std::string& path);
/// The same for a file's text already read (`path` names it in errors).
YAML::Node parseYamlText(const std::string& text, const std::string& path);

/// A map section that checks each key is read once and no unknown key is left over.
class YamlSection {
 public:
  YamlSection(const YAML::Node& node, std::string file, std::string path);
  /// A required finite number in [lo, hi].
  double number(const std::string& key, double lo, double hi);
  /// A required finite number in (lo, hi]: above lo, at most hi.
  double numberAbove(const std::string& key, double lo, double hi);
  /// A required whole number in [lo, hi]: 40.9 is refused, not read as 40.
  int integer(const std::string& key, int lo, int hi);
  /// An optional number: `fallback` when the key is absent.
  double numberOr(const std::string& key, double fallback, double lo, double hi);
  bool flag(const std::string& key);
  bool flagOr(const std::string& key, bool fallback);
  std::string text(const std::string& key);
  bool has(const std::string& key) const;
  /// A nested map section (required).
  YamlSection section(const std::string& key);
  /// Marks a key as handled elsewhere (e.g. a section another loader validates).
  void skip(const std::string& key);
  /// Throws for every key not consumed (typo / unknown key).
  void finish() const;
  int line() const;
  int lineOf(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node lookup(const std::string& key) const;
  double read(const std::string& key, double lo, double hi, bool above_lo);
  std::string qualified(const std::string& key) const;  ///< "section.key"
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
  int header_line_ = 0;  ///< the line of the key that opens this section (0: the top level)
};

}  // namespace codrive::core
