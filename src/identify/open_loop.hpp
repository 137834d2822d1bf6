#pragma once
// Open-loop prediction for validation: the planning model driven by a log's inputs (v_x, delta,
// F_M, M_tv, prepared as the fit prepares them) over each usable stretch of the log from its
// first logged v_y and r, with nothing fitted to the log; the errors of the predicted v_y and r
// against the log.
#include <vector>

#include "identify/log_sample.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {

struct PredictionError {
  bool finite = true;      ///< false: the prediction diverged (errors then cover the samples before)
  int samples = 0;
  double vy_rms_mps = 0.0;
  double r_rms_radps = 0.0;
  double vy_signal_rms_mps = 0.0;   ///< RMS of the logged signals themselves, over the same samples
  double r_signal_rms_radps = 0.0;
  /// Squared errors summed over consecutive 0.5 s blocks of the log (for a paired comparison).
  std::vector<double> block_vy2, block_r2;
  /// Both errors relative to their signal, squared and added: one figure to compare models by.
  double score() const;
};

/// `a` predicts the same log significantly worse than `b`: its score is higher, and the
/// blocks' paired score differences have a mean above zero at 95 % (one-sided t test), so
/// two equally good models are not told apart by the log's noise.
bool significantlyWorse(const PredictionError& a, const PredictionError& b);

PredictionError predictOpenLoop(const model::VehicleParams& p, const DriveLog& log);

}  // namespace codrive::identify
