#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/road.hpp"

#include <gtest/gtest.h>

namespace gpgstack::game {
namespace {

const VehicleShape car{.lr = 2, .lf = 2, .width = 2};

double in_target(double qx, double qy, double px, double py, double psi) {
  return point_in_rectangle<double>(Point<double>(qx, qy), px, py, psi, car, 1e-4);
}

TEST(Collision, ProductConstraintMatchesHandComputedValues) {
  // The reference's check values for a 4 × 2 car at the origin, ε = 1e-4.
  EXPECT_NEAR(in_target(0, 0, 0, 0, 0), -4.0012, 1e-4);
  EXPECT_NEAR(in_target(1, 0.5, 0, 0, 0), -2.2509, 1e-4);
  EXPECT_NEAR(in_target(2, 1, 0, 0, 0), -8e-8, 1e-9);  // exact corner contact
  EXPECT_EQ(in_target(2.1, 0, 0, 0, 0), 0.0);          // just ahead of the front edge
  EXPECT_EQ(in_target(0, -1.2, 0, 0, 0), 0.0);         // right of the car
}

TEST(Collision, TargetFrameFollowsTheHeading) {
  // Rotated by 90°: the car's length now lies along y.
  const double q = M_PI / 2;
  EXPECT_EQ(in_target(1.5, 0, 0, 0, q), 0.0);            // 1.5 across: outside the half-width 1
  EXPECT_LT(in_target(0, 1.5, 0, 0, q), 0.0);            // 1.5 along: inside the half-length 2
  EXPECT_NEAR(in_target(5, 3, 5, 3, q), -4.0012, 1e-4);  // centre, translated
}

TEST(Collision, PairHasCornersAndScaledNosesInOrder) {
  const CollisionSettings settings{.epsilon = 1e-4, .nose_scale = 10};
  // B is 3 m ahead of A in the same lane: A's front corners and nose are inside B,
  // B's rear corners are inside A.
  const double a[3] = {0, 0, 0}, b[3] = {3, 0, 0};
  const auto c = pair_collision_constraints<double>(a, car, b, car, settings);
  // A's FL, FR are at x = 2 (1 m into B: d = (4, 2, 0... )).
  EXPECT_LT(c[0], 0);
  EXPECT_LT(c[1], 0);
  EXPECT_EQ(c[2], 0);
  EXPECT_EQ(c[3], 0);
  EXPECT_NEAR(c[4], 10 * in_target(2, 0, 3, 0, 0), 1e-15);
  EXPECT_EQ(c[5], 0);  // B's front corners are far ahead of A
  EXPECT_EQ(c[6], 0);
  EXPECT_LT(c[7], 0);
  EXPECT_LT(c[8], 0);
  EXPECT_EQ(c[9], 0);  // B's nose is outside A
  // Apart: every constraint is exactly zero.
  const double far[3] = {20, 0, 0};
  for (double v : pair_collision_constraints<double>(a, car, far, car, settings)) EXPECT_EQ(v, 0);
}

TEST(Road, BoundaryConstraintsOnEveryCorner) {
  const Road road{.lower_edge = -1.5, .upper_edge = 4.5, .lane_centres = {0, 3}};
  const double x[3] = {3, 3, 0};
  const auto h = road_boundary_constraints<double>(x, car, road);
  // Left corners at y = 4, right corners at y = 2.
  EXPECT_DOUBLE_EQ(h[0], 5.5);  // FL: 4 − (−1.5)
  EXPECT_DOUBLE_EQ(h[1], 0.5);  // FL: 4.5 − 4
  EXPECT_DOUBLE_EQ(h[2], 3.5);  // FR: 2 + 1.5
  EXPECT_DOUBLE_EQ(h[3], 2.5);
  const double off[3] = {0, 4.0, 0};
  EXPECT_LT(road_boundary_constraints<double>(off, car, road)[1], 0);  // FL above the edge
}

}  // namespace
}  // namespace gpgstack::game

namespace gpgstack::game {
namespace {

// The separation test may only say "apart" when all 10 constraints are zero.
TEST(Collision, SeparationTestNeverHidesAnActiveConstraint) {
  const VehicleShape a{.lr = 2, .lf = 2, .width = 2}, b{.lr = 1.5, .lf = 2.5, .width = 1.8};
  const CollisionSettings settings;
  int apart = 0, touching = 0;
  for (int i = 0; i < 4000; ++i) {
    // A deterministic sweep of relative poses around A.
    const double bx = -6 + 12 * ((i * 37) % 4000) / 4000.0,
                 by = -4 + 8 * ((i * 91) % 4000) / 4000.0;
    const double pa = 0.3 * std::sin(i * 0.7), pb = 1.5 * std::cos(i * 0.3);
    const double xa[3] = {0, 0, pa}, xb[3] = {bx, by, pb};
    const auto c = pair_collision_constraints<double>(xa, a, xb, b, settings);
    bool any = false;
    for (double v : c) any |= v != 0;
    const bool sep = separated(0, 0, std::cos(pa), std::sin(pa), a, bx, by, std::cos(pb),
                               std::sin(pb), b, settings.epsilon);
    if (sep) {
      ++apart;
      EXPECT_FALSE(any) << "pose " << i;
    }
    if (any) ++touching;
  }
  EXPECT_GT(apart, 1000);    // the test does spare work
  EXPECT_GT(touching, 100);  // and the sweep has overlapping poses
}

}  // namespace
}  // namespace gpgstack::game

