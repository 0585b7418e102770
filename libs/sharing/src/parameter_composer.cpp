#include "gpgstack/sharing/parameter_composer.hpp"

#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/sharing/own_parameters.hpp"

#include <algorithm>
#include <stdexcept>

namespace gpgstack::sharing {

ParameterComposer::ParameterComposer(const game::GameDefinition& def, int own_vehicle,
                                     std::vector<double> base, std::int64_t loaded_ns)
    : def_(def),
      own_(own_vehicle),
      estimated_(std::move(base)),
      sources_(def.vehicles.size(), messages::ParameterSource::ScenarioDefault),
      made_(def.vehicles.size(), loaded_ns),
      shared_(def.vehicles.size(), 0),
      shared_values_(def.vehicles.size()) {
  if (estimated_.size() != def.parameters.size())
    throw std::invalid_argument("parameter composer: θ has " + std::to_string(estimated_.size()) +
                                " entries, the game " + std::to_string(def.parameters.size()));
  if (own_vehicle < 0 || own_vehicle >= static_cast<int>(def.vehicles.size()) ||
      def.vehicles[static_cast<std::size_t>(own_vehicle)].role != game::VehicleRole::Autonomous)
    throw std::invalid_argument("parameter composer: vehicle " + std::to_string(own_vehicle) +
                                " is not an autonomous car");
  sources_[static_cast<std::size_t>(own_vehicle)] = messages::ParameterSource::OwnConfig;
  theta_ = estimated_;
}

std::string ParameterComposer::own_estimate_problem(
    const messages::ParameterEstimates& estimates) const {
  for (const messages::ParameterEstimate& e : estimates.estimates)
    if (e.vehicle_id == own_)
      return "estimates: an estimate of this car's own parameters (vehicle " +
             std::to_string(own_) + "): it knows them";
  return {};
}

std::string ParameterComposer::estimates_problem(
    const messages::ParameterEstimates& estimates) const {
  if (std::string why = own_estimate_problem(estimates); !why.empty()) return why;
  return conversions::estimates_problem(def_, estimates);
}

void ParameterComposer::apply_estimates(const messages::ParameterEstimates& estimates) {
  if (std::string why = own_estimate_problem(estimates); !why.empty())
    throw std::invalid_argument(std::move(why));
  conversions::apply_estimates(def_, estimates, estimated_);  // checks all, then writes
  for (const messages::ParameterEstimate& e : estimates.estimates) {
    const auto v = static_cast<std::size_t>(e.vehicle_id);
    if (shared_[v]) continue;
    sources_[v] = messages::ParameterSource::Learned;
    made_[v] = estimates.stamp_ns;
  }
  compose();
}

void ParameterComposer::set_shared(const std::vector<messages::VehicleParameters>& valid,
                                   std::size_t count) {
  for (std::size_t v = 0; v < shared_.size(); ++v) {
    if (!shared_[v]) continue;
    const bool still =
        std::any_of(valid.begin(), valid.begin() + static_cast<long>(count),
                    [&](const auto& m) { return m.vehicle_id == static_cast<int>(v); });
    if (still) continue;
    // Expired: learned from now on, starting from its last shared value.
    shared_[v] = 0;
    write_cost_weights(def_, shared_values_[v], estimated_);
    sources_[v] = messages::ParameterSource::Learned;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const messages::VehicleParameters& m = valid[i];
    if (m.vehicle_id == own_ || m.vehicle_id < 0 ||
        m.vehicle_id >= static_cast<int>(def_.vehicles.size()))
      continue;
    const auto v = static_cast<std::size_t>(m.vehicle_id);
    shared_[v] = 1;
    shared_values_[v] = m;  // reuses its storage
    sources_[v] = messages::ParameterSource::Shared;
    made_[v] = m.stamp_ns;
  }
  compose();
}

void ParameterComposer::set_own_parameter(int index, double value) {
  if (index < 0 || index >= static_cast<int>(def_.parameters.size()) ||
      def_.parameters[static_cast<std::size_t>(index)].vehicle != own_)
    throw std::invalid_argument("parameter " + std::to_string(index) + " is not one of vehicle " +
                                std::to_string(own_) + "'s own");
  estimated_[static_cast<std::size_t>(index)] = value;
  compose();
}

double ParameterComposer::age_s(int vehicle, std::int64_t now_ns) const {
  return std::max(0.0, static_cast<double>(now_ns - made_ns(vehicle)) * 1e-9);
}

void ParameterComposer::compose() {
  theta_ = estimated_;  // same size: no allocation
  for (std::size_t v = 0; v < shared_.size(); ++v)
    if (shared_[v]) write_cost_weights(def_, shared_values_[v], theta_);
}

}  // namespace gpgstack::sharing
