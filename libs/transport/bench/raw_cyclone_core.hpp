#pragma once
// What a raw Cyclone DDS ping and pong share: a domain made from the transport's
// own (private) domain XML, a participant on it and the two topics, so that raw
// and ours share every network setting and differ in API only.
#include "ping_pong_sides.hpp"

#include <dds/dds.h>

namespace gpgstack::transport::bench {

/// A Cyclone domain created with gpgstack's loopback-only XML (never CYCLONEDDS_URI)
/// and one participant on it. The process must not hold a transport Cyclone
/// participant on the same domain id at the same time (the cases never overlap).
class RawCycloneCore {
 public:
  RawCycloneCore(const Setup& s, const dds_topic_descriptor_t* descriptor);
  ~RawCycloneCore() { dds_delete(domain_); }  // and everything in it
  RawCycloneCore(const RawCycloneCore&) = delete;
  RawCycloneCore& operator=(const RawCycloneCore&) = delete;

  dds_entity_t participant() const { return participant_; }
  dds_entity_t ping_topic() const { return ping_; }
  dds_entity_t pong_topic() const { return pong_; }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = -1;
  dds_entity_t ping_ = -1;
  dds_entity_t pong_ = -1;
};

}  // namespace gpgstack::transport::bench
