#include "study/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.hpp"
#include "core/worker_pool.hpp"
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

namespace {

/// Each stack's race: TRO once per stack that plans differently (the baseline's line is without
/// M_tv), shared read-only by every run.
struct StudyRaces {
  std::map<std::string, sim::RaceSetup> by_stack;
  json tro_lap_time_s = json::object();
  std::string track_name;
  double track_length_m = 0.0;
};

sim::RaceInputs inputsFor(const StudyOptions& o, const sim::StackSpec& stack) {
  sim::RaceInputs in = o.race;
  in.stack = stack;
  return in;
}

StudyRaces prepareRaces(const StudyOptions& o) {
  if (o.stacks.empty()) throw InputError("", 0, "study: no stack given");
  StudyRaces r;
  for (const sim::StackSpec& stack : o.stacks) {
    if (r.by_stack.count(stack.name)) throw InputError("", 0, "study: stack '" + stack.name + "' given twice");
    const sim::RaceSetup* same = nullptr;  // stacks that plan alike share one TRO
    for (const auto& [name, race] : r.by_stack)
      if (sim::plansAlike(race.stack, stack)) same = &race;
    if (same) {
      sim::RaceSetup copy = *same;
      copy.stack = stack;
      r.by_stack.emplace(stack.name, std::move(copy));
    } else {
      r.by_stack.emplace(stack.name, sim::prepareRace(inputsFor(o, stack)));
    }
    const sim::RaceSetup& race = r.by_stack.at(stack.name);
    r.tro_lap_time_s[stack.name] = race.tro.lap_time_s;
    r.track_name = race.track_name;
    r.track_length_m = race.track->length();
  }
  return r;
}

struct Task {
  RunDraw draw;
  const sim::StackSpec* stack;
};

/// The shard's runs, each with every stack.
std::vector<Task> studyTasks(const StudyOptions& o) {
  std::vector<Task> tasks;
  for (int i = 0; i < o.runs; ++i) {
    if (i % o.shard_count != o.shard_index - 1) continue;
    const RunDraw d = o.mode == "corners" ? cornerRun(o.config, o.seed, i, o.runs) : drawRun(o.config, o.seed, i);
    for (const sim::StackSpec& stack : o.stacks) tasks.push_back({d, &stack});
  }
  return tasks;
}

/// One run: the draw's car with the stack (on a map of its own when the study perturbs the map:
/// its mapping errors drawn, its TRO on it, a failure of which is the run's).
json runTask(const StudyOptions& o, const StudyRaces& races, const Task& t) {
  const sim::CarInputs car{perturbedPlant(o.car.plant, t.draw, o.config), o.car.llc};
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
    const sim::RaceSetup& shared = races.by_stack.at(t.stack->name);
    if (o.config.perturbsMap()) {
      sim::RaceInputs in = inputsFor(o, *t.stack);
      in.map_errors = mapErrorsOf(t.draw);
      in.map_seed = t.draw.noise_seed ^ 0x6d6170u;  // "map": its own stream beside the sensors'
      sim::RaceSetup race = sim::prepareRace(in);
      race.mpc.sqp.linearization_threads = shared.mpc.sqp.linearization_threads;
      s = sim::runOnCar(race, car, lo);
    } else {
      s = sim::runOnCar(shared, car, lo);
    }
  } catch (const std::exception& e) {
    error = std::string("run failed: ") + e.what();
  }
  if (o.on_run && error.empty()) o.on_run(t.draw.id, t.stack->name, s);
  return runJson(t.draw, t.stack->name, s, error);
}

json studySettings(const StudyOptions& o, const StudyRaces& races) {
  json settings;
  settings["track"] = races.track_name;
  settings["map"] = o.map_file.empty() ? json(nullptr) : json(o.map_file);
  settings["scoring"] = {{"rules", o.scoring.rules}, {"cone_down_or_out_s", o.scoring.cone_down_or_out_s},
                         {"off_course_s", o.scoring.off_course_s}};
  settings["track_length_m"] = races.track_length_m;
  settings["laps"] = o.laps;
  settings["runs"] = o.runs;
  settings["seed"] = o.seed;
  settings["seed_purpose"] = o.config.seedPurpose(o.seed);  // tuning seeds are not evidence
  settings["tuning_seeds"] = {{"min", o.config.tuning_seed_min}, {"max", o.config.tuning_seed_max}};
  settings["mode"] = o.mode;
  json names = json::array(), specs = json::object();
  for (const sim::StackSpec& st : o.stacks) {
    names.push_back(st.name);
    specs[st.name] = report::stackJson(st, races.by_stack.at(st.name).track_margin_m);
  }
  settings["stacks"] = names;
  settings["stack_specs"] = specs;  // each stack's LLC, aids and tuning as raced
  settings["noise"] = o.noise;
  settings["tro_solver"] = races.by_stack.begin()->second.tro_settings.solver;
  settings["ranges"] = rangesJson(o.config);
  settings["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}};
  return settings;
}

}  // namespace

json runStudy(const StudyOptions& o, const StudyProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
    throw InputError("", 0, "--shard K/M needs 1 <= K <= M");
  checkStudyMode(o.config, o.mode, o.runs);
  StudyRaces races = prepareRaces(o);
  const std::vector<Task> tasks = studyTasks(o);
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(tasks.size())));
  // The jobs already share the cores: each run's linearisation gets what is left of them (one
  // thread when jobs >= cores), so its helper does not compete with the other runs' solvers.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (auto& [stack, race] : races.by_stack)
    race.mpc.sqp.linearization_threads = std::clamp(cores / threads, 1, race.mpc.sqp.linearization_threads);

  std::vector<json> results(tasks.size());
  std::mutex report_mutex;
  int done = 0;
  core::WorkerPool pool(threads);
  pool.forEach(static_cast<int>(tasks.size()), [&](int k, int) {
    results[k] = runTask(o, races, tasks[k]);
    std::lock_guard<std::mutex> lock(report_mutex);
    ++done;
    if (progress) progress(results[k], done, static_cast<int>(tasks.size()));
  });
  json timing = {{"wall_time_s", std::chrono::duration<double>(Clock::now() - wall0).count()}, {"jobs", threads}};
  return assembleStudy(studySettings(o, races), json(results), races.tro_lap_time_s, timing);
}

}  // namespace codrive::study
