#pragma once
// Whether the planners of several autonomous cars solved the same game: for every
// cycle that two planners both answered with a solved plan, the largest
// difference between their predictions of each vehicle both predict. With
// vehicle-to-vehicle sharing the cars know each other's costs and solve one game
// (the paper's normalized Nash equilibrium), so the predictions agree to solver
// tolerance; without it each car solves its own guess of the game.
#include "gpgstack/messages/plan.hpp"

#include <cstdint>
#include <vector>

namespace gpgstack::records {

struct PlanAgreement {
  struct Entry {
    int planner_a = 0, planner_b = 0;  ///< the planning vehicles, a < b
    int vehicle = 0;                   ///< the predicted vehicle
    std::uint64_t cycles = 0;          ///< cycles both answered with a solved plan
    /// Largest |difference| of a predicted state entry (px, py [m], heading [rad],
    /// speed [m/s]) over those cycles, and the cycle where.
    double max_difference = 0.0;
    std::uint64_t worst_cycle = 0;
  };
  std::vector<Entry> entries;  ///< by planner pair, then vehicle
};

/// The agreement of the solved plans in `plans` (any order; a plan sent again for
/// the same cycle counts once).
PlanAgreement plan_agreement(const std::vector<messages::Plan>& plans);

}  // namespace gpgstack::records
