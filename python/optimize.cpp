// codrive.optimize: `codrive optimize`, its tro.json as a dict and raceline.csv as arrays.
#include "bindings.hpp"
#include "convert.hpp"
#include "core/error.hpp"
#include "keywords.hpp"
#include "optimize_run.hpp"

namespace py = pybind11;

namespace codrive::python {

namespace {

py::dict optimize(const py::object& track, py::kwargs kwargs) {
  const auto o = parseOptions<app::OptimizeOptions>(app::addOptimizeOptions, track, kwargs, "optimize");
  const app::Optimization r = withoutGil([&] { return app::optimize(o); });
  // as the command's exit status 3, after the same files (given out) are written
  if (!r.line) throw SolverError(r.tro.solver, r.tro.status, "trajectory optimisation returned no solution (" + r.tro.status + ")");
  if (!r.tro.optimal)
    throw SolverError(r.tro.solver, r.tro.status,
                      "trajectory optimisation did not converge: " + planning::troFailureText(r.tro));
  return py::dict(py::arg("tro") = toPython(r.tro_json), py::arg("raceline") = racelineArrays(*r.line));
}

}  // namespace

void bindOptimize(py::module_& m) {
  m.def("optimize", &optimize, py::arg("track") = py::none(),
        optionsDoc<app::OptimizeOptions>(
            app::addOptimizeOptions,
            "The offline trajectory optimisation of a track, as `codrive optimize`: returns {'tro': tro.json as a "
            "dict, 'raceline': raceline.csv's columns as arrays}; with out=DIR it writes the command's files there "
            "too. track: a file, a bundled track's name or a Track (None: the default track). A solve that does not "
            "converge raises codrive.SolverError (its files written first, given out).")
            .c_str());
}

}  // namespace codrive::python
