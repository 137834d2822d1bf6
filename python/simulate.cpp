// codrive.simulate and codrive.compare: the closed-loop commands, each run's summary.json as a
// dict and log.csv as arrays.
#include "bindings.hpp"
#include "compare_run.hpp"
#include "convert.hpp"
#include "keywords.hpp"
#include "report/summary_writer.hpp"
#include "simulate_run.hpp"

namespace py = pybind11;

namespace codrive::python {

namespace {

py::dict runDict(const app::StackRun& r) {
  return py::dict(py::arg("summary") = toPython(report::summaryJson(r.summary, r.settings)),
                  py::arg("log") = logArrays(r.summary.log));
}

py::dict simulate(const py::object& track, py::kwargs kwargs) {
  auto o = parseOptions<app::SimulateOptions>(app::addSimulateOptions, track, kwargs, "simulate");
  o.run.progress = false;
  const app::StackRun r = withoutGil([&] { return app::simulate(o); });
  return runDict(r);
}

py::dict compare(const py::object& track, py::kwargs kwargs) {
  auto o = parseOptions<app::CompareOptions>(app::addCompareOptions, track, kwargs, "compare");
  o.run.progress = false;
  const app::Comparison c = withoutGil([&] { return app::compare(o); });
  return py::dict(py::arg("compare") = toPython(c.table), py::arg("tro") = toPython(c.tro),
                  py::arg("raceline") = racelineArrays(c.full.race.line), py::arg("full") = runDict(c.full),
                  py::arg("paper") = runDict(c.paper),
                  py::arg("baseline") = runDict(c.baseline));
}

}  // namespace

void bindSimulate(py::module_& m) {
  m.def("simulate", &simulate, py::arg("track") = py::none(),
        optionsDoc<app::SimulateOptions>(
            app::addSimulateOptions,
            "One stack driving laps in closed loop, as `codrive simulate`: returns {'summary': summary.json as a "
            "dict, 'log': log.csv's columns as arrays of one length}; with out=DIR it writes the command's files and "
            "report.html there too. A run that leaves the track or stops early is a result (summary's left_track, "
            "completed, failure), not an error; a TRO that does not converge raises codrive.SolverError.")
            .c_str());
  m.def("compare", &compare, py::arg("track") = py::none(),
        optionsDoc<app::CompareOptions>(
            app::addCompareOptions,
            "TRO, the paper's full stack, its baseline and codrive's full stack on one track, as `codrive compare`: "
            "returns {'compare': compare.json, 'tro': tro/tro.json, 'raceline': tro/raceline.csv's columns, and "
            "'full', 'paper', 'baseline': each run as simulate returns it}; with out=DIR it writes the command's "
            "files and report.html there too.")
            .c_str());
}

}  // namespace codrive::python
