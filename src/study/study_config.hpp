#pragma once
// The ranges of a Monte Carlo study (config/study.yaml): what each run perturbs in the plant,
// and which study seeds are for tuning (docs/study.md).
#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace codrive::study {

/// One perturbed quantity, drawn uniformly in [min, max] (or at its ends: the corners mode).
struct Range {
  std::string name;  ///< key in study.yaml and in study.json (unit in the suffix)
  double min = 0.0, max = 0.0;
  bool varies() const { return min < max; }
};

struct StudyConfig {
  /// In the fixed order of the draws, rangeNames() (a new range goes last, so the earlier
  /// draws of run i stay).
  std::vector<Range> ranges;
  std::string mpc_computation_delay = "fixed";  ///< "fixed" (the run's mpc_computation_time_s) or "off"
  /// The seeds a tuning study may use: results on them are not reported as evidence.
  std::uint64_t tuning_seed_min = 1000, tuning_seed_max = 1019;
  const Range& range(const std::string& name) const;
  /// The ranges with min < max, in draw order: the corners mode's factors.
  std::vector<Range> varyingRanges() const;
  /// Any of the map_ ranges reaches above 0: each run plans on its own map.
  bool perturbsMap() const;
  /// "tuning" for a seed in tuning_seeds, else "reporting".
  std::string seedPurpose(std::uint64_t seed) const;
};

/// The names of the ranges, in the order they are drawn.
const std::vector<std::string>& rangeNames();

/// Reads study.yaml. Unknown, duplicate, missing or out-of-range keys and min > max raise
/// InputError(file, line, message naming the key).
StudyConfig loadStudyConfig(const std::string& path);
/// The same from the file already read (`path` names it in errors).
StudyConfig studyConfigFrom(const YAML::Node& doc, const std::string& path);

}  // namespace codrive::study
