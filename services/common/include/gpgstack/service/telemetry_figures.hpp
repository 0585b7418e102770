#pragma once
// A service's figures as a telemetry message: named values, set in a fixed order
// so that the message keeps its storage from one report to the next.
#include "gpgstack/messages/limits.hpp"
#include "gpgstack/messages/telemetry.hpp"

#include <string>
#include <string_view>

namespace gpgstack::service {

class TelemetryFigures {
 public:
  explicit TelemetryFigures(std::string service);
  /// Sets the figure `name` (added the first time it is set). A name longer than
  /// messages::limits::kMaxFigureName, or a new figure beyond messages::limits::kMaxFigures − 1, is
  /// not added but counted in the figure "figures_dropped" (the last slot is kept
  /// for it), so that one figure too many never makes the whole message invalid.
  void set(std::string_view name, double value);
  /// Figures set but not added (see set()).
  std::uint64_t dropped() const { return dropped_; }
  /// The message for the next report: sequence number and stamp set.
  const messages::Telemetry& message(std::int64_t stamp_ns);
  /// Every figure set so far as YAML, "service: NAME" then "figure: value" lines:
  /// the service's summary file (service::write_summary).
  std::string yaml() const;

 private:
  void set_dropped();

  messages::Telemetry message_;
  std::uint64_t dropped_ = 0;
};

}  // namespace gpgstack::service
