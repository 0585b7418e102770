#pragma once
#include "gpgstack/transport/qos.hpp"

#include <dds/dds.h>

#include <memory>
#include <string>

namespace gpgstack::transport::cyclonedds {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

/// Every policy gpgstack cares about set explicitly (the same ones as for Fast DDS).
QosPtr endpoint_qos(const Qos& qos);
/// The policy's name for an incompatible-QoS report.
std::string policy_name(dds_qos_policy_id_t id);

}  // namespace gpgstack::transport::cyclonedds
