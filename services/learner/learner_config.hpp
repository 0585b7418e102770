#pragma once
// The learner service's parameters (config/services/learner.yaml), each declared
// once in learner_parameters(): key, command-line option, range and meaning.
#include "gpgstack/config/parameter_table.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <chrono>
#include <string>

namespace gpgstack::learner {

struct LearnerConfig {
  std::string scenario = "../scenarios/merging.yaml";
  std::string vehicle = "red";
  std::string belief = "courteous";
  solver::LimitMode limits = solver::LimitMode::Realtime;
  bool sharing = true;
  std::string unshared_belief;
  std::string parameter_bounds = "../sharing/parameter_bounds.yaml";
  bool wait_for_shared = false;
  std::chrono::milliseconds shared_timeout{10000};
  std::chrono::milliseconds max_stamp_skew{5000};
};

/// Every parameter of the learner's config file, declared once.
const config::ParameterTable<LearnerConfig>& learner_parameters();

/// Reads a learner config; throws config::ConfigError "file:line: key: reason".
LearnerConfig load_learner_config(const std::string& path);

}  // namespace gpgstack::learner
