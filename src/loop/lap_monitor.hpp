#pragma once
// Lap timing at the start/finish line (s = 0 of the centre line) and the check that the car's
// body stays inside the track edges, measured on the real track geometry.
#include <vector>

#include "track/reference_path.hpp"

namespace codrive::sim {

struct LapRecord {
  int lap = 0;
  double time_s = 0.0;
  bool left_track = false;
  double max_abs_n_excess_m = 0.0;  ///< how far the body went beyond an edge (0 inside)
  int cones_hit = 0;                ///< cones the body touched (down or out), against the world's cones
  int off_courses = 0;              ///< times all four wheels left the track
  double scored_time_s = 0.0;       ///< time_s plus the scoring's penalties
};

/// How far a body with corners at (+-corner_length, +-corner_width) from its CoG reaches beyond
/// the track edges at the curvilinear pose (s, n, mu) [m] (0 inside); edge_margin_m is added back
/// to the path's widths to get the real edges.
double bodyExcess_m(const track::ReferencePath& track, double s_m, double n_m, double mu_rad, double edge_margin_m,
                    double corner_length_m, double corner_width_m);

class LapMonitor {
 public:
  /// edge_margin_m: added back to the path's widths to get the real edges.
  LapMonitor(const track::ReferencePath& track, double edge_margin_m, double corner_length_m, double corner_width_m);

  /// Feed the true pose every plant step. Returns true when a lap was completed at this step.
  bool update(double t_s, double x_m, double y_m, double psi_rad);
  const std::vector<LapRecord>& laps() const { return laps_; }
  double s() const { return s_; }
  double n() const { return n_; }
  double mu() const { return mu_; }
  /// Excess of the body beyond the edges at the last update [m].
  double excess() const { return excess_; }
  double maxExcess() const { return max_excess_all_; }
  double progress() const { return lap_index_ * track_.length() + s_; }

 private:
  const track::ReferencePath& track_;
  double margin_, lc_, wc_;
  double s_ = 0.0, n_ = 0.0, mu_ = 0.0, excess_ = 0.0, max_excess_lap_ = 0.0, max_excess_all_ = 0.0;
  double lap_start_t_ = 0.0;
  double travelled_m_ = 0.0;  ///< progress since the last crossing
  int lap_index_ = 0;
  bool started_ = false;
  std::vector<LapRecord> laps_;
};

}  // namespace codrive::sim
