#pragma once
// Vehicle rectangles: corners and nose in the world frame, from (px, py, ψ).
#include <Eigen/Core>

#include <array>
#include <cmath>

namespace gpgstack::game {

/// A vehicle as a rectangle around its centre of mass: lf ahead, lr behind, width
/// across. (For the paper's cars lr = lf = 2, width = 2: a 4 × 2 rectangle.)
struct VehicleShape {
  double lr = 2.0;
  double lf = 2.0;
  double width = 2.0;
};

template <class T>
using Point = Eigen::Matrix<T, 2, 1>;

/// Corners in the order front-left, front-right, rear-right, rear-left, for the
/// heading given by its cosine c and sine sn.
template <class T>
std::array<Point<T>, 4> corners_from_heading(const T& px, const T& py, const T& c, const T& sn,
                                             const VehicleShape& s) {
  const T hw(0.5 * s.width), lf(s.lf), lr(s.lr);
  // e = (c, sn) heading, n = (−sn, c) left normal.
  return {Point<T>(px + lf * c - hw * sn, py + lf * sn + hw * c),
          Point<T>(px + lf * c + hw * sn, py + lf * sn - hw * c),
          Point<T>(px - lr * c + hw * sn, py - lr * sn - hw * c),
          Point<T>(px - lr * c - hw * sn, py - lr * sn + hw * c)};
}

/// Corners in the order front-left, front-right, rear-right, rear-left.
template <class T>
std::array<Point<T>, 4> corners(const T& px, const T& py, const T& psi, const VehicleShape& s) {
  using std::cos, std::sin;
  return corners_from_heading(px, py, T(cos(psi)), T(sin(psi)), s);
}

/// The middle of the front edge.
template <class T>
Point<T> nose(const T& px, const T& py, const T& psi, const VehicleShape& s) {
  using std::cos, std::sin;
  return Point<T>(px + T(s.lf) * cos(psi), py + T(s.lf) * sin(psi));
}

}  // namespace gpgstack::game
