#include "telemetry_node.hpp"

#include "gpgstack/service/notifier.hpp"

#include "gpgstack/transport/log_rate.hpp"

#include "prometheus_text.hpp"
#include "telemetry_report.hpp"

#include "gpgstack/service/endpoint_figures.hpp"
#include "gpgstack/service/realtime_setup.hpp"
#include "gpgstack/sharing/parameters_topic.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/qos.hpp"

namespace gpgstack::telemetry {

template <class T>
transport::Subscriber<T> TelemetryNode::subscribe(transport::Participant& participant,
                                                  const char* profile, std::string topic) {
  transport::SubscriberOptions<T> options;
  options.on_message = [this, topic](const T& message) {
    enqueue({clock_.stamp_now_ns(), topic, message});  // stamped on arrival
  };
  options.on_event = [this](const transport::Event& e) {
    // The launcher waits for the plan writers' match (the notified event, not
    // this line) before it starts perception, so that the record has every plan
    // from cycle 0.
    if (e.kind == transport::EventKind::Matched) {
      log_.info("matched on '{}': {} writer(s)", e.topic, e.total_count);
      service::Notifier::instance().matched(false, e.topic, e.total_count);
    }
    if ((e.kind == transport::EventKind::MessageRejected ||
         e.kind == transport::EventKind::SampleLost) &&
        transport::worth_logging(static_cast<std::uint64_t>(e.total_count)))
      log_.warn("{} on '{}': {}", transport::to_string(e.kind), e.topic, e.detail);
  };
  return participant.create_subscriber<T>(topic, transport::qos_profile(profile),
                                          std::move(options));
}

TelemetryNode::TelemetryNode(const TelemetryConfig& config, std::string scenario_name,
                             std::map<int, std::string> vehicle_names,
                             transport::Participant& participant, const service::Clock& clock,
                             spdlog::logger& log, const std::vector<std::string>& autonomous_cars)
    : config_(config),
      scenario_name_(std::move(scenario_name)),
      clock_(clock),
      log_(log),
      started_(clock.steady_now()),
      core_({.deadline = config.deadline,
             .max_samples = config.max_samples,
             .vehicle_names = std::move(vehicle_names)}),
      states_(subscribe<messages::WorldState>(participant, "state")),
      telemetry_(subscribe<messages::Telemetry>(participant, "telemetry")) {
  std::string cars;
  for (const std::string& car : autonomous_cars) {
    plans_.push_back(
        subscribe<messages::Plan>(participant, "plan", transport::car_topic<messages::Plan>(car)));
    estimates_.push_back(subscribe<messages::ParameterEstimates>(
        participant, "estimates", transport::car_topic<messages::ParameterEstimates>(car)));
    vehicle_parameters_.push_back(subscribe<messages::VehicleParameters>(
        participant, "vehicle_parameters", sharing::parameters_topic(car)));
    cars += (cars.empty() ? "'" : ", '") + car + "'";
  }
  if (!config_.record.empty()) {
    record_.emplace(config_.record, records::RecordHeader{.scenario = scenario_name_,
                                                          .writer = "gpgstack-telemetry"});
    log_.info("recording every message to {}", config_.record);
  }
  if (config_.http_port >= 0) {
    server_ = std::make_unique<MetricsServer>(config_.http_bind, config_.http_port,
                                              [this] { return render_metrics(); });
    log_.info("serving Prometheus metrics on http://{}:{}/metrics", config_.http_bind,
              server_->port());
  }
  log_.info(
      "topics: reads '{}', '{}' and the plans, estimates and shared parameters of {} (a topic "
      "of each per car); deadline {} ms, summary every {} ms",
      states_.topic(), telemetry_.topic(), cars.empty() ? "no car" : "the cars " + cars,
      config_.deadline.count(), config_.summary_period.count());
  service::Notifier::instance().ready();  // every reader exists
}

TelemetryNode::~TelemetryNode() = default;

void TelemetryNode::enqueue(records::RecordEntry entry) {
  {
    std::lock_guard lock(inbox_mutex_);
    if (inbox_.size() >= kInboxCapacity) {
      ++inbox_dropped_;  // the node's thread is far behind: keep the newest
      inbox_.pop_front();
    }
    inbox_.push_back(std::move(entry));
  }
  inbox_ready_.notify_one();
}

void TelemetryNode::take(records::RecordEntry& entry) {
  if (record_ && !record_failed_) {
    try {
      record_->write(entry);
    } catch (const records::RecordError& e) {
      record_failed_ = true;  // once: the rest of the run is still measured
      log_.error("recording stopped: {}", e.what());
    }
  }
  std::lock_guard lock(core_mutex_);
  core_.observe(entry);
}

std::vector<ReaderCounters> TelemetryNode::reader_counters() const {
  std::vector<ReaderCounters> out;
  const auto add = [&](const auto& reader) {
    const transport::EndpointStatus s = reader.status();
    out.push_back({reader.topic(), s.rejected, s.samples_lost, s.foreign});
  };
  add(states_);
  for (const auto& reader : plans_) add(reader);
  for (const auto& reader : estimates_) add(reader);
  for (const auto& reader : vehicle_parameters_) add(reader);
  add(telemetry_);
  return out;
}

std::string TelemetryNode::render_metrics() {
  const std::vector<ReaderCounters> readers = reader_counters();
  const double uptime = std::chrono::duration<double>(clock_.steady_now() - started_).count();
  std::lock_guard lock(core_mutex_);
  return render_prometheus(core_, readers, uptime, config_.metrics_window);
}

void TelemetryNode::log_summary() {  // the node's thread: no lock to read
  std::string plans;
  for (const auto& [who, o] : core_.outcomes()) {
    const auto& e2e = core_.hop(Hop::WorldStateToPlan);
    const auto it = e2e.find(who);
    const Percentiles p =
        it != e2e.end() ? it->second.recent_percentiles(config_.metrics_window) : Percentiles{};
    const auto solve = core_.solve_ms().find(who);
    plans += fmt::format(
        "; {}: {} plans ({} solved, {} shifted, {} safe stop, {} late), state→plan p50 {:.2f} "
        "p99 {:.2f} max {:.2f} ms, solve p99 {:.2f} ms",
        who, o.total(), o.solved, o.shifted, o.safe_stop, o.late, p.p50, p.p99, p.max,
        solve != core_.solve_ms().end()
            ? solve->second.recent_percentiles(config_.metrics_window).p99
            : 0.0);
  }
  log_.info("{:.1f} s: {} world states{}", core_.elapsed_s(), core_.world_states(),
            plans.empty() ? "; no plans yet" : plans);
}

void TelemetryNode::record_own_figures() {  // the node's thread
  service::report_reader(own_figures_, states_);
  for (const auto& reader : plans_) service::report_reader(own_figures_, reader);
  for (const auto& reader : estimates_) service::report_reader(own_figures_, reader);
  service::report_reader(own_figures_, telemetry_);
  for (const auto& reader : vehicle_parameters_) service::report_reader(own_figures_, reader);
  {
    std::lock_guard lock(inbox_mutex_);
    own_figures_.set("inbox_dropped", static_cast<double>(inbox_dropped_));
  }
  own_figures_.set("record_failed", record_failed_ ? 1.0 : 0.0);
  {
    std::lock_guard lock(core_mutex_);
    const TelemetryCore::Overflow& o = core_.overflow();
    own_figures_.set("overflow_services", static_cast<double>(o.services));
    own_figures_.set("overflow_figures", static_cast<double>(o.figures));
    own_figures_.set("overflow_vehicles", static_cast<double>(o.vehicles));
  }
  const std::int64_t now = clock_.stamp_now_ns();
  records::RecordEntry entry{now, telemetry_.topic(), own_figures_.message(now)};
  take(entry);
}

int TelemetryNode::run(const service::StopFlag& stop) {
  if (config_.processing_nice > 0 || config_.arrival_priority > 0) {
    // This thread only: the DDS threads, created with the participant, keep theirs.
    const service::SetupResult r = config_.arrival_priority > 0
                                       ? service::set_normal_scheduling(config_.processing_nice)
                                       : service::set_nice(config_.processing_nice);
    if (r.ok)
      log_.info("processing thread at {}", r.message);
    else
      log_.warn("{}", r.message);
  }
  auto next_summary = clock_.steady_now() + config_.summary_period;
  auto next_flush = clock_.steady_now() + config_.record_flush_period;
  std::deque<records::RecordEntry> batch;
  std::uint64_t dropped_reported = 0;
  while (true) {
    const bool stopping = stop.stop_requested();
    {
      std::unique_lock lock(inbox_mutex_);
      if (!stopping)
        inbox_ready_.wait_for(lock, std::chrono::milliseconds(100),
                              [&] { return !inbox_.empty(); });
      batch.swap(inbox_);
      if (inbox_dropped_ > dropped_reported) {
        log_.warn("{} messages dropped: the telemetry thread fell behind",
                  inbox_dropped_ - dropped_reported);
        dropped_reported = inbox_dropped_;
      }
    }
    for (records::RecordEntry& entry : batch) take(entry);
    batch.clear();
    if (stopping) break;
    if (clock_.steady_now() >= next_summary) {
      log_summary();
      record_own_figures();
      next_summary += config_.summary_period;
    }
    if (clock_.steady_now() >= next_flush) {
      if (record_ && !record_failed_) {
        try {
          record_->flush();
        } catch (const records::RecordError& e) {
          record_failed_ = true;
          log_.error("recording stopped: {}", e.what());
        }
      }
      next_flush = clock_.steady_now() + config_.record_flush_period;
    }
  }
  record_own_figures();
  log_summary();  // the last one: its p50/p99 are of the last window, the report's of the run
  int code = 0;
  if (record_) {
    try {
      record_->flush();
      log_.info("recorded {} messages to {}", record_->records_written(), config_.record);
    } catch (const records::RecordError& e) {
      log_.error("{}", e.what());
      code = 1;
    }
    if (record_failed_) code = 1;
  }
  if (!config_.report_dir.empty()) {
    try {
      write_report(config_.report_dir, core_,
                   {.scenario = scenario_name_,
                    .records_written = record_ ? record_->records_written() : 0});
      log_.info("report written to {}", config_.report_dir);
    } catch (const std::exception& e) {
      log_.error("{}", e.what());
      code = 1;
    }
  }
  return code;
}

}  // namespace gpgstack::telemetry
