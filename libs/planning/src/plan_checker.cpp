#include "gpgstack/planning/plan_checker.hpp"

#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/separation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gpgstack::planning {

PlanChecker::PlanChecker(const game::GameDefinition& def, PlanCheckOptions options)
    : def_(def), options_(options), path_stop_(def.horizon) {
  if (!(options_.margin >= 0.0))
    throw std::invalid_argument("plan check: margin " + std::to_string(options_.margin) +
                                " m must be 0 or more");
  if (options_.substeps < 1)
    throw std::invalid_argument("plan check: substeps " + std::to_string(options_.substeps) +
                                " must be at least 1");
  if (options_.max_tail_steps < 0)
    throw std::invalid_argument("plan check: max_tail_steps " +
                                std::to_string(options_.max_tail_steps) + " must be 0 or more");
  pairs_ = def.pairs_with_a_player();
  required_.resize(pairs_.size());
  x_.resize(def.vehicles.size());
  corners_.resize(def.vehicles.size());
  tail_obstacle_.resize(def.vehicles.size());
  tail_start_.resize(def.vehicles.size());
  path_.resize(4 * (static_cast<std::size_t>(def.horizon) + 1));
}

void PlanChecker::measure(double time_s) {
  for (std::size_t v = 0; v < x_.size(); ++v)  // once per vehicle, not per pair
    corners_[v] = game::corners(x_[v][0], x_[v][1], x_[v][2], def_.vehicles[v].shape);
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    const auto [a, b] = pairs_[q];
    const double d = game::signed_distance(corners_[static_cast<std::size_t>(a)],
                                           corners_[static_cast<std::size_t>(b)]);
    if (time_s == 0.0) {
      // Nothing changes the present: a pair already closer than the margin must
      // only not come closer still.
      required_[q] = std::min(options_.margin, d);
      continue;
    }
    record(q, d, time_s, false);
  }
}

void PlanChecker::record(std::size_t pair, double d, double time_s, bool while_braking) {
  ++result_.points_checked;
  if (d < required_[pair]) result_.passed = false;
  if (d < result_.min_distance) {
    result_.min_distance = d;
    result_.vehicle_a = pairs_[pair][0];
    result_.vehicle_b = pairs_[pair][1];
    result_.time_s = time_s;
    result_.while_braking = while_braking;
  }
}

void PlanChecker::measure_tail(int braking_vehicle, double time_s) {
  const auto e = static_cast<std::size_t>(braking_vehicle);
  corners_[e] = game::corners(x_[e][0], x_[e][1], x_[e][2], def_.vehicles[e].shape);
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    const auto [a, b] = pairs_[q];
    if (a != braking_vehicle && b != braking_vehicle) continue;
    const auto o = static_cast<std::size_t>(a == braking_vehicle ? b : a);
    if (!tail_obstacle_[o]) continue;
    corners_[o] = game::corners(x_[o][0], x_[o][1], x_[o][2], def_.vehicles[o].shape);
    record(q, game::signed_distance(corners_[e], corners_[o]), time_s, true);
  }
}

