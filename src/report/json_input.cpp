#include "report/json_input.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace codrive::report {

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string body = text.str();
  try {
    return nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, body.size());
    const int line = 1 + static_cast<int>(std::count(body.begin(), body.begin() + at, '\n'));
    const bool at_end = at + 1 >= body.size();
    throw InputError(path, line, at_end ? "truncated JSON (the file ends inside a value)" : "not valid JSON");
  }
}

namespace {
bool isKind(const nlohmann::json& v, nlohmann::json::value_t kind) {
  using K = nlohmann::json::value_t;
  if (kind == K::number_float) return v.is_number();
  if (kind == K::number_integer) return v.is_number_integer();
  return v.type() == kind;
}
const char* kindName(nlohmann::json::value_t kind) {
  using K = nlohmann::json::value_t;
  switch (kind) {
    case K::number_float: return "a number";
    case K::number_integer: return "an integer";
    case K::string: return "a string";
    case K::boolean: return "true or false";
    case K::array: return "an array";
    case K::object: return "an object";
    default: return "a value";
  }
}
}  // namespace

const nlohmann::json& member(const nlohmann::json& j, const std::string& key, nlohmann::json::value_t kind,
                             const std::string& path, const std::string& where) {
  const std::string name = where.empty() ? "'" + key + "'" : "'" + key + "' of " + where;
  if (!j.is_object() || !j.contains(key)) throw InputError(path, 0, "missing key " + name);
  const nlohmann::json& v = j.at(key);
  if (!isKind(v, kind)) throw InputError(path, 0, "key " + name + " is not " + kindName(kind));
  return v;
}

}  // namespace codrive::report
