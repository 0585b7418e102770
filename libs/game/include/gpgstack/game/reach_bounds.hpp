#pragma once
// Which vehicle pairs can interact within one solve (exact collision model).
// Every pair the scenario lists carries sixteen separator constraints per step,
// and each evaluation of the game pays for them whether or not the two vehicles
// can come near each other. Before a solve the measured states bound where every
// vehicle can be over the horizon: an obstacle follows its own fixed trajectory;
// a player's reference point moves at most D = |v0|·T + A·T²/2 (speed_bound: its
// largest acceleration input A, friction only slowing it), along its heading for
// a double integrator (ψ is constant), in any direction for a kinematic bicycle.
// If the axis-aligned boxes holding all of two vehicles' reachable rectangles are
// further apart than the pair's margins, one axis-aligned line separates every
// pose either can take, at every step and with the margins: the pair's
// constraints can be met by a separator whatever the inputs, so the solve leaves
// them out and its cost grows with the pairs that can interact, not with all pairs.
#include "gpgstack/game/game_definition.hpp"

#include <Eigen/Core>

namespace gpgstack::game {

/// An axis-aligned box [x_lo, x_hi] × [y_lo, y_hi], m; empty() holds nothing.
struct ReachBox {
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
  static ReachBox empty();
};

/// Grows `box` to hold the vehicle's rectangle at the pose (px, py, ψ): an
/// obstacle's box is that of its poses over the horizon.
void include_pose(ReachBox& box, const Vehicle& vehicle, double px, double py, double psi);

/// The box holding the rectangle of a player at every pose it can reach within
/// `duration` seconds from x0 with its inputs in their bounds.
ReachBox reachable_box(const Vehicle& vehicle, const Eigen::Vector4d& x0, double duration);

/// The Euclidean distance between two boxes (0 where they overlap), m.
double box_distance(const ReachBox& a, const ReachBox& b);

}  // namespace gpgstack::game
