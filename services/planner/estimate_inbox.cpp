#include "estimate_inbox.hpp"

#include "gpgstack/transport/log_rate.hpp"

#include <spdlog/spdlog.h>

namespace gpgstack::planner {

EstimateInbox::EstimateInbox(transport::Subscriber<messages::ParameterEstimates>& reader,
                             const PlannerCore& core, const sharing::ParameterBounds& bounds,
                             EstimateInboxOptions options, const service::Clock& clock,
                             spdlog::logger& log, PlannerCounters& counters)
    : reader_(reader),
      core_(core),
      bounds_(bounds),
      options_(options),
      clock_(clock),
      log_(log),
      counters_(counters) {}

std::string EstimateInbox::problem(const messages::ParameterEstimates& e) const {
  const std::int64_t ahead = e.stamp_ns - clock_.stamp_now_ns();
  if (ahead > std::chrono::nanoseconds(options_.max_stamp_skew).count())
    return fmt::format("stamped {:.3f} s ahead of this clock (limit {} ms)",
                       static_cast<double>(ahead) * 1e-9, options_.max_stamp_skew.count());
  if (-ahead > std::chrono::nanoseconds(options_.max_estimate_age).count())
    return fmt::format("stamped {:.3f} s ago (limit {} ms)", static_cast<double>(-ahead) * 1e-9,
                       options_.max_estimate_age.count());
  if (std::string why = core_.beliefs().estimates_problem(e); !why.empty()) return why;
  return bounds_.violation(e);
}

void EstimateInbox::keep(std::optional<messages::ParameterEstimates>& e) {
  if (!e) return;
  if (e->estimator_id != core_.vehicle()) {
    if (++counters_.estimates_wrong_sender;
        transport::worth_logging(counters_.estimates_wrong_sender))
      log_.warn(
          "refused an estimate of estimator {} on this car's topic '{}': only this car's "
          "learner (id {}) writes it ({} so far)",
          e->estimator_id, reader_.topic(), core_.vehicle(), counters_.estimates_wrong_sender);
    return;
  }
  if (const std::string why = problem(*e); why.empty()) {
    pending_ = std::move(e);
  } else if (++counters_.estimates_refused; transport::worth_logging(counters_.estimates_refused)) {
    log_.warn("refused an estimate of cycle {}: {} ({} so far)", e->cycle, why,
              counters_.estimates_refused);
  }
}

void EstimateInbox::collect(std::uint64_t cycle, const service::StopFlag& stop) {
  while (std::optional<messages::ParameterEstimates> e = reader_.take()) keep(e);
  if (!options_.wait_for_estimates) return;
  const auto until = clock_.steady_now() + options_.estimate_timeout;
  while (!(pending_ && pending_->cycle >= cycle) && !stop.stop_requested()) {
    if (clock_.steady_now() >= until) {
      ++counters_.estimate_timeouts;
      log_.warn("no estimate for cycle {} within {} ms: solving with the newest one", cycle,
                options_.estimate_timeout.count());
      return;
    }
    std::optional<messages::ParameterEstimates> e = reader_.take(std::chrono::milliseconds(20));
    keep(e);
  }
}

}  // namespace gpgstack::planner
