#pragma once
// gpgstack's vendor-neutral settings in Fast DDS terms. Every QoS object is built
// from a default-constructed value, never from the factory's defaults, which XML
// profiles (FASTRTPS_DEFAULT_PROFILES_FILE) could change.
#include "gpgstack/transport/network_config.hpp"
#include "gpgstack/transport/qos.hpp"
#include "gpgstack/transport/security_config.hpp"

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <string>

namespace gpgstack::transport::fastdds {

eprosima::fastdds::dds::DomainParticipantQos participant_qos(const std::string& name,
                                                             const NetworkConfig& network);
/// Adds the builtin security plugins with the files of `security` (an
/// authenticated config) to `qos`'s properties.
void add_security(const SecurityConfig& security,
                  eprosima::fastdds::dds::DomainParticipantQos& qos);
eprosima::fastdds::dds::DataWriterQos writer_qos(const Qos& qos);
eprosima::fastdds::dds::DataReaderQos reader_qos(const Qos& qos);
/// The policy's name for an incompatible-QoS report.
std::string policy_name(eprosima::fastdds::dds::QosPolicyId_t id);

}  // namespace gpgstack::transport::fastdds
