#include "identify/open_loop.hpp"

#include <cmath>

#include "core/statistics.hpp"
#include "identify/fit_segments.hpp"
#include "identify/model_fit.hpp"

namespace codrive::identify {

double PredictionError::score() const {
  const auto relative = [](double error, double signal) { return signal > 0.0 ? error / signal : error; };
  const double vy = relative(vy_rms_mps, vy_signal_rms_mps), r = relative(r_rms_radps, r_signal_rms_radps);
  return finite ? vy * vy + r * r : INFINITY;
}

namespace {
constexpr double kBlock_s = 0.5;
}  // namespace

bool significantlyWorse(const PredictionError& a, const PredictionError& b) {
  if (!a.finite || !b.finite) return !a.finite && b.finite;
  if (!(a.score() > b.score())) return false;
  const std::size_t m = a.block_r2.size();
  if (m < 3 || b.block_r2.size() != m) return true;  // too short to tell noise apart: by the score
  const auto relative = [](double sum2, int n, double signal) { return signal > 0.0 ? sum2 / (n * signal * signal) : sum2 / n; };
  std::vector<double> d(m);
  double mean = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    d[k] = relative(a.block_vy2[k], a.samples, a.vy_signal_rms_mps) + relative(a.block_r2[k], a.samples, a.r_signal_rms_radps) -
           relative(b.block_vy2[k], b.samples, b.vy_signal_rms_mps) - relative(b.block_r2[k], b.samples, b.r_signal_rms_radps);
    mean += d[k] / m;
  }
  double var = 0.0;
  for (double x : d) var += (x - mean) * (x - mean) / (m - 1);
  // one-sided 95 %: the two-sided 90 % quantile, about 0.84 of the 95 % one
  const double t = 0.84 * core::studentT975(static_cast<int>(m) - 1);
  return mean > t * std::sqrt(var / m);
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
      const std::size_t block = static_cast<std::size_t>(std::max(0.0, (s.t_s[i] - segments.front().t_s.front()) / kBlock_s));
      if (e.block_r2.size() <= block) {
        e.block_r2.resize(block + 1, 0.0);
        e.block_vy2.resize(block + 1, 0.0);
      }
      if (s.channels.vy) {
        const double dvy = prediction.vy_mps[k] - s.vy_mps[i];
        vy2 += dvy * dvy;
        e.block_vy2[block] += dvy * dvy;
        vy_signal2 += s.vy_mps[i] * s.vy_mps[i];
      }
      const double dr = prediction.r_radps[k] - s.r_radps[i];
      r2 += dr * dr;
      e.block_r2[block] += dr * dr;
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
