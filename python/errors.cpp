// codrive's C++ errors as Python exceptions: InputError (bad files or options) is a ValueError
// carrying the file and line at fault, SolverError a RuntimeError carrying the solver and its
// status. Any other error keeps pybind11's mapping (std::exception: RuntimeError).
#include <string>

#include "bindings.hpp"
#include "core/error.hpp"

namespace py = pybind11;

namespace codrive::python {

namespace {

/// A new exception class, module.name; its reference is kept for the process's life (the
/// translator raises it until the interpreter is gone).
py::handle newException(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = m.attr("__name__").cast<std::string>() + "." + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, type);
  return type;
}

/// Raises an instance of type made with the message, its attributes set.
void raise(py::handle type, const char* what, const py::dict& attributes) {
  py::object error = type(what);
  for (const auto& [key, value] : attributes) py::setattr(error, key, value);
  PyErr_SetObject(type.ptr(), error.ptr());
}

py::object noneIfEmpty(const std::string& s) { return s.empty() ? py::object(py::none()) : py::object(py::str(s)); }

}  // namespace

void bindErrors(py::module_& m) {
  static const py::handle input_error =
      newException(m, "InputError", PyExc_ValueError,
                   "Bad input: a file codrive cannot read, or an option out of its range. Attributes: file (the "
                   "file at fault, None for an option), line (1-based, None when no single line is at fault), "
                   "message (what is wrong, without the place).");
  static const py::handle solver_error =
      newException(m, "SolverError", PyExc_RuntimeError,
                   "A solver found no solution where one is needed (the trajectory optimisation). Attributes: "
                   "solver (codrive or ipopt), status (as the solver reported it).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise(input_error, e.what(),
            py::dict(py::arg("file") = noneIfEmpty(e.file()),
                     py::arg("line") = e.line() > 0 ? py::object(py::int_(e.line())) : py::object(py::none()),
                     py::arg("message") = e.message()));
    } catch (const SolverError& e) {
      raise(solver_error, e.what(), py::dict(py::arg("solver") = e.solver(), py::arg("status") = e.status()));
    }
  });
}

}  // namespace codrive::python
