#include "gpgstack/service/world_state_order.hpp"

namespace gpgstack::service {

StateOrder order_of(std::uint64_t cycle, std::int64_t stamp_ns,
                    const std::optional<LastState>& last) {
  if (!last) return StateOrder::First;
  if (cycle > last->cycle) return StateOrder::Next;
  if (cycle == last->cycle) return StateOrder::Repeat;
  return stamp_ns > last->stamp_ns ? StateOrder::NewRun : StateOrder::Stale;
}

const char* to_string(StateOrder order) {
  switch (order) {
    case StateOrder::First: return "first";
    case StateOrder::Next: return "next";
    case StateOrder::Repeat: return "repeat";
    case StateOrder::Stale: return "stale";
    case StateOrder::NewRun: return "new run";
  }
  return "?";
}

}  // namespace gpgstack::service
