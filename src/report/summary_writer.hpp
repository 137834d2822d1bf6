#pragma once
// Writers of a closed-loop run's outputs: summary.json and log.csv (design contract; log.csv's
// columns in report/log_writer), and mpc_steps.csv (one row per MPC-Curv step, for the report's
// timing figure).
#include <string>

#include <nlohmann/json.hpp>

#include "report/log_writer.hpp"
#include "loop/run_summary.hpp"

namespace codrive::report {

/// The four-wheel car's parameters as summary.json's plant object (sections as in the vehicle
/// file's sim: section).
nlohmann::json carParamsJson(const sim::CarParams& params);
/// A process on the wall clock: its components' deadlines, its links' latencies, notes, events.
nlohmann::json wallClockJson(const sim::RealtimeRun& run);
/// settings: what the run was made with (written as `settings`; see the command line).
nlohmann::json summaryJson(const sim::RunSummary& run, const nlohmann::json& settings = nlohmann::json::object());
void writeSummaryJson(const sim::RunSummary& run, const std::string& path,
                      const nlohmann::json& settings = nlohmann::json::object());
/// `t_s,solve_ms,ok`: each MPC-Curv step's tick, measured solve time and success (1/0).
void writeMpcStepsCsv(const sim::RunSummary& run, const std::string& path);

}  // namespace codrive::report
