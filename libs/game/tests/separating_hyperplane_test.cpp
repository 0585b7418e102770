// The exact collision model (separating_hyperplane.hpp): for hand-placed and
// random poses, the least violation any separator can reach is max(0, D − sd/2)
// with sd the exact signed distance (separation.hpp), so the model reports
// crossing, identical, offset and touching poses as violations of the right
// depth; its closed-form gradient matches central differences; and the start
// separator from best_separating_axis satisfies the constraints wherever the
// rectangles are 2D apart. The bound between samples (between_samples.hpp) is
// checked on simulated steps.
#include "gpgstack/game/separating_hyperplane.hpp"
#include "gpgstack/game/between_samples.hpp"
#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/separation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace gpgstack::game {
namespace {

const VehicleShape kCar{2.0, 2.0, 2.0};  // 4 m × 2 m, the paper's cars
using Pose = std::array<double, 3>;      // px, py, ψ

// The reference point m: any constant (here the midpoint) gives the same verdicts.
std::array<double, 2> midpoint(const Pose& a, const Pose& b) {
  return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
}

double max_violation(const Pose& a, const Pose& b, double phi, double s, double d) {
  const double sep[2] = {phi, s};
  const auto m = midpoint(a, b);
  const auto h = separator_constraints<double>(a.data(), std::cos(a[2]), std::sin(a[2]), kCar,
                                               b.data(), std::cos(b[2]), std::sin(b[2]), kCar,
                                               separator_normal<double>(sep), sep, m.data(), d, d);
  return *std::max_element(h.begin(), h.end());
}

// The least max_j h_j over the separator: for each φ the offset s that balances
// the two sides (from the projections of the corners), then the best φ on a fine
// grid, refined by golden sections around the best grid point.
double least_violation(const Pose& a, const Pose& b, double d) {
  const Quad qa = corners(a[0], a[1], a[2], kCar), qb = corners(b[0], b[1], b[2], kCar);
  const Point<double> m(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
  const auto at = [&](double phi) {
    const Point<double> n(std::cos(phi), std::sin(phi));
    double a_hi = -1e300, b_lo = 1e300;
    for (const auto& v : qa) a_hi = std::max(a_hi, n.dot(v - m));
    for (const auto& w : qb) b_lo = std::min(b_lo, n.dot(w - m));
    return max_violation(a, b, phi, 0.5 * (a_hi + b_lo), d);
  };
  const int grid = 3600;
  double best_phi = 0, best = 1e300;
  for (int i = 0; i < grid; ++i) {
    const double phi = -M_PI + 2 * M_PI * i / grid;
    if (const double v = at(phi); v < best) best = v, best_phi = phi;
  }
  double lo = best_phi - 2 * M_PI / grid, hi = best_phi + 2 * M_PI / grid;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 80; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (at(x1) < at(x2)) {
      hi = x2;
    } else {
      lo = x1;
    }
  }
  return std::min(best, at(0.5 * (lo + hi)));
}

double sd(const Pose& a, const Pose& b) {
  return signed_distance(corners(a[0], a[1], a[2], kCar), corners(b[0], b[1], b[2], kCar));
}

TEST(SeparatingHyperplane, HandPlacedPosesAreViolationsOfTheirDepth) {
  const double d = 0.16;  // half of a 0.32 m margin
  const Pose origin{0, 0, 0};
  struct Case {
    const char* what;
    Pose b;
    double signed_distance;  // by hand
  };
  const Case cases[] = {
      {"identical", {0, 0, 0}, -2.0},
      {"0.5 m lateral offset", {0, 0.5, 0}, -1.5},
      {"crossing at 90°, centres together", {0, 0, M_PI / 2}, -3.0},
      {"touching bumper to bumper", {4, 0, 0}, 0.0},
      {"1 m apart in line", {5, 0, 0}, 1.0},
      {"side by side, 1.5 m apart", {0, 3.5, 0}, 1.5},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_NEAR(sd(origin, c.b), c.signed_distance, 1e-12);
    EXPECT_NEAR(least_violation(origin, c.b, d), std::max(0.0, d - c.signed_distance / 2), 1e-6);
  }
  // Crossing at 0.6 rad (the product form reports max|g| = 0 here).
  const Pose crossing{0, 0, 0.6};
  EXPECT_GT(least_violation(origin, crossing, d), d + 0.5);
  EXPECT_NEAR(least_violation(origin, crossing, d), d - sd(origin, crossing) / 2, 1e-6);
}

TEST(SeparatingHyperplane, ProductFormIsBlindWhereTheExactModelIsNot) {
  // The paper's model on the hand-placed poses, for the record: zero on the
  // crossings, below the solver's δ = 1e-2 (feasible to it) on identical and
  // offset poses, zero when touching; the exact model sees each with its depth.
  const CollisionSettings paper;
  const auto largest = [&](const Pose& b) {
    const double a[3] = {0, 0, 0};
    double out = 0;
    for (double v : pair_collision_constraints<double>(a, kCar, b.data(), kCar, paper))
      out = std::max(out, std::abs(v));
    return out;
  };
  EXPECT_EQ(largest({0, 0, 0.6}), 0.0);
  EXPECT_EQ(largest({0, 0, M_PI / 2}), 0.0);
  EXPECT_LT(largest({0, 0, 0}), 1e-2);
  EXPECT_LT(largest({0, 0.5, 0}), 1e-2);
  EXPECT_LT(largest({4, 0, 0}), 1e-2);
  const double d = 0.15;
  for (const Pose& b : {Pose{0, 0, 0.6}, Pose{0, 0, M_PI / 2}, Pose{0, 0, 0}, Pose{0, 0.5, 0}})
    EXPECT_GT(least_violation({0, 0, 0}, b, d), d + 0.5);
  EXPECT_NEAR(least_violation({0, 0, 0}, {4, 0, 0}, d), d, 1e-6);  // touching: the margin short
}

TEST(SeparatingHyperplane, LeastViolationMatchesTheSignedDistanceOnRandomPoses) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), ang(-M_PI, M_PI), half(0.0, 0.5);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose a{pos(rng), pos(rng), ang(rng)}, b{pos(rng), pos(rng), ang(rng)};
    const double d = half(rng);
    const double expected = std::max(0.0, d - sd(a, b) / 2);
    const double least = least_violation(a, b, d);
    ASSERT_NEAR(least, expected, 1e-6) << "trial " << trial;
    // The verdict: some separator satisfies all eight constraints iff the
    // rectangles are at least 2D apart.
    (sd(a, b) >= 2 * d ? feasible : infeasible) += 1;
  }
  EXPECT_GT(feasible, 50);
  EXPECT_GT(infeasible, 50);
}

