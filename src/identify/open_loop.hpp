#pragma once
// Open-loop prediction for validation: the planning model driven by a log's inputs (v_x, delta,
// F_M, M_tv, prepared as the fit prepares them) over each usable stretch of the log from its
// first logged v_y and r, with nothing fitted to the log; the errors of the predicted v_y and r
// against the log.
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
  /// Both errors relative to their signal, squared and added: one figure to compare models by.
  double score() const;
};

PredictionError predictOpenLoop(const model::VehicleParams& p, const DriveLog& log);

}  // namespace codrive::identify
