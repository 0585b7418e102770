#pragma once
// Forward-mode automatic differentiation: a value and N partial derivatives.
// The game model's small local functions (one RK4 step, one collision pair, one
// cost term) are written once as templates on their scalar type and evaluated
// with Jet to get exact local Jacobians; the horizon-long gradient is then one
// adjoint sweep over those Jacobians. Jet<T, N> nests (T may itself be a Jet).
#include <Eigen/Core>

#include <array>
#include <cmath>

namespace gpgstack::game {

template <class T, int N>
struct Jet {
  T a{};                 ///< value
  std::array<T, N> v{};  ///< ∂/∂ of the N seeded variables

  Jet() = default;
  Jet(T value) : a(value) {}  // NOLINT: constants convert implicitly
  Jet(T value, int seed) : a(value) { v[seed] = T(1); }

  Jet& operator+=(const Jet& o) {
    a += o.a;
    for (int i = 0; i < N; ++i) v[i] += o.v[i];
    return *this;
  }
  Jet& operator-=(const Jet& o) {
    a -= o.a;
    for (int i = 0; i < N; ++i) v[i] -= o.v[i];
    return *this;
  }
  Jet& operator*=(const Jet& o) { return *this = *this * o; }
  Jet& operator/=(const Jet& o) { return *this = *this / o; }

  friend Jet operator+(Jet x, const Jet& y) { return x += y; }
  friend Jet operator-(Jet x, const Jet& y) { return x -= y; }
  friend Jet operator-(Jet x) {
    x.a = -x.a;
    for (int i = 0; i < N; ++i) x.v[i] = -x.v[i];
    return x;
  }
  friend Jet operator*(const Jet& x, const Jet& y) {
    Jet r(x.a * y.a);
    for (int i = 0; i < N; ++i) r.v[i] = x.v[i] * y.a + x.a * y.v[i];
    return r;
  }
  friend Jet operator/(const Jet& x, const Jet& y) {
    const T inv = T(1) / y.a;
    Jet r(x.a * inv);
    for (int i = 0; i < N; ++i) r.v[i] = (x.v[i] - r.a * y.v[i]) * inv;
    return r;
  }
  friend bool operator<(const Jet& x, const Jet& y) { return x.a < y.a; }
  friend bool operator>(const Jet& x, const Jet& y) { return x.a > y.a; }
  friend bool operator<=(const Jet& x, const Jet& y) { return x.a <= y.a; }
  friend bool operator>=(const Jet& x, const Jet& y) { return x.a >= y.a; }
};

// Chain rule for f(x): value f(a), derivative f'(a)·v.
template <class T, int N>
Jet<T, N> chain(const Jet<T, N>& x, const T& f, const T& df) {
  Jet<T, N> r(f);
  for (int i = 0; i < N; ++i) r.v[i] = df * x.v[i];
  return r;
}

template <class T, int N>
Jet<T, N> sin(const Jet<T, N>& x) {
  using std::cos, std::sin;
  return chain(x, sin(x.a), cos(x.a));
}
template <class T, int N>
Jet<T, N> cos(const Jet<T, N>& x) {
  using std::cos, std::sin;
  return chain(x, cos(x.a), T(-sin(x.a)));
}
template <class T, int N>
Jet<T, N> tan(const Jet<T, N>& x) {
  using std::tan;
  const T t = tan(x.a);
  return chain(x, t, T(T(1) + t * t));
}
template <class T, int N>
Jet<T, N> atan(const Jet<T, N>& x) {
  using std::atan;
  return chain(x, atan(x.a), T(T(1) / (T(1) + x.a * x.a)));
}
template <class T, int N>
Jet<T, N> exp(const Jet<T, N>& x) {
  using std::exp;
  const T e = exp(x.a);
  return chain(x, e, e);
}
template <class T, int N>
Jet<T, N> sqrt(const Jet<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.a);
  return chain(x, s, T(T(0.5) / s));
}

/// The value part, through any nesting.
inline double value_of(double x) { return x; }
template <class T, int N>
double value_of(const Jet<T, N>& x) {
  return value_of(x.a);
}

/// Whether every part (value and derivatives, through any nesting) is zero: a
/// weight whose value is zero may still carry a derivative (a seeded multiplier).
inline bool is_zero(double x) { return x == 0; }
template <class T, int N>
bool is_zero(const Jet<T, N>& x) {
  if (!is_zero(x.a)) return false;
  for (int i = 0; i < N; ++i)
    if (!is_zero(x.v[i])) return false;
  return true;
}

}  // namespace gpgstack::game

// Lets Eigen hold Jets in fixed-size matrices (states of 4, small Jacobians).
template <class T, int N>
struct Eigen::NumTraits<gpgstack::game::Jet<T, N>> : Eigen::NumTraits<double> {
  using Real = gpgstack::game::Jet<T, N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 1 + 3 * N,
  };
};
