#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "report/log_writer.hpp"
#include "report/raceline_writer.hpp"

namespace py = pybind11;

namespace codrive::python {

py::object toPython(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::boolean:
      return py::bool_(j.get<bool>());
    case T::number_integer:
      return py::int_(j.get<std::int64_t>());
    case T::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case T::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case T::string:
      return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list list;
      for (const nlohmann::json& e : j) list.append(toPython(e));
      return std::move(list);
    }
    case T::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = toPython(value);
      return std::move(dict);
    }
    default:  // null, and the binary and discarded values codrive never writes
      return py::none();
  }
}

py::array_t<double> toArray(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::dict logArrays(const std::vector<sim::LogRow>& rows) {
  py::dict columns;
  for (const report::LogColumn& c : report::logColumns()) {
    py::array_t<double> a(static_cast<py::ssize_t>(rows.size()));
    double* out = a.mutable_data();
    for (const sim::LogRow& r : rows) *out++ = c.value(r);
    columns[c.name] = a;
  }
  return columns;
}

py::dict racelineArrays(const planning::Raceline& line) {
  py::dict columns;
  for (const report::RacelineColumn& c : report::racelineColumns()) {
    py::array_t<double> a(line.size());
    double* out = a.mutable_data();
    for (int k = 0; k < line.size(); ++k) *out++ = c.value(line, k);
    columns[c.name] = a;
  }
  return columns;
}

}  // namespace codrive::python
