#pragma once
// Exact collision avoidance of two vehicle rectangles with a margin, by a
// separating line (see the reference notes on collision models). Two convex
// polygons A and B are at least D_A + D_B apart iff some unit normal n and offset
// c give
//     n·v ≤ c − D_A for every corner v of A,   n·w ≥ c + D_B for every corner w of B.
// The game has one such line per vehicle pair and step, n = (cos φ, sin φ) and
// c = n·m + s, and asks it to separate the pair at both ends of the step: then it
// separates them at every instant in between once each side's margin includes
// what its corners can swing out between the samples (between_samples.hpp). m is
// a reference point per pair and step fixed before the solve (the pair's
// midpoint, extrapolated from the measured states) so that s stays of the order
// of the cars' size wherever they are on the road. φ and s are extra decision
// variables shared by the two players of the pair; they enter no cost, so the
// potential is unchanged and the game is still a potential game with shared
// constraints. At one instant the eight constraints, in the quadratic-penalty
// group as h = max(0, ·) = 0 (like the product form), are
//     h_i     = max(0, n·(v_i − m) − s + D_A)      i = 0…3, corners of A,
//     h_{4+j} = max(0, s + D_B − n·(w_j − m))      j = 0…3, corners of B,
// each smooth where it is positive, so ½‖h‖² has a locally Lipschitz gradient.
// For a given n the best s balances the two sides, and the best n is the one along
// which the projections overlap least, so with D_A = D_B = D
//     min over (φ, s) of max_j h_j = max(0, D − signed_distance(A, B)/2):
// zero exactly when the rectangles are 2D or more apart, and otherwise half the
// missing distance; a crossing or full overlap is a violation with its depth.
// Why this model and not OBCA's duals (obca.hpp), decided by measurement
// (gpgstack-experiment, deterministic limits, the same scenes and margin, this
// machine): on the merging scene the separating lines took 172–675 evaluations
// per GPG solve on average and never reached the 9000-evaluation limit; the duals
// took 5000–7000, reached the limit in 12–54 of the 55 steps, and 18–40 of their
// plans per run were refused by the independent check. On the overtaking scene
// the duals braked to safe stops in 26–60 of 60 steps (the car never got past the
// slow one) where the lines overtook with every plan applied. Besides: a line is
// one object over a whole step, which gives the bound between samples
// (between_samples.hpp), while the duals describe each instant's faces only; and
// the line's two variables are free, so the decision box gains no bounds and the
// learner's bound complementarity no terms, where OBCA's eight duals per pair are
// bounded below and mostly at that bound.
#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/geometry.hpp"
#include "gpgstack/game/jet.hpp"

#include <array>
#include <cmath>

