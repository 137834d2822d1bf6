// codrive.study and codrive.report: the Monte Carlo study (study.json as a dict) and the HTML
// report of an output directory.
#include "bindings.hpp"
#include "convert.hpp"
#include "data_paths.hpp"
#include "keywords.hpp"
#include "report/html_report.hpp"
#include "study_run.hpp"

namespace py = pybind11;

namespace codrive::python {

namespace {

py::object study(const py::object& track, py::kwargs kwargs) {
  const auto o = parseOptions<app::StudyRunOptions>(app::addStudyOptions, track, kwargs, "study");
  return toPython(withoutGil([&] { return app::runStudyFrom(o); }));
}

std::string report(const py::object& dir) {
  const std::string path = py::module_::import("os").attr("fspath")(dir).cast<std::string>();
  return withoutGil([&] { return report::writeReport(path, app::reportAssets()); });
}

}  // namespace

void bindStudy(py::module_& m) {
  m.def("study", &study, py::arg("track") = py::none(),
        optionsDoc<app::StudyRunOptions>(
            app::addStudyOptions,
            "A Monte Carlo study of the stacks on perturbed cars, as `codrive study`: returns study.json as a dict "
            "(runs and laps required); with out=DIR it writes study.json there too (keep_runs=True: each run's "
            "summary.json and log.csv under DIR/runs/).")
            .c_str());
  m.def("report", &report, py::arg("dir"),
        "Writes DIR/report.html from the outputs in DIR (the out= of compare, simulate, optimize or study), as "
        "`codrive report DIR`, and returns its path. Bad or missing outputs raise codrive.InputError.");
}

}  // namespace codrive::python
