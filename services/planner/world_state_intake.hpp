#pragma once
// What the planner does with a world state that arrives: refuses it (stamped too
// far from this clock, or not the game's: counted and logged), answers it, sends
// the last plan again (the same cycle: perception resends until every planner
// has answered, lockstep), drops it (older than the last answered), or answers
// it as the first of a new run (a lower cycle stamped later: perception
// restarted, and the car starts over).
#include "planner_counters.hpp"

#include "gpgstack/car/car.hpp"
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/messages/world_state.hpp"
#include "gpgstack/service/clock.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <cstdint>
#include <optional>

namespace gpgstack::planner {

class WorldStateIntake {
 public:
  enum class Action { Answer, Refused, Repeated, Stale };

  WorldStateIntake(const game::GameDefinition& def, std::chrono::milliseconds max_stamp_skew,
                   const service::Clock& clock, spdlog::logger& log, PlannerCounters& counters);

  /// Checks `world` and converts it into `state` (its storage reused); tells
  /// `car` of a new run. Counts refused, stale and new-run states.
  Action take(const messages::WorldState& world, car::Car& car, conversions::GameState& state);
  /// `world` is answered, having arrived at `arrival`: the last state now.
  void answering(const messages::WorldState& world, std::chrono::steady_clock::time_point arrival);
  /// The last answered state's stamp (nothing before the first).
  const std::optional<std::int64_t>& last_stamp_ns() const { return last_stamp_ns_; }
  /// Whether no state was answered for longer than `timeout` (after the first).
  bool silent_for(std::chrono::milliseconds timeout) const;

 private:
  const game::GameDefinition& def_;
  std::chrono::milliseconds max_stamp_skew_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  PlannerCounters& counters_;
  std::optional<std::int64_t> last_stamp_ns_;
  std::chrono::steady_clock::time_point last_arrival_{};
};

}  // namespace gpgstack::planner
