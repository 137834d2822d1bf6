#include <yaml-cpp/yaml.h>

#include <cmath>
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

/// PacSim list: [{position: [x, y, z], class: blue}]. Cones of the lanes (left / right) are
/// boundary cones; big orange ones in any list mark the start.
void pacsimLane(const YAML::Node& track, const std::string& key, const std::string& file,
                std::vector<Cone>* lane, std::vector<Cone>* big_orange) {
  const YAML::Node list = track[key];
  if (!list || list.IsNull()) return;
  if (!list.IsSequence()) throw InputError(file, lineOf(list), key + " must be a list of cones");
  static const std::set<std::string> kClasses = {"blue", "yellow", "orange", "big_orange",
                                                 "timekeeping", "unknown", "invisible"};
  for (const auto& item : list) {
    if (!item.IsMap()) throw InputError(file, lineOf(item), key + ": expected {position, class}");
    for (auto it = item.begin(); it != item.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k != "position" && k != "class")
        throw InputError(file, lineOf(it->first), key + ": unknown cone key '" + k + "'");
    }
    if (!item["position"]) throw InputError(file, lineOf(item), key + ": cone without position");
    const Cone cone = point(item["position"], file, key + " position");
    std::string cls;
    if (item["class"]) {
      if (!item["class"].IsScalar())
        throw InputError(file, lineOf(item["class"]), key + ": class must be a name");
      cls = item["class"].Scalar();
      if (!kClasses.count(cls))
        throw InputError(file, lineOf(item["class"]), key + ": unknown cone class '" + cls + "'");
    }
    if (lane) lane->push_back(cone);
    if (big_orange && cls == "big_orange") big_orange->push_back(cone);
  }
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
      pacsimLane(track, "left", file.path, &map.left, &map.big_orange);
      pacsimLane(track, "right", file.path, &map.right, &map.big_orange);
      pacsimLane(track, "time_keeping", file.path, nullptr, &map.big_orange);
      pacsimLane(track, "unknown", file.path, nullptr, &map.big_orange);
    } else if (root["cones_left"] || root["cones_right"]) {
      map.left = pointList(root, "cones_left", file.path);
      map.right = pointList(root, "cones_right", file.path);
      map.orange = pointList(root, "cones_orange", file.path);
      map.big_orange = pointList(root, "cones_orange_big", file.path);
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
