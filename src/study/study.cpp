#include "study/study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.hpp"
#include "report/settings_json.hpp"
#include "sim/car/car_params.hpp"
#include "loop/closed_loop.hpp"
#include "study/corner_design.hpp"
#include "study/ladder.hpp"
#include "study/perturbation.hpp"

namespace codrive::study {

using nlohmann::json;

namespace {

json runJson(const RunDraw& draw, const std::string& stack, const sim::RunSummary& s, const std::string& error) {
  json pert = json::object();
  for (const auto& [name, value] : draw.values) pert[name] = value;
  json laps = json::array();
  for (const sim::LapRecord& l : s.laps) laps.push_back(l.time_s);
  json r;
  r["id"] = draw.id;
  r["stack"] = stack;
  r["perturbation"] = pert;
  r["noise_seed"] = draw.noise_seed;
  r["laps_completed"] = static_cast<int>(s.laps.size());
  r["left_track"] = s.left_track;
  r["completed"] = error.empty() && s.completed && !s.left_track;
  r["lap_times_s"] = laps;
  r["mean_lap_s"] = s.mean_lap_s > 0.0 ? json(s.mean_lap_s) : json(nullptr);
  // over the flying laps (2..L) as in summary.json; a one-lap study: that lap
  if (s.best_lap_s > 0.0)
    r["best_lap_s"] = s.best_lap_s;
  else if (!s.laps.empty())
    r["best_lap_s"] = s.laps.front().time_s;
  else
    r["best_lap_s"] = nullptr;
  r["max_excess_m"] = s.max_abs_n_excess_m;
  // scored by the rules against the world's cones (every lap driven, the unfinished too)
  r["cones_hit"] = static_cast<int>(s.contacts.size());
  r["off_courses"] = static_cast<int>(s.off_courses.size());
  r["best_scored_lap_s"] = s.best_scored_lap_s > 0.0 ? json(s.best_scored_lap_s) : json(nullptr);
  if (s.map)
    r["map"] = {{"merged", s.map->merged}, {"resided", s.map->resided}, {"skipped", s.map->skipped},
                {"gaps", s.map->gaps}, {"largest_gap_m", s.map->largest_gap.length_m}};
  r["regen_energy_j"] = s.braking.regen_j;
  r["friction_brake_energy_j"] = s.braking.friction_j;
  r["emergency_activations"] = s.emergency_activations;
  r["mpc_failures"] = s.mpc_failures;
  r["mpc_max_ms"] = s.mpc.max_ms;        // wall-clock: depends on the machine and its load
  r["wall_time_s"] = s.wall_time_s;      // the same
  r["failure"] = error.empty() ? s.failure : error;
  return r;
}

json statsOf(const json& runs, const std::string& stack, double tro_lap_time_s) {
  int n = 0, ok = 0, cones = 0, off = 0, clean = 0;
  std::vector<double> best, scored;
  for (const json& r : runs) {
    if (r.at("stack") != stack) continue;
    ++n;
    cones += r.value("cones_hit", 0);
    off += r.value("off_courses", 0);
    if (r.at("completed").get<bool>() && r.value("cones_hit", 0) == 0 && r.value("off_courses", 0) == 0) ++clean;
    if (r.at("completed").get<bool>() && r.contains("best_scored_lap_s") && r.at("best_scored_lap_s").is_number())
      scored.push_back(r.at("best_scored_lap_s").get<double>());
    if (r.at("completed").get<bool>()) {
      ++ok;
      if (r.at("best_lap_s").is_number()) best.push_back(r.at("best_lap_s").get<double>());
    }
  }
  json s;
  s["runs"] = n;
  s["completed_runs"] = ok;
  s["completion_rate"] = n ? static_cast<double>(ok) / n : 0.0;
  if (best.empty()) {
    s["best_lap_mean_s"] = nullptr;
    s["best_lap_std_s"] = nullptr;
  } else {
    double mean = 0.0;
    for (double b : best) mean += b;
    mean /= best.size();
    double var = 0.0;
    for (double b : best) var += (b - mean) * (b - mean);
    s["best_lap_mean_s"] = mean;
    s["best_lap_std_s"] = best.size() > 1 ? std::sqrt(var / (best.size() - 1)) : 0.0;
  }
  s["tro_lap_time_s"] = tro_lap_time_s;
  s["cones_hit"] = cones;
  s["off_courses"] = off;
  s["clean_runs"] = clean;  // completed without a cone or an off-course
  if (scored.empty()) {
    s["best_scored_lap_mean_s"] = nullptr;
  } else {
    double mean = 0.0;
    for (double b : scored) mean += b;
    s["best_scored_lap_mean_s"] = mean / static_cast<double>(scored.size());
  }
  return s;
}

/// Settings that must agree between shards of one study (the shard itself excluded).
json studyIdentity(const json& settings) {
  json s = settings;
  s.erase("shard");
  return s;
}

}  // namespace

json rangesJson(const StudyConfig& c) {
  json r = json::object();
  for (const Range& x : c.ranges) r[x.name] = {{"min", x.min}, {"max", x.max}};
  r["mpc_computation_delay"] = c.mpc_computation_delay;
  return r;
}

json assembleStudy(json settings, json runs, const json& tro, json timing) {
  std::vector<std::string> stacks = settings.at("stacks").get<std::vector<std::string>>();
  auto order = [&stacks](const json& r) {
    const std::string st = r.at("stack").get<std::string>();
    return std::make_pair(r.at("id").get<int>(),
                          static_cast<int>(std::find(stacks.begin(), stacks.end(), st) - stacks.begin()));
  };
  std::vector<json> sorted(runs.begin(), runs.end());
  std::stable_sort(sorted.begin(), sorted.end(), [&](const json& a, const json& b) { return order(a) < order(b); });
  json out;
  out["settings"] = std::move(settings);
  out["runs"] = json(sorted);
  json st = json::object();
  for (const std::string& name : stacks) st[name] = statsOf(out["runs"], name, tro.at(name).get<double>());
  out["stacks"] = st;
  out["ladder"] = ladderTable(out["runs"], stacks, tro);
  out["timing"] = std::move(timing);
  return out;
}

json mergeStudies(const std::vector<std::pair<std::string, json>>& shards) {
  if (shards.empty()) throw InputError("", 0, "study merge: no shard given");
  const auto& [file0, first] = shards.front();
  const json identity = studyIdentity(first.at("settings"));
  const int shard_count = first.at("settings").at("shard").at("count").get<int>();
  std::set<int> seen;
  json runs = json::array();
  double wall = 0.0;
  for (const auto& [file, s] : shards) {
    if (!s.contains("settings") || !s.contains("runs") || !s.contains("stacks"))
      throw InputError(file, 0, "not a study.json (settings, runs, stacks)");
    if (studyIdentity(s.at("settings")) != identity)
      throw InputError(file, 0,
                       "belongs to another study than " + file0 +
                           " (track, laps, runs, seed, mode, stacks or ranges differ)");
    if (s.at("stacks") .size() != first.at("stacks").size())
      throw InputError(file, 0, "its stacks differ from " + file0);
    for (const auto& [name, st] : s.at("stacks").items())
      if (st.at("tro_lap_time_s") != first.at("stacks").at(name).at("tro_lap_time_s"))
        throw InputError(file, 0, "its TRO lap of the " + name + " stack differs from " + file0 + "'s");
    const json& sh = s.at("settings").at("shard");
    if (sh.at("count").get<int>() != shard_count)
      throw InputError(file, 0, "is a shard of " + std::to_string(sh.at("count").get<int>()) + ", " + file0 +
                                    " one of " + std::to_string(shard_count));
    if (!seen.insert(sh.at("index").get<int>()).second)
      throw InputError(file, 0, "shard " + std::to_string(sh.at("index").get<int>()) + " given twice");
    for (const json& r : s.at("runs")) runs.push_back(r);
    wall = std::max(wall, s.at("timing").value("wall_time_s", 0.0));
  }
  if (static_cast<int>(seen.size()) != shard_count) {
    std::string missing;
    for (int k = 1; k <= shard_count; ++k)
      if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    throw InputError(file0, 0, "study merge: shard(s) " + missing + " of " + std::to_string(shard_count) +
                                   " missing");
  }
  json settings = first.at("settings");
  settings["shard"] = {{"index", 1}, {"count", 1}};
  json tro = json::object();
  for (const auto& [name, st] : first.at("stacks").items()) tro[name] = st.at("tro_lap_time_s");
  json timing = {{"wall_time_s", wall}, {"merged_shards", shard_count}};
  return assembleStudy(settings, runs, tro, timing);
}

void checkStudyMode(const StudyConfig& config, const std::string& mode, int runs) {
  if (mode == "random") return;
  if (mode != "corners") throw InputError("", 0, "--mode must be random or corners, not '" + mode + "'");
  const std::string problem = cornerRunsProblem(runs, static_cast<int>(config.varyingRanges().size()));
  if (!problem.empty()) throw InputError("", 0, "--mode corners: " + problem);
}

json runStudy(const StudyOptions& o, const StudyProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
    throw InputError("", 0, "--shard K/M needs 1 <= K <= M");
  const StudyConfig& config = o.config;
  checkStudyMode(config, o.mode, o.runs);
  const sim::CarParams& nominal = o.car.plant;

  // TRO once per stack (the baseline's line is without M_tv), shared read-only by every run (a
  // study of the map: each run solves its own too, on its map)
  std::map<std::string, sim::RaceSetup> races;
  json tro = json::object();
  std::string track_name;
  double track_length = 0.0;
  auto inputsFor = [&](const sim::StackSpec& stack) {
    sim::RaceInputs in = o.race;
    in.stack = stack;
    return in;
  };
  if (o.stacks.empty()) throw InputError("", 0, "study: no stack given");
  for (const sim::StackSpec& stack : o.stacks) {
    if (races.count(stack.name)) throw InputError("", 0, "study: stack '" + stack.name + "' given twice");
    // stacks that plan alike share one TRO
    const sim::RaceSetup* same = nullptr;
    for (const auto& [name, r] : races)
      if (sim::plansAlike(r.stack, stack)) same = &r;
    if (same) {
      sim::RaceSetup copy = *same;
      copy.stack = stack;
      races.emplace(stack.name, std::move(copy));
    } else {
      races.emplace(stack.name, sim::prepareRace(inputsFor(stack)));
    }
    const sim::RaceSetup& r = races.at(stack.name);
    tro[stack.name] = r.tro.lap_time_s;
    track_name = r.track_name;
    track_length = r.track->length();
  }

  struct Task {
    RunDraw draw;
    const sim::StackSpec* stack;
  };
  std::vector<Task> tasks;
  for (int i = 0; i < o.runs; ++i) {
    if (i % o.shard_count != o.shard_index - 1) continue;
    const RunDraw d = o.mode == "corners" ? cornerRun(config, o.seed, i, o.runs) : drawRun(config, o.seed, i);
    for (const sim::StackSpec& stack : o.stacks) tasks.push_back({d, &stack});
  }

  std::vector<json> results(tasks.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  int done = 0;
  auto worker = [&] {
    for (std::size_t k = next++; k < tasks.size(); k = next++) {
      const Task& t = tasks[k];
      const sim::CarInputs car{perturbedPlant(nominal, t.draw, config), o.car.llc};
      sim::LoopOptions lo;
      lo.laps = o.laps;
      lo.noise = o.noise;
      lo.seed = t.draw.noise_seed;
      lo.keep_log = static_cast<bool>(o.on_run);
      lo.mpc_delay = sim::MpcDelayMode::kFixed;
      lo.scoring = o.scoring;
      sim::RunSummary s;
      std::string error;
      try {
        if (config.perturbsMap()) {
          // the run's own map: its mapping errors drawn, its TRO on it (a failure is the run's)
          sim::RaceInputs in = inputsFor(*t.stack);
          in.map_errors = mapErrorsOf(t.draw);
          in.map_seed = t.draw.noise_seed ^ 0x6d6170u;  // "map": its own stream beside the sensors'
          sim::RaceSetup race = sim::prepareRace(in);
          race.mpc.sqp.linearization_threads = races.at(t.stack->name).mpc.sqp.linearization_threads;
          s = sim::runOnCar(race, car, lo);
        } else {
          s = sim::runOnCar(races.at(t.stack->name), car, lo);
        }
      } catch (const std::exception& e) {
        error = std::string("run failed: ") + e.what();
      }
      results[k] = runJson(t.draw, t.stack->name, s, error);
      if (o.on_run && error.empty()) o.on_run(t.draw.id, t.stack->name, s);
      std::lock_guard<std::mutex> lock(report_mutex);
      ++done;
      if (progress) progress(results[k], done, static_cast<int>(tasks.size()));
    }
  };
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(tasks.size())));
  // The jobs already share the cores: each run's linearisation gets what is left of them (one
  // thread when jobs >= cores), so its helper does not compete with the other runs' solvers.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (auto& [stack, race] : races)
    race.mpc.sqp.linearization_threads = std::clamp(cores / threads, 1, race.mpc.sqp.linearization_threads);
  std::vector<std::thread> pool;
  for (int j = 1; j < threads; ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();

  json settings;
  settings["track"] = track_name;
  settings["map"] = o.map_file.empty() ? json(nullptr) : json(o.map_file);
  settings["scoring"] = {{"rules", o.scoring.rules}, {"cone_down_or_out_s", o.scoring.cone_down_or_out_s},
                         {"off_course_s", o.scoring.off_course_s}};
  settings["track_length_m"] = track_length;
  settings["laps"] = o.laps;
  settings["runs"] = o.runs;
  settings["seed"] = o.seed;
  settings["seed_purpose"] = config.seedPurpose(o.seed);  // tuning seeds are not evidence
  settings["tuning_seeds"] = {{"min", config.tuning_seed_min}, {"max", config.tuning_seed_max}};
  settings["mode"] = o.mode;
  json names = json::array(), specs = json::object();
  for (const sim::StackSpec& st : o.stacks) {
    names.push_back(st.name);
    specs[st.name] = report::stackJson(st, races.at(st.name).track_margin_m);
  }
  settings["stacks"] = names;
  settings["stack_specs"] = specs;  // each stack's LLC, aids and tuning as raced
  settings["noise"] = o.noise;
  settings["tro_solver"] = races.begin()->second.tro_settings.solver;
  settings["ranges"] = rangesJson(config);
  settings["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}};
  json timing = {{"wall_time_s", std::chrono::duration<double>(Clock::now() - wall0).count()},
                 {"jobs", threads}};
  return assembleStudy(settings, json(results), tro, timing);
}

}  // namespace codrive::study
