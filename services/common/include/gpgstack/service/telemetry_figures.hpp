#pragma once
// A service's figures as a telemetry message: named values, set in a fixed order
// so that the message keeps its storage from one report to the next.
#include "gpgstack/messages/telemetry.hpp"

#include <string>
#include <string_view>

namespace gpgstack::service {

class TelemetryFigures {
 public:
  explicit TelemetryFigures(std::string service);
  /// Sets the figure `name` (added the first time it is set).
  void set(std::string_view name, double value);
  /// The message for the next report: sequence number and stamp set.
  const messages::Telemetry& message(std::int64_t stamp_ns);

 private:
  messages::Telemetry message_;
};

}  // namespace gpgstack::service
