#pragma once
// A box {z : lower <= z <= upper} with possibly infinite bounds: the set C of the
// decision variables and the set D of the ALM constraints.
#include "gpgstack/solver/types.hpp"

#include <string>
#include <string_view>

namespace gpgstack::solver {

struct Box {
  Vec lower;
  Vec upper;

  /// The box R^n: every bound infinite.
  static Box unbounded(Index n);
  /// The box [lower, upper]^n with the same bounds on every component.
  static Box uniform(Index n, double lower, double upper);

  Index size() const { return lower.size(); }

  /// Empty string when the box is well formed (sizes agree, no NaN bound,
  /// lower <= upper, lower < +inf, upper > -inf); otherwise says what is wrong,
  /// naming `what` and the first offending component.
  std::string check(std::string_view what) const;
};

/// out = Π_box(z), component-wise clamp. `out` may alias `z`.
void project(const Box& box, crvec z, rvec out);

/// The distance vector z − Π_box(z).
void projection_difference(const Box& box, crvec z, rvec out);

}  // namespace gpgstack::solver
