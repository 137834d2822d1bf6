#pragma once
// From codrive's outputs to Python objects: JSON as dicts and lists, tables as numpy arrays by
// column name; and running a long computation without holding the interpreter.
#include <pybind11/iostream.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planning/raceline.hpp"
#include "loop/run_summary.hpp"

namespace codrive::python {

/// The value as Python's json module would read the file it is written to: objects as dicts,
/// arrays as lists, a non-finite number as None (the file's null).
pybind11::object toPython(const nlohmann::json& j);

pybind11::array_t<double> toArray(const std::vector<double>& values);
/// log.csv: each column (report::logColumns) as an array, one element per row.
pybind11::dict logArrays(const std::vector<sim::LogRow>& rows);
/// raceline.csv: each column (report::racelineColumns) as an array, one element per stage.
pybind11::dict racelineArrays(const planning::Raceline& line);

/// Runs f() with the GIL released, so other Python threads go on meanwhile; what codrive says
/// on std::cerr goes to sys.stderr (a notebook shows it).
template <class F>
auto withoutGil(F&& f) {
  pybind11::scoped_estream_redirect to_stderr;
  pybind11::gil_scoped_release release;
  return f();
}

}  // namespace codrive::python
