#pragma once
// Moves a stage-major plan one step forward: stage k+1 becomes stage k and the
// last stage is filled with a given value. Used for warm starts (inputs: 0,
// multipliers: 0, penalties: their initial value) and, by the planner service,
// for the fallback plan published when a solve misses its deadline.
#include "gpgstack/solver/types.hpp"

namespace gpgstack::planning {

/// v holds `stages` blocks of `block` entries, starting at `offset`. Shifts them
/// by one block and sets the last block to `fill`. No allocation.
void shift_stages(solver::rvec v, solver::Index offset, solver::Index block, int stages,
                  double fill);

}  // namespace gpgstack::planning