TEST(SeparatingHyperplane, StartSeparatorIsFeasibleWhereverThePairIsApart) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-8.0, 8.0), ang(-M_PI, M_PI);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Pose a{pos(rng), pos(rng), ang(rng)}, b{pos(rng), pos(rng), ang(rng)};
    const Quad qa = corners(a[0], a[1], a[2], kCar), qb = corners(b[0], b[1], b[2], kCar);
    const SeparatingAxis axis = best_separating_axis(qa, qb);
    const double m = axis.normal.dot(Point<double>(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])));
    const double phi = std::atan2(axis.normal.y(), axis.normal.x()), s = axis.offset - m;
    // A gap along one axis never overstates the distance.
    EXPECT_LE(axis.gap, sd(a, b) + 1e-9);
    if (axis.gap < 0) continue;
    ++checked;
    EXPECT_NEAR(max_violation(a, b, phi, s, axis.gap / 2), 0.0, 1e-9);
    EXPECT_GT(max_violation(a, b, phi, s, axis.gap / 2 + 0.01), 0.0);
  }
  EXPECT_GT(checked, 100);
}

TEST(SeparatingHyperplane, GradientMatchesCentralDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-2.5, 2.5), ang(-M_PI, M_PI), w(0.1, 2.0);
  const double d = 0.2, step = 1e-6;
  int active_cases = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Poses close enough that constraints are active, and random separators.
    double x[8] = {pos(rng), pos(rng), ang(rng), pos(rng),
                   pos(rng), ang(rng), ang(rng), 0.5 * pos(rng)};
    const double ref[2] = {0.3 * pos(rng), 0.3 * pos(rng)};
    const double da = d, db = 1.5 * d;
    double weights[kSeparatorConstraintsPerPoint];
    for (double& v : weights) v = w(rng);
    const auto value = [&](const double* z) {
      const auto h = separator_constraints<double>(
          z, std::cos(z[2]), std::sin(z[2]), kCar, z + 3, std::cos(z[5]), std::sin(z[5]), kCar,
          separator_normal<double>(z + 6), z + 6, ref, da, db);
      double sum = 0;
      for (int j = 0; j < kSeparatorConstraintsPerPoint; ++j) sum += weights[j] * h[j];
      return sum;
    };
    double ga[3] = {0, 0, 0}, gb[3] = {0, 0, 0}, gs[2] = {0, 0};
    add_separator_gradient<double>(x, std::cos(x[2]), std::sin(x[2]), kCar, x + 3, std::cos(x[5]),
                                   std::sin(x[5]), kCar, separator_normal<double>(x + 6), x + 6,
                                   ref, da, db, weights, ga, gb, gs);
    const double analytic[8] = {ga[0], ga[1], ga[2], gb[0], gb[1], gb[2], gs[0], gs[1]};
    if (value(x) > 0) ++active_cases;
    for (int i = 0; i < 8; ++i) {
      double up[8], down[8];
      std::copy(x, x + 8, up);
      std::copy(x, x + 8, down);
      up[i] += step;
      down[i] -= step;
      const double numeric = (value(up) - value(down)) / (2 * step);
      EXPECT_NEAR(analytic[i], numeric, 1e-5 * std::max(1.0, std::abs(numeric)))
          << "trial " << trial << " variable " << i;
    }
  }
  EXPECT_GT(active_cases, 40);
}

