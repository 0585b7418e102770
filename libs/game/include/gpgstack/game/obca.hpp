#pragma once
// The dual (OBCA) collision model, kept to compare with the separating lines
// (separating_hyperplane.hpp) by measurement: Zhang, Liniger and Borrelli,
// "Optimization-Based Collision Avoidance" (IEEE TCST 2021). Rectangles
// A = {y : A_A y ≤ b_A} and B are at least d apart iff there are λ_A, λ_B ≥ 0 with
//     A_Aᵀλ_A + A_Bᵀλ_B = 0,   ‖A_Aᵀλ_A‖ ≤ 1,   −b_Aᵀλ_A − b_Bᵀλ_B ≥ d.
// For a rectangle with heading ψ, reference point p and face normals e_i in its
// own frame ((1,0), (−1,0), (0,1), (0,−1), offsets g = (lf, lr, w/2, w/2)),
// A_Xᵀλ_X = R(ψ_X)·ℓ_X with ℓ_X = (λ₁ − λ₂, λ₃ − λ₄), and b_Xᵀλ_X = gᵀλ_X + (R ℓ_X)ᵀp_X.
// Per pair and stage: 8 duals (λ_A, λ_B) in [0, ∞), 4 constraints in the
// penalty group: the two components of R_Aℓ_A + R_Bℓ_B (equalities),
// max(0, ‖ℓ_A‖² − 1) (the norm does not depend on the pose) and
// max(0, d + g_Aᵀλ_A + g_Bᵀλ_B + (R_Aℓ_A)ᵀp_A + (R_Bℓ_B)ᵀp_B).
// It is exact at the sampling instants only: the duals describe each instant's
// faces, so no one line is held over a step (the bound of between_samples.hpp
// does not apply). The measurement that chose the separating lines over it is in
// separating_hyperplane.hpp. The learner leaves the duals' lower bound out of its
// bound complementarity (they have no upper bound): use this model for planning
// comparisons, not for learning.
#include "gpgstack/game/geometry.hpp"
#include "gpgstack/game/jet.hpp"

#include <array>
#include <cmath>

namespace gpgstack::game {

inline constexpr int kObcaVariables = 8;
inline constexpr int kObcaConstraintsPerPair = 4;

namespace obca_detail {
inline std::array<double, 4> offsets(const VehicleShape& s) {
  return {s.lf, s.lr, 0.5 * s.width, 0.5 * s.width};
}
}  // namespace obca_detail

/// The four constraints; a and b are (px, py, ψ) with cos/sin given, lambda =
/// (λ_A, λ_B), d the distance to keep.
template <class T>
std::array<T, kObcaConstraintsPerPair> obca_constraints(const T* a, const T& ca, const T& sa,
                                                        const VehicleShape& shape_a, const T* b,
                                                        const T& cb, const T& sb,
                                                        const VehicleShape& shape_b,
                                                        const T* lambda, double d) {
  const T* la = lambda;
  const T* lb = lambda + 4;
  const T ax = la[0] - la[1], ay = la[2] - la[3];            // ℓ_A
  const T bx = lb[0] - lb[1], by = lb[2] - lb[3];            // ℓ_B
  const T vax = ca * ax - sa * ay, vay = sa * ax + ca * ay;  // R_A ℓ_A
  const T vbx = cb * bx - sb * by, vby = sb * bx + cb * by;  // R_B ℓ_B
  const auto ga = obca_detail::offsets(shape_a), gb = obca_detail::offsets(shape_b);
  T support(d);
  for (int i = 0; i < 4; ++i) support += T(ga[i]) * la[i] + T(gb[i]) * lb[i];
  support += vax * a[0] + vay * a[1] + vbx * b[0] + vby * b[1];
  return {vax + vbx, vay + vby, max_zero(ax * ax + ay * ay - T(1.0)), max_zero(support)};
}

/// Adds Σ_j w_j·∂h_j: to grad_a, grad_b (∂/∂(px, py, ψ)) and grad_lambda (8).
/// With v_X = R_X ℓ_X: ∂v_X/∂ψ_X = J v_X, ∂v_X/∂λ_X = R_X e_i (±R_X's columns).
template <class T>
void add_obca_gradient(const T* a, const T& ca, const T& sa, const VehicleShape& shape_a,
                       const T* b, const T& cb, const T& sb, const VehicleShape& shape_b,
                       const T* lambda, double d, const T* w, T* grad_a, T* grad_b,
                       T* grad_lambda) {
  const T* la = lambda;
  const T* lb = lambda + 4;
  const T ax = la[0] - la[1], ay = la[2] - la[3];
  const T bx = lb[0] - lb[1], by = lb[2] - lb[3];
  const T vax = ca * ax - sa * ay, vay = sa * ax + ca * ay;
  const T vbx = cb * bx - sb * by, vby = sb * bx + cb * by;
  const auto ga = obca_detail::offsets(shape_a), gb = obca_detail::offsets(shape_b);
  T support(d);
  for (int i = 0; i < 4; ++i) support += T(ga[i]) * la[i] + T(gb[i]) * lb[i];
  support += vax * a[0] + vay * a[1] + vbx * b[0] + vby * b[1];
  // d/dℓ of a function of v = R ℓ with gradient (gx, gy) in v: Rᵀ(gx, gy).
  // Equalities (weights w0, w1 on v_A + v_B); the support term (w3, where > 0)
  // adds w3·p_X to the v_X gradient and w3·g to λ.
  T gvax = w[0], gvay = w[1], gvbx = w[0], gvby = w[1];
  const bool support_active = value_of(support) > 0 && value_of(w[3]) != 0;
  if (support_active) {
    gvax += w[3] * a[0];
    gvay += w[3] * a[1];
    gvbx += w[3] * b[0];
    gvby += w[3] * b[1];
    grad_a[0] += w[3] * vax;
    grad_a[1] += w[3] * vay;
    grad_b[0] += w[3] * vbx;
    grad_b[1] += w[3] * vby;
    for (int i = 0; i < 4; ++i) {
      grad_lambda[i] += w[3] * T(ga[i]);
      grad_lambda[4 + i] += w[3] * T(gb[i]);
    }
  }
  // ψ: ∂v/∂ψ = J v = (−v_y, v_x).
  grad_a[2] += gvax * (-vay) + gvay * vax;
  grad_b[2] += gvbx * (-vby) + gvby * vbx;
  // ℓ: Rᵀ g_v; then λ: ∂ℓ/∂λ = (+x, −x, +y, −y).
  T lax = ca * gvax + sa * gvay, lay = -sa * gvax + ca * gvay;
  T lbx = cb * gvbx + sb * gvby, lby = -sb * gvbx + cb * gvby;
  // The norm term: max(0, ‖ℓ_A‖² − 1), gradient 2ℓ_A where positive.
  if (value_of(ax * ax + ay * ay - T(1.0)) > 0 && value_of(w[2]) != 0) {
    lax += T(2.0) * w[2] * ax;
    lay += T(2.0) * w[2] * ay;
  }
  grad_lambda[0] += lax;
  grad_lambda[1] -= lax;
  grad_lambda[2] += lay;
  grad_lambda[3] -= lay;
  grad_lambda[4] += lbx;
  grad_lambda[5] -= lbx;
  grad_lambda[6] += lby;
  grad_lambda[7] -= lby;
}

}  // namespace gpgstack::game
