#include "planner_config.hpp"

namespace gpgstack::planner {

const config::ParameterTable<PlannerConfig>& planner_parameters() {
  using C = PlannerConfig;
  static const config::ParameterTable<C> table =
      config::ParameterTable<C>()
          .text("scenario", &C::scenario, "the scenario file, relative to the config file")
          .text("vehicle", &C::vehicle,
                "the autonomous vehicle this process plans for: its name or id in the scenario")
          .text("belief", &C::belief,
                "the human behaviour the car believes in until the first estimate arrives")
          .milliseconds("deadline_ms", &C::deadline, 10, 10000,
                        "a plan is published within this time of its world state's stamp")
          .milliseconds("publish_margin_ms", &C::publish_margin, 0, 1000,
                        "kept back from the deadline for conversion and publishing (the solve's "
                        "budget is the deadline less the state's age on arrival and this); the "
                        "planner measures the real cost and uses the larger")
          .choice("limits", &C::limits, solver::kLimitModeNames,
                  "realtime: the solver's wall-clock caps apply and a late solve is replaced by "
                  "the fallback; deterministic: no wall-clock cap, the same plans on any "
                  "machine (lockstep runs; lateness is still counted)")
          .boolean("wait_for_estimates", &C::wait_for_estimates,
                   "wait for the learner's estimate of each cycle before solving it (lockstep "
                   "learning runs); otherwise the newest estimate is used")
          .milliseconds("estimate_timeout_ms", &C::estimate_timeout, 1, 600000,
                        "with wait_for_estimates: how long to wait for it")
          .milliseconds("state_timeout_ms", &C::state_timeout, 10, 600000,
                        "no valid world state for this long after the last: publish a safe stop "
                        "(realtime only); 2.5 cycles: one lost state is the shifted plan's to "
                        "cover, two in a row brake")
          .milliseconds("max_stamp_skew_ms", &C::max_stamp_skew, 1, 3600000,
                        "world states and estimates stamped further than this from this clock "
                        "are refused (a clock that jumped, a replayed file)")
          .milliseconds("max_estimate_age_ms", &C::max_estimate_age, 1, 3600000,
                        "estimates of this car's learner stamped longer ago than this are "
                        "refused on arrival; one in use stays until a newer one comes")
          .integer("telemetry_every", &C::telemetry_every, 1, 10000,
                   "figures to telemetry every this many cycles")
          .milliseconds("inject_solve_delay_ms", &C::inject_solve_delay, 0, 60000,
                        "test option: sleep this long inside the solve of cycles k*inject_every-1, "
                        "after the solver returns (a late solve the deadline logic cannot tell "
                        "from a slow solver)")
          .integer("inject_every", &C::inject_every, 0, 1000000,
                   "test option: with inject_solve_delay_ms, every this many cycles (0 with a "
                   "delay: every cycle)")
          .boolean("sharing", &C::sharing,
                   "vehicle-to-vehicle sharing: publish this car's own parameters and use the "
                   "other autonomous cars' as known")
          .milliseconds("sharing_validity_ms", &C::sharing_validity, 10, 3600000,
                        "how long receivers may use the parameters this car sends")
          .milliseconds("sharing_period_ms", &C::sharing_period, 10, 3600000,
                        "they are sent again this often, each time with a new validity")
          .text("parameter_bounds", &C::parameter_bounds,
                "the physical bounds received parameters and estimates must lie in (relative "
                "to the config file)")
          .text("unshared_belief", &C::unshared_belief,
                "what the car believes of another autonomous car while it shares nothing valid: "
                "that car's behaviour of this name (empty: the scenario's values)")
          .boolean("wait_for_shared", &C::wait_for_shared,
                   "lockstep runs: before the first cycle, wait up to shared_timeout_ms for every "
                   "other autonomous car's parameters")
          .milliseconds("shared_timeout_ms", &C::shared_timeout, 1, 600000,
                        "with wait_for_shared: how long to wait")
          .boolean("lock_memory", &C::lock_memory,
                   "mlockall (needs CAP_IPC_LOCK or a large RLIMIT_MEMLOCK; logged when not "
                   "permitted)")
          .integer("realtime_priority", &C::realtime_priority, 0, 99,
                   "SCHED_FIFO priority of every thread (needs CAP_SYS_NICE); 0: normal "
                   "scheduling")
          .integer("cpu", &C::cpu, -1, 1023,
                   "pin the cycle and solve threads to this CPU; -1: any");
  return table;
}

PlannerConfig load_planner_config(const std::string& path) {
  return config::load_config(path, planner_parameters(), &check);
}

std::string check(const PlannerConfig& c) {
  if (c.publish_margin >= c.deadline) return "publish_margin_ms must be less than deadline_ms";
  if (c.sharing_period >= c.sharing_validity)
    return "sharing_period_ms must be less than sharing_validity_ms (a refresh must come before "
           "the last value expires)";
  return {};
}

}  // namespace gpgstack::planner
