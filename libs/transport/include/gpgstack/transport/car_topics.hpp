#pragma once
// The topics that belong to one car, each named after it: its planner's plans
// ("gpgstack/plan/red"), its learner's estimates ("gpgstack/parameter_estimates/red")
// and its shared parameters ("gpgstack/vehicle_parameters/red", also
// sharing::parameters_topic). One topic per car is what binds a car's messages to
// its identity under DDS Security: the fleet's permissions
// (deploy/make-fleet-pki.sh) let a car's identity publish on its own topics only,
// so the topic a sample arrives on says which car sent it, and its readers refuse
// a sample that names another car (`wrong_sender`). Without security the readers
// still pin one writer per topic and key (writer_trust.hpp).
#include "gpgstack/transport/message_kind.hpp"

#include <string>
#include <string_view>
#include <type_traits>

namespace gpgstack::transport {

/// The topic of `car`'s messages of type T (Plan, ParameterEstimates or
/// VehicleParameters): the type's default topic, '/', the car's name.
template <class T>
std::string car_topic(std::string_view car) {
  static_assert(std::is_same_v<T, messages::Plan> ||
                    std::is_same_v<T, messages::ParameterEstimates> ||
                    std::is_same_v<T, messages::VehicleParameters>,
                "only plans, estimates and shared parameters have one topic per car");
  std::string topic = MessageTraits<T>::default_topic;
  topic += '/';
  topic += car;
  return topic;
}

}  // namespace gpgstack::transport
