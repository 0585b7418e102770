#pragma once
// What a car does with this cycle's plan, the one three-way outcome of the
// planner's decision, the planner service's published status and the car's
// controller: the new plan, the plan it follows shifted on, or braking.
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/names/name_table.hpp"

#include <string_view>

namespace gpgstack::car {

enum class PlanOutcome {
  Applied,   ///< the new plan (the controller: a received plan's first stage)
  Shifted,   ///< the plan followed so far, shifted on (the controller: a later stage of it)
  SafeStop,  ///< braking: along the plan's path once its stages are used up, or now
};

inline constexpr names::NameTable kPlanOutcomeNames{
    std::pair{PlanOutcome::Applied, std::string_view("applied")},
    std::pair{PlanOutcome::Shifted, std::string_view("shifted")},
    std::pair{PlanOutcome::SafeStop, std::string_view("safe_stop")}};

/// The status a plan of this outcome is published with (idl/plan.idl).
constexpr messages::PlanStatus to_plan_status(PlanOutcome outcome) {
  switch (outcome) {
    case PlanOutcome::Applied: return messages::PlanStatus::Solved;
    case PlanOutcome::Shifted: return messages::PlanStatus::FallbackShifted;
    case PlanOutcome::SafeStop: return messages::PlanStatus::SafeStop;
  }
  return messages::PlanStatus::Failed;
}

}  // namespace gpgstack::car
