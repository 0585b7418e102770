#pragma once
// Limited-memory BFGS in a ring buffer, applied with the two-loop recursion.
// PANOC uses it on the forward–backward residual: pairs s = Δx, y = −Δp.
#include "gpgstack/solver/types.hpp"

#include <limits>
#include <string>
#include <vector>

namespace gpgstack::solver {

class Lbfgs {
 public:
  struct Options {
    /// Number of (s, y) pairs kept.
    int memory = 20;
    /// Curvature safeguard: a pair is rejected unless yᵀs > min_curvature · sᵀs.
    double min_curvature = std::numeric_limits<double>::epsilon();
    /// A pair with sᵀs at or below this is rejected (no information in it).
    double min_step_squared =
        std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
    /// Cautious BFGS (Li–Fukushima): also require yᵀs/sᵀs ≥ ϵ·‖r‖^α, where r is
    /// the residual at the new point. Off with ϵ = 0 (the default).
    double cautious_epsilon = 0.0;
    double cautious_alpha = 1.0;

    /// Empty when valid, else the name of the offending field and why.
    std::string check() const;
  };

  Lbfgs() = default;
  explicit Lbfgs(const Options& options) : options_(options) {}

  /// Sets the options and (re)allocates for dimension n when it or the memory
  /// changed. Forgets all pairs.
  void configure(Index n, const Options& options);
  /// Forgets all pairs; keeps storage.
  void reset();

  /// Offers a pair; returns whether it passed the curvature safeguard and was stored.
  /// `residual_norm` is used only by the cautious test.
  bool update(crvec s, crvec y, double residual_norm = 0.0);

  /// q = H·v with H the current inverse-Jacobian estimate. Returns false (and
  /// leaves q untouched) when no pair is stored. q must not alias v.
  bool apply(crvec v, rvec q);

  /// Stores a pair without the curvature test (the structured direction tests the
  /// curvature on the free components when it applies the pairs). Refuses only
  /// non-finite pairs and s = 0.
  bool force_update(crvec s, crvec y);

  /// q_J = H_JJ·v_J over the components where free[i] is true, q = 0 elsewhere:
  /// the two-loop recursion with every inner product restricted to J, skipping
  /// the pairs whose restricted curvature fails the safeguard. Returns false when
  /// no pair survives (q untouched). q must not alias v.
  bool apply_masked(crvec v, const std::vector<bool>& free, rvec q);

  /// Multiplies every stored y by `factor` (and 1/yᵀs accordingly): keeps the
  /// pairs of the FB-residual L-BFGS valid when PANOC's step size γ changes, since
  /// the residual p scales with γ.
  void scale_y(double factor);

  int stored_pairs() const { return count_; }
  const Options& options() const { return options_; }

 private:
  Options options_;
  Mat s_;           // n × memory
  Mat y_;           // n × memory
  Vec rho_;         // 1 / yᵀs
  Vec alpha_;       // two-loop scratch
  Vec rho_masked_;  // 1 / (yᵀs)_J of the pairs, 0 where skipped
  int newest_ = -1;
  int count_ = 0;
};

}  // namespace gpgstack::solver
