#pragma once
// Readers and writers on a raw Cyclone participant, with the endpoint QoS the
// transport makes from the same gt::Qos; and the take with loans both raw
// Cyclone listeners use.
#include "gpgstack/transport/qos.hpp"

#include <dds/dds.h>

namespace gpgstack::transport::bench {

namespace gt = gpgstack::transport;

/// Takes everything available with loans, calls f on each valid sample.
template <class Sample, class F>
void take_loaned(dds_entity_t reader, F&& f) {
  constexpr int kBatch = 16;
  for (;;) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data) f(*static_cast<const Sample*>(samples[i]));
    dds_return_loan(reader, samples, n);
    if (n < kBatch) return;
  }
}

/// A reader whose data-available listener calls on_data(reader, arg); throws on failure.
dds_entity_t cyclone_reader(dds_entity_t participant, dds_entity_t topic, const gt::Qos& qos,
                            void* arg, dds_on_data_available_fn on_data);

/// A writer without listener; throws on failure.
dds_entity_t cyclone_writer(dds_entity_t participant, dds_entity_t topic, const gt::Qos& qos);

}  // namespace gpgstack::transport::bench
