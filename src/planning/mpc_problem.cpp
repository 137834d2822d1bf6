#include "planning/mpc_problem.hpp"

#include <limits>

#include "planning/tro.hpp"

namespace codrive::planning {

using model::kNg;
using model::kNu;
using model::kNx;
using model::kNz;
namespace X = model::X;
namespace U = model::U;

namespace {
constexpr double kCostScale = 0.1;  // per-stage cost of order one, as in TRO

/// The physical state and input of scaled stage variables z = [x / sx; u / su] (the state from
/// z's first kNx entries, so a scaled state alone will do), on z's scalar.
template <class V>
model::StateT<typename V::Scalar> physicalState(const V& z) {
  model::StateT<typename V::Scalar> x;
  for (int i = 0; i < kNx; ++i) x(i) = z(i) * stateScale()(i);
  return x;
}
template <class V>
model::InputT<typename V::Scalar> physicalInput(const V& z) {
  model::InputT<typename V::Scalar> u;
  for (int i = 0; i < kNu; ++i) u(i) = z(kNx + i) * inputScale()(i);
  return u;
}
}  // namespace

MpcProblem::MpcProblem(const model::VehicleParams& vehicle, const MpcSettings& settings)
    : p_(vehicle),
      settings_(settings),
      dt_(settings.stageTime_s()),
      bounds_(model::boxBounds(vehicle, -1.0, std::min(settings.vmax_mps, 90.0))),
      path_(settings.horizon),
      substeps_(settings.horizon, settings.rk2_substeps) {
  // Without torque vectoring M_tv is pinned to a hair's width around zero: an interior-point QP
  // cannot represent a variable whose two bounds coincide (no interior).
  if (!settings_.torque_vectoring) bounds_.u_lo(U::kMtv) = -1e-3, bounds_.u_hi(U::kMtv) = 1e-3;
  // n is bounded by the track rows, v_y and r by the grip rows: their generous validity box is
  // never reached and each side would cost the QP a slack and a multiplier at every stage.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i : {int(X::kN), int(X::kVy), int(X::kR)}) bounds_.x_lo(i) = -kInf, bounds_.x_hi(i) = kInf;
}

model::State MpcProblem::scaleState(const model::State& x) { return x.cwiseQuotient(stateScale()); }
Eigen::Matrix<double, kNz, 1> MpcProblem::scaleStage(const model::State& x, const model::Input& u) {
  Eigen::Matrix<double, kNz, 1> z;
  z.head<kNx>() = x.cwiseQuotient(stateScale());
  z.tail<kNu>() = u.cwiseQuotient(inputScale());
  return z;
}
model::State MpcProblem::stateOf(const Eigen::VectorXd& z) { return z.head<kNx>().cwiseProduct(stateScale()); }
model::Input MpcProblem::inputOf(const Eigen::VectorXd& z) { return z.segment<kNu>(kNx).cwiseProduct(inputScale()); }

template <class T>
Eigen::Matrix<T, kNx + kNg, 1> MpcProblem::stageFunctions(int k, const Eigen::Matrix<T, kNz, 1>& z) const {
  const model::StateT<T> x = physicalState(z);
  const model::InputT<T> u = physicalInput(z);
  const model::PathPoint& pp = path_[k];
  // explicit midpoint rule (RK2), in sub-steps: a stage (37.5 ms) is close to the lateral
  // dynamics' time constant at low speed, beyond one RK2 step's stability region
  const int m = substeps_[k];
  const double h = dt_ / m;
  model::StateT<T> xs = x;
  for (int j = 0; j < m; ++j) {
    const model::StateT<T> k1 = model::timeDerivative(p_, xs, u, pp.kappa_radpm, settings_.low_speed);
    model::StateT<T> xm;
    for (int i = 0; i < kNx; ++i) xm(i) = xs(i) + (0.5 * h) * k1(i);
    const model::StateT<T> k2 = model::timeDerivative(p_, xm, u, pp.kappa_radpm, settings_.low_speed);
    for (int i = 0; i < kNx; ++i) xs(i) = xs(i) + h * k2(i);
  }
  Eigen::Matrix<T, kNx + kNg, 1> out;
  for (int i = 0; i < kNx; ++i) out(i) = xs(i) / stateScale()(i);
  out.template tail<kNg>() = model::pathConstraints(p_, x, pp);
  return out;
}

template <class T>
T MpcProblem::stageCost(int k, const Eigen::Matrix<T, kNz, 1>& z) const {
  const model::StateT<T> x = physicalState(z);
  const model::InputT<T> u = physicalInput(z);
  return kCostScale * model::stageCost(p_, settings_.weights, x, u, path_[k].kappa_radpm, path_[k].n_ref_m);
}

void MpcProblem::stageBounds(int k, Eigen::Ref<Eigen::VectorXd> z_lo, Eigen::Ref<Eigen::VectorXd> z_hi,
                             Eigen::Ref<Eigen::VectorXd> g_lo, Eigen::Ref<Eigen::VectorXd> g_hi) const {
  if (k == 0) {
    z_lo.head<kNx>() = z_hi.head<kNx>() = x0_.cwiseQuotient(stateScale());
  } else {
    z_lo.head<kNx>() = bounds_.x_lo.cwiseQuotient(stateScale());
    z_hi.head<kNx>() = bounds_.x_hi.cwiseQuotient(stateScale());
  }
  z_lo.tail<kNu>() = bounds_.u_lo.cwiseQuotient(inputScale());
  z_hi.tail<kNu>() = bounds_.u_hi.cwiseQuotient(inputScale());
  g_lo.setConstant(-1e20);
  g_hi.setZero();
  const int track_stages = settings_.relax_track_stages, grip_stages = settings_.relax_stages;
  // Only at speed: below the dynamic model's range the slip angles of a rolling start say nothing.
  if (k < std::max(track_stages, grip_stages) && x0_(X::kVx) >= settings_.low_speed.v_dynamic_mps) {
    auto fade = [k](int stages) { return stages > 0 ? std::max(0.0, 1.0 - static_cast<double>(k) / stages) : 0.0; };
    const double f_track = fade(track_stages), f_grip = fade(grip_stages);
    for (int i = 0; i < model::kNg; ++i) g_hi(i) = initial_excess_(i) * (i <= model::G::kRightMinus ? f_track : f_grip);
  }
}

void MpcProblem::updateInitialExcess() {
  if (settings_.relax_stages == 0 && settings_.relax_track_stages == 0) return;  // off: no work per tick
  initial_excess_ = model::pathConstraints(p_, x0_, path_[0]).cwiseMax(0.0);
}

void MpcProblem::terminalBounds(Eigen::Ref<Eigen::VectorXd> x_lo, Eigen::Ref<Eigen::VectorXd> x_hi) const {
  x_lo = bounds_.x_lo.cwiseQuotient(stateScale());
  x_hi = bounds_.x_hi.cwiseQuotient(stateScale());
  x_hi(X::kVx) = std::min(x_hi(X::kVx), v_terminal_ / stateScale()(X::kVx));
  const double band = settings_.terminal_n_band_m;
  x_lo(X::kN) = std::max(-terminal_right_ + p_.corner_width_m, terminal_n_ref_ - band) / stateScale()(X::kN);
  x_hi(X::kN) = std::min(terminal_left_ - p_.corner_width_m, terminal_n_ref_ + band) / stateScale()(X::kN);
}

void MpcProblem::initialGuess(int k, Eigen::Ref<Eigen::VectorXd> z) const {
  if (guess_) {
    z = (*guess_)[k];
  } else {
    z = scaleStage(x0_, model::Input::Zero());
  }
  if (k == 0) z.head<kNx>() = scaleState(x0_);
}
void MpcProblem::initialTerminalGuess(Eigen::Ref<Eigen::VectorXd> x) const {
  if (guess_terminal_) x = *guess_terminal_;
  else x = scaleState(x0_);
}

void MpcProblem::evalStageCurvature(int k, const Eigen::VectorXd& zv, const Eigen::VectorXd& lam_g,
                                    Eigen::Ref<Eigen::MatrixXd> hess) const {
  // The path constraints depend on the state only and the cost's input terms are the separable
  // u^T R u: the state block comes from three jets, each in the states its part depends on
  // (the cost in n, mu, v_x, v_y, delta; the track rows in n, mu; the grip rows, where the tyre
  // model makes most of the work, in v_x, v_y, r, F_M, delta), and a part whose multipliers are
  // all zero is skipped. The input block is 2 R (scaled).
  namespace G = model::G;
  const Eigen::Matrix<double, kNx, 1> zx = zv.head<kNx>();
  const auto weighted = [&lam_g](const auto& g, int begin, int end) {
    using T = typename std::decay_t<decltype(g)>::Scalar;
    T sum(0.0);
    for (int i = begin; i < end; ++i)
      if (lam_g(i) != 0.0) sum += lam_g(i) * g(i);
    return sum;
  };
  const auto any = [&lam_g](int begin, int end) { return (lam_g.segment(begin, end - begin).array() != 0.0).any(); };

  Eigen::Matrix<double, kNx, kNx> hx = Eigen::Matrix<double, kNx, kNx>::Zero();
  model::addHessianInVariables<5>(
      [&](const auto& zz) {
        using T = typename std::decay_t<decltype(zz)>::Scalar;
        Eigen::Matrix<T, kNz, 1> z;
        z.template head<kNx>() = zz;
        for (int i = kNx; i < kNz; ++i) z(i) = T(0.0);
        return stageCost(k, z);
      },
      zx, {X::kN, X::kMu, X::kVx, X::kVy, X::kDelta}, hx);
  if (any(G::kLeftPlus, G::kRightMinus + 1))
    model::addHessianInVariables<2>(
        [&](const auto& zz) {
          using T = typename std::decay_t<decltype(zz)>::Scalar;
          Eigen::Matrix<T, 4, 1> g;
          model::trackConstraints(p_, physicalState(zz), path_[k], g.data());
          return weighted(g, 0, 4);
        },
        zx, {X::kN, X::kMu}, hx);
  if (any(G::kEllipseFront, kNg))
    model::addHessianInVariables<5>(
        [&](const auto& zz) { return weighted(model::pathConstraints(p_, physicalState(zz), path_[k]), G::kEllipseFront, kNg); },
        zx, {X::kVx, X::kVy, X::kR, X::kFm, X::kDelta}, hx);
  hess.setZero();
  hess.topLeftCorner<kNx, kNx>() = hx;
  const model::CostWeights& w = settings_.weights;
  const double r[kNu] = {w.r_dfm, w.r_ddelta, w.r_mtv};
  for (int i = 0; i < kNu; ++i) hess(kNx + i, kNx + i) = 2.0 * kCostScale * r[i] * inputScale()(i) * inputScale()(i);
}

void MpcProblem::softPenalty(int k, Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const {
  namespace G = model::G;
  for (int i = G::kLeftPlus; i <= G::kRightMinus; ++i) lin(i) = settings_.soft_track_lin, quad(i) = settings_.soft_track_quad;
  for (int i = G::kEllipseFront; i < G::kSize; ++i)
    lin(i) = settings_.soft_ellipse_lin, quad(i) = settings_.soft_ellipse_quad;
}

void MpcProblem::terminalSoftPenalty(Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const {
  lin.setZero();
  quad.setZero();
  lin(X::kVx) = settings_.soft_terminal_lin;
  quad(X::kVx) = settings_.soft_terminal_quad;
  lin(X::kN) = settings_.soft_track_lin;
  quad(X::kN) = settings_.soft_track_quad;
}

template class AdStageNlp<MpcProblem>;

}  // namespace codrive::planning
