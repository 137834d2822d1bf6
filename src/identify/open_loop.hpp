#pragma once
// Open-loop prediction: the planning model driven by a log's inputs (delta, F_M, M_tv, held
// at the mean of each interval's two samples, 1 ms RK4 substeps) from the log's first state
// above the dynamic-model speed; the errors of the predicted v_y and r against the log.
#include "identify/log_sample.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {

struct PredictionError {
  bool finite = true;      ///< false: the prediction diverged (errors then cover the samples before)
  int samples = 0;
  double vy_rms_mps = 0.0;
  double r_rms_radps = 0.0;
};

PredictionError predictOpenLoop(const model::VehicleParams& p, const DriveLog& log);

}  // namespace codrive::identify
