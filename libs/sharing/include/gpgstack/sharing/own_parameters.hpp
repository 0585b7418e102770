#pragma once
// What an autonomous car shares about itself, and how a receiver checks that it
// describes that car of its own game and takes its cost weights.
//
// Only the cost weights can differ between two cars' games: they are what the
// other cars would otherwise have to learn. The rest (collision parameter, road
// margin, input bounds, size) is the game's structure, which both games must
// have alike for the two cars to solve the same game; a receiver refuses a value
// whose structure differs from its game's instead of solving another game.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"

#include <string>
#include <vector>

namespace gpgstack::sharing {

/// Vehicle `vehicle` of `def` with the parameters θ: its cost weights (its
/// entries of θ, in θ's order), the collision model's parameter (ε of the product
/// form, the exact model's margin), its road margin (0: its corners are kept on
/// the road, the game's only road constraint), its input bounds and its size. The
/// stamps, version and validity are the sender's to set.
messages::VehicleParameters own_parameters(const game::GameDefinition& def, int vehicle,
                                           const std::vector<double>& theta);

/// Empty when `m` describes vehicle m.vehicle_id of `def` as the game has it: an
/// autonomous player with as many cost weights as it has parameters and the same
/// structure (within 1e-9); else the first difference, named.
std::string game_mismatch(const game::GameDefinition& def, const messages::VehicleParameters& m);

/// Writes m's cost weights into m.vehicle_id's entries of θ (m must pass
/// game_mismatch). Returns whether an entry changed.
bool write_cost_weights(const game::GameDefinition& def, const messages::VehicleParameters& m,
                        std::vector<double>& theta);

}  // namespace gpgstack::sharing
