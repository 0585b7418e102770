#include "qos_policy_names.hpp"

namespace gpgstack::transport::detail {

const char* standard_policy_name(int id) {
  static const char* const names[] = {"INVALID",
                                      "USER_DATA",
                                      "DURABILITY",
                                      "PRESENTATION",
                                      "DEADLINE",
                                      "LATENCY_BUDGET",
                                      "OWNERSHIP",
                                      "OWNERSHIP_STRENGTH",
                                      "LIVELINESS",
                                      "TIME_BASED_FILTER",
                                      "PARTITION",
                                      "RELIABILITY",
                                      "DESTINATION_ORDER",
                                      "HISTORY",
                                      "RESOURCE_LIMITS",
                                      "ENTITY_FACTORY",
                                      "WRITER_DATA_LIFECYCLE",
                                      "READER_DATA_LIFECYCLE",
                                      "TOPIC_DATA",
                                      "GROUP_DATA",
                                      "TRANSPORT_PRIORITY",
                                      "LIFESPAN",
                                      "DURABILITY_SERVICE"};
  if (id < 0 || id >= static_cast<int>(sizeof(names) / sizeof(names[0]))) return nullptr;
  return names[id];
}

}  // namespace gpgstack::transport::detail
