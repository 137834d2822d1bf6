#pragma once
// The referee: from the plant's truth, every cone the body touches (once per lap) and every
// off-course (all four wheels outside the real track's boundary), per lap and where.
#include <set>
#include <vector>

#include "sim/car/car_params.hpp"
#include "loop/executor.hpp"
#include "loop/lap_monitor.hpp"
#include "loop/link.hpp"
#include "loop/messages.hpp"
#include "loop/run_summary.hpp"
#include "loop/world.hpp"

namespace codrive::sim {

class ScoringObserver final : public Observer {
 public:
  /// body: the footprint the cones are judged against; chassis: where the wheels are. laps: the
  /// lap monitor, for the lap an event falls in.
  ScoringObserver(const World& world, const track::BodyFootprint& body, const ChassisParams& chassis,
                  const LapMonitor& laps, const Link<PlantReport>& truth);
  bool observe(double t_s) override;
  /// The contacts and off-courses into the summary (before RunSummary::close counts them per lap).
  void writeTo(RunSummary& summary) const;

 private:
  const World& world_;
  track::BodyFootprint body_;
  ChassisParams chassis_;
  const LapMonitor& laps_;
  const Link<PlantReport>& truth_;
  std::vector<std::size_t> near_;
  std::set<std::pair<int, std::size_t>> hit_;  ///< (lap, cone) already counted
  std::vector<ConeContact> contacts_;
  std::vector<OffCourse> off_courses_;
  bool off_ = false;
};

}  // namespace codrive::sim
