// The block Levenberg-Marquardt against the dense one on the same stacked problem: decays
// y = a_w exp(-k t) + c with a shared rate k and offset c (globals) and an amplitude a_w per
// block (locals). Same optimum, same classic covariance of the globals; the per-block sandwich
// agrees with it when the residuals are independent and of equal size.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "identify/block_least_squares.hpp"
#include "identify/levenberg_marquardt.hpp"

namespace codrive::identify {
namespace {

constexpr int kBlocks = 40, kRows = 50;

class Decays final : public BlockResiduals {
 public:
  explicit Decays(unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (int w = 0; w < kBlocks; ++w)
      for (int i = 0; i < kRows; ++i) y_[w][i] = (1.0 + 0.05 * w) * std::exp(-1.7 * t(i)) + 0.3 + noise(rng);
  }
  int globals() const override { return 2; }
  int blocks() const override { return kBlocks; }
  int locals(int) const override { return 1; }
  int residuals(int) const override { return kRows; }
  bool evaluate(int w, const Eigen::VectorXd& g, const Eigen::VectorXd& l, Eigen::VectorXd& r) const override {
    r.resize(kRows);
    for (int i = 0; i < kRows; ++i) r(i) = l(0) * std::exp(-g(0) * t(i)) + g(1) - y_[w][i];
    return true;
  }
  static double t(int i) { return 0.05 * i; }

 private:
  double y_[kBlocks][kRows];
};

TEST(BlockLeastSquares, AgreesWithTheDenseSolverOnTheStackedProblem) {
  const Decays f(7);
  Eigen::VectorXd g0(2);
  g0 << 1.0, 0.0;
  const std::vector<Eigen::VectorXd> l0(kBlocks, Eigen::VectorXd::Ones(1));
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(2, INFINITY);
  BlockLmSettings settings;
  settings.threads = 2;
  const BlockLmResult block = solveBlockLeastSquares(f, g0, l0, -inf, inf, settings);
  ASSERT_EQ(block.status, LmStatus::kConverged);

  const int p = 2 + kBlocks;
  const ResidualFunction stacked = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    const auto eval = [&](const Eigen::VectorXd& z, Eigen::VectorXd& out) {
      out.resize(kBlocks * kRows);
      Eigen::VectorXd rw;
      for (int w = 0; w < kBlocks; ++w) {
        f.evaluate(w, z.head(2), z.segment(2 + w, 1), rw);
        out.segment(w * kRows, kRows) = rw;
      }
    };
    eval(x, r);
    if (J) *J = finiteDifferenceJacobian([&](const Eigen::VectorXd& z, Eigen::VectorXd& o, Eigen::MatrixXd*) { eval(z, o); }, x);
  };
  Eigen::VectorXd x0(p);
  x0 << g0, Eigen::VectorXd::Ones(kBlocks);
  const LmResult dense = solveLevenbergMarquardt(stacked, x0, Eigen::VectorXd::Constant(p, -INFINITY),
                                                 Eigen::VectorXd::Constant(p, INFINITY));
  ASSERT_TRUE(dense.ok());
  EXPECT_NEAR(block.theta(0), dense.theta(0), 1e-6);
  EXPECT_NEAR(block.theta(1), dense.theta(1), 1e-6);
  for (int w = 0; w < kBlocks; ++w) EXPECT_NEAR(block.locals[w](0), dense.theta(2 + w), 1e-6);
  EXPECT_NEAR(block.cost, dense.cost, 1e-9 * dense.cost);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(block.covariance_classic(i, i), dense.covariance(i, i), 1e-3 * dense.covariance(i, i));
    // independent residuals of one size: the sandwich estimates the same variance
    EXPECT_NEAR(block.covariance_blocks(i, i), block.covariance_classic(i, i), 0.5 * block.covariance_classic(i, i));
  }
  EXPECT_NEAR(block.theta(0), 1.7, 4.0 * std::sqrt(block.covariance_classic(0, 0)));
}

TEST(BlockLeastSquares, HoldsAGlobalAtItsBoundAndFixesEqualBounds) {
  const Decays f(8);
  Eigen::VectorXd g0(2), lo(2), hi(2);
  g0 << 1.0, 0.0;
  lo << 0.0, -INFINITY;
  hi << 1.2, INFINITY;  // the rate's optimum, 1.7, lies beyond
  const std::vector<Eigen::VectorXd> l0(kBlocks, Eigen::VectorXd::Ones(1));
  const BlockLmResult r = solveBlockLeastSquares(f, g0, l0, lo, hi);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.theta(0), 1.2);
  lo(1) = hi(1) = 0.25;
  const BlockLmResult fixed = solveBlockLeastSquares(f, g0, l0, lo, hi);
  EXPECT_DOUBLE_EQ(fixed.theta(1), 0.25);
  EXPECT_EQ(fixed.free_globals, 1);
  EXPECT_EQ(fixed.covariance_blocks(1, 1), 0.0);
}

}  // namespace
}  // namespace codrive::identify
