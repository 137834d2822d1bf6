#pragma once
// The data blob of `codrive report DIR`, by what DIR holds: a compare (compare.json with tro/,
// full/, baseline/), a simulate run (summary.json, log.csv), an optimize run (raceline.csv) or a
// study (study.json).
#include <string>

#include <nlohmann/json.hpp>

namespace codrive::report {

/// {kind: compare|simulate|optimize|study, title, track, tro_lines, stacks, study}.
/// InputError when dir is not a directory, holds no codrive outputs, or one of its files is bad.
nlohmann::json reportData(const std::string& dir);

}  // namespace codrive::report
