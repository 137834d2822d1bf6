// TRO's structured derivatives (7-state jets plus the chain rule through the inputs) equal the
// generic 10-variable second-order pass at points and multipliers all over the problem.
#include <gtest/gtest.h>

#include <random>

#include "planning/raceline.hpp"
#include "planning/tro_nlp.hpp"
#include "support/bundled_tro.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

TEST(TroNlp, StructuredDerivativesMatchTheGenericPass) {
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  const track::ReferencePath track = track::loadTrack(testing::bundledFile("data/tracks/fsg2019_cones.csv"), opt);
  const PathSamples path = samplePath(track, 0.5);
  const model::VehicleParams& p = testing::bundledVehicle();
  const TroSettings settings = testing::bundledTro();
  const SpeedProfile profile = centreLineSpeedProfile(p, path, settings.vmax_mps);
  const TroNlp nlp(p, path, settings, profile);
  using Base = AdStageNlp<TroNlp, model::kNgTro>;
  const int nx = nlp.nx(), ng = nlp.ng(), nz = nlp.nz();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pert(-0.3, 0.3), mult(-2.0, 2.0);
  for (int k = 0; k < path.size(); k += 37) {
    Eigen::VectorXd z(nz), lam_next(nx), lam_g(ng);
    nlp.initialGuess(k, z);
    for (int i = 0; i < nz; ++i) z(i) += pert(rng);
    z(model::X::kVx) = std::max(z(model::X::kVx), 0.4);  // dynamic range (v_x >= 3 m/s) in scaled units
    for (int i = 0; i < nx; ++i) lam_next(i) = mult(rng);
    for (int i = 0; i < ng; ++i) lam_g(i) = std::abs(mult(rng));
    double c1, c2;
    Eigen::VectorXd n1(nx), n2(nx), g1(ng), g2(ng), gr1(nz), gr2(nz);
    Eigen::MatrixXd jn1(nx, nz), jn2(nx, nz), jg1(ng, nz), jg2(ng, nz), h1(nz, nz), h2(nz, nz);
    nlp.evalStageDerivatives(k, z, 0.7, lam_next, lam_g, c1, n1, g1, gr1, jn1, jg1, h1);
    nlp.Base::evalStageDerivatives(k, z, 0.7, lam_next, lam_g, c2, n2, g2, gr2, jn2, jg2, h2);
    const double tol = 1e-10;
    EXPECT_NEAR(c1, c2, tol * (1.0 + std::abs(c2))) << k;
    EXPECT_LT((n1 - n2).cwiseAbs().maxCoeff(), tol * (1.0 + n2.cwiseAbs().maxCoeff())) << k;
    EXPECT_LT((g1 - g2).cwiseAbs().maxCoeff(), tol * (1.0 + g2.cwiseAbs().maxCoeff())) << k;
    EXPECT_LT((gr1 - gr2).cwiseAbs().maxCoeff(), tol * (1.0 + gr2.cwiseAbs().maxCoeff())) << k;
    EXPECT_LT((jn1 - jn2).cwiseAbs().maxCoeff(), tol * (1.0 + jn2.cwiseAbs().maxCoeff())) << k;
    EXPECT_LT((jg1 - jg2).cwiseAbs().maxCoeff(), tol * (1.0 + jg2.cwiseAbs().maxCoeff())) << k;
    EXPECT_LT((h1 - h2).cwiseAbs().maxCoeff(), tol * (1.0 + h2.cwiseAbs().maxCoeff())) << k << "\n" << h1 - h2;
  }
}

}  // namespace
}  // namespace codrive::planning
