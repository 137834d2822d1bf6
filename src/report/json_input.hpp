#pragma once
// Reading codrive's JSON outputs for the report: parse errors and missing or mistyped keys are
// InputErrors that name the file (and the line of a parse error).
#include <string>

#include <nlohmann/json.hpp>

namespace codrive::report {

nlohmann::json readJsonFile(const std::string& path);
/// j[key] when present and of the kind (number, string, boolean, array, object); InputError
/// naming path, `where` (e.g. "laps[2]") and the key otherwise.
const nlohmann::json& member(const nlohmann::json& j, const std::string& key, nlohmann::json::value_t kind,
                             const std::string& path, const std::string& where = "");

}  // namespace codrive::report
