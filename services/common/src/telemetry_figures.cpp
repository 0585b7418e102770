#include "gpgstack/service/telemetry_figures.hpp"

namespace gpgstack::service {

TelemetryFigures::TelemetryFigures(std::string service) { message_.service = std::move(service); }

void TelemetryFigures::set(std::string_view name, double value) {
  for (messages::Figure& f : message_.figures)
    if (f.name == name) {
      f.value = value;
      return;
    }
  message_.figures.push_back({std::string(name), value});
}

const messages::Telemetry& TelemetryFigures::message(std::int64_t stamp_ns) {
  ++message_.sequence_number;
  message_.stamp_ns = stamp_ns;
  return message_;
}

}  // namespace gpgstack::service
