#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>

#include "core/error.hpp"
#include "track/cone_map.hpp"

namespace codrive::track {
namespace {

int lineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

/// Duplicate keys anywhere in the document are an error (yaml-cpp keeps the first silently).
/// `budget` counts the nodes left to visit: a document holds fewer nodes than it has bytes, so
/// running out means aliases of aliases expanding it exponentially (a "billion laughs").
void checkUniqueKeys(const YAML::Node& node, const std::string& file, std::size_t& budget) {
  if (budget == 0)
    throw InputError(file, lineOf(node), "YAML aliases expand the document far beyond its size");
  --budget;
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && !seen.insert(it->first.Scalar()).second)
        throw InputError(file, lineOf(it->first), "duplicate key '" + it->first.Scalar() + "'");
      checkUniqueKeys(it->second, file, budget);
    }
  } else if (node.IsSequence()) {
    for (const auto& child : node) checkUniqueKeys(child, file, budget);
  }
}

double number(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsScalar()) throw InputError(file, lineOf(node), what + " is not a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, lineOf(node), what + " is not a number: '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v)) throw InputError(file, lineOf(node), what + " is not finite");
  if (std::abs(v) > kMaxCoordinate_m)
    throw InputError(file, lineOf(node), what + " is absurd (|value| > 1e6 m)");
  return v;
}

/// [x, y] or [x, y, z] -> (x, y).
Cone point(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsSequence() || node.size() < 2 || node.size() > 3)
    throw InputError(file, lineOf(node), what + ": expected [x, y] or [x, y, z]");
  Cone cone;
  cone.position = {number(node[0], file, what + " x"), number(node[1], file, what + " y")};
  if (node.size() == 3) number(node[2], file, what + " z");
  cone.line = lineOf(node);
  return cone;
}

std::vector<Cone> pointList(const YAML::Node& root, const std::string& key,
                            const std::string& file) {
  std::vector<Cone> cones;
  const YAML::Node list = root[key];
  if (!list || list.IsNull()) return cones;
  if (!list.IsSequence()) throw InputError(file, lineOf(list), key + " must be a list of [x, y]");
  for (const auto& item : list) cones.push_back(point(item, file, key));
  return cones;
}

/// The class of a PacSim cone (nullopt when the entry has none).
std::optional<ConeClass> pacsimClass(const YAML::Node& item, const std::string& file,
                                     const std::string& key) {
  const YAML::Node cls = item["class"];
  if (!cls) return std::nullopt;
  if (!cls.IsScalar()) throw InputError(file, lineOf(cls), key + ": class must be a name");
  const std::optional<ConeClass> c = parseConeClass(cls.Scalar());
  if (!c)
    throw InputError(file, lineOf(cls), key + ": unknown cone class '" + cls.Scalar() +
                                            "' (expected " + coneClassList() + ")");
  return c;
}

/// One PacSim cone entry {position: [x, y, z], class: name}.
Cone pacsimCone(const YAML::Node& item, const std::string& file, const std::string& key) {
  if (!item.IsMap()) throw InputError(file, lineOf(item), key + ": expected {position, class}");
  for (auto it = item.begin(); it != item.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "position" && k != "class")
      throw InputError(file, lineOf(it->first), key + ": unknown cone key '" + k + "'");
  }
  if (!item["position"]) throw InputError(file, lineOf(item), key + ": cone without position");
  return point(item["position"], file, key + " position");
}

YAML::Node pacsimList(const YAML::Node& track, const std::string& key, const std::string& file) {
  const YAML::Node list = track[key];
  if (!list || list.IsNull()) return YAML::Node(YAML::NodeType::Sequence);
  if (!list.IsSequence()) throw InputError(file, lineOf(list), key + " must be a list of cones");
  return list;
}

