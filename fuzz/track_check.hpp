#pragma once
// What an accepted track must satisfy: a finite positive length, and the Frenet projection of a
// point on the centre line coming back to its own arc length.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "track/reference_path.hpp"

namespace codrive::fuzz {

inline void checkAcceptedTrack(const track::ReferencePath& path) {
  if (!(std::isfinite(path.length()) && path.length() > 0.0)) {
    std::fprintf(stderr, "accepted track of length %g\n", path.length());
    std::abort();
  }
  for (int k = 0; k < 8; ++k) {
    const double s = path.length() * k / 8.0;
    const double kappa = path.curvature(s), wl = path.widthLeft(s), wr = path.widthRight(s);
    if (!std::isfinite(kappa) || !(wl > 0.0) || !(wr > 0.0)) {
      std::fprintf(stderr, "accepted track: at s = %g curvature %g, widths %g / %g\n", s, kappa, wl, wr);
      std::abort();
    }
    const auto p = path.position(s);
    const auto pose = path.project(p.x(), p.y());
    if (!(std::abs(path.deltaS(s, pose.s_m)) < 1e-3 * (1.0 + path.length()) && std::abs(pose.n_m) < 1e-3)) {
      std::fprintf(stderr, "accepted track: the centre point at s = %g projects to (%g, %g)\n", s, pose.s_m, pose.n_m);
      std::abort();
    }
  }
}

}  // namespace codrive::fuzz
