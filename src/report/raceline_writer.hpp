#pragma once
// Writers of the optimiser's outputs (design contract): raceline.csv, raceline_tum.csv, tro.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planning/raceline.hpp"
#include "planning/tro_accuracy.hpp"

namespace codrive::report {

struct RacelineColumn {
  const char* name;
  double (*value)(const planning::Raceline& line, int k);
};

/// Every column of raceline.csv, in the file's order: the line's geometry, the planning model's
/// states and inputs along it, the time.
const std::vector<RacelineColumn>& racelineColumns();

void writeRacelineCsv(const planning::Raceline& line, const std::string& path);
/// The 7-column exchange format of the public raceline optimisers: `# s_m; x_m; y_m; psi_rad;
/// kappa_radpm; vx_mps; ax_mps2`, s along the driven line, heading 0 = north.
void writeRacelineTum(const planning::Raceline& line, const std::string& path);
/// tro.json's content. settings: what the optimisation was made with (written as `settings`);
/// accuracy: the RK4 re-integration of the lap (written as `accuracy` when given); sections:
/// further top-level entries (`map`, `clearance`).
nlohmann::json troJson(const planning::TroResult& tro, const planning::Raceline& line,
                       const nlohmann::json& settings = nlohmann::json::object(),
                       const planning::TroAccuracy* accuracy = nullptr,
                       const nlohmann::json& sections = nlohmann::json::object());
void writeTroJson(const planning::TroResult& tro, const planning::Raceline& line, const std::string& path,
                  const nlohmann::json& settings = nlohmann::json::object(),
                  const planning::TroAccuracy* accuracy = nullptr,
                  const nlohmann::json& sections = nlohmann::json::object());

}  // namespace codrive::report
