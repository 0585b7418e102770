#include "shared_beliefs.hpp"

#include "gpgstack/service/notifier.hpp"
#include "gpgstack/sharing/parameter_version.hpp"

#include <spdlog/spdlog.h>

namespace gpgstack::planner {

SharedBeliefs::SharedBeliefs(const PlannerConfig& config, transport::Participant& participant,
                             const PlannerCore& core, const sharing::ParameterBounds& bounds,
                             const service::Clock& clock, spdlog::logger& log)
    : config_(config),
      core_(core),
      clock_(clock),
      log_(log),
      own_theta_(core.parameters()),
      version_in_use_(core.definition().vehicles.size(), 0) {
  const game::GameDefinition& def = core.definition();
  const std::string& name = def.vehicles[static_cast<std::size_t>(core.vehicle())].name;
  if (config.sharing)
    link_.emplace(participant, def, core.vehicle(), own_theta_,
                  service::SharedParametersLinkOptions{.publish_own = true,
                                                       .read_own = false,
                                                       .validity = config.sharing_validity,
                                                       .period = config.sharing_period,
                                                       .bounds = bounds,
                                                       .start_ns = clock.stamp_now_ns()},
                  log);
  else
    log_.info("vehicle-to-vehicle sharing off: the other autonomous cars are learned like humans");
  if (config.change_cycle >= 0) {
    change_index_ = def.parameter_index(core.vehicle(), config.change_parameter);
    if (change_index_ < 0)
      throw std::invalid_argument("--change-own-parameter: '" + config.change_parameter +
                                  "' is not a parameter of '" + name + "'");
    log_.warn("test option: own parameter '{}' becomes {} at cycle {}", config.change_parameter,
              config.change_value, config.change_cycle);
  }
}

void SharedBeliefs::wait_for_all(const service::StopFlag& stop, PlannerCounters& counters) {
  if (link_ && config_.wait_for_shared &&
      !link_->wait_for_all(config_.shared_timeout, stop, clock_) && !stop.stop_requested())
    ++counters.shared_timeouts;
}

void SharedBeliefs::poll() {
  if (link_) link_->poll(clock_.stamp_now_ns());
}

void SharedBeliefs::prepare(std::uint64_t cycle, SolveJob& job) {
  job.own_change.reset();
  job.shared_count = 0;
  if (change_index_ >= 0 && cycle == static_cast<std::uint64_t>(config_.change_cycle)) {
    own_theta_[static_cast<std::size_t>(change_index_)] = config_.change_value;
    job.own_change = std::pair{change_index_, config_.change_value};
    if (link_) link_->change_own(own_theta_, clock_.stamp_now_ns());
    log_.info("cycle {}: own parameter '{}' is now {}", cycle, config_.change_parameter,
              config_.change_value);
    service::Notifier::instance().event(
        fmt::format("own {} {} {}", config_.change_parameter, config_.change_value, cycle));
  }
  if (!link_) return;
  const std::int64_t now = clock_.stamp_now_ns();
  link_->poll(now);
  job.shared_count = link_->valid(job.shared, now);
  for (std::size_t i = 0; i < job.shared_count; ++i) {
    const messages::VehicleParameters& m = job.shared[i];
    std::uint64_t& used = version_in_use_[static_cast<std::size_t>(m.vehicle_id)];
    if (m.version != used) {
      const std::string& name =
          core_.definition().vehicles[static_cast<std::size_t>(m.vehicle_id)].name;
      log_.info("cycle {}: solving with the shared parameters of '{}', version {} ({:.2f} ms old)",
                cycle, name, sharing::version_text(m.version),
                static_cast<double>(now - m.stamp_ns) * 1e-6);
      service::Notifier::instance().event(
          fmt::format("shared in-use {} {} {} {}", name, sharing::version_changes(m.version),
                      sharing::version_start_ns(m.version) / 1'000'000, cycle));
    }
    used = m.version;
  }
}

void SharedBeliefs::report(service::TelemetryFigures& figures) const {
  if (link_) link_->report(figures);
}

}  // namespace gpgstack::planner
