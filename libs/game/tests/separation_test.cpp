// The exact signed distance of two vehicle rectangles: hand-placed poses the
// paper's product form gets wrong (crossing, identical, offset, touching), and
// random poses against brute force.
#include "gpgstack/game/separation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gpgstack::game {
namespace {

const VehicleShape kCar{2.0, 2.0, 2.0};  // 4 m × 2 m, the paper's cars

Quad car(double x, double y, double psi) { return corners(x, y, psi, kCar); }

TEST(SignedDistance, HandPlacedPoses) {
  // Nose to tail along the lane, 1 m apart.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(5, 0, 0)), 1.0, 1e-12);
  // Side by side in adjacent lanes 3.5 m apart: 1.5 m between the sides.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(0, 3.5, 0)), 1.5, 1e-12);
  // Corner to corner, diagonally: (1, 1) between the nearest corners.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(5, 3, 0)), std::sqrt(2.0), 1e-12);
  // Touching.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(4, 0, 0)), 0.0, 1e-12);
  // Identical poses: the shortest way out is sideways, the width.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(0, 0, 0)), -2.0, 1e-12);
  // 0.5 m lateral offset: 1.5 m of overlap across.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(0, 0.5, 0)), -1.5, 1e-12);
  // Crossing at 90° with the centres together (the product form sees nothing):
  // on either axis the projections are [−2, 2] and [−1, 1], 3 m of overlap.
  EXPECT_NEAR(signed_distance(car(0, 0, 0), car(0, 0, M_PI / 2)), -3.0, 1e-12);
  // Crossing at 0.6 rad, centres together: overlapping, deeply.
  EXPECT_LT(signed_distance(car(0, 0, 0), car(0, 0, 0.6)), -1.0);
  EXPECT_TRUE(overlap(car(0, 0, 0), car(0, 0, 0.6)));
  EXPECT_FALSE(overlap(car(0, 0, 0), car(5, 0, 0)));
}

TEST(SignedDistance, IsSymmetricAndInvariantUnderRigidMotion) {
  const Quad a = car(1, 2, 0.3), b = car(4, 4.5, -0.7);
  const double d = signed_distance(a, b);
  EXPECT_NEAR(signed_distance(b, a), d, 1e-12);
  const double r = 1.1;  // rotate both about the origin and shift
  const auto moved = [&](double x, double y, double psi) {
    return car(std::cos(r) * x - std::sin(r) * y + 7, std::sin(r) * x + std::cos(r) * y - 3,
               psi + r);
  };
  EXPECT_NEAR(signed_distance(moved(1, 2, 0.3), moved(4, 4.5, -0.7)), d, 1e-9);
}

/// Brute force: the smallest distance between sampled boundary points, and
/// whether any sampled point of one lies inside the other.
double sampled_distance(const Quad& a, const Quad& b, int n) {
  double best = 1e300;
  for (int i = 0; i < 4; ++i)
    for (int s = 0; s <= n; ++s) {
      const Point<double> p = a[i] + (a[(i + 1) % 4] - a[i]) * (double(s) / n);
      for (int j = 0; j < 4; ++j)
        for (int t = 0; t <= n; ++t) {
          const Point<double> q = b[j] + (b[(j + 1) % 4] - b[j]) * (double(t) / n);
          best = std::min(best, (p - q).norm());
        }
    }
  return best;
}

bool inside(const Point<double>& p, const Quad& q) {
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const Point<double> e = q[(i + 1) % 4] - q[i], d = p - q[i];
    const double c = e.x() * d.y() - e.y() * d.x();
    const int s = c > 1e-12 ? 1 : (c < -1e-12 ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}

TEST(SignedDistance, RandomPosesAgreeWithBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-6, 6), ang(-M_PI, M_PI);
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Quad a = car(0, 0, ang(rng)), b = car(pos(rng), pos(rng), ang(rng));
    const double d = signed_distance(a, b);
    bool any_inside = false;
    for (const auto& p : a) any_inside = any_inside || inside(p, b);
    for (const auto& p : b) any_inside = any_inside || inside(p, a);
    if (d > 1e-9) {
      ++apart;
      EXPECT_FALSE(any_inside) << trial;
      // Sampled boundaries can only be farther apart than the exact distance.
      const double sampled = sampled_distance(a, b, 100);
      EXPECT_GE(sampled, d - 1e-9) << trial;
      EXPECT_LE(sampled, d + 0.05) << trial;
    } else if (d < -0.05) {
      // Found independently: some sampled boundary point of one lies inside the
      // other (also where no corner does: two crossing cars).
      ++overlapping;
      bool boundary_inside = false;
      for (const auto& [p, q] : {std::pair{&a, &b}, std::pair{&b, &a}})
        for (int i = 0; i < 4 && !boundary_inside; ++i)
          for (int s = 0; s <= 100 && !boundary_inside; ++s)
            boundary_inside = inside((*p)[i] + ((*p)[(i + 1) % 4] - (*p)[i]) * (s / 100.0), *q);
      EXPECT_TRUE(boundary_inside) << trial << ": distance " << d;
    }
  }
  EXPECT_GT(apart, 50);
  EXPECT_GT(overlapping, 50);
}

}  // namespace
}  // namespace gpgstack::game
