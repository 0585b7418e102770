#pragma once
// How a world state follows the last one a service took, by cycle and stamp: the
// next cycle, a lockstep repeat, a stale (reordered or late) state, or the first
// state of a new run. A new run is a lower cycle with a newer stamp: perception
// was restarted (kill, crash, supervisor) and replays from cycle 0, and a service
// that took it for stale would refuse every state until the new run overtook the
// old cycle number.
#include <cstdint>
#include <optional>

namespace gpgstack::service {

enum class StateOrder {
  First,   ///< no state before
  Next,    ///< a later cycle (gaps included)
  Repeat,  ///< the same cycle again (lockstep resends it until every planner answers)
  Stale,   ///< an earlier cycle, stamped no later than the last: an old state delivered late
  NewRun,  ///< an earlier cycle stamped later than the last: perception started again
};

struct LastState {
  std::uint64_t cycle = 0;
  std::int64_t stamp_ns = 0;
};

StateOrder order_of(std::uint64_t cycle, std::int64_t stamp_ns,
                    const std::optional<LastState>& last);

const char* to_string(StateOrder order);

}  // namespace gpgstack::service
