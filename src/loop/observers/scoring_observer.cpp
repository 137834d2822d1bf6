#include "loop/observers/scoring_observer.hpp"

#include <cmath>

namespace codrive::sim {

ScoringObserver::ScoringObserver(const World& world, const track::BodyFootprint& body, const ChassisParams& chassis,
                                 const LapMonitor& laps, const Link<PlantReport>& truth)
    : world_(world), body_(body), chassis_(chassis), laps_(laps), truth_(truth) {}

bool ScoringObserver::observe(double t_s) {
  const PlantReport* r = truth_.lastSent();
  if (!r || !std::isfinite(r->truth.x_m)) return false;
  const VehicleState& s = r->truth;
  const int lap = static_cast<int>(laps_.laps().size()) + 1;
  // cones: those the body touches, each once a lap
  const double reach_m = std::hypot(body_.corner_length_m, body_.corner_width_m) + 0.5;
  world_.cones->near({s.x_m, s.y_m}, reach_m, near_);
  for (std::size_t i : near_) {
    const track::WorldCone& cone = world_.cones->cones()[i];
    if (track::bodyClearance_m(s.x_m, s.y_m, s.psi_rad, body_, cone) > 0.0) continue;
    if (hit_.insert({lap, i}).second) contacts_.push_back({lap, t_s, s.x_m, s.y_m, cone});
  }
  // off-course: all four wheels outside the boundary. A wheel at (x, y) in the body frame sits at
  // about s + x cos(mu) - y sin(mu), n + x sin(mu) + y cos(mu) of the track.
  const track::ReferencePath& track = *world_.track;
  const double c = std::cos(laps_.mu()), sn = std::sin(laps_.mu());
  bool all_out = true;
  for (const auto& [x, y] : {std::pair{chassis_.lf_m, 0.5 * chassis_.track_front_m},
                             std::pair{chassis_.lf_m, -0.5 * chassis_.track_front_m},
                             std::pair{-chassis_.lr_m, 0.5 * chassis_.track_rear_m},
                             std::pair{-chassis_.lr_m, -0.5 * chassis_.track_rear_m}}) {
    const double s_w = track.wrap(laps_.s() + x * c - y * sn);
    const double n_w = laps_.n() + x * sn + y * c;
    all_out = all_out && (n_w > track.widthLeft(s_w) || n_w < -track.widthRight(s_w));
  }
  if (all_out && !off_) off_courses_.push_back({lap, t_s, s.x_m, s.y_m});
  off_ = all_out;
  return false;
}

void ScoringObserver::writeTo(RunSummary& summary) const {
  summary.cones_scored = !world_.cones->cones().empty();
  summary.contacts = contacts_;
  summary.off_courses = off_courses_;
}

}  // namespace codrive::sim
