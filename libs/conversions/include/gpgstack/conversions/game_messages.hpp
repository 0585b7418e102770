#pragma once
// The one place where game types (libs/game, libs/solver) become DDS domain messages
// (libs/messages) and back. Every service converts through it, so a vehicle is the
// same vehicle, a role the same role and an input the same input on both sides of
// a topic.
//
// Vehicle ids on the wire are the vehicles' indices in the scenario's vehicle list.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/game/game_layout.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/world_state.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace gpgstack::conversions {

messages::VehicleRole to_message(game::VehicleRole role);
/// Throws std::invalid_argument for a value outside the enum (a cast integer).
game::VehicleRole from_message(messages::VehicleRole role);

/// The world as the game sees it: one state and one held input per vehicle of the
/// game, in the game's vehicle order.
struct GameState {
  std::vector<Eigen::Vector4d> states;
  std::vector<Eigen::Vector2d> last_inputs;
};

/// The states of every vehicle of `def` as a world-state message (id = index).
messages::WorldState to_world_state(const game::GameDefinition& def, const GameState& state,
                                    std::uint64_t cycle, std::int64_t stamp_ns);

/// The game's view of a world state. Throws std::invalid_argument naming the first
/// mismatch: a vehicle of the game missing or given twice, an id the game does not
/// know, a role or a size that differs from the game's, a non-finite value.
GameState from_world_state(const game::GameDefinition& def, const messages::WorldState& world);
/// The same into `out`, reusing its storage: allocates nothing once `out` has held
/// a state of this game (the planner's cycle). On a throw `out` is unspecified.
void from_world_state(const game::GameDefinition& def, const messages::WorldState& world,
                      GameState& out);

/// The inputs of `vehicle` (a player) in the game's decision vector u, as the plan
/// message carries them: N × 2, stage-major, zero-padded past the model's inputs.
std::vector<double> plan_inputs(const game::GameLayout& layout, int vehicle, const solver::Vec& u);
/// The same into `out`, reusing its storage.
void plan_inputs(const game::GameLayout& layout, int vehicle, const solver::Vec& u,
                 std::vector<double>& out);
/// The first-stage input of a plan message (zero-padded to two entries).
Eigen::Vector2d first_input(const messages::Plan& plan);

/// The solver figures a plan carries, from the solve that produced it.
messages::SolverFigures solver_figures(const solver::AlmStats& stats);

}  // namespace gpgstack::conversions