/// A side list (left / right): the list is the side, as PacSim itself reads it (its skidpad has
/// yellow cones in left:), except for the cones that mark no boundary.
void pacsimSide(const YAML::Node& track, const std::string& key, const std::string& file,
                std::vector<Cone>& side, ConeMap& map) {
  for (const auto& item : pacsimList(track, key, file)) {
    const Cone cone = pacsimCone(item, file, key);
    const std::optional<ConeClass> cls = pacsimClass(item, file, key);
    if (cls == ConeClass::kTimekeeping || cls == ConeClass::kInvisible) {
      ++map.skipped[coneClassName(*cls)];
      continue;
    }
    side.push_back(cone);
    if (cls == ConeClass::kBigOrange) map.big_orange.push_back(cone);
  }
}

/// time_keeping (PacSim takes every entry as a timekeeping cone) and unknown (cones off the
/// lanes): no side; big orange cones among the unknown ones mark the start.
void pacsimOffLane(const YAML::Node& track, const std::string& key, const std::string& file,
                   ConeMap& map) {
  for (const auto& item : pacsimList(track, key, file)) {
    const Cone cone = pacsimCone(item, file, key);
    const ConeClass cls = pacsimClass(item, file, key).value_or(ConeClass::kUnknown);
    if (key == "time_keeping") {
      ++map.skipped[coneClassName(ConeClass::kTimekeeping)];
    } else if (cls == ConeClass::kBigOrange) {
      map.big_orange.push_back(cone);
    } else if (cls == ConeClass::kUnknown || cls == ConeClass::kTimekeeping ||
               cls == ConeClass::kInvisible) {
      ++map.skipped[coneClassName(cls)];
    } else {
      ++map.skipped[std::string(coneClassName(cls)) + " (in " + key + ":)"];
    }
  }
}

/// Open layouts (acceleration, skidpad) have no lap to optimise.
void requireClosedLanes(const YAML::Node& track, const std::string& file) {
  const YAML::Node closed = track["lanesFirstWithLastConnected"];
  if (!closed || !closed.IsScalar()) return;
  bool value = true;
  try {
    value = closed.as<bool>();
  } catch (const YAML::Exception&) {
    throw InputError(file, lineOf(closed), "lanesFirstWithLastConnected must be true or false");
  }
  if (!value)
    throw InputError(file, lineOf(closed),
                     "lanesFirstWithLastConnected: false is an open layout (acceleration, "
                     "skidpad); a closed circuit is needed");
}

}  // namespace

ConeMap readConeYaml(const TextFile& file) {
  YAML::Node root;
  try {
    root = YAML::Load(file.content);
  } catch (const YAML::ParserException& e) {
    throw InputError(file.path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file.path, 0, "expected a YAML map of cone lists");
  std::size_t node_budget = file.content.size();
  checkUniqueKeys(root, file.path, node_budget);
  ConeMap map;
  map.file = file.path;
  try {
    if (root["track"] && root["track"].IsMap()) {
      const YAML::Node track = root["track"];
      requireClosedLanes(track, file.path);
      pacsimSide(track, "left", file.path, map.left, map);
      pacsimSide(track, "right", file.path, map.right, map);
      pacsimOffLane(track, "time_keeping", file.path, map);
      pacsimOffLane(track, "unknown", file.path, map);
    } else if (root["cones_left"] || root["cones_right"]) {
      map.left = pointList(root, "cones_left", file.path);
      map.right = pointList(root, "cones_right", file.path);
      map.big_orange = pointList(root, "cones_orange_big", file.path);
      // flat lists without a side: small orange cones bound nothing here
      if (const std::size_t n = pointList(root, "cones_orange", file.path).size())
        map.skipped[std::string(coneClassName(ConeClass::kSmallOrange)) + " (no side)"] += static_cast<int>(n);
      // the timing gate: counted, not read (the layout leaves other keys to their owners)
      const YAML::Node gate = root["tk_device"];
      if (gate && gate.IsSequence() && gate.size() > 0)
        map.skipped[coneClassName(ConeClass::kTimekeeping)] += static_cast<int>(gate.size());
    } else {
      throw InputError(file.path, 0,
                       "not a cone map: expected cones_left / cones_right lists or "
                       "track: left / right");
    }
  } catch (const YAML::Exception& e) {
    throw InputError(file.path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML: " + e.msg);
  }
  return map;
}

}  // namespace codrive::track
