// Every bundled real track loads in every format, with usable curvature.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/angles.hpp"
#include "track/reference_path.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

struct Profile {
  double max_abs_kappa = 0.0;
  double max_abs_dkappa = 0.0;
  double min_width = INFINITY;
};

Profile profile(const ReferencePath& p) {
  Profile r;
  for (double s = 0.0; s < p.length(); s += 0.05) {
    const double k = p.curvature(s), dk = p.curvatureDerivative(s);
    EXPECT_TRUE(std::isfinite(k) && std::isfinite(dk)) << p.name() << " s = " << s;
    r.max_abs_kappa = std::max(r.max_abs_kappa, std::abs(k));
    r.max_abs_dkappa = std::max(r.max_abs_dkappa, std::abs(dk));
    r.min_width = std::min({r.min_width, p.widthLeft(s), p.widthRight(s)});
  }
  return r;
}

class FormulaStudentTrack : public ::testing::TestWithParam<std::string> {};

TEST_P(FormulaStudentTrack, AllFormatsLoadWithSmoothCurvature) {
  const std::string name = GetParam();
  for (const std::string suffix : {"_centerline.csv", "_cones.csv", "_cones.yaml"}) {
    const ReferencePath p = loadTrack(testing::bundledTrack(name + suffix));
    EXPECT_EQ(p.name(), name + suffix.substr(0, suffix.find('.')));
    const Profile r = profile(p);
    // Surveyed cones: no curvature spikes (tightest FS hairpins are ~4 m at the centre line).
    EXPECT_LT(r.max_abs_kappa, 0.5) << p.name();
    EXPECT_LT(r.max_abs_dkappa, 0.3) << p.name();
    EXPECT_GT(r.min_width, 1.0) << p.name();
    EXPECT_LT(r.min_width, 2.5) << p.name();
    EXPECT_GT(p.length(), 200.0);
    EXPECT_LT(p.length(), 350.0);
    // FS tracks run clockwise from near (0, 0) heading about +x.
    EXPECT_TRUE(p.clockwise()) << p.name();
    if (name != "fsi_fssim") {
      EXPECT_LT(p.position(0.0).norm(), 3.0) << p.name();
      EXPECT_LT(std::abs(p.heading(0.0)), 0.4) << p.name();
    }
  }
}

TEST_P(FormulaStudentTrack, FormatsAgreeOnLapLength) {
  const std::string name = GetParam();
  const ReferencePath centre = loadTrack(testing::bundledTrack(name + "_centerline.csv"));
  const ReferencePath cones_csv = loadTrack(testing::bundledTrack(name + "_cones.csv"));
  const ReferencePath cones_yaml = loadTrack(testing::bundledTrack(name + "_cones.yaml"));
  // The same cones in two formats give the same track.
  EXPECT_NEAR(cones_csv.length() / cones_yaml.length(), 1.0, 1e-6);
  // The bundled centre-line files were derived from the cones by another method that sits up to
  // 0.4 m towards the inside of corners (their left and right widths differ there); ours is
  // centred, hence slightly longer: within 1.5 % (0.5 to 1.2 % on these tracks).
  EXPECT_NEAR(cones_csv.length() / centre.length(), 1.0, 0.015) << name;
  EXPECT_GE(cones_csv.length(), centre.length());
  // The two centre lines are the same road: every point within 0.5 m.
  for (double s = 0.0; s < cones_csv.length(); s += 1.0) {
    const Eigen::Vector2d q = cones_csv.position(s);
    EXPECT_LT(std::abs(centre.project(q.x(), q.y()).n_m), 0.5) << name << " s = " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Real, FormulaStudentTrack,
                         ::testing::Values("fsg2019", "fsg2023", "fse2023", "fss2019", "fsi_fssim"));

TEST(RealCircuits, NorisringAndMonzaLoad) {
  const ReferencePath nori = loadTrack(testing::bundledTrack("norisring_centerline.csv"));
  EXPECT_FALSE(nori.clockwise());
  EXPECT_NEAR(nori.length(), 2300.0, 50.0);
  const ReferencePath monza = loadTrack(testing::bundledTrack("monza_centerline.csv"));
  EXPECT_NEAR(monza.length(), 5790.0, 50.0);
  for (const ReferencePath* p : {&nori, &monza}) {
    const Profile r = profile(*p);
    EXPECT_LT(r.max_abs_kappa, 0.15) << p->name();  // tightest hairpin ~8.5 m
    EXPECT_LT(r.max_abs_dkappa, 0.05) << p->name();
    EXPECT_GT(r.min_width, 3.0) << p->name();
  }
}

}  // namespace
}  // namespace codrive::track
