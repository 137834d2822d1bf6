// TRO on the EUFS simulator's closed tracks, at the stack's margin with the shipped tuning: every
// one the car fits is optimal and beats the centre line; the two that leave the car too little
// room at that margin are infeasible for a reason the geometry shows, and optimal with less.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "planning/raceline.hpp"
#include "support/bundled_tro.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

const model::VehicleParams& vehicle() {
  static const model::VehicleParams p =
      model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  return p;
}

track::ReferencePath eufsTrack(const std::string& name, double margin_m = track::kStackTrackMargin_m,
                               double narrow_track_width_m = track::TrackOptions{}.narrow_track_width_m) {
  track::TrackOptions opt;
  opt.safety_margin_m = margin_m;
  opt.narrow_track_width_m = narrow_track_width_m;
  return track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/" + name + ".csv", opt);
}

TroResult solve(const track::ReferencePath& track) { return solveTro(vehicle(), samplePath(track, 0.5), testing::bundledTro()); }

/// Narrowest lane of the path, both widths together [m].
double narrowestLane(const track::ReferencePath& p) {
  double lane = INFINITY;
  for (double s = 0.0; s < p.length(); s += 0.05) lane = std::min(lane, p.widthLeft(s) + p.widthRight(s));
  return lane;
}

/// Tightest radius of curvature of the centre line [m].
double tightestRadius(const track::ReferencePath& p) {
  double kappa = 0.0;
  for (double s = 0.0; s < p.length(); s += 0.05) kappa = std::max(kappa, std::abs(p.curvature(s)));
  return 1.0 / kappa;
}

// eufs_track_created (0.5 m between its cones) is refused by the track reader at this margin
// (tests/track/eufs_tracks_test.cpp); eufs_smallcircle and eufs_small_track_2 below.
class TroEufsTrack : public ::testing::TestWithParam<const char*> {};

TEST_P(TroEufsTrack, OptimalAtTheStackMargin) {
  const std::string name = GetParam();
  const track::ReferencePath track = eufsTrack(name);
  const TroResult r = solve(track);
  ASSERT_TRUE(r.optimal) << name << ": " << r.status << " (" << r.worst_violation << ")";
  EXPECT_TRUE(r.worst_violation.empty()) << name << ": " << r.worst_violation;
  // The centre-line lap (a point mass on the friction limit) bounds the TRO's where the car can
  // turn the centre line at all: not in the hairpin track's, whose smoothed centre line turns at
  // 1.9 m at the ends of its island, inside the car's turning circle (2.8 m at the steering lock).
  const double turning_m = vehicle().wheelbase_m() / std::tan(vehicle().delta_max_rad);
  const bool turnable = tightestRadius(track) > turning_m;
  if (turnable) {
    EXPECT_LT(r.lap_time_s, r.centre_line_lap_time_s) << name;
  }
  if (name == "eufs_hairpin_02_03_2023") {
    EXPECT_LT(tightestRadius(track), 0.75 * turning_m);
  }
  RecordProperty("tro_lap_time_s", std::to_string(r.lap_time_s));
  std::cout << name << ": TRO lap " << r.lap_time_s << " s (" << r.solver << "), centre line "
            << r.centre_line_lap_time_s << " s\n";
}

INSTANTIATE_TEST_SUITE_P(Closed, TroEufsTrack,
                         ::testing::Values("eufs_bm_long_straight", "eufs_bm_text_bubble", "eufs_b_shape_02_03_2023",
                                           "eufs_fsds_training", "eufs_hairpin_02_03_2023",
                                           "eufs_jellybean_02_03_2023", "eufs_qr_nov_2022", "eufs_peanut",
                                           "eufs_small_oval", "eufs_small_track", "eufs_legacy_small_track"));

// small_track with the cones of its last corners moved: 2.55 m between its boundaries at the
// narrowest, where the car's body (2 W_c = 1.4 m) and the margins at both edges need 2.6 m. Below
// the rules' 3 m the margin gives way (leaving the room of a 3 m track) and says where; held
// everywhere, it leaves the car no room.
TEST(TroEufsNarrowTracks, SmallTrack2IsNarrowerThanTheCarWithItsFullMargins) {
  const track::ReferencePath held = eufsTrack("eufs_small_track_2", track::kStackTrackMargin_m, 0.0);
  EXPECT_LT(narrowestLane(held), 2.0 * vehicle().corner_width_m);
  EXPECT_FALSE(solve(held).optimal);
  const track::ReferencePath at_stack = eufsTrack("eufs_small_track_2");
  ASSERT_FALSE(at_stack.notes().empty());
  EXPECT_NE(at_stack.notes().front().find("the safety margin gives way"), std::string::npos) << at_stack.notes().front();
  EXPECT_GT(narrowestLane(at_stack), 2.0 * vehicle().corner_width_m);
  const TroResult r = solve(at_stack);
  ASSERT_TRUE(r.optimal) << r.status << " (" << r.worst_violation << ")";
  EXPECT_LT(r.lap_time_s, r.centre_line_lap_time_s);
}

// A circle of radius about 3 m, 3 m wide: the car turns it at its steering lock, its body at an
// angle mu to the centre line (the sideslip of a turn this tight), and a body at mu takes
// 2 (W_c cos mu + L_c sin |mu|) of the lane, more than the stack's margins leave (1.8 m).
TEST(TroEufsNarrowTracks, SmallCircleNeedsMoreLaneThanTheStackMarginLeaves) {
  const model::VehicleParams& p = vehicle();
  const double lane_m = narrowestLane(eufsTrack("eufs_smallcircle"));
  EXPECT_FALSE(solve(eufsTrack("eufs_smallcircle")).optimal);
  const TroResult r = solve(eufsTrack("eufs_smallcircle", 0.4));
  ASSERT_TRUE(r.optimal) << r.status << " (" << r.worst_violation << ")";
  double delta_max = 0.0, body_min = INFINITY;
  for (const model::State& x : r.x) {
    delta_max = std::max(delta_max, std::abs(x(X::kDelta)));
    const double mu = x(X::kMu);
    body_min = std::min(body_min, 2.0 * (p.corner_width_m * std::cos(mu) + p.corner_length_m * std::abs(std::sin(mu))));
  }
  EXPECT_GT(delta_max, 0.98 * p.delta_max_rad) << "at the steering lock";
  EXPECT_GT(body_min, lane_m) << "the body takes more than the lane at the stack's margin at every stage";
}

}  // namespace
}  // namespace codrive::planning