namespace gpgstack::game {

/// φ and s per pair and step.
inline constexpr int kSeparatorVariables = 2;
/// At one instant: 4 corners of A, then 4 corners of B.
inline constexpr int kSeparatorConstraintsPerPoint = 8;
/// Per pair and step: the eight at the start of the step, then the eight at its end.
inline constexpr int kSeparatorConstraintsPerPair = 2 * kSeparatorConstraintsPerPoint;

/// The line's unit normal n = (cos φ, sin φ), which the evaluator computes once
/// per pair and step (the constraints at both ends of the step and their
/// gradients share it).
template <class T>
std::array<T, 2> separator_normal(const T* sep) {
  using std::cos, std::sin;
  return {T(cos(sep[0])), T(sin(sep[0]))};
}

/// The eight constraints of the pair (A, B) at one instant; a and b are
/// (px, py, ψ) with the headings' cosines and sines given, sep = (φ, s) with its
/// normal n = separator_normal(sep) given, ref = m, margin_a = D_A and
/// margin_b = D_B.
template <class T>
std::array<T, kSeparatorConstraintsPerPoint> separator_constraints(
    const T* a, const T& ca, const T& sa, const VehicleShape& shape_a, const T* b, const T& cb,
    const T& sb, const VehicleShape& shape_b, const std::array<T, 2>& normal, const T* sep,
    const double* ref, double margin_a, double margin_b) {
  const T& nx = normal[0];
  const T& ny = normal[1];
  const T mx(ref[0]), my(ref[1]);
  const auto corners_a = corners_from_heading(a[0], a[1], ca, sa, shape_a);
  const auto corners_b = corners_from_heading(b[0], b[1], cb, sb, shape_b);
  std::array<T, kSeparatorConstraintsPerPoint> out;
  for (int i = 0; i < 4; ++i) {
    const T along_a = nx * (corners_a[i][0] - mx) + ny * (corners_a[i][1] - my);
    const T along_b = nx * (corners_b[i][0] - mx) + ny * (corners_b[i][1] - my);
    out[i] = max_zero(along_a - sep[1] + T(margin_a));
    out[4 + i] = max_zero(sep[1] + T(margin_b) - along_b);
  }
  return out;
}

/// Adds Σ_j w_j·∂h_j of the eight constraints at one instant: ∂/∂(px, py, ψ) of A
/// to grad_a, of B to grad_b, ∂/∂(φ, s) to grad_sep. With n⊥ = (−sin φ, cos φ),
/// r = v − p a corner's offset from its vehicle's reference point and
/// J r = (−r_y, r_x) its derivative in ψ, where z = n·(v_i − m) − s + D_A > 0:
///   ∂z/∂p_A = n, ∂z/∂ψ_A = n·J r_i, ∂z/∂φ = n⊥·(v_i − m), ∂z/∂s = −1;
/// and for B's corners (z = s + D_B − n·(w_j − m)) the same with B's corner and
/// the signs turned. m is a constant. Zero where h_j = 0.
template <class T>
void add_separator_gradient(const T* a, const T& ca, const T& sa, const VehicleShape& shape_a,
                            const T* b, const T& cb, const T& sb, const VehicleShape& shape_b,
                            const std::array<T, 2>& normal, const T* sep, const double* ref,
                            double margin_a, double margin_b, const T* w, T* grad_a, T* grad_b,
                            T* grad_sep) {
  const T& nx = normal[0];
  const T& ny = normal[1];
  const T mx(ref[0]), my(ref[1]);
  const auto corners_a = corners_from_heading(a[0], a[1], ca, sa, shape_a);
  const auto corners_b = corners_from_heading(b[0], b[1], cb, sb, shape_b);
  for (int i = 0; i < 4; ++i) {
    // Corner i of A.
    if (value_of(w[i]) != 0) {
      const T ox = corners_a[i][0] - mx, oy = corners_a[i][1] - my;
      if (value_of(nx * ox + ny * oy - sep[1] + T(margin_a)) > 0) {
        const T rx = corners_a[i][0] - a[0], ry = corners_a[i][1] - a[1];
        grad_a[0] += w[i] * nx;
        grad_a[1] += w[i] * ny;
        grad_a[2] += w[i] * (ny * rx - nx * ry);
        grad_sep[0] += w[i] * (nx * oy - ny * ox);
        grad_sep[1] -= w[i];
      }
    }
    // Corner i of B.
    const T& wb = w[4 + i];
    if (value_of(wb) != 0) {
      const T ox = corners_b[i][0] - mx, oy = corners_b[i][1] - my;
      if (value_of(sep[1] + T(margin_b) - (nx * ox + ny * oy)) > 0) {
        const T rx = corners_b[i][0] - b[0], ry = corners_b[i][1] - b[1];
        grad_b[0] -= wb * nx;
        grad_b[1] -= wb * ny;
        grad_b[2] -= wb * (ny * rx - nx * ry);
        grad_sep[0] -= wb * (nx * oy - ny * ox);
        grad_sep[1] += wb;
      }
    }
  }
}

}  // namespace gpgstack::game
