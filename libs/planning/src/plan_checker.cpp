#include "gpgstack/planning/plan_checker.hpp"

#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/separation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace gpgstack::planning {

PlanChecker::PlanChecker(const game::GameDefinition& def, PlanCheckOptions options)
    : def_(def), options_(options) {
  if (!(options_.margin >= 0.0))
    throw std::invalid_argument("plan check: margin " + std::to_string(options_.margin) +
                                " m must be 0 or more");
  if (options_.substeps < 1)
    throw std::invalid_argument("plan check: substeps " + std::to_string(options_.substeps) +
                                " must be at least 1");
  pairs_ = def.pairs_with_a_player();
  required_.resize(pairs_.size());
  x_.resize(def.vehicles.size());
  corners_.resize(def.vehicles.size());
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
    ++result_.points_checked;
    if (d < required_[q]) result_.passed = false;
    if (d < result_.min_distance) {
      result_.min_distance = d;
      result_.vehicle_a = a;
      result_.vehicle_b = b;
      result_.time_s = time_s;
    }
  }
}

const PlanCheckResult& PlanChecker::check(const game::GameLayout& layout,
                                          const std::vector<Eigen::Vector4d>& states,
                                          const std::vector<Eigen::Vector2d>& held,
                                          solver::crvec u) {
  if (states.size() != def_.vehicles.size() || held.size() != def_.vehicles.size())
    throw std::invalid_argument("plan check: " + std::to_string(states.size()) + " states and " +
                                std::to_string(held.size()) + " held inputs for " +
                                std::to_string(def_.vehicles.size()) + " vehicles");
  result_ = {};
  result_.passed = true;
  result_.min_distance = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < x_.size(); ++v) x_[v] = states[v];
  const double h = def_.ts / options_.substeps;
  measure(0.0);
  for (int k = 0; k < def_.horizon; ++k)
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
  return result_;
}

}  // namespace gpgstack::planning
