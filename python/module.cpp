// `import codrive`: codrive's commands as Python functions returning its outputs as dicts and
// numpy arrays (docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(codrive, m) {
  m.doc() =
      "codrive: motion planning and control for autonomous racing. Each function is a command of the "
      "codrive CLI, its keyword arguments the command's options (dashes as underscores), its result "
      "the files the command writes, as dicts and numpy arrays (docs/python.md).";
  m.attr("__version__") = CODRIVE_VERSION;
  codrive::python::bindErrors(m);
  codrive::python::bindTrack(m);
  codrive::python::bindOptimize(m);
  codrive::python::bindSimulate(m);
  codrive::python::bindStudy(m);
}
