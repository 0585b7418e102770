#pragma once
// A service's end of vehicle-to-vehicle sharing: this car's own parameters sent
// on its topic (at start, on every change, and again every period with a new
// validity), the other autonomous cars' topics read into a SharedParameterTable,
// and every acceptance, refusal and expiry logged and counted. Poll it from the
// service's own thread; nothing runs on DDS threads but the transport's counting.
#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/sharing/shared_parameter_table.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace gpgstack::service {

struct SharedParametersLinkOptions {
  /// Publish this car's own parameters (the planner); false: only read (the learner).
  bool publish_own = true;
  /// Also read this car's own topic (the learner follows its planner's changes).
  bool read_own = false;
  std::chrono::milliseconds validity{2000};
  std::chrono::milliseconds period{500};
  sharing::ParameterBounds bounds;
  /// When this process started, ns of the stamp clock: the start of its versions
  /// (sharing::first_version). 0: versions from 1, as a test's without a clock.
  std::int64_t start_ns = 0;
};

class SharedParametersLink {
 public:
  /// For the autonomous car `own_vehicle` of `def`; `theta` holds its own values.
  /// Throws TransportError when an endpoint cannot be made (e.g. DDS Security
  /// refuses the writer: no grant for this car's topic).
  SharedParametersLink(transport::Participant& participant, const game::GameDefinition& def,
                       int own_vehicle, const std::vector<double>& theta,
                       SharedParametersLinkOptions options, spdlog::logger& log);

  /// This car's own parameters changed (θ's own entries): sends a new version now.
  void change_own(const std::vector<double>& theta, std::int64_t now_ns);
  /// Sends again when due, takes everything that arrived, logs expiries.
  void poll(std::int64_t now_ns);
  /// The other cars' values valid at `now_ns`, into out[0 .. count); returns count.
  std::size_t valid(std::vector<messages::VehicleParameters>& out, std::int64_t now_ns) const;
  /// Whether every other autonomous car has a valid value.
  bool all_valid(std::int64_t now_ns) const;
  /// Polls until every other car has a valid value, `stop` is requested or
  /// `timeout` passed (then logs that it goes on without them); returns whether
  /// all arrived.
  bool wait_for_all(std::chrono::milliseconds timeout, const StopFlag& stop, const Clock& clock);
  /// The last value this car's own topic carried (read_own) that passed the
  /// checks of another car's (bounds, stamps, version), or nullptr.
  const messages::VehicleParameters* own_received() const { return table_.own_value(); }
  const sharing::SharedParameterTable& table() const { return table_; }
  /// Samples the transport refused on the shared topics, the own one included
  /// (malformed: NaN, sizes).
  std::int64_t refused_by_transport() const;
  /// Adds the sharing figures to `f`: accepted, refused by reason, expirations,
  /// this car's version.
  void report(TelemetryFigures& f) const;

 private:
  void send(std::int64_t now_ns);

  const game::GameDefinition& def_;
  spdlog::logger& log_;
  SharedParametersLinkOptions options_;
  sharing::SharedParameterTable table_;
  messages::VehicleParameters own_;
  std::optional<transport::Publisher<messages::VehicleParameters>> writer_;
  std::vector<std::pair<int, transport::Subscriber<messages::VehicleParameters>>> readers_;
  std::optional<transport::Subscriber<messages::VehicleParameters>> own_reader_;
  std::int64_t next_send_ns_ = 0;
};

}  // namespace gpgstack::service
