#include "gpgstack/solver/box.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace gpgstack::solver {

Box Box::unbounded(Index n) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {Vec::Constant(n, -inf), Vec::Constant(n, inf)};
}

Box Box::uniform(Index n, double lower, double upper) {
  return {Vec::Constant(n, lower), Vec::Constant(n, upper)};
}

std::string Box::check(std::string_view what) const {
  std::ostringstream err;
  if (lower.size() != upper.size()) {
    err << what << ": lower bound has " << lower.size() << " components, upper bound "
        << upper.size();
    return err.str();
  }
  for (Index i = 0; i < lower.size(); ++i) {
    const double l = lower[i], u = upper[i];
    if (std::isnan(l) || std::isnan(u)) {
      err << what << "[" << i << "]: bound is NaN";
    } else if (l > u) {
      err << what << "[" << i << "]: lower bound " << l << " exceeds upper bound " << u;
    } else if (l == std::numeric_limits<double>::infinity() ||
               u == -std::numeric_limits<double>::infinity()) {
      err << what << "[" << i << "]: empty interval [" << l << ", " << u << "]";
    } else {
      continue;
    }
    return err.str();
  }
  return {};
}

void project(const Box& box, crvec z, rvec out) { out = z.cwiseMax(box.lower).cwiseMin(box.upper); }

void projection_difference(const Box& box, crvec z, rvec out) {
  out = z - z.cwiseMax(box.lower).cwiseMin(box.upper);
}

}  // namespace gpgstack::solver
