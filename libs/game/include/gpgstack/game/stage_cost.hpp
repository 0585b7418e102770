#pragma once
// One stage of a game's cost for scalar type T: all players' private terms
// (only_player < 0) or those of players[only_player], plus the shared terms.
// state(v) and input(v) give pointers to vehicle v's state (4 entries) and input
// at that stage. Used on predicted trajectories (GpgEvaluator) and on measured
// states (closed-loop metrics).
#include "gpgstack/game/cost_terms.hpp"
#include "gpgstack/game/game_definition.hpp"

#include <vector>

namespace gpgstack::game {

template <class T, class StateOf, class InputOf>
T stage_cost(const GameDefinition& def, const std::vector<double>& theta, StateOf&& state,
             InputOf&& input, int only_player) {
  T cost(0.0);
  auto add = [&](const CostTerm& term) {
    const TermSupport s = support(term);
    const int second = s.second >= 0 ? s.second : s.first;
    cost += T(weight_value(weight_of(term), theta)) *
            feature<T>(term, state(s.first), state(second), input(s.first),
                       def.vehicles[s.first].shape, def.vehicles[second].shape);
  };
  for (const auto& [owner, term] : def.private_terms)
    if (only_player < 0 || def.players[static_cast<std::size_t>(only_player)] == owner) add(term);
  for (const CostTerm& term : def.shared_terms) add(term);
  return cost;
}

}  // namespace gpgstack::game
