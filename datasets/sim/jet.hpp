#pragma once
// Second-order forward-mode automatic differentiation: a value with its first and second time
// derivatives. The foot pose is written once over Jet, so velocity, acceleration and angular
// rate are exact derivatives of the same smooth functions (docs/methods/simulator.md s3: derived exactly).
#include <cmath>

namespace pdr::datasets::sim {

struct Jet {
  double v = 0.0;   ///< value
  double d1 = 0.0;  ///< d/dt
  double d2 = 0.0;  ///< d^2/dt^2
  constexpr Jet() = default;
  constexpr Jet(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  constexpr Jet(double value, double first, double second) : v(value), d1(first), d2(second) {}
};

inline Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2}; }
inline Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2}; }
inline Jet operator-(Jet a) { return {-a.v, -a.d1, -a.d2}; }
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * a.d1 * b.d1 + a.v * b.d2};
}
inline Jet operator*(double s, Jet a) { return {s * a.v, s * a.d1, s * a.d2}; }
inline Jet& operator+=(Jet& a, Jet b) { return a = a + b; }

/// f(a) from f, f' and f'' at a.v (chain rule to second order).
inline Jet chain(Jet a, double f, double df, double d2f) { return {f, df * a.d1, d2f * a.d1 * a.d1 + df * a.d2}; }
inline Jet sin(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return chain(a, s, c, -s);
}
inline Jet cos(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return chain(a, c, -s, -c);
}
inline Jet exp(Jet a) {
  const double e = std::exp(a.v);
  return chain(a, e, e, e);
}

}  // namespace pdr::datasets::sim
