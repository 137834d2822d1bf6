#include "identify/open_loop.hpp"

#include <algorithm>
#include <cmath>

#include "identify/model_plant.hpp"

namespace codrive::identify {

namespace X = model::X;

PredictionError predictOpenLoop(const model::VehicleParams& p, const DriveLog& log) {
  PredictionError e;
  const auto& rows = log.rows;
  std::size_t start = 0;
  while (start < rows.size() && rows[start].vx_mps < 3.5) ++start;
  if (start >= rows.size()) return e;
  model::State x = model::State::Zero();
  x(X::kVx) = rows[start].vx_mps;
  x(X::kVy) = rows[start].vy_mps;
  x(X::kR) = rows[start].r_radps;
  double vy2 = 0.0, r2 = 0.0;
  for (std::size_t i = start; i + 1 < rows.size(); ++i) {
    const LogSample& a = rows[i];
    const LogSample& b = rows[i + 1];
    const double dt = b.t_s - a.t_s;
    if (!(dt > 0.0)) continue;
    // delta and F_M linear between the samples (through the model's rate inputs), M_tv their mean
    x(X::kDelta) = a.delta_rad;
    x(X::kFm) = a.fm_n;
    model::Input u;
    u(model::U::kDFm) = (b.fm_n - a.fm_n) / dt;
    u(model::U::kDDelta) = (b.delta_rad - a.delta_rad) / dt;
    u(model::U::kMtv) = 0.5 * (a.mtv_nm + b.mtv_nm);
    const int substeps = std::max(1, static_cast<int>(std::ceil(dt / 1e-3 - 1e-9)));
    for (int k = 0; k < substeps; ++k) x = stepPlanningModel(p, x, u, dt / substeps);
    if (!x.allFinite()) {
      e.finite = false;
      break;
    }
    const double dvy = x(X::kVy) - b.vy_mps, dr = x(X::kR) - b.r_radps;
    vy2 += dvy * dvy;
    r2 += dr * dr;
    ++e.samples;
  }
  if (e.samples > 0) {
    e.vy_rms_mps = std::sqrt(vy2 / e.samples);
    e.r_rms_radps = std::sqrt(r2 / e.samples);
  }
  return e;
}

}  // namespace codrive::identify
