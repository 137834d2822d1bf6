#pragma once
// Where a stage-wise NLP's solution violates its constraints most: what both TRO solvers report.

namespace codrive::solver {

/// The largest violation's place (stage -1 when there is none).
struct OcpViolation {
  enum class Kind { kNone, kDynamics, kPathConstraint, kStageBound, kTerminalBound };
  Kind kind = Kind::kNone;
  int stage = -1;
  int index = -1;  ///< state row (dynamics), constraint row, or variable of z_k / x_N
};

}  // namespace codrive::solver
