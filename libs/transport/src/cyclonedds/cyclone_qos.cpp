#include "cyclone_qos.hpp"

#include "../qos_policy_names.hpp"

namespace gpgstack::transport::cyclonedds {

namespace {
dds_duration_t duration(std::chrono::nanoseconds d) {
  return d.count() == 0 ? DDS_INFINITY : static_cast<dds_duration_t>(d.count());
}
}  // namespace

QosPtr endpoint_qos(const Qos& qos) {
  QosPtr q(dds_create_qos());
  dds_qset_reliability(q.get(),
                       qos.reliability == Reliability::Reliable ? DDS_RELIABILITY_RELIABLE
                                                                : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q.get(), qos.durability == Durability::TransientLocal
                                   ? DDS_DURABILITY_TRANSIENT_LOCAL
                                   : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, qos.history_depth);
  dds_qset_deadline(q.get(), duration(qos.deadline));
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, duration(qos.liveliness_lease));
  return q;
}

std::string policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_PROPERTY_QOS_POLICY_ID: return "PROPERTY";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY_ENFORCEMENT";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    default: break;
  }
  if (const char* n = detail::standard_policy_name(static_cast<int>(id))) return n;
  return "policy " + std::to_string(static_cast<int>(id));
}

}  // namespace gpgstack::transport::cyclonedds
