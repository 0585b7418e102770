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
// The braking tail: a car that gets no newer plan applies this one for a few
// stages (GameDefinition::fallback_stages) and then brakes along the plan's path
// (PathStop). So, given the plan's vehicle and the stage where its braking would
// begin, the check also rolls that out: the vehicle brakes from where the plan has
// it at that stage, steering as the plan steers along its path, until it stands,
// the obstacles move on by their models, and it must stop short of every obstacle
// ahead of it by the same margin. A plan that keeps its speed toward a stationary
// car passes every sample of its horizon and can still leave the car no room to
// stop once plans are lost. Humans and the other players are not in the tail: they
// react, and nothing says how; nor are obstacles behind the car (braking ahead of
// one is its driver's to see).
//
//   PlanChecker check(def, {.margin = 0.3});
//   const PlanCheckResult& r = check.check(problem.layout(), states, held, u);
//   if (!r.passed) use_the_fallback(r.vehicle_a, r.vehicle_b, r.time_s, r.min_distance);
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/game/game_layout.hpp"
#include "gpgstack/planning/path_stop.hpp"
#include "gpgstack/planning/safe_stop.hpp"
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
  /// The braking tail ends when the vehicle stands or after this many steps (10 s
  /// at the scenarios' 0.2 s: 2 m/s² stops a car from 20 m/s within it).
  int max_tail_steps = 50;
  /// How the vehicle brakes in the tail: the safe stop's deceleration, along the
  /// plan's path (PathStop), then its steering past the path's end.
  SafeStopOptions safe_stop = {};
};

struct PlanCheckResult {
  bool passed = true;
  double min_distance = 0.0;  ///< smallest signed distance after the present, m (negative: overlap)
  int vehicle_a = -1, vehicle_b = -1;  ///< the pair where it was found
  double time_s = 0.0;                 ///< and when, from the measured states
  /// The point found was in the braking tail.
  bool while_braking = false;
  int points_checked = 0;
};

/// Whose contingency check() also rolls out (the braking tail, above).
struct BrakingTail {
  int vehicle = -1;    ///< the player whose plan it is; −1: no tail
  int from_stage = 0;  ///< the stage where its braking begins, 0 … horizon
};

class PlanChecker {
 public:
  /// Throws std::invalid_argument for a margin below 0, substeps below 1 or a
  /// negative max_tail_steps.
  PlanChecker(const game::GameDefinition& def, PlanCheckOptions options = {});

  /// Checks the plan u (the game's decision vector) from the measured states;
  /// `held`: the inputs the non-players hold (also in the tail). `tail`: the
  /// braking tail to check as well. Allocates nothing after the first call. Throws
  /// std::invalid_argument for sizes that are not the game's, or a tail of a
  /// vehicle that is not a player or from a stage outside the horizon.
  const PlanCheckResult& check(const game::GameLayout& layout,
                               const std::vector<Eigen::Vector4d>& states,
                               const std::vector<Eigen::Vector2d>& held, solver::crvec u,
                               BrakingTail tail = {});
  /// The braking vehicle's states at the samples of the last check() with a tail
  /// ((horizon + 1) × 4, px, py, ψ, v): the path its braking tail kept to.
  const std::vector<double>& tail_vehicle_path() const { return path_; }

 private:
  void measure(double time_s);
  /// Counts one point of pair `pair` at distance d.
  void record(std::size_t pair, double d, double time_s, bool while_braking);
  /// The tail's points: the braking vehicle against the obstacles ahead of it.
  void measure_tail(int braking_vehicle, double time_s);
  void braking_tail(const game::GameLayout& layout, const std::vector<Eigen::Vector2d>& held,
                    solver::crvec u, BrakingTail tail);

  const game::GameDefinition& def_;
  PlanCheckOptions options_;
  std::vector<std::array<int, 2>> pairs_;  // every pair of which one vehicle decides
  std::vector<double> required_;           // per pair: min(margin, its distance now)
  std::vector<Eigen::Vector4d> x_;
  std::vector<std::array<Eigen::Vector2d, 4>> corners_;  // of each vehicle at the point checked
  std::vector<char> tail_obstacle_;          // per vehicle: moved and checked in the tail
  std::vector<Eigen::Vector4d> tail_start_;  // the states where the braking begins
  std::vector<double> path_;                 // the braking vehicle's states at the samples
  PathStop path_stop_;
  PlanCheckResult result_;
};

}  // namespace gpgstack::planning
