#pragma once
// Second-order forward-mode automatic differentiation: a scalar carrying its value, gradient and
// Hessian with respect to N inputs. Every elementary operation applies the second-order chain
// rule, so the templated model code yields exact Hessians in one pass.
//
// Why not Eigen's AutoDiffScalar nested twice: each nested operation builds N inner
// AutoDiffScalar temporaries, and a stage Hessian came out about four times slower than with
// this flat value / gradient / packed-triangle layout, which the compiler unrolls and vectorises
// (bench_model_hessian).
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace codrive::model {

template <int N>
struct Jet2 {
  static constexpr int kPacked = N * (N + 1) / 2;  ///< Hessian entries (i <= j), row-major

  double v = 0.0;
  std::array<double, N> g{};        ///< gradient
  std::array<double, kPacked> h{};  ///< Hessian, upper triangle packed row by row

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants enter expressions implicitly

  /// The i-th independent variable at `value`.
  static Jet2 variable(double value, int i) {
    Jet2 x(value);
    x.g[i] = 1.0;
    return x;
  }

  Jet2& operator+=(const Jet2& b) { return *this = *this + b; }
  Jet2& operator-=(const Jet2& b) { return *this = *this - b; }
  Jet2& operator*=(const Jet2& b) { return *this = *this * b; }
  Jet2& operator/=(const Jet2& b) { return *this = *this / b; }
};

namespace jet_detail {

/// f(a) with f' = d1, f'' = d2 at a.v.
template <int N>
[[gnu::always_inline]] inline Jet2<N> chain(const Jet2<N>& a, double value, double d1, double d2) {
  Jet2<N> out(value);
  for (int i = 0; i < N; ++i) out.g[i] = d1 * a.g[i];
  for (int i = 0, k = 0; i < N; ++i) {
    const double gi = d2 * a.g[i];
    for (int j = i; j < N; ++j, ++k) out.h[k] = d1 * a.h[k] + gi * a.g[j];
  }
  return out;
}

/// f(a, b) with first partials fa, fb and second partials faa, fab, fbb at (a.v, b.v).
template <int N>
[[gnu::always_inline]] inline Jet2<N> chain(const Jet2<N>& a, const Jet2<N>& b, double value, double fa, double fb,
                                             double faa, double fab, double fbb) {
  Jet2<N> out(value);
  for (int i = 0; i < N; ++i) out.g[i] = fa * a.g[i] + fb * b.g[i];
  for (int i = 0, k = 0; i < N; ++i) {
    // row i of faa ga ga^T + fab (ga gb^T + gb ga^T) + fbb gb gb^T = pa ga^T + pb gb^T
    const double pa = faa * a.g[i] + fab * b.g[i], pb = fab * a.g[i] + fbb * b.g[i];
    for (int j = i; j < N; ++j, ++k) out.h[k] = fa * a.h[k] + fb * b.h[k] + pa * a.g[j] + pb * b.g[j];
  }
  return out;
}

}  // namespace jet_detail

template <int N>
Jet2<N> operator+(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> out(a.v + b.v);
  for (int i = 0; i < N; ++i) out.g[i] = a.g[i] + b.g[i];
  for (int k = 0; k < Jet2<N>::kPacked; ++k) out.h[k] = a.h[k] + b.h[k];
  return out;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> out(a.v - b.v);
  for (int i = 0; i < N; ++i) out.g[i] = a.g[i] - b.g[i];
  for (int k = 0; k < Jet2<N>::kPacked; ++k) out.h[k] = a.h[k] - b.h[k];
  return out;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a) {
  Jet2<N> out(-a.v);
  for (int i = 0; i < N; ++i) out.g[i] = -a.g[i];
  for (int k = 0; k < Jet2<N>::kPacked; ++k) out.h[k] = -a.h[k];
  return out;
}
template <int N>
Jet2<N> operator+(const Jet2<N>& a) {
  return a;
}
// The jet-jet products, quotients and chain rules are forced inline: GCC kept them out of line,
// each call passing its 21-double (N = 5) result through memory; inline, MPC-Curv's tick takes
// 1.2 % fewer instructions.
template <int N>
[[gnu::always_inline]] inline Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> out(a.v * b.v);
  for (int i = 0; i < N; ++i) out.g[i] = a.v * b.g[i] + b.v * a.g[i];
  for (int i = 0, k = 0; i < N; ++i) {
    const double ai = a.g[i], bi = b.g[i];
    for (int j = i; j < N; ++j, ++k) out.h[k] = a.v * b.h[k] + b.v * a.h[k] + ai * b.g[j] + bi * a.g[j];
  }
  return out;
}
/// q = a / b from a = q b in one pass: q' = (a' - q b') / b, q'' = (a'' - q b'' - q' b'^T - b' q'^T) / b
/// (a product with the reciprocal's jet would take two).
template <int N>
[[gnu::always_inline]] inline Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  const double inv = 1.0 / b.v, q = a.v * inv;
  Jet2<N> out(q);
  for (int i = 0; i < N; ++i) out.g[i] = (a.g[i] - q * b.g[i]) * inv;
  for (int i = 0, k = 0; i < N; ++i) {
    const double qi = out.g[i], bi = b.g[i];
    for (int j = i; j < N; ++j, ++k) out.h[k] = (a.h[k] - q * b.h[k] - qi * b.g[j] - bi * out.g[j]) * inv;
  }
  return out;
}

