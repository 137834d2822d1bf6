#include "identify/open_loop.hpp"

#include <cmath>

#include "identify/fit_segments.hpp"

namespace codrive::identify {

double PredictionError::score() const {
  const auto relative = [](double error, double signal) { return signal > 0.0 ? error / signal : error; };
  const double vy = relative(vy_rms_mps, vy_signal_rms_mps), r = relative(r_rms_radps, r_signal_rms_radps);
  return finite ? vy * vy + r * r : INFINITY;
}

PredictionError predictOpenLoop(const model::VehicleParams& p, const DriveLog& log) {
  PredictionError e;
  const std::vector<Segment> segments = fitSegments({log});
  double vy2 = 0.0, r2 = 0.0, vy_signal2 = 0.0, r_signal2 = 0.0;
  WindowPrediction prediction;
  for (const Window& run : usableRuns(segments, p)) {
    const Segment& s = segments[run.segment];
    predictWindow(p, s, run, s.channels.vy ? s.vy_mps[run.begin] : 0.0, s.r_radps[run.begin], prediction);
    if (!prediction.finite) {
      e.finite = false;
      break;
    }
    for (int k = 1; k < run.end - run.begin; ++k) {
      const int i = run.begin + k;
      if (s.channels.vy) {
        const double dvy = prediction.vy_mps[k] - s.vy_mps[i];
        vy2 += dvy * dvy;
        vy_signal2 += s.vy_mps[i] * s.vy_mps[i];
      }
      const double dr = prediction.r_radps[k] - s.r_radps[i];
      r2 += dr * dr;
      r_signal2 += s.r_radps[i] * s.r_radps[i];
      ++e.samples;
    }
  }
  if (e.samples > 0) {
    e.vy_rms_mps = std::sqrt(vy2 / e.samples);
    e.r_rms_radps = std::sqrt(r2 / e.samples);
    e.vy_signal_rms_mps = std::sqrt(vy_signal2 / e.samples);
    e.r_signal_rms_radps = std::sqrt(r_signal2 / e.samples);
  }
  return e;
}

}  // namespace codrive::identify
