#include "raw_cyclone_core.hpp"

#include "gpgstack/transport/network_config.hpp"

#include "cyclonedds/cyclone_core.hpp"
#include "loopback_bind_guard.hpp"

#include <stdexcept>
#include <string>

namespace gpgstack::transport::bench {

namespace tc = gpgstack::transport::cyclonedds;

RawCycloneCore::RawCycloneCore(const Setup& s, const dds_topic_descriptor_t* descriptor) {
  gt::detail::enable_loopback_bind_guard();
  const std::string xml = tc::domain_config_xml(gt::NetworkConfig::loopback());
  domain_ = dds_create_domain(static_cast<dds_domainid_t>(s.domain), xml.c_str());
  if (domain_ < 0)
    throw std::runtime_error("raw Cyclone DDS: no domain: " + tc::cyclone_error(domain_));
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, s.name.c_str());
  participant_ = dds_create_participant(static_cast<dds_domainid_t>(s.domain), qos, nullptr);
  dds_delete_qos(qos);
  if (participant_ >= 0) {
    ping_ = dds_create_topic(participant_, descriptor, s.ping_topic.c_str(), nullptr, nullptr);
    pong_ = dds_create_topic(participant_, descriptor, s.pong_topic.c_str(), nullptr, nullptr);
  }
  if (participant_ < 0 || ping_ < 0 || pong_ < 0) {
    dds_delete(domain_);
    throw std::runtime_error("raw Cyclone DDS: no participant/topics");
  }
}

}  // namespace gpgstack::transport::bench
