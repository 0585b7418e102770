#include "learner_config.hpp"

namespace gpgstack::learner {

const config::ParameterTable<LearnerConfig>& learner_parameters() {
  using C = LearnerConfig;
  static const config::ParameterTable<C> table =
      config::ParameterTable<C>()
          .text("scenario", &C::scenario, "the scenario file, relative to the config file")
          .text("vehicle", &C::vehicle, "the autonomous car whose beliefs are learned")
          .text("belief", &C::belief, "its initial belief of the humans")
          .choice("limits", &C::limits, solver::kLimitModeNames,
                  "deterministic drops the wall-clock caps of the learner's and the shadow "
                  "planner's solvers")
          .boolean("sharing", &C::sharing,
                   "follow the other autonomous cars' shared parameters (known while valid, "
                   "learned while missing or expired); false: always learn them")
          .text("unshared_belief", &C::unshared_belief,
                "another car's behaviour believed while it shares nothing (the planner's; "
                "empty: the scenario's values)")
          .text("parameter_bounds", &C::parameter_bounds,
                "the physical bounds received parameters must lie in (relative to the config "
                "file)")
          .boolean("wait_for_shared", &C::wait_for_shared,
                   "lockstep: wait for every other car's parameters before the first world state")
          .milliseconds("shared_timeout_ms", &C::shared_timeout, 1, 600000,
                        "with wait_for_shared: how long to wait")
          .milliseconds("max_stamp_skew_ms", &C::max_stamp_skew, 1, 3600000,
                        "world states stamped further than this from this clock are refused (as "
                        "the planner's)");
  return table;
}

LearnerConfig load_learner_config(const std::string& path) {
  return config::load_config(path, learner_parameters());
}

}  // namespace gpgstack::learner
