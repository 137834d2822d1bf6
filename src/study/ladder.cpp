#include "study/ladder.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/statistics.hpp"

namespace codrive::study {

using nlohmann::json;

namespace {

struct RunOutcome {
  bool completed = false;
  double best_lap_s = NAN;  ///< NaN without a flying lap
  double mean_lap_s = NAN;
};

using Outcomes = std::map<int, RunOutcome>;  ///< by car id

Outcomes outcomesOf(const json& runs, const std::string& stack) {
  Outcomes out;
  for (const json& r : runs) {
    if (r.at("stack") != stack) continue;
    RunOutcome o;
    o.completed = r.at("completed").get<bool>();
    if (r.contains("best_lap_s") && r.at("best_lap_s").is_number()) o.best_lap_s = r.at("best_lap_s").get<double>();
    if (r.contains("mean_lap_s") && r.at("mean_lap_s").is_number()) o.mean_lap_s = r.at("mean_lap_s").get<double>();
    out[r.at("id").get<int>()] = o;
  }
  return out;
}

json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json intervalJson(const core::MeanInterval& m, double scale = 1.0) {
  if (m.n == 0) return nullptr;
  return {{"mean", m.mean * scale}, {"low", finiteOrNull(m.low * scale)}, {"high", finiteOrNull(m.high * scale)}};
}

/// This stack against `other` on the cars both drove.
json paired(const Outcomes& self, const Outcomes& other, const std::string& other_name, double tro_lap_s) {
  std::vector<double> completion, best;
  double gap_sum = 0.0;
  for (const auto& [id, a] : self) {
    const auto b = other.find(id);
    if (b == other.end()) continue;
    completion.push_back(static_cast<double>(a.completed) - static_cast<double>(b->second.completed));
    if (a.completed && b->second.completed && std::isfinite(a.best_lap_s) && std::isfinite(b->second.best_lap_s)) {
      best.push_back(a.best_lap_s - b->second.best_lap_s);
      gap_sum += b->second.best_lap_s - tro_lap_s;
    }
  }
  json j;
  j["stack"] = other_name;
  j["cars"] = static_cast<int>(completion.size());
  j["both_completed"] = static_cast<int>(best.size());
  j["completion_diff_1"] = intervalJson(core::meanInterval95(completion));
  const core::MeanInterval d = core::meanInterval95(best);
  j["best_lap_diff_s"] = intervalJson(d);
  // the share closed: -(difference) over the other's mean gap to this stack's bound; when that gap
  // is not positive (the other at or below this stack's bound) there is no gap to close
  const double gap_s = best.empty() ? 0.0 : gap_sum / static_cast<double>(best.size());
  if (gap_s > 0.0) {
    const core::MeanInterval m = d;
    json share = {{"mean", -m.mean / gap_s},
                  {"low", finiteOrNull(-m.high / gap_s)},
                  {"high", finiteOrNull(-m.low / gap_s)},
                  {"gap_s", gap_s}};
    j["gap_share_closed_1"] = share;
  } else {
    j["gap_share_closed_1"] = nullptr;
  }
  return j;
}

double meanOf(const Outcomes& runs, double RunOutcome::*field) {
  double sum = 0.0;
  int n = 0;
  for (const auto& [id, o] : runs)
    if (o.completed && std::isfinite(o.*field)) {
      sum += o.*field;
      ++n;
    }
  return n ? sum / n : NAN;
}

}  // namespace

json ladderTable(const json& runs, const std::vector<std::string>& stacks, const json& tro) {
  json ladder;
  if (stacks.empty()) return ladder;
  const std::string reference =
      std::find(stacks.begin(), stacks.end(), "baseline") != stacks.end() ? "baseline" : stacks.front();
  ladder["reference"] = reference;
  const Outcomes ref = outcomesOf(runs, reference);
  json rungs = json::array();
  for (std::size_t k = 0; k < stacks.size(); ++k) {
    const std::string& name = stacks[k];
    const Outcomes self = outcomesOf(runs, name);
    int completed = 0;
    for (const auto& [id, o] : self) completed += o.completed;
    const double tro_s = tro.at(name).get<double>();
    json r;
    r["stack"] = name;
    r["runs"] = static_cast<int>(self.size());
    r["completed_runs"] = completed;
    r["completion_rate"] = self.empty() ? 0.0 : static_cast<double>(completed) / static_cast<double>(self.size());
    r["best_lap_mean_s"] = finiteOrNull(meanOf(self, &RunOutcome::best_lap_s));
    r["mean_lap_mean_s"] = finiteOrNull(meanOf(self, &RunOutcome::mean_lap_s));
    r["tro_lap_time_s"] = tro_s;
    r["vs_reference"] = name == reference ? json(nullptr) : paired(self, ref, reference, tro_s);
    r["vs_previous"] = k == 0 ? json(nullptr) : paired(self, outcomesOf(runs, stacks[k - 1]), stacks[k - 1], tro_s);
    rungs.push_back(r);
  }
  ladder["rungs"] = rungs;
  return ladder;
}

}  // namespace codrive::study
