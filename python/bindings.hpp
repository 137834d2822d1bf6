#pragma once
// The module's parts, one file each: module.cpp calls them in turn.
#include <pybind11/pybind11.h>

namespace codrive::python {

void bindErrors(pybind11::module_& m);    ///< InputError, SolverError and their translation
void bindTrack(pybind11::module_& m);     ///< Track, read_track, tracks
void bindOptimize(pybind11::module_& m);  ///< optimize
void bindSimulate(pybind11::module_& m);  ///< simulate, compare
void bindStudy(pybind11::module_& m);     ///< study, report

}  // namespace codrive::python