void PlanChecker::braking_tail(const game::GameLayout& layout,
                               const std::vector<Eigen::Vector2d>& held, solver::crvec u,
                               BrakingTail tail) {
  const int braking_vehicle = tail.vehicle;
  const auto e = static_cast<std::size_t>(braking_vehicle);
  const game::Vehicle& car = def_.vehicles[e];
  const double h = def_.ts / options_.substeps;
  // The obstacles ahead of the car where its braking begins: what it would drive
  // into, not what would drive into it.
  const Eigen::Vector4d& start = tail_start_[e];
  const Eigen::Vector2d heading(std::cos(start[2]), std::sin(start[2]));
  for (std::size_t v = 0; v < x_.size(); ++v) {
    const Eigen::Vector2d towards(tail_start_[v][0] - start[0], tail_start_[v][1] - start[1]);
    tail_obstacle_[v] = !layout.is_player(static_cast<int>(v)) && towards.dot(heading) > 0.0;
    x_[v] = tail_start_[v];
  }
  // Along the plan's path from the stage where the braking begins.
  const int from = tail.from_stage;
  const double* steering = game::input_size(car.dynamics) >= 2 && from < def_.horizon
                               ? u.data() + layout.input_index(braking_vehicle, from) + 1
                               : nullptr;
  path_stop_.set_path(path_.data() + 4 * static_cast<std::size_t>(from), 4, steering,
                      static_cast<std::size_t>(game::input_size(car.dynamics)), def_.horizon - from,
                      def_.ts);
  for (int k = 0; k < options_.max_tail_steps && x_[e][3] > 0.0; ++k) {
    const Eigen::Vector2d stop = path_stop_.input(car, def_.ts, x_[e], options_.safe_stop);
    const double v_before = x_[e][3];
    for (int s = 1; s <= options_.substeps; ++s) {
      x_[e] = game::rk4_step<double>(car.dynamics, car.dynamics_parameters, h, x_[e], stop.data());
      x_[e][3] = std::max(x_[e][3], 0.0);  // RK4's overshoot of a full stop
      for (std::size_t v = 0; v < x_.size(); ++v)
        if (tail_obstacle_[v]) {
          const game::Vehicle& veh = def_.vehicles[v];
          x_[v] = game::rk4_step<double>(veh.dynamics, veh.dynamics_parameters, h, x_[v],
                                         held[v].data());
        }
      measure_tail(braking_vehicle,
                   def_.ts * (tail.from_stage + k + static_cast<double>(s) / options_.substeps));
    }
    path_stop_.advance(v_before, x_[e][3], def_.ts);
  }
}

const PlanCheckResult& PlanChecker::check(const game::GameLayout& layout,
                                          const std::vector<Eigen::Vector4d>& states,
                                          const std::vector<Eigen::Vector2d>& held, solver::crvec u,
                                          BrakingTail tail) {
  if (states.size() != def_.vehicles.size() || held.size() != def_.vehicles.size())
    throw std::invalid_argument("plan check: " + std::to_string(states.size()) + " states and " +
                                std::to_string(held.size()) + " held inputs for " +
                                std::to_string(def_.vehicles.size()) + " vehicles");
  if (tail.vehicle >= static_cast<int>(def_.vehicles.size()) ||
      (tail.vehicle >= 0 && !layout.is_player(tail.vehicle)))
    throw std::invalid_argument("plan check: the braking vehicle " + std::to_string(tail.vehicle) +
                                " is not a player");
  if (tail.vehicle >= 0 && (tail.from_stage < 0 || tail.from_stage > def_.horizon))
    throw std::invalid_argument("plan check: braking from stage " +
                                std::to_string(tail.from_stage) + ", outside the horizon of " +
                                std::to_string(def_.horizon));
  result_ = {};
  result_.passed = true;
  result_.min_distance = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < x_.size(); ++v) x_[v] = states[v];
  const double h = def_.ts / options_.substeps;
  measure(0.0);
  const auto keep_path = [&](int k) {  // the braking vehicle's state at sample k
    if (tail.vehicle < 0) return;
    const Eigen::Vector4d& x = x_[static_cast<std::size_t>(tail.vehicle)];
    for (int i = 0; i < 4; ++i) path_[4 * static_cast<std::size_t>(k) + i] = x[i];
  };
  keep_path(0);
  for (int k = 0; k < def_.horizon; ++k) {
    if (k == tail.from_stage) tail_start_ = x_;  // sizes equal: no allocation
    for (int s = 1; s <= options_.substeps; ++s) {
      for (std::size_t v = 0; v < x_.size(); ++v) {
        const game::Vehicle& veh = def_.vehicles[v];
        const int vi = static_cast<int>(v);
        const double* input =
            layout.is_player(vi) ? u.data() + layout.input_index(vi, k) : held[v].data();
        x_[v] = game::rk4_step<double>(veh.dynamics, veh.dynamics_parameters, h, x_[v], input);
      }
      measure(def_.ts * (k + static_cast<double>(s) / options_.substeps));
    }
    keep_path(k + 1);
  }
  if (tail.vehicle >= 0) {
    if (tail.from_stage == def_.horizon) tail_start_ = x_;
    braking_tail(layout, held, u, tail);
  }
  return result_;
}

}  // namespace gpgstack::planning
