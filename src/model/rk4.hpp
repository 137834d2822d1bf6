#pragma once
// The classical fourth-order Runge-Kutta step, the one used wherever the planning model's
// continuous dynamics are integrated finely (the model plant, TRO's re-integration, the
// identification's predictions). x is any vector type with + and scalar * (an Eigen vector,
// or a plain double); the stage formula is written out once so every caller gets the same
// rounding.

namespace codrive::model {

/// One step of h of x' = f(c, x), where c is the stage's place within the step as a fraction of
/// it (0, 1/2, 1/2, 1): inputs that vary over the step are interpolated by c.
template <class V, class F>
V rk4Stages(const F& f, const V& x, double h) {
  const V k1 = f(0.0, x);
  const V k2 = f(0.5, V(x + 0.5 * h * k1));
  const V k3 = f(0.5, V(x + 0.5 * h * k2));
  const V k4 = f(1.0, V(x + h * k3));
  return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// One step of h of the autonomous x' = f(x) (inputs held over the step).
template <class V, class F>
V rk4(const F& f, const V& x, double h) {
  return rk4Stages([&f](double, const V& y) { return V(f(y)); }, x, h);
}

}  // namespace codrive::model
