#pragma once
// The independent check of a plan, before it is applied: every vehicle is rolled
// out from the measured states under the plan's inputs (the players') or its held
// input (the others'), in RK4 sub-steps of ts / substeps, and every pair of
// vehicles of which one decides must stay at least `margin` apart at every sample
// and sub-step after the present, by the exact signed distance of their
// rectangles (game::signed_distance). A pair already closer than the margin must
// not come closer than it is. It does not
// use the game's collision constraints, so it sees what they cannot (the paper's
// product form reports crossing and full overlaps as feasible).
//
//   PlanChecker check(def, {.margin = 0.3});
//   const PlanCheckResult& r = check.check(problem.layout(), states, held, u);
//   if (!r.passed) use_the_fallback(r.vehicle_a, r.vehicle_b, r.time_s, r.min_distance);
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/game/game_layout.hpp"
#include "gpgstack/solver/types.hpp"

#include <Eigen/Core>

#include <vector>

namespace gpgstack::planning {

struct PlanCheckOptions {
  /// Smallest distance allowed between any two vehicles' rectangles, m.
  double margin = 0.3;
  /// Points checked per step: the sample and substeps − 1 between it and the next.
  /// (The corners of a turning car swing between samples; 4 sub-steps of the
  /// paper's 0.2 s step at 5 m/s are 0.25 m apart.)
  int substeps = 4;
};

struct PlanCheckResult {
  bool passed = true;
  double min_distance = 0.0;  ///< smallest signed distance after the present, m (negative: overlap)
  int vehicle_a = -1, vehicle_b = -1;  ///< the pair where it was found
  double time_s = 0.0;                 ///< and when, from the measured states
  int points_checked = 0;
};

class PlanChecker {
 public:
  /// Throws std::invalid_argument for a margin below 0 or substeps below 1.
  PlanChecker(const game::GameDefinition& def, PlanCheckOptions options = {});

  /// Checks the plan u (the game's decision vector) from the measured states;
  /// `held`: the inputs the non-players hold over the horizon. Allocates nothing
  /// after the first call.
  const PlanCheckResult& check(const game::GameLayout& layout,
                               const std::vector<Eigen::Vector4d>& states,
                               const std::vector<Eigen::Vector2d>& held, solver::crvec u);

 private:
  void measure(double time_s);

  const game::GameDefinition& def_;
  PlanCheckOptions options_;
  std::vector<std::array<int, 2>> pairs_;  // every pair of which one vehicle decides
  std::vector<double> required_;           // per pair: min(margin, its distance now)
  std::vector<Eigen::Vector4d> x_;
  std::vector<std::array<Eigen::Vector2d, 4>> corners_;  // of each vehicle at the point checked
  PlanCheckResult result_;
};

}  // namespace gpgstack::planning