// between_samples.hpp: a line that separates two vehicles at both ends of a step,
// with each side's margin raised by its swing, separates them at every one of 200
// instants in between, and the pair stays 2D apart throughout; without the swing
// some steps would not.
TEST(BetweenSamples, ALineThatSeparatesBothEndsSeparatesTheWholeStep) {
  Vehicle car;
  car.dynamics = DynamicsModel::KinematicBicycle;
  car.shape = kCar;
  car.input_lower = {-2.0, -0.5};
  car.input_upper = {2.0, 0.5};
  Vehicle truck = car;
  truck.dynamics = DynamicsModel::DoubleIntegrator;
  truck.input_lower = {-3.0};
  truck.input_upper = {3.0};
  const double ts = 0.2, speed_limit = 12.0, d = 0.15;
  const double swing_car =
      between_samples_swing(body_point_acceleration_bound(car, speed_limit), ts);
  const double swing_truck =
      between_samples_swing(body_point_acceleration_bound(truck, speed_limit), ts);
  EXPECT_GT(swing_car, swing_truck);
  EXPECT_LT(swing_car, 0.2);  // 0.14 m at 12 m/s: small next to a 0.3 m margin

  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), ang(-M_PI, M_PI), speed(-3.0, 11.0),
      unit(0.0, 1.0);
  const auto step = [&](const Vehicle& v, State<double> x, const double* u, double t) {
    const int sub = 20;  // RK4 in sub-steps: the motion itself, not a sampled plan
    for (int i = 0; i < sub; ++i)
      x = rk4_step<double>(v.dynamics, v.dynamics_parameters, t / sub, x, u);
    return x;
  };
  // Largest projection of a's corners and smallest of b's on n.
  const auto extremes = [](const State<double>& a, const State<double>& b, const Point<double>& n) {
    double hi = -1e300, lo = 1e300;
    for (const auto& v : corners(a[0], a[1], a[2], kCar)) hi = std::max(hi, n.dot(v));
    for (const auto& w : corners(b[0], b[1], b[2], kCar)) lo = std::min(lo, n.dot(w));
    return std::pair{hi, lo};
  };
  int checked = 0, swing_needed = 0;
  for (int trial = 0; trial < 3000 && checked < 300; ++trial) {
    const State<double> xa(pos(rng), pos(rng), ang(rng), speed(rng));
    const State<double> xb(pos(rng) + 5, pos(rng), ang(rng), speed(rng));
    const double ua[2] = {-2.0 + 4.0 * unit(rng), -0.5 + unit(rng)};
    const double ub[1] = {-3.0 + 6.0 * unit(rng)};
    const State<double> ya = step(car, xa, ua, ts), yb = step(truck, xb, ub, ts);
    // A line that separates both ends with the swing margins, if there is one
    // among the edge normals at the end of the step.
    const Quad qa = corners(ya[0], ya[1], ya[2], kCar), qb = corners(yb[0], yb[1], yb[2], kCar);
    const Point<double> n = best_separating_axis(qa, qb).normal;
    const auto [hi0, lo0] = extremes(xa, xb, n);
    const auto [hi1, lo1] = extremes(ya, yb, n);
    const double hi = std::max(hi0, hi1) + d + swing_car, lo = std::min(lo0, lo1) - d - swing_truck;
    if (hi > lo) continue;  // no such line along n
    ++checked;
    const double c = 0.5 * (hi + lo);
    double worst_a = -1e300, worst_b = 1e300, closest = 1e300;
    for (int i = 1; i < 200; ++i) {
      const double t = ts * i / 200;
      const State<double> pa = step(car, xa, ua, t), pb = step(truck, xb, ub, t);
      const auto [h, l] = extremes(pa, pb, n);
      worst_a = std::max(worst_a, h);
      worst_b = std::min(worst_b, l);
      closest = std::min(closest, signed_distance(corners(pa[0], pa[1], pa[2], kCar),
                                                  corners(pb[0], pb[1], pb[2], kCar)));
    }
    EXPECT_LE(worst_a, c - d + 1e-9) << "trial " << trial;
    EXPECT_GE(worst_b, c + d - 1e-9) << "trial " << trial;
    EXPECT_GE(closest, 2 * d - 1e-9) << "trial " << trial;
    // Did the corners swing past the larger end value (so the swing was needed)?
    if (worst_a > std::max(hi0, hi1) + 1e-6 || worst_b < std::min(lo0, lo1) - 1e-6) ++swing_needed;
  }
  EXPECT_GE(checked, 300);
  EXPECT_GE(swing_needed, 3);
}

}  // namespace
}  // namespace gpgstack::game
