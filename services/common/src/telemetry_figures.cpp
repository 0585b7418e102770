#include "gpgstack/service/telemetry_figures.hpp"

#include <cstdio>

namespace gpgstack::service {

TelemetryFigures::TelemetryFigures(std::string service) { message_.service = std::move(service); }

void TelemetryFigures::set(std::string_view name, double value) {
  for (messages::Figure& f : message_.figures)
    if (f.name == name) {
      f.value = value;
      return;
    }
  // The last slot is kept for "figures_dropped" until that figure exists.
  const std::size_t room =
      dropped_ > 0 ? messages::limits::kMaxFigures : messages::limits::kMaxFigures - 1;
  if (name.size() > messages::limits::kMaxFigureName || message_.figures.size() >= room) {
    ++dropped_;
    set_dropped();
    return;
  }
  message_.figures.push_back({std::string(name), value});
}

void TelemetryFigures::set_dropped() {
  for (messages::Figure& f : message_.figures)
    if (f.name == "figures_dropped") {
      f.value = static_cast<double>(dropped_);
      return;
    }
  message_.figures.push_back({"figures_dropped", static_cast<double>(dropped_)});
}

const messages::Telemetry& TelemetryFigures::message(std::int64_t stamp_ns) {
  ++message_.sequence_number;
  message_.stamp_ns = stamp_ns;
  return message_;
}

std::string TelemetryFigures::yaml() const {
  std::string out = "service: " + message_.service + "\n";
  char value[32];
  for (const messages::Figure& f : message_.figures) {
    std::snprintf(value, sizeof value, "%.17g", f.value);
    out += f.name + ": " + value + "\n";
  }
  return out;
}

}  // namespace gpgstack::service
