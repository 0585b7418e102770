#pragma once
// Whether a run did what its autonomous cars are in the scene for: each car's
// goal (scenario::Goal) completed and at which step, how far it drove and how
// long it stood. Safety figures alone cannot tell a car that kept its margin by
// stopping from one that merged; these can.
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gpgstack::simulation {

/// Below this speed a car counts as standing, m/s.
inline constexpr double kSlowSpeed = 0.5;

struct CarProgress {
  int vehicle = -1;
  bool has_goal = false;
  bool completed = false;
  int completed_step = -1;    ///< first step at which the goal held; −1: never
  double distance = 0.0;      ///< path length driven, m
  double slow_seconds = 0.0;  ///< time spent below kSlowSpeed, s
  Eigen::Vector4d final_state = Eigen::Vector4d::Zero();  ///< x of the last step
};

/// Whether `goal` holds at the states of one step, for the car goal.vehicle.
bool goal_holds(const scenario::Scenario& scenario, const scenario::Goal& goal,
                const std::vector<Eigen::Vector4d>& states);

/// Progress of every vehicle in `cars` over a run's states (one entry per step,
/// all vehicles), sampled every ts seconds. A car without a goal gets
/// has_goal = false and the distance and standing time only.
std::vector<CarProgress> measure_progress(const scenario::Scenario& scenario,
                                          const std::vector<int>& cars,
                                          const std::vector<std::vector<Eigen::Vector4d>>& states);

/// The same for a closed-loop run's autonomous cars (RunResult::autonomous_players).
std::vector<CarProgress> measure_progress(const scenario::Scenario& scenario, const RunResult& run);

/// What the tables print of a car's goal: "no goal", "done, step N" or "NOT DONE".
std::string goal_verdict(bool has_goal, bool completed, int completed_step);

}  // namespace gpgstack::simulation
