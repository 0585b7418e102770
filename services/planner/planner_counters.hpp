#pragma once
// What the planner service counts and measures, declared once (service::Counter):
// its telemetry figures come from these tables.
#include "gpgstack/service/counter_table.hpp"

#include <array>
#include <cstdint>

namespace gpgstack::planner {

struct PlannerCounters {
  std::uint64_t cycles = 0, solved = 0, shifted = 0, safe_stops = 0, late = 0;
  std::uint64_t deadline_misses = 0, failed_solves = 0, injected_delays = 0;
  std::uint64_t invalid_states = 0, stale_states = 0, skipped_states = 0, repeated_states = 0;
  std::uint64_t new_runs = 0, state_timeouts = 0;
  std::uint64_t estimates_refused = 0, estimate_timeouts = 0, estimates_wrong_sender = 0;
  std::uint64_t shared_timeouts = 0;
  double last_solve_ms = 0, max_solve_ms = 0, last_latency_ms = 0, max_latency_ms = 0;
  double last_iterations = 0;
};

using Counter = service::Counter<PlannerCounters>;
using Gauge = service::Gauge<PlannerCounters>;

inline constexpr std::array kPlannerCounters{
    Counter{"cycles", &PlannerCounters::cycles,
            "world states answered, and state timeouts answered with a safe stop"},
    Counter{"plans_solved", &PlannerCounters::solved, "published the solved plan"},
    Counter{"plans_shifted", &PlannerCounters::shifted, "published the plan followed, shifted on"},
    Counter{"plans_safe_stop", &PlannerCounters::safe_stops, "published a safe stop"},
    Counter{"plans_late", &PlannerCounters::late,
            "published after the deadline (measured from the stamps)"},
    Counter{"deadline_misses", &PlannerCounters::deadline_misses,
            "the solve was not ready by the deadline: the fallback was published"},
    Counter{"failed_solves", &PlannerCounters::failed_solves,
            "the solve was ready but its plan refused (status, check, not finite)"},
    Counter{"injected_delays", &PlannerCounters::injected_delays,
            "solves the test option inject_solve_delay_ms delayed"},
    Counter{"invalid_states", &PlannerCounters::invalid_states,
            "world states refused: not the game's, or stamped too far from this clock"},
    Counter{"stale_states", &PlannerCounters::stale_states,
            "world states older than the last one answered"},
    Counter{"skipped_states", &PlannerCounters::skipped_states,
            "world states dropped unanswered: a newer one was already queued"},
    Counter{"repeated_states", &PlannerCounters::repeated_states,
            "the same cycle again (lockstep): the plan was sent again"},
    Counter{"new_runs", &PlannerCounters::new_runs,
            "a lower cycle stamped later: perception restarted"},
    Counter{"state_timeouts", &PlannerCounters::state_timeouts,
            "no valid world state in time: a safe stop was published"},
    Counter{"estimates_refused", &PlannerCounters::estimates_refused,
            "this car's learner's estimates that failed their checks (the solve's refusals "
            "included)"},
    Counter{"estimate_timeouts", &PlannerCounters::estimate_timeouts,
            "lockstep: the cycle's estimate did not come in time"},
    Counter{"estimates_wrong_sender", &PlannerCounters::estimates_wrong_sender,
            "estimates on this car's topic that name another estimator"},
    Counter{"shared_timeouts", &PlannerCounters::shared_timeouts,
            "lockstep: another car's parameters did not come in time"},
};

inline constexpr std::array kPlannerGauges{
    Gauge{"solve_ms", &PlannerCounters::last_solve_ms, "the last solve's wall time, ms"},
    Gauge{"solve_ms_max", &PlannerCounters::max_solve_ms, "the longest solve's, ms"},
    Gauge{"inner_iterations", &PlannerCounters::last_iterations,
          "the last solve's inner iterations"},
    Gauge{"plan_latency_ms", &PlannerCounters::last_latency_ms,
          "the last plan's publish stamp less its world state's, ms"},
    Gauge{"plan_latency_ms_max", &PlannerCounters::max_latency_ms, "the largest of them, ms"},
};

}  // namespace gpgstack::planner
