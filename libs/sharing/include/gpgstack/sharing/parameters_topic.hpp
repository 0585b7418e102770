#pragma once
// The topic a car shares its own parameters on: one per car, named after it. The
// fleet's DDS Security permissions (deploy/make-fleet-pki.sh) let each car's
// identity write only its own topic, so the topic a value arrives on says who
// sent it: SharedParameterTable refuses a value naming another car.
#include <string>

namespace gpgstack::sharing {

inline constexpr const char* kParametersTopicPrefix = "gpgstack/vehicle_parameters/";

inline std::string parameters_topic(const std::string& vehicle_name) {
  return kParametersTopicPrefix + vehicle_name;
}

}  // namespace gpgstack::sharing
