#pragma once
// The telemetry service: subscribes to every gpgstack topic, measures latencies
// and deadline outcomes (TelemetryCore), prints a live one-line summary, serves
// the figures on /metrics (Prometheus), records every message it receives, and
// writes a report at the end. Messages are stamped with the receive time on the
// DDS thread and handed to the node's own thread, which does all the work.
#include "metrics_server.hpp"
#include "prometheus_text.hpp"
#include "telemetry_config.hpp"
#include "telemetry_core.hpp"

#include "gpgstack/records/record_file.hpp"
#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace gpgstack::telemetry {

class TelemetryNode {
 public:
  /// `vehicle_names`: id → name of the scenario's vehicles (may be empty).
  /// `autonomous_cars`: the names of the cars whose shared parameters it records.
  TelemetryNode(const TelemetryConfig& config, std::string scenario_name,
                std::map<int, std::string> vehicle_names, transport::Participant& participant,
                const service::Clock& clock, spdlog::logger& log,
                const std::vector<std::string>& autonomous_cars = {});
  TelemetryNode(const TelemetryNode&) = delete;
  TelemetryNode& operator=(const TelemetryNode&) = delete;
  ~TelemetryNode();

  /// Runs until `stop`; then takes what is still queued, flushes the record and
  /// writes the report. Returns 0, or 1 when the record or report failed.
  int run(const service::StopFlag& stop);

 private:
  template <class T>
  transport::Subscriber<T> subscribe(
      transport::Participant& participant, const char* profile,
      std::string topic = transport::MessageTraits<T>::default_topic);
  void enqueue(records::RecordEntry entry);
  void take(records::RecordEntry& entry);
  std::string render_metrics();
  void log_summary();
  /// Telemetry's own figures (its readers' counters, messages dropped), recorded
  /// and observed like any service's, so that the record says what telemetry lost.
  void record_own_figures();
  std::vector<ReaderCounters> reader_counters() const;

  TelemetryConfig config_;
  std::string scenario_name_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  std::chrono::steady_clock::time_point started_;

  // The node's thread is the only writer of core_ and reads it without the lock;
  // it locks to write, and the HTTP thread locks to read.
  mutable std::mutex core_mutex_;
  TelemetryCore core_;
  std::optional<records::RecordWriter> record_;
  bool record_failed_ = false;

  std::mutex inbox_mutex_;
  std::condition_variable inbox_ready_;
  std::deque<records::RecordEntry> inbox_;
  std::uint64_t inbox_dropped_ = 0;
  static constexpr std::size_t kInboxCapacity = 10000;
  service::TelemetryFigures own_figures_{"telemetry"};

  // After the inbox (they feed it) and before the server (it reads their counters).
  transport::Subscriber<messages::WorldState> states_;
  // Per autonomous car, on its topics (transport/car_topics.hpp).
  std::vector<transport::Subscriber<messages::Plan>> plans_;
  std::vector<transport::Subscriber<messages::ParameterEstimates>> estimates_;
  /// One per autonomous car: its shared-parameters topic (sharing::parameters_topic).
  std::vector<transport::Subscriber<messages::VehicleParameters>> vehicle_parameters_;
  transport::Subscriber<messages::Telemetry> telemetry_;
  std::unique_ptr<MetricsServer> server_;  // last: destroyed first, it renders core_
};

}  // namespace gpgstack::telemetry
