#include "gpgstack/planning/plan_shifter.hpp"

namespace gpgstack::planning {

void shift_stages(solver::rvec v, solver::Index offset, solver::Index block, int stages,
                  double fill) {
  if (block == 0 || stages == 0) return;
  const solver::Index len = block * (stages - 1);
  // Forward copy within one buffer: each element moves towards the front.
  for (solver::Index i = 0; i < len; ++i) v[offset + i] = v[offset + i + block];
  v.segment(offset + len, block).setConstant(fill);
}

}  // namespace gpgstack::planning