#include "gpgstack/game/jet.hpp"

namespace gpgstack::game {
namespace {

// Constraint j of the pair alone, written plainly from the definition: the
// reference that forward-mode AD differentiates for the closed-form gradient.
template <class T>
T pair_collision_constraint(int j, const T* a, const VehicleShape& shape_a, const T* b,
                            const VehicleShape& shape_b, const CollisionSettings& settings) {
  using std::cos, std::sin;
  // Constraints 0–4 put a point of A in B, 5–9 a point of B in A.
  const bool a_in_b = j < 5;
  const T* src = a_in_b ? a : b;
  const T* dst = a_in_b ? b : a;
  const VehicleShape& src_shape = a_in_b ? shape_a : shape_b;
  const VehicleShape& dst_shape = a_in_b ? shape_b : shape_a;
  const int point = a_in_b ? j : j - 5;
  const T cs = cos(src[2]), ss = sin(src[2]), cd = cos(dst[2]), sd = sin(dst[2]);
  if (point == 4) {
    const Point<T> q(src[0] + T(src_shape.lf) * cs, src[1] + T(src_shape.lf) * ss);
    return T(settings.nose_scale) *
           point_in_rectangle(q, dst[0], dst[1], cd, sd, dst_shape, settings.epsilon);
  }
  const auto c = corners_from_heading(src[0], src[1], cs, ss, src_shape);
  return point_in_rectangle(c[point], dst[0], dst[1], cd, sd, dst_shape, settings.epsilon);
}

// The closed-form gradient of every constraint of a pair against forward-mode AD,
// over overlapping poses with all kinds of headings.
TEST(Collision, ClosedFormConstraintGradientsMatchAutomaticDifferentiation) {
  const VehicleShape sa{.lr = 2, .lf = 2, .width = 2}, sb{.lr = 1.5, .lf = 2.5, .width = 1.8};
  const CollisionSettings settings;
  using J = Jet<double, 6>;
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const double a[3] = {0.3 * std::sin(i), 0.2 * std::cos(i), 0.4 * std::sin(0.7 * i)};
    const double b[3] = {-3 + 6 * ((i * 37) % 400) / 400.0, -2 + 4 * ((i * 91) % 400) / 400.0,
                         1.2 * std::cos(0.3 * i)};
    const J ja[3] = {J(a[0], 0), J(a[1], 1), J(a[2], 2)};
    const J jb[3] = {J(b[0], 3), J(b[1], 4), J(b[2], 5)};
    for (int j = 0; j < kCollisionConstraintsPerPair; ++j) {
      const J ad = pair_collision_constraint<J>(j, ja, sa, jb, sb, settings);
      double ga[3] = {}, gb[3] = {};
      const double g =
          pair_collision_constraint_gradient<double>(j, a, sa, b, sb, settings, 1.0, ga, gb);
      ASSERT_NEAR(g, ad.a, 1e-12);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(ga[k], ad.v[k], 1e-10) << "pose " << i << " constraint " << j;
        EXPECT_NEAR(gb[k], ad.v[3 + k], 1e-10) << "pose " << i << " constraint " << j;
      }
      checked += g != 0;
    }
  }
  EXPECT_GT(checked, 200);  // the poses do overlap
}

}  // namespace
}  // namespace gpgstack::game

namespace gpgstack::game {
namespace {

TEST(Road, ClosedFormGradientMatchesAutomaticDifferentiation) {
  const Road road{.lower_edge = -1.5, .upper_edge = 4.5, .lane_centres = {0, 3}};
  const VehicleShape shape{.lr = 1.7, .lf = 2.3, .width = 1.9};
  using J = Jet<double, 3>;
  for (const double psi : {0.0, 0.3, -1.1, 2.9}) {
    const double x[3] = {1.5, 2.0, psi};
    const double w[kRoadConstraintsPerVehicle] = {0.5, -1.0, 2.0, 0.25, -0.75, 1.5, 3.0, -2.0};
    const J xj[3] = {J(x[0], 0), J(x[1], 1), J(x[2], 2)};
    const auto h = road_boundary_constraints<J>(xj, shape, road);
    double expected[3] = {0, 0, 0};
    for (int j = 0; j < kRoadConstraintsPerVehicle; ++j)
      for (int i = 0; i < 3; ++i) expected[i] += w[j] * h[j].v[i];
    double grad[3] = {0, 0, 0};
    add_road_constraint_gradient<double>(std::cos(psi), std::sin(psi), shape, w, grad);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(grad[i], expected[i], 1e-12) << "psi " << psi << " i " << i;
  }
}

}  // namespace
}  // namespace gpgstack::game
