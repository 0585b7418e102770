#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/world_state.hpp"

namespace gpgstack::messages {

const char* to_string(VehicleRole role) {
  switch (role) {
    case VehicleRole::Human: return "human";
    case VehicleRole::Autonomous: return "autonomous";
    case VehicleRole::Obstacle: return "obstacle";
  }
  return "unknown";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::FallbackShifted: return "fallback-shifted";
    case PlanStatus::Failed: return "failed";
  }
  return "unknown";
}

}  // namespace gpgstack::messages
