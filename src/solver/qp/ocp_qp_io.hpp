#pragma once
// Plain-text dump of an OCP-QP (all data, full precision), for reproducing a solver outcome
// outside the loop that produced it and for regression tests.
#include <string>

#include "solver/qp/ocp_qp.hpp"

namespace codrive::solver {

void writeOcpQp(const OcpQp& qp, const std::string& path);
/// Throws std::runtime_error on a malformed file.
OcpQp readOcpQp(const std::string& path);

}  // namespace codrive::solver
