#pragma once
// Forward-mode automatic differentiation for the independent derivation of the dynamics:
// Dual<T> carries a value and one directional derivative; nesting Dual<Dual<double>> gives
// mixed second derivatives exactly.

#include <cmath>

namespace armcap::test {

template <typename T>
struct Dual {
  T v{};  // value
  T d{};  // derivative
  Dual() = default;
  Dual(double x) : v(x), d(0.0) {}  // NOLINT: constants promote implicitly
  Dual(T value, T derivative) : v(value), d(derivative) {}
};

template <typename T>
Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) {
  return {a.v + b.v, a.d + b.d};
}
template <typename T>
Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) {
  return {a.v - b.v, a.d - b.d};
}
template <typename T>
Dual<T> operator-(const Dual<T>& a) {
  return {-a.v, -a.d};
}
template <typename T>
Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
template <typename T>
Dual<T> operator*(double s, const Dual<T>& a) {
  return {s * a.v, s * a.d};
}
template <typename T>
Dual<T>& operator+=(Dual<T>& a, const Dual<T>& b) {
  return a = a + b;
}

inline double sin_of(double x) {
  return std::sin(x);
}
inline double cos_of(double x) {
  return std::cos(x);
}
template <typename T>
Dual<T> sin_of(const Dual<T>& a) {
  return {sin_of(a.v), cos_of(a.v) * a.d};
}
template <typename T>
Dual<T> cos_of(const Dual<T>& a) {
  return {cos_of(a.v), -1.0 * (sin_of(a.v) * a.d)};
}

}  // namespace armcap::test
