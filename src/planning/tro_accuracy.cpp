#include "planning/tro_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>

#include "model/autodiff.hpp"
#include "model/bicycle_model.hpp"
#include "model/rk4.hpp"

namespace codrive::planning {

namespace {

using model::kNx;
namespace X = model::X;

/// [x; t] along the path, and its rate d[x; t]/ds: the spatial dynamics and the time per metre.
using StateTime = Eigen::Matrix<double, kNx + 1, 1>;
StateTime spatialRate(const model::VehicleParams& p, const StateTime& xt, const model::Input& u, double kappa) {
  const model::State x = xt.head<kNx>();
  const double s_dot = model::progressRate(x, kappa);
  StateTime r;
  r << model::timeDerivative(p, x, u, kappa) / s_dot, 1.0 / s_dot;
  return r;
}

/// Eigenvalues of the (v_y, r) block of d(dx/ds)/dx: the lateral modes per metre.
std::pair<std::complex<double>, std::complex<double>> lateralModes(const model::VehicleParams& p, const model::State& x,
                                                                   const model::Input& u, double kappa) {
  using Ad = model::Ad1<2>;
  model::StateT<Ad> xa = x.cast<Ad>();
  xa(X::kVy) = Ad(x(X::kVy), 2, 0);
  xa(X::kR) = Ad(x(X::kR), 2, 1);
  const model::StateT<Ad> f = model::spatialDerivative(p, xa, model::InputT<Ad>(u.cast<Ad>()), kappa);
  const Eigen::Vector2d row_vy = f(X::kVy).derivatives(), row_r = f(X::kR).derivatives();
  const double a = row_vy(0), b = row_vy(1), c = row_r(0), d = row_r(1);
  const std::complex<double> mean = 0.5 * (a + d);
  const std::complex<double> root = std::sqrt(std::complex<double>(0.25 * (a - d) * (a - d) + b * c));
  return {mean + root, mean - root};
}

}  // namespace

TroAccuracy troAccuracy(const model::VehicleParams& p, const TroResult& r, double fine_step_s) {
  TroAccuracy a;
  a.fine_step_s = fine_step_s;
  a.max_defect.assign(kNx, 0.0);
  a.max_defect_s_m.assign(kNx, 0.0);
  a.rms_defect.assign(kNx, 0.0);
  const int n = r.path.size();
  if (n == 0 || static_cast<int>(r.x.size()) != n || static_cast<int>(r.u.size()) != n) return a;
  const double ds = r.path.ds_m;
  a.slowest_vx_mps = r.x[0](X::kVx);
  for (int k = 0; k < n; ++k) {
    const model::State& xk = r.x[k];
    const model::Input& uk = r.u[k];
    const double kappa = r.path.kappa_radpm[k];
    const double s_dot = model::progressRate(xk, kappa);
    a.lap_time_euler_s += ds / s_dot;
    a.slowest_vx_mps = std::min(a.slowest_vx_mps, xk(X::kVx));
    // RK4 in s with steps of about fine_step_s of driving
    const int m = std::max(1, static_cast<int>(std::ceil(ds / (std::max(s_dot, 0.1) * fine_step_s))));
    const double h = ds / m;
    StateTime xt;
    xt << xk, 0.0;
    const auto rate = [&](const StateTime& y) { return spatialRate(p, y, uk, kappa); };
    for (int i = 0; i < m; ++i) xt = model::rk4(rate, xt, h);
    const model::State x = xt.head<kNx>();
    a.lap_time_fine_s += xt(kNx);
    const model::State defect = x - r.x[(k + 1) % n];
    for (int i = 0; i < kNx; ++i) {
      const double d = std::abs(defect(i));
      a.rms_defect[i] += d * d;
      if (d > a.max_defect[i]) {
        a.max_defect[i] = d;
        a.max_defect_s_m[i] = r.path.s_m[k];
      }
    }
    // TRO's step on this stage: ds, or ds / m with m forward-Euler substeps
    const double h_tro = ds / (r.substeps.empty() ? 1 : r.substeps[k]);
    const auto [l1, l2] = lateralModes(p, xk, uk, kappa);
    if (std::abs(1.0 + h_tro * l1) > 1.0 || std::abs(1.0 + h_tro * l2) > 1.0) {
      ++a.euler_unstable_stages;
      a.fastest_unstable_vx_mps = std::max(a.fastest_unstable_vx_mps, xk(X::kVx));
    }
  }
  for (double& v : a.rms_defect) v = std::sqrt(v / n);
  return a;
}

std::string troAccuracyText(const TroAccuracy& a) {
  std::ostringstream os;
  os.precision(4);
  char laps[96];
  std::snprintf(laps, sizeof laps, "lap %.3f s (Euler %.3f s)", a.lap_time_fine_s, a.lap_time_euler_s);
  os << "RK4 re-integration (" << 1e3 * a.fine_step_s << " ms): " << laps << "; largest defect per stage: n "
     << 1e3 * a.max_defect[X::kN] << " mm, mu "
     << a.max_defect[X::kMu] << " rad, v_x " << a.max_defect[X::kVx] << " m/s, v_y " << a.max_defect[X::kVy]
     << " m/s, r " << a.max_defect[X::kR] << " rad/s; ";
  if (a.euler_unstable_stages == 0)
    os << "Euler stable on every stage";
  else
    os << "Euler unstable for the lateral modes on " << a.euler_unstable_stages << " stages (up to "
       << a.fastest_unstable_vx_mps << " m/s)";
  return os.str();
}

}  // namespace codrive::planning
