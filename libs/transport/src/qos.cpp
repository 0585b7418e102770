#include "gpgstack/transport/qos.hpp"

#include <stdexcept>

namespace gpgstack::transport {

using namespace std::chrono_literals;

std::string Qos::check() const {
  if (history_depth < 1 || history_depth > 10000)
    return "qos.history_depth = " + std::to_string(history_depth) + " must be in [1, 10000]";
  if (deadline.count() < 0) return "qos.deadline is negative";
  if (liveliness_lease.count() < 0) return "qos.liveliness_lease is negative";
  return {};
}

Qos qos_profile(std::string_view name) {
  Qos q;
  if (name == "state") {
    q.reliability = Reliability::BestEffort;
    q.deadline = 300ms;
  } else if (name == "plan") {
    q.deadline = 300ms;
  } else if (name == "estimates" || name == "vehicle_parameters") {
    q.durability = Durability::TransientLocal;
  } else if (name == "telemetry") {
    q.history_depth = 16;
  } else {
    throw std::invalid_argument("unknown QoS profile '" + std::string(name) +
                                "': expected state, plan, estimates, vehicle_parameters or "
                                "telemetry");
  }
  return q;
}

}  // namespace gpgstack::transport
