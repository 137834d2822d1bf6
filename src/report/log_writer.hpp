#pragma once
// log.csv (design contract), as a car records it: the columns without a prefix hold what the
// car's computer has (its clock, the estimate and its stamp, the estimate's track position, the
// commands it sent, the controllers' internals, the slip ratios it estimates); the plant's truth
// is only in the columns prefixed true_. Every column is declared once, in logColumns(): its
// name with the unit and where it comes from; the header and the rows are written from that.
#include <string>
#include <vector>

#include "loop/run_summary.hpp"

namespace codrive::report {

struct LogColumn {
  const char* name;
  double (*value)(const sim::LogRow&);
};

/// Every column of a closed-loop run's log.csv, in the file's order.
const std::vector<LogColumn>& logColumns();

/// The closed loop's log.csv: every column.
void writeLogCsv(const std::vector<sim::LogRow>& rows, const std::string& path);
void writeLogCsv(const sim::RunSummary& run, const std::string& path);
/// Only the named columns of logColumns(), in the order given (std::invalid_argument for a name
/// that is none of them): the log of a drive that has no track or no MPC (codrive maneuver).
void writeLogCsv(const std::vector<sim::LogRow>& rows, const std::string& path, const std::vector<std::string>& columns);

}  // namespace codrive::report
