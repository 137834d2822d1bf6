// Cone class names as the simulators spell them, and the one-line account of skipped cones.
#include <algorithm>
#include <cctype>

#include "track/cone_map.hpp"

namespace codrive::track {

std::optional<ConeClass> parseConeClass(const std::string& name) {
  std::string key = trim(name);
  if (key.size() >= 2 && (key.front() == '"' || key.front() == '\'') && key.back() == key.front())
    key = key.substr(1, key.size() - 2);
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) {
    return c == '_' ? '-' : static_cast<char>(std::tolower(c));
  });
  if (key == "blue") return ConeClass::kBlue;
  if (key == "yellow") return ConeClass::kYellow;
  if (key == "orange" || key == "small-orange") return ConeClass::kSmallOrange;
  if (key == "big-orange" || key == "orange-big") return ConeClass::kBigOrange;
  if (key == "unknown") return ConeClass::kUnknown;
  if (key == "timekeeping" || key == "time-keeping") return ConeClass::kTimekeeping;
  if (key == "invisible") return ConeClass::kInvisible;
  return std::nullopt;
}

const char* coneClassName(ConeClass c) {
  switch (c) {
    case ConeClass::kBlue: return "blue";
    case ConeClass::kYellow: return "yellow";
    case ConeClass::kSmallOrange: return "small-orange";
    case ConeClass::kBigOrange: return "big-orange";
    case ConeClass::kUnknown: return "unknown";
    case ConeClass::kTimekeeping: return "timekeeping";
    case ConeClass::kInvisible: return "invisible";
  }
  return "unknown";
}

const char* coneClassList() {
  return "blue, yellow, orange (small-orange), big-orange, unknown, timekeeping or invisible; "
         "'-' and '_' alike";
}

std::string describeSkipped(const SkippedCones& skipped) {
  std::string text;
  for (const auto& [what, count] : skipped) {
    if (count <= 0) continue;
    if (!text.empty()) text += ", ";
    text += std::to_string(count) + " " + what;
  }
  return text;
}

}  // namespace codrive::track
