#pragma once
// Exact collision avoidance between rectangles in product form (Hermans et al.,
// Sathya et al.): a point q lies outside rectangle T iff
//   g(q; T) = −∏ᵢ max(dᵢ(q) + ε, 0) = 0,
// with dᵢ the signed distances of q to T's four edges (positive inside) and ε a
// slight enlargement. ½g² has a Lipschitz gradient, which is what PANOC needs.
#include "gpgstack/game/geometry.hpp"

#include <array>
#include <cmath>

namespace gpgstack::game {

struct CollisionSettings {
  double epsilon = 1e-4;     ///< enlargement ε of every rectangle [m]
  double nose_scale = 10.0;  ///< weight of the nose-in-rectangle constraints
};

/// Constraints per vehicle pair and time step: 4 corners of A in B, the nose of A
/// in B, 4 corners of B in A, the nose of B in A.
inline constexpr int kCollisionConstraintsPerPair = 10;

template <class T>
T max_zero(const T& x) {
  return x > T(0.0) ? x : T(0.0);
}

/// g(q; T) for the target rectangle at (px, py, ψ) with the given shape.
template <class T>
T point_in_rectangle(const Point<T>& q, const T& px, const T& py, const T& psi,
                     const VehicleShape& shape, double epsilon) {
  using std::cos, std::sin;
  const T c = cos(psi), sn = sin(psi);
  const T dx = q[0] - px, dy = q[1] - py;
  const T s = dx * c + dy * sn;   // along the heading
  const T t = -dx * sn + dy * c;  // to the left
  const T e(epsilon), hw(0.5 * shape.width);
  return -(max_zero(T(shape.lf) - s + e) * max_zero(hw + t + e) * max_zero(T(shape.lr) + s + e) *
           max_zero(hw - t + e));
}

/// Radius of the circle around the centre of mass that contains the rectangle.
inline double circumradius(const VehicleShape& s) {
  const double l = s.lf > s.lr ? s.lf : s.lr;
  return std::sqrt(l * l + 0.25 * s.width * s.width);
}

/// True when the two rectangles are certainly apart: their circumscribed circles
/// (enlarged by ε) do not meet, so every constraint of the pair and its gradient is
/// exactly zero. A cheap test that spares the 10 products for most pairs.
inline bool certainly_apart(double ax, double ay, const VehicleShape& sa, double bx, double by,
                            const VehicleShape& sb, const CollisionSettings& settings) {
  const double reach = circumradius(sa) + circumradius(sb) + 2 * settings.epsilon;
  const double dx = ax - bx, dy = ay - by;
  return dx * dx + dy * dy > reach * reach;
}

/// The 10 constraints of the pair (A, B) in the order above; a and b are (px, py, ψ).
template <class T>
std::array<T, kCollisionConstraintsPerPair> pair_collision_constraints(
    const T* a, const VehicleShape& shape_a, const T* b, const VehicleShape& shape_b,
    const CollisionSettings& settings) {
  std::array<T, kCollisionConstraintsPerPair> out;
  const auto ca = corners(a[0], a[1], a[2], shape_a);
  const auto cb = corners(b[0], b[1], b[2], shape_b);
  const double e = settings.epsilon;
  const T scale(settings.nose_scale);
  for (int i = 0; i < 4; ++i) out[i] = point_in_rectangle(ca[i], b[0], b[1], b[2], shape_b, e);
  out[4] = scale * point_in_rectangle(nose(a[0], a[1], a[2], shape_a), b[0], b[1], b[2], shape_b, e);
  for (int i = 0; i < 4; ++i) out[5 + i] = point_in_rectangle(cb[i], a[0], a[1], a[2], shape_a, e);
  out[9] = scale * point_in_rectangle(nose(b[0], b[1], b[2], shape_b), a[0], a[1], a[2], shape_a, e);
  return out;
}

}  // namespace gpgstack::game
