#include "loop/observers/lap_observer.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

LapObserver::LapObserver(const track::ReferencePath& track, double edge_margin_m, double corner_length_m,
                         double corner_width_m, const Link<PlantReport>& truth, int laps_wanted,
                         double abort_excess_m, double t_max_s)
    : monitor_(track, edge_margin_m, corner_length_m, corner_width_m),
      truth_(truth),
      track_length_m_(track.length()),
      laps_wanted_(laps_wanted),
      abort_excess_m_(abort_excess_m),
      t_max_s_(t_max_s) {
  if (const PlantReport* r = truth_.lastSent()) monitor_.update(r->t_s, r->truth.x_m, r->truth.y_m, r->truth.psi_rad);
}

bool LapObserver::observe(double t_s) {
  const PlantReport* r = truth_.lastSent();
  if (!r) return false;
  const VehicleState& s = r->truth;
  if (!std::isfinite(s.x_m) || !std::isfinite(s.vx_mps)) {
    failure_ = "plant state became non-finite";
    return true;
  }
  monitor_.update(t_s, s.x_m, s.y_m, s.psi_rad);
  if (static_cast<int>(monitor_.laps().size()) >= laps_wanted_) {
    completed_ = true;
    return true;
  }
  if (monitor_.excess() > abort_excess_m_) {
    failure_ = "the car left the track";
    return true;
  }
  if (t_s > t_max_s_) {
    failure_ = "time limit reached before the laps were driven";
    return true;
  }
  return false;
}

double LapObserver::fraction() const {
  return std::min(1.0, (monitor_.laps().size() + monitor_.s() / track_length_m_) / laps_wanted_);
}

}  // namespace codrive::sim
