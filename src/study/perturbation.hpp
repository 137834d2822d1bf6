#pragma once
// What run i of a study drives: a perturbed plant and a sensor-noise seed, both drawn from a
// random stream that depends on (study seed, i) only, so run i is the same car whatever the
// number of runs, the number of threads or the sharding (the corners mode: the same for a given
// number of runs).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/car/car_params.hpp"
#include "study/study_config.hpp"
#include "track/map_errors.hpp"

namespace codrive::study {

struct RunDraw {
  int id = 0;
  std::uint64_t noise_seed = 0;
  std::vector<std::pair<std::string, double>> values;  ///< per range name, in rangeNames() order
  double value(const std::string& name) const;
};

/// The draw of run `id` of the study with `seed`: a splitmix64 stream keyed by (seed, id).
RunDraw drawRun(const StudyConfig& config, std::uint64_t seed, int id);

/// Run `id` of a corners study of `runs` runs (corner_design.hpp): each varying range, in draw
/// order, is a factor of the design and sits at its min (level -1) or max (+1); a range with
/// min == max stays there. The levels do not depend on the seed; the noise seed is drawRun's.
/// Requires cornerRunsProblem(runs, varying ranges) to be empty.
RunDraw cornerRun(const StudyConfig& config, std::uint64_t seed, int id, int runs);

/// The value of range `name` that leaves the plant as `nominal` has it: 0 for a relative change,
/// a shift or a map error, 1 for a scale, the vehicle file's value for a quantity set to u.
double nominalValue(const std::string& name, const sim::CarParams& nominal);

/// The mapping run's errors of a draw (map_ ranges; colour errors rounded to a count).
track::MapErrors mapErrorsOf(const RunDraw& draw);

/// The nominal plant with a draw applied (the planning model is not touched).
sim::CarParams perturbedPlant(const sim::CarParams& nominal, const RunDraw& draw, const StudyConfig& config);

}  // namespace codrive::study
