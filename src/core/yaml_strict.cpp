#include "core/yaml_strict.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "core/error.hpp"

namespace codrive::core {

bool inPhysicalRange(double v, double lo, double hi, bool above_lo) {
  return (above_lo ? v > lo : v >= lo) && v <= hi;
}

std::string physicalRangeText(double lo, double hi, bool above_lo) {
  std::ostringstream os;
  os << (above_lo ? "(" : "[") << lo << ", " << hi << "]";
  return os.str();
}

YAML::Node loadYamlFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError(path, 0, "cannot open file (does it exist?)");
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory, expected a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseYamlText(buffer.str(), path);
}

YAML::Node parseYamlText(const std::string& text, const std::string& path) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, 0, "file is empty");
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0 || (c < 0x09) || (c > 0x0d && c < 0x20 && c != 0x1b)) {
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + i, '\n'));
      throw InputError(path, line, "binary data, expected a YAML text file");
    }
  }
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(path, root.Mark().line + 1, "expected a YAML map at the top level");
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
}

YamlSection::YamlSection(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) throw InputError(file_, line(), "'" + path_ + "' must be a map of keys");
  // yaml-cpp keeps duplicate keys as separate pairs: reject them here. A key that is a list or a
  // map (`? [a, b]`) or null names nothing; every later lookup reads keys as text.
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw InputError(file_, kv.first.Mark().line + 1,
                       "a key of '" + (path_.empty() ? std::string("the top level") : path_) + "' is not a name");
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second)
      throw InputError(file_, kv.first.Mark().line + 1, "duplicate key '" + qualified(key) + "'");
  }
}

std::string YamlSection::qualified(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

int YamlSection::line() const { return node_.Mark().line + 1; }

int YamlSection::lineOf(const std::string& key) const {
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return kv.first.Mark().line + 1;
  return line();
}

bool YamlSection::has(const std::string& key) const {
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return true;
  return false;
}

YAML::Node YamlSection::lookup(const std::string& key) const {
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return kv.second;
  // at the section's header: the key belongs there
  throw InputError(file_, header_line_ > 0 ? header_line_ : line(), "missing key '" + qualified(key) + "'");
}

double YamlSection::number(const std::string& key, double lo, double hi) { return read(key, lo, hi, false); }

double YamlSection::numberAbove(const std::string& key, double lo, double hi) { return read(key, lo, hi, true); }

double YamlSection::read(const std::string& key, double lo, double hi, bool above_lo) {
  const YAML::Node v = lookup(key);
  used_.insert(key);
  const int at = v.Mark().line + 1;
  const std::string name = qualified(key);
  if (!v.IsScalar()) throw InputError(file_, at, "'" + name + "' must be a number");
  double value = 0.0;
  try {
    const std::string s = v.as<std::string>();
    std::size_t used = 0;
    value = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    throw InputError(file_, at, "'" + name + "' is not a number: '" + v.as<std::string>() + "'");
  }
  if (!std::isfinite(value)) throw InputError(file_, at, "'" + name + "' must be finite");
  if (!inPhysicalRange(value, lo, hi, above_lo)) {
    std::ostringstream os;
    os << "'" << name << "' = " << value << " is outside the physical range " << physicalRangeText(lo, hi, above_lo);
    throw InputError(file_, at, os.str());
  }
  return value;
}

int YamlSection::integer(const std::string& key, int lo, int hi) {
  const double value = number(key, lo, hi);
  if (value != std::floor(value))
    throw InputError(file_, lineOf(key), "'" + qualified(key) + "' must be a whole number, not " + lookup(key).as<std::string>());
  return static_cast<int>(value);
}

double YamlSection::numberOr(const std::string& key, double fallback, double lo, double hi) {
  return has(key) ? number(key, lo, hi) : fallback;
}

bool YamlSection::flag(const std::string& key) {
  const YAML::Node v = lookup(key);
  used_.insert(key);
  try {
    return v.as<bool>();
  } catch (const YAML::Exception&) {
    throw InputError(file_, v.Mark().line + 1, "'" + qualified(key) + "' must be true or false");
  }
}

bool YamlSection::flagOr(const std::string& key, bool fallback) { return has(key) ? flag(key) : fallback; }

std::string YamlSection::text(const std::string& key) {
  const YAML::Node v = lookup(key);
  used_.insert(key);
  if (!v.IsScalar()) throw InputError(file_, v.Mark().line + 1, "'" + qualified(key) + "' must be text");
  return v.as<std::string>();
}

YamlSection YamlSection::section(const std::string& key) {
  const YAML::Node v = lookup(key);
  used_.insert(key);
  YamlSection child(v, file_, qualified(key));
  child.header_line_ = lineOf(key);
  return child;
}

void YamlSection::skip(const std::string& key) { used_.insert(key); }

void YamlSection::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key))
      throw InputError(file_, kv.first.Mark().line + 1,
                       "unknown key '" + qualified(key) + "'");
  }
}

}  // namespace codrive::core
