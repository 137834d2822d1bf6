// The tyre-curve grip observer against a car whose tyres are the planning model's with their
// peak friction scaled by mu: in a steady corner the IMU reads mu times the model's lateral
// acceleration at the same slip angles, so the ratio is mu and the factor threshold / mu.
#include <gtest/gtest.h>

#include <cmath>

#include "model/bicycle_model.hpp"
#include "model/vehicle_params.hpp"
#include "planning/grip_observer.hpp"
#include "planning/tyre_grip_observer.hpp"

namespace codrive::planning {
namespace {

constexpr double kTyreTick_s = 0.025;

const model::VehicleParams& tyreVehicle() {
  static const model::VehicleParams p = model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  return p;
}

const TyreGripSettings& shippedTyre() {
  static const TyreGripSettings s =
      loadGripObserverSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml").tyre;
  return s;
}

/// The model's lateral acceleration at a state.
double tyreModelAy(double vx, double vy, double r, double delta) {
  model::State x = model::State::Zero();
  x(model::X::kVx) = vx;
  x(model::X::kVy) = vy;
  x(model::X::kR) = r;
  x(model::X::kDelta) = delta;
  const auto f = model::tyreForces(tyreVehicle(), x);
  return (f.fy_front_n * std::cos(delta) + f.fy_rear_n) / tyreVehicle().mass_kg;
}

/// `duration_s` of left and right corners at 15 m/s, slip angles at a share of the peak, on a
/// surface mu times the model's; a_x as given.
TyreGripObserver tyreCorner(double mu, double duration_s, double ax_mps2 = 0.0, double delta_rad = 0.06) {
  TyreGripObserver g(shippedTyre());
  for (double t = 0.0; t < duration_s; t += kTyreTick_s) {
    const double side = std::fmod(t, 4.0) < 2.0 ? 1.0 : -1.0;
    const double vx = 15.0, vy = -0.05 * side, r = 0.5 * side, delta = delta_rad * side;
    g.update(tyreVehicle(), kTyreTick_s, vx, vy, r, delta, ax_mps2, mu * tyreModelAy(vx, vy, r, delta));
  }
  return g;
}

TEST(TyreGripObserver, TheCornerLoadsTheTyres) {
  // the test's corner counts: the model's a_y above the active share of its tyres' peak
  const double peak = gripLimit_mps2(tyreVehicle(), 15.0) / tyreVehicle().ellipse_lambda;
  EXPECT_GT(std::abs(tyreModelAy(15.0, -0.05, 0.5, 0.06)), shippedTyre().active_share_1 * peak);
}

TEST(TyreGripObserver, TheModelsOwnCarKeepsTheModelsGrip) {
  const TyreGripObserver g = tyreCorner(1.0, 20.0);
  EXPECT_NEAR(g.ratio(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
}

TEST(TyreGripObserver, LessFrictionIsReadFromTheCurveBeforeTheLimit) {
  for (const double mu : {0.8, 0.7, 0.65}) {
    const TyreGripObserver g = tyreCorner(mu, 10.0);
    EXPECT_NEAR(g.ratio(), mu, 1e-9) << mu;
    EXPECT_NEAR(g.factor(), shippedTyre().threshold_ratio_1 / mu, 1e-9) << mu;
  }
}

TEST(TyreGripObserver, BoundedAndSilentWithoutEvidence) {
  EXPECT_DOUBLE_EQ(tyreCorner(0.2, 10.0).factor(), shippedTyre().max_factor_1);
  // hard braking (combined slip the lateral curve does not hold) and a straight do not count
  EXPECT_DOUBLE_EQ(tyreCorner(0.6, 10.0, -10.0).factor(), 1.0);
  EXPECT_DOUBLE_EQ(tyreCorner(0.6, 10.0, 0.0, 0.0).factor(), 1.0);
  EXPECT_TRUE(std::isnan(tyreCorner(0.6, 10.0, 0.0, 0.0).ratio()));
  TyreGripSettings off = shippedTyre();
  off.enabled = false;
  TyreGripObserver g(off);
  g.update(tyreVehicle(), kTyreTick_s, 15.0, 0.0, 0.5, 0.06, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
  TyreGripObserver h(shippedTyre());
  h.update(tyreVehicle(), NAN, 15.0, 0.0, 0.5, 0.06, 0.0, 1.0);
  h.update(tyreVehicle(), kTyreTick_s, 15.0, NAN, 0.5, 0.06, 0.0, 1.0);
  EXPECT_TRUE(std::isnan(h.ratio()));
}

}  // namespace
}  // namespace codrive::planning
