#include "raw_cyclone_endpoints.hpp"

#include "cyclonedds/cyclone_core.hpp"
#include "cyclonedds/cyclone_qos.hpp"

#include <stdexcept>

namespace gpgstack::transport::bench {

namespace tc = gpgstack::transport::cyclonedds;

dds_entity_t cyclone_reader(dds_entity_t participant, dds_entity_t topic, const gt::Qos& qos,
                            void* arg, dds_on_data_available_fn on_data) {
  dds_listener_t* listener = dds_create_listener(arg);
  dds_lset_data_available(listener, on_data);
  const dds_entity_t r =
      dds_create_reader(participant, topic, tc::endpoint_qos(qos).get(), listener);
  dds_delete_listener(listener);
  if (r < 0) throw std::runtime_error("raw Cyclone DDS: no reader: " + tc::cyclone_error(r));
  return r;
}

dds_entity_t cyclone_writer(dds_entity_t participant, dds_entity_t topic, const gt::Qos& qos) {
  const dds_entity_t w =
      dds_create_writer(participant, topic, tc::endpoint_qos(qos).get(), nullptr);
  if (w < 0) throw std::runtime_error("raw Cyclone DDS: no writer: " + tc::cyclone_error(w));
  return w;
}

}  // namespace gpgstack::transport::bench
