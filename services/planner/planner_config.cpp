#include "planner_config.hpp"

#include "gpgstack/config/node.hpp"

namespace gpgstack::planner {

PlannerConfig load_planner_config(const std::string& path) {
  const config::Document doc = config::Document::load(path);
  config::Map m = doc.root().map();
  PlannerConfig c;
  auto ms = [](const config::Node& n, int lo, int hi) {
    return std::chrono::milliseconds(n.int_in(lo, hi));
  };
  if (auto v = m.optional("scenario")) c.scenario = v->text();
  if (auto v = m.optional("vehicle")) c.vehicle = v->text();
  if (auto v = m.optional("belief")) c.belief = v->text();
  if (auto v = m.optional("deadline_ms")) c.deadline = ms(*v, 10, 10000);
  if (auto v = m.optional("publish_margin_ms")) c.publish_margin = ms(*v, 0, 1000);
  if (auto v = m.optional("limits")) c.limits = v->choice(solver::kLimitModeNames);
  if (auto v = m.optional("wait_for_estimates")) c.wait_for_estimates = v->boolean();
  if (auto v = m.optional("estimate_timeout_ms")) c.estimate_timeout = ms(*v, 1, 600000);
  if (auto v = m.optional("state_timeout_ms")) c.state_timeout = ms(*v, 10, 600000);
  if (auto v = m.optional("max_stamp_skew_ms")) c.max_stamp_skew = ms(*v, 1, 3600000);
  if (auto v = m.optional("max_estimate_age_ms")) c.max_estimate_age = ms(*v, 1, 3600000);
  if (auto v = m.optional("telemetry_every")) c.telemetry_every = v->int_in(1, 10000);
  if (auto v = m.optional("inject_solve_delay_ms")) c.inject_solve_delay = ms(*v, 0, 60000);
  if (auto v = m.optional("inject_every")) c.inject_every = v->int_in(0, 1000000);
  if (auto v = m.optional("sharing")) c.sharing = v->boolean();
  if (auto v = m.optional("sharing_validity_ms")) c.sharing_validity = ms(*v, 10, 3600000);
  if (auto v = m.optional("sharing_period_ms")) c.sharing_period = ms(*v, 10, 3600000);
  if (auto v = m.optional("parameter_bounds")) c.parameter_bounds = v->text();
  if (auto v = m.optional("unshared_belief")) c.unshared_belief = v->text();
  if (auto v = m.optional("wait_for_shared")) c.wait_for_shared = v->boolean();
  if (auto v = m.optional("shared_timeout_ms")) c.shared_timeout = ms(*v, 1, 600000);
  if (auto v = m.optional("lock_memory")) c.lock_memory = v->boolean();
  if (auto v = m.optional("realtime_priority")) c.realtime_priority = v->int_in(0, 99);
  if (auto v = m.optional("cpu")) c.cpu = v->int_in(-1, 1023);
  m.finish();
  if (const std::string e = check(c); !e.empty()) doc.root().fail(e);
  return c;
}

std::string check(const PlannerConfig& c) {
  if (c.publish_margin >= c.deadline) return "publish_margin_ms must be less than deadline_ms";
  if (c.sharing_period >= c.sharing_validity)
    return "sharing_period_ms must be less than sharing_validity_ms (a refresh must come before "
           "the last value expires)";
  return {};
}

}  // namespace gpgstack::planner
