#pragma once
// Exact collision avoidance between rectangles in product form (Hermans et al.,
// Sathya et al.): a point q lies outside rectangle T iff
//   g(q; T) = −∏ᵢ max(dᵢ(q) + ε, 0) = 0,
// with dᵢ the signed distances of q to T's four edges (positive inside) and ε a
// slight enlargement. ½g² has a Lipschitz gradient, which is what PANOC needs.
#include "gpgstack/game/geometry.hpp"
#include "gpgstack/names/name_table.hpp"

#include <array>
#include <cmath>
#include <string_view>

namespace gpgstack::game {

/// How the game keeps vehicles apart (scenario key collision.model).
enum class CollisionModel {
  /// The paper's: no corner or nose of one rectangle inside the other, in product
  /// form. Blind to crossing overlaps and without a margin; kept so that the
  /// paper's table stays reproducible.
  ProductForm,
  /// Exact for convex polygons, with a margin in metres: a separating line per
  /// pair and stage, its angle and offset extra decision variables
  /// (separating_hyperplane.hpp).
  SeparatingHyperplane,
  /// The dual (OBCA) reformulation of the rectangles' distance, at the samples
  /// only (obca.hpp): kept to compare with the separating lines by measurement.
  DualObca,
};

inline constexpr names::NameTable kCollisionModelNames{
    std::pair{CollisionModel::ProductForm, std::string_view("product_form")},
    std::pair{CollisionModel::SeparatingHyperplane, std::string_view("separating_hyperplane")},
    std::pair{CollisionModel::DualObca, std::string_view("dual_obca")}};

/// Separating hyperplane: how a solve chooses on which side of each other the two
/// vehicles of a pair pass (planning::SideGuide). The separators are local: a
/// solve keeps each pair on the side its warm start has, so a plan carried from
/// one step to the next can never change which vehicle goes first, and a car that
/// started behind an obstacle stays behind it. Before each solve the guide solves
/// the same game in the paper's product form, which sees the other vehicles only
/// where they overlap and so moves freely between the sides, on a longer horizon,
/// which sees the stationary car or the closing gap while there is still time to
/// act on it; the exact solve then starts from the guide's inputs, its separators
/// at the best separating axes of the guide's poses, each angle held within
/// lock_half_width of that axis. If that solve cannot meet the constraints, the
/// planner solves from its own shifted plan as before.
struct SideGuideSettings {
  bool enabled = true;
  /// Stages of the guide's game; 0: twice the game's horizon. (Measured on the
  /// merging scene: with the game's own 15 stages the stubborn human's runs still
  /// stop behind the white car, seen too late to let yellow pass; with 30 all but
  /// the wrong-belief run complete the merge.)
  int horizon = 0;
  /// How far each separator's angle may turn from the guide's axis, rad: π/4 keeps
  /// the side (an axis turned by π/2 is another side) and lets the line follow the
  /// vehicles' headings.
  double lock_half_width = 0.7853981633974483;
  /// The guide's share of a plan's budget (evaluations and time): the rest is the
  /// exact solves'. A guide that never converges (on the crossing scene it ran
  /// into the evaluation limit at every step) must not starve them.
  double budget_share = 0.25;
};

struct CollisionSettings {
  CollisionModel model = CollisionModel::ProductForm;
  double epsilon = 1e-4;     ///< product form: enlargement ε of every rectangle [m]
  double nose_scale = 10.0;  ///< product form: weight of the nose-in-rectangle constraints
  /// Separating hyperplane: the distance d_min every pair keeps at all times [m],
  /// the margin the independent plan check (planning::PlanChecker) holds plans to.
  double margin = 0.3;
  /// Separating hyperplane: distance added to the margin at the samples so that a
  /// plan the solver accepts with its constraint tolerance δ still keeps the
  /// margin: each of a pair's constraints may be violated by δ on either side of
  /// the line, so 2δ [m]. The scenario reader sets it from solver.constraint_tolerance.
  double tolerance_allowance = 0.02;
  /// Separating hyperplane: the side guide of every solve.
  SideGuideSettings guide = {};
};

/// Product form: constraints per vehicle pair and time step: 4 corners of A in B, the nose of A
/// in B, 4 corners of B in A, the nose of B in A.
inline constexpr int kCollisionConstraintsPerPair = 10;

template <class T>
T max_zero(const T& x) {
  return x > T(0.0) ? x : T(0.0);
}

/// g(q; T) for the target rectangle at (px, py) with heading (c, sn) = (cos ψ, sin ψ).
template <class T>
T point_in_rectangle(const Point<T>& q, const T& px, const T& py, const T& c, const T& sn,
                     const VehicleShape& shape, double epsilon) {
  const T dx = q[0] - px, dy = q[1] - py;
  const T s = dx * c + dy * sn;   // along the heading
  const T t = -dx * sn + dy * c;  // to the left
  const T e(epsilon), hw(0.5 * shape.width);
  return -(max_zero(T(shape.lf) - s + e) * max_zero(hw + t + e) * max_zero(T(shape.lr) + s + e) *
           max_zero(hw - t + e));
}

/// g(q; T) for the target rectangle at (px, py, ψ).
template <class T>
T point_in_rectangle(const Point<T>& q, const T& px, const T& py, const T& psi,
                     const VehicleShape& shape, double epsilon) {
  using std::cos, std::sin;
  return point_in_rectangle(q, px, py, T(cos(psi)), T(sin(psi)), shape, epsilon);
}

/// The 10 constraints of the pair (A, B) in the order above; a and b are (px, py, ψ),
/// with cos ψ and sin ψ of both vehicles given (cached by the evaluator).
template <class T>
std::array<T, kCollisionConstraintsPerPair> pair_collision_constraints(
    const T* a, const T& ca, const T& sa, const VehicleShape& shape_a, const T* b, const T& cb,
    const T& sb, const VehicleShape& shape_b, const CollisionSettings& settings) {
  std::array<T, kCollisionConstraintsPerPair> out;
  const auto corners_a = corners_from_heading(a[0], a[1], ca, sa, shape_a);
  const auto corners_b = corners_from_heading(b[0], b[1], cb, sb, shape_b);
  const double e = settings.epsilon;
  const T scale(settings.nose_scale);
  const Point<T> nose_a(a[0] + T(shape_a.lf) * ca, a[1] + T(shape_a.lf) * sa);
  const Point<T> nose_b(b[0] + T(shape_b.lf) * cb, b[1] + T(shape_b.lf) * sb);
  for (int i = 0; i < 4; ++i)
    out[i] = point_in_rectangle(corners_a[i], b[0], b[1], cb, sb, shape_b, e);
  out[4] = scale * point_in_rectangle(nose_a, b[0], b[1], cb, sb, shape_b, e);
  for (int i = 0; i < 4; ++i)
    out[5 + i] = point_in_rectangle(corners_b[i], a[0], a[1], ca, sa, shape_a, e);
  out[9] = scale * point_in_rectangle(nose_b, a[0], a[1], ca, sa, shape_a, e);
  return out;
}

template <class T>
std::array<T, kCollisionConstraintsPerPair> pair_collision_constraints(
    const T* a, const VehicleShape& shape_a, const T* b, const VehicleShape& shape_b,
    const CollisionSettings& settings) {
  using std::cos, std::sin;
  return pair_collision_constraints<T>(a, T(cos(a[2])), T(sin(a[2])), shape_a, b, T(cos(b[2])),
                                       T(sin(b[2])), shape_b, settings);
}

/// Constraint j of the pair and its gradient in closed form: returns g_j and adds
/// w·∂g_j/∂(px, py, ψ) of A to grad_a and of B to grad_b. With the point
/// q = p_src + α·e_src + β·n_src (a corner or the nose of the source vehicle) and
/// (s, t) its coordinates in the target's frame, g = −∏ fᵢ, fᵢ = max(dᵢ + ε, 0):
///   ∂g/∂s = −f₂f₄(f₁ − f₃), ∂g/∂t = −f₁f₃(f₄ − f₂),
///   ∂g/∂q = g_s·e_dst + g_t·n_dst = −∂g/∂p_dst, ∂g/∂ψ_dst = g_s·t − g_t·s,
///   ∂q/∂ψ_src = α·n_src − β·e_src.
/// The same with cos ψ and sin ψ of both vehicles given (the evaluator caches
/// them per stage: ten constraints of a pair share them).
template <class T>
T pair_collision_constraint_gradient(int j, const T* a, const T& cos_a, const T& sin_a,
                                     const VehicleShape& shape_a, const T* b, const T& cos_b,
                                     const T& sin_b, const VehicleShape& shape_b,
                                     const CollisionSettings& settings, const T& w, T* grad_a,
                                     T* grad_b) {
  const bool a_in_b = j < 5;
  const T* src = a_in_b ? a : b;
  const T* dst = a_in_b ? b : a;
  T* grad_src = a_in_b ? grad_a : grad_b;
  T* grad_dst = a_in_b ? grad_b : grad_a;
  const VehicleShape& ss = a_in_b ? shape_a : shape_b;
  const VehicleShape& ds = a_in_b ? shape_b : shape_a;
  const int point = a_in_b ? j : j - 5;
  // Offsets of FL, FR, RR, RL and the nose along and across the source's heading.
  const double hw = 0.5 * ss.width;
  const double along[5] = {ss.lf, ss.lf, -ss.lr, -ss.lr, ss.lf};
  const double across[5] = {hw, -hw, -hw, hw, 0.0};
  const T alpha(along[point]), beta(across[point]);
  const T scale(point == 4 ? settings.nose_scale : 1.0);
  const T& cs = a_in_b ? cos_a : cos_b;
  const T& sns = a_in_b ? sin_a : sin_b;
  const T& cd = a_in_b ? cos_b : cos_a;
  const T& snd = a_in_b ? sin_b : sin_a;
  const T qx = src[0] + alpha * cs - beta * sns, qy = src[1] + alpha * sns + beta * cs;
  const T dx = qx - dst[0], dy = qy - dst[1];
  const T sc = dx * cd + dy * snd, tc = -dx * snd + dy * cd;
  const T e(settings.epsilon), dhw(0.5 * ds.width);
  const T f1 = max_zero(T(ds.lf) - sc + e), f2 = max_zero(dhw + tc + e);
  const T f3 = max_zero(T(ds.lr) + sc + e), f4 = max_zero(dhw - tc + e);
  const T g = -(f1 * f2 * f3 * f4) * scale;
  // Outside (some factor clipped to 0): g and its gradient are zero.
  if (!(f1 > T(0.0) && f2 > T(0.0) && f3 > T(0.0) && f4 > T(0.0))) return g;
  const T gs = -(f2 * f4 * (f1 - f3)) * scale * w, gt = -(f1 * f3 * (f4 - f2)) * scale * w;
  const T gqx = gs * cd - gt * snd, gqy = gs * snd + gt * cd;
  grad_src[0] += gqx;
  grad_src[1] += gqy;
  // ∂q/∂ψ_src = α·n_src − β·e_src, n_src = (−sin, cos), e_src = (cos, sin).
  grad_src[2] += gqx * (-alpha * sns - beta * cs) + gqy * (alpha * cs - beta * sns);
  grad_dst[0] -= gqx;
  grad_dst[1] -= gqy;
  grad_dst[2] += gs * tc - gt * sc;
  return g;
}

template <class T>
T pair_collision_constraint_gradient(int j, const T* a, const VehicleShape& shape_a, const T* b,
                                     const VehicleShape& shape_b, const CollisionSettings& settings,
                                     const T& w, T* grad_a, T* grad_b) {
  using std::cos, std::sin;
  return pair_collision_constraint_gradient<T>(j, a, T(cos(a[2])), T(sin(a[2])), shape_a, b,
                                               T(cos(b[2])), T(sin(b[2])), shape_b, settings, w,
                                               grad_a, grad_b);
}

/// True when the (ε-enlarged) rectangles are separated along one of their four
/// edge normals: then no corner or nose of one lies in the other, and every
/// constraint of the pair and its gradient is exactly zero. Exact for rectangles
/// and cheap (given the headings' sines and cosines), it spares the products for
/// most pairs, including cars side by side in adjacent lanes.
inline bool separated(double ax, double ay, double ca, double sa, const VehicleShape& shape_a,
                      double bx, double by, double cb, double sb, const VehicleShape& shape_b,
                      double epsilon) {
  const double dx = bx - ax, dy = by - ay;
  // Half extent of rectangle R (heading c, s) along unit axis (ux, uy), about its
  // centre of mass: the offset (lf − lr)/2 moves the geometric centre.
  auto extent = [](const VehicleShape& r, double c, double s, double ux, double uy,
                   double& centre) {
    const double along = c * ux + s * uy, across = -s * ux + c * uy;
    centre = 0.5 * (r.lf - r.lr) * along;
    return 0.5 * (r.lf + r.lr) * std::abs(along) + 0.5 * r.width * std::abs(across);
  };
  const double axes[4][2] = {{ca, sa}, {-sa, ca}, {cb, sb}, {-sb, cb}};
  for (const auto& axis : axes) {
    double centre_a = 0, centre_b = 0;
    const double ra = extent(shape_a, ca, sa, axis[0], axis[1], centre_a);
    const double rb = extent(shape_b, cb, sb, axis[0], axis[1], centre_b);
    const double distance = std::abs(dx * axis[0] + dy * axis[1] + centre_b - centre_a);
    if (distance > ra + rb + 2 * epsilon) return true;
  }
  return false;
}

}  // namespace gpgstack::game