// Mixed with constants: no products of derivative arrays.
template <int N>
Jet2<N> operator+(const Jet2<N>& a, double c) {
  Jet2<N> out = a;
  out.v += c;
  return out;
}
template <int N>
Jet2<N> operator+(double c, const Jet2<N>& a) {
  return a + c;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, double c) {
  return a + (-c);
}
template <int N>
Jet2<N> operator-(double c, const Jet2<N>& a) {
  return -a + c;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, double c) {
  Jet2<N> out(a.v * c);
  for (int i = 0; i < N; ++i) out.g[i] = c * a.g[i];
  for (int k = 0; k < Jet2<N>::kPacked; ++k) out.h[k] = c * a.h[k];
  return out;
}
template <int N>
Jet2<N> operator*(double c, const Jet2<N>& a) {
  return a * c;
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, double c) {
  return a * (1.0 / c);
}
template <int N>
Jet2<N> operator/(double c, const Jet2<N>& a) {
  const double inv = 1.0 / a.v;
  return jet_detail::chain(a, c * inv, -c * inv * inv, 2.0 * c * inv * inv * inv);
}

// Comparisons act on the value (branches of the model, e.g. its low-speed blend).
#define CODRIVE_JET2_COMPARISON(op)                                                   \
  template <int N>                                                                    \
  bool operator op(const Jet2<N>& a, const Jet2<N>& b) { return a.v op b.v; }         \
  template <int N>                                                                    \
  bool operator op(const Jet2<N>& a, double b) { return a.v op b; }                   \
  template <int N>                                                                    \
  bool operator op(double a, const Jet2<N>& b) { return a op b.v; }
CODRIVE_JET2_COMPARISON(<)
CODRIVE_JET2_COMPARISON(<=)
CODRIVE_JET2_COMPARISON(>)
CODRIVE_JET2_COMPARISON(>=)
CODRIVE_JET2_COMPARISON(==)
CODRIVE_JET2_COMPARISON(!=)
#undef CODRIVE_JET2_COMPARISON

// Elementary functions, found by argument-dependent lookup next to `using std::sin;`.
template <int N>
Jet2<N> sin(const Jet2<N>& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return jet_detail::chain(a, s, c, -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return jet_detail::chain(a, c, -s, -c);
}
template <int N>
Jet2<N> tan(const Jet2<N>& a) {
  const double t = std::tan(a.v), d1 = 1.0 + t * t;
  return jet_detail::chain(a, t, d1, 2.0 * t * d1);
}
template <int N>
Jet2<N> atan(const Jet2<N>& a) {
  const double d1 = 1.0 / (1.0 + a.v * a.v);
  return jet_detail::chain(a, std::atan(a.v), d1, -2.0 * a.v * d1 * d1);
}
template <int N>
Jet2<N> atan2(const Jet2<N>& y, const Jet2<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v, inv = 1.0 / r2, inv2 = inv * inv;
  return jet_detail::chain(y, x, std::atan2(y.v, x.v), x.v * inv, -y.v * inv, -2.0 * x.v * y.v * inv2,
                           (y.v * y.v - x.v * x.v) * inv2, 2.0 * x.v * y.v * inv2);
}
template <int N>
Jet2<N> sqrt(const Jet2<N>& a) {
  const double s = std::sqrt(a.v);
  return jet_detail::chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}

/// Value, gradient and Hessian (full, symmetric) of a second-order jet.
template <int N>
void unpack(const Jet2<N>& a, double& value, Eigen::Matrix<double, N, 1>& grad, Eigen::Matrix<double, N, N>& hess) {
  value = a.v;
  for (int i = 0; i < N; ++i) grad(i) = a.g[i];
  for (int i = 0, k = 0; i < N; ++i)
    for (int j = i; j < N; ++j, ++k) hess(i, j) = hess(j, i) = a.h[k];
}

}  // namespace codrive::model

namespace Eigen {

template <int N>
struct NumTraits<codrive::model::Jet2<N>> : NumTraits<double> {
  using Real = codrive::model::Jet2<N>;
  using NonInteger = codrive::model::Jet2<N>;
  using Nested = codrive::model::Jet2<N>;
  using Literal = codrive::model::Jet2<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + codrive::model::Jet2<N>::kPacked,
    AddCost = 1 + N + codrive::model::Jet2<N>::kPacked,
    MulCost = 4 * (1 + N + codrive::model::Jet2<N>::kPacked),
  };
};

// Matrices of jets times (or divided by) plain scalars, as in x + 0.5 h k1.
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<codrive::model::Jet2<N>, double, BinaryOp> {
  using ReturnType = codrive::model::Jet2<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, codrive::model::Jet2<N>, BinaryOp> {
  using ReturnType = codrive::model::Jet2<N>;
};

}  // namespace Eigen
