#pragma once
// Prints one line per solve so a test log shows iterations and times.
#include "gpgstack/solver/alm_solver.hpp"

#include <cstdio>
#include <string_view>

namespace gpgstack::solver::testing {

inline void report(std::string_view name, const AlmStats& s) {
  std::printf(
      "[solve] %-28.*s %-14.*s outer %3d inner %5d  eps %.2e delta %.2e delta_qp %.2e  f %.10g  "
      "%.3f ms\n",
      static_cast<int>(name.size()), name.data(), static_cast<int>(to_string(s.status).size()),
      to_string(s.status).data(), s.outer_iterations, s.inner.iterations, s.epsilon, s.delta,
      s.delta_penalty, s.objective, s.elapsed.count() * 1e3);
}

inline void report(std::string_view name, const PanocStats& s) {
  std::printf("[solve] %-28.*s %-14.*s iterations %5d  eps %.2e  psi %.10g  %.3f ms\n",
              static_cast<int>(name.size()), name.data(),
              static_cast<int>(to_string(s.status).size()), to_string(s.status).data(),
              s.iterations, s.epsilon, s.objective, s.elapsed.count() * 1e3);
}

}  // namespace gpgstack::solver::testing
