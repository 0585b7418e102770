#include "our_ping_pong.hpp"

namespace gpgstack::transport::bench {

gt::ParticipantConfig our_config(gt::Vendor vendor, const Setup& s) {
  gt::ParticipantConfig c;
  c.vendor = vendor;
  c.domain_id = s.domain;
  c.name = s.name;
  c.network = gt::NetworkConfig::loopback();
  return c;
}

}  // namespace gpgstack::transport::bench
