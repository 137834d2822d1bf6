#include <gtest/gtest.h>

#include <cmath>

#include "sim/car/tyre.hpp"
#include "support/sim_test_util.hpp"

namespace codrive::sim {
namespace {

const TyreParams& tyreParams() { return test::defaultCar().tyre; }

TEST(Tyre, ZeroSlipGivesZeroForceAndTheInitialSlope) {
  const Tyre tyre(tyreParams());
  const TyreForces f = tyre.forces(0.0, 0.0, 600.0);
  EXPECT_EQ(f.fx_n, 0.0);
  EXPECT_EQ(f.fy_n, 0.0);
  const MagicFormulaParams& mf = tyreParams().longitudinal;
  EXPECT_NEAR(f.dfx_dkappa_n, 600.0 * tyre.loadScale(600.0) * mf.b_1 * mf.c_1 * mf.d_1, 1e-9);
}

TEST(Tyre, NoLoadNoForce) {
  const Tyre tyre(tyreParams());
  const TyreForces f = tyre.forces(0.1, 0.1, 0.0);
  EXPECT_EQ(f.fx_n, 0.0);
  EXPECT_EQ(f.fy_n, 0.0);
  EXPECT_EQ(tyre.forces(0.1, 0.1, -5.0).fy_n, 0.0);
}

TEST(Tyre, PeakFrictionIsDAtNominalLoad) {
  const Tyre tyre(tyreParams());
  const double fz = tyreParams().nominal_load_n;
  double peak_x = 0.0;
  double peak_y = 0.0;
  for (double s = 0.0; s < 1.0; s += 1e-4) {
    peak_x = std::max(peak_x, tyre.forces(s, 0.0, fz).fx_n / fz);
    peak_y = std::max(peak_y, -tyre.forces(0.0, s, fz).fy_n / fz);
  }
  EXPECT_NEAR(peak_x, 1.6, 1e-6);
  EXPECT_NEAR(peak_y, 1.6, 1e-6);
  // The peak sits at the slip found by the bisection (gotthard: about 0.14 / 8 degrees).
  EXPECT_NEAR(tyre.forces(tyre.peakSlipRatio(), 0.0, fz).fx_n / fz, 1.6, 1e-9);
  EXPECT_GT(tyre.peakSlipRatio(), 0.1);
  EXPECT_LT(tyre.peakSlipRatio(), 0.2);
}

TEST(Tyre, LateralForceOpposesSlipAngleAndDriveFollowsSlipRatio) {
  const Tyre tyre(tyreParams());
  for (double a : {0.01, 0.05, 0.2, 1.0}) {
    EXPECT_LT(tyre.forces(0.0, a, 500.0).fy_n, 0.0) << a;
    EXPECT_GT(tyre.forces(0.0, -a, 500.0).fy_n, 0.0) << a;
    EXPECT_GT(tyre.forces(a, 0.0, 500.0).fx_n, 0.0) << a;
    EXPECT_LT(tyre.forces(-a, 0.0, 500.0).fx_n, 0.0) << a;
  }
}

TEST(Tyre, FrictionFallsWithLoad) {
  const Tyre tyre(tyreParams());
  const double k = tyre.peakSlipRatio();
  const double fz0 = tyreParams().nominal_load_n;
  const double mu_light = tyre.forces(k, 0.0, 0.5 * fz0).fx_n / (0.5 * fz0);
  const double mu_nominal = tyre.forces(k, 0.0, fz0).fx_n / fz0;
  const double mu_heavy = tyre.forces(k, 0.0, 2.0 * fz0).fx_n / (2.0 * fz0);
  EXPECT_GT(mu_light, mu_nominal);
  EXPECT_GT(mu_nominal, mu_heavy);
  // The force itself still grows with load.
  EXPECT_GT(tyre.forces(k, 0.0, 2.0 * fz0).fx_n, tyre.forces(k, 0.0, fz0).fx_n);
  EXPECT_NEAR(mu_heavy, 1.6 * (1.0 + tyreParams().load_sensitivity_1), 1e-9);
}

TEST(Tyre, CombinedSlipStaysInsideTheFrictionCircle) {
  const Tyre tyre(tyreParams());
  const double fz = 700.0;
  const double mu_max = 1.6 * tyre.loadScale(fz);
  const double pure_y = -tyre.forces(0.0, 0.05, fz).fy_n;
  const double combined_y = -tyre.forces(0.1, 0.05, fz).fy_n;
  EXPECT_LT(combined_y, pure_y);  // drive slip costs lateral grip
  for (double k = -1.0; k <= 1.0; k += 0.05)
    for (double a = -0.6; a <= 0.6; a += 0.05) {
      const TyreForces f = tyre.forces(k, a, fz);
      EXPECT_LE(std::hypot(f.fx_n, f.fy_n), mu_max * fz * (1.0 + 1e-12)) << k << " " << a;
    }
}

TEST(Tyre, SlopeMatchesFiniteDifference) {
  const Tyre tyre(tyreParams());
  for (double k : {-0.3, -0.05, 0.02, 0.1, 0.14, 0.5})
    for (double a : {0.0, 0.03, -0.1}) {
      const double h = 1e-6;
      const double fd =
          (tyre.forces(k + h, a, 800.0).fx_n - tyre.forces(k - h, a, 800.0).fx_n) / (2.0 * h);
      EXPECT_NEAR(tyre.forces(k, a, 800.0).dfx_dkappa_n, fd, 1e-4 * std::max(1.0, std::abs(fd)))
          << k << " " << a;
    }
}

}  // namespace
}  // namespace codrive::sim
