#include "fastdds_qos.hpp"

#include "../qos_policy_names.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>

namespace gpgstack::transport::fastdds {

namespace fd = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

Locator_t udp_locator(const std::string& address, std::uint32_t port = 0) {
  Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(l, address);
  l.port = port;
  return l;
}

eprosima::fastrtps::Duration_t duration(std::chrono::nanoseconds d) {
  if (d.count() == 0) return eprosima::fastrtps::c_TimeInfinite;
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(d.count() / 1000000000),
                                        static_cast<std::uint32_t>(d.count() % 1000000000));
}

template <class EndpointQos>
void common(const Qos& qos, EndpointQos& q) {
  q.reliability().kind = qos.reliability == Reliability::Reliable ? fd::RELIABLE_RELIABILITY_QOS
                                                                  : fd::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = qos.durability == Durability::TransientLocal
                            ? fd::TRANSIENT_LOCAL_DURABILITY_QOS
                            : fd::VOLATILE_DURABILITY_QOS;
  q.history().kind = fd::KEEP_LAST_HISTORY_QOS;
  q.history().depth = qos.history_depth;
  q.deadline().period = duration(qos.deadline);
  q.liveliness().kind = fd::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = duration(qos.liveliness_lease);
  if (qos.liveliness_lease.count() > 0)
    q.liveliness().announcement_period = duration(qos.liveliness_lease / 3);
  // Data sharing would bypass the UDP transport (and the network namespace).
  q.data_sharing().off();
}

}  // namespace

fd::DomainParticipantQos participant_qos(const std::string& name, const NetworkConfig& network) {
  fd::DomainParticipantQos q;
  q.name(name);
  // No built-in transports: they are UDP on every interface plus shared memory.
  q.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = network.interfaces;
  udp->maxInitialPeersRange = static_cast<std::uint32_t>(network.max_participants);
  // Largest datagram (Fast DDS's default, set explicitly): the largest valid
  // message (a Plan at the bounds of limits.hpp, 53 kB) fits in one; larger samples
  // are fragmented and then refused by the readers' payload limit (reader_qos).
  udp->maxMessageSize = 65500;
  q.transport().user_transports.push_back(udp);

  auto& builtin = q.wire_protocol().builtin;
  // With unicast discovery a participant that starts later learns of the running
  // ones from their periodic announcements only (Fast DDS's default: every 3 s),
  // so a restarted service would wait up to 3 s for its peers: every 250 ms
  // instead (a few small datagrams per peer slot on loopback).
  builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(0, 250000000u);
  builtin.initialPeersList.clear();
  for (const auto& peer : network.peers) builtin.initialPeersList.push_back(udp_locator(peer));
  // Explicit unicast locators replace the default ones, including the multicast
  // discovery locator; add it back only when the config allows multicast.
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficMulticastLocatorList.clear();
  q.wire_protocol().default_unicast_locator_list.clear();
  q.wire_protocol().default_multicast_locator_list.clear();
  for (const auto& address : network.interfaces) {
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator(address));
    q.wire_protocol().default_unicast_locator_list.push_back(udp_locator(address));
  }
  if (network.multicast)
    builtin.metatrafficMulticastLocatorList.push_back(udp_locator("239.255.0.1"));
  return q;
}

void add_security(const SecurityConfig& security, fd::DomainParticipantQos& q) {
  // Fast DDS takes only file:// URIs with an absolute path ("Unsupported URI
  // format" otherwise); SecurityConfig::files() makes them absolute.
  const SecurityFiles f = security.files();
  auto uri = [](const std::string& path) { return "file://" + path; };
  auto& p = q.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.identity_certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

fd::DataWriterQos writer_qos(const Qos& qos) {
  fd::DataWriterQos q;
  common(qos, q);
  q.publish_mode().kind = fd::SYNCHRONOUS_PUBLISH_MODE;
  // Fast DDS announces a reliable writer's history every 3 s by default, so a lost
  // sample is repaired only seconds later, whole planning cycles late; Cyclone
  // does it every 100 ms. Match Cyclone.
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000u);
  return q;
}

fd::DataReaderQos reader_qos(const Qos& qos) {
  fd::DataReaderQos q;
  common(qos, q);
  // Payloads of the type's maximum serialized size (from the IDL bounds), fixed:
  // Fast DDS then refuses a larger sample when its first fragment arrives, before
  // allocating anything for it. The default (PREALLOCATED_WITH_REALLOC) grows a
  // payload to whatever size a writer announces, hundreds of MB if it says so.
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
  // Preallocated at that size: as many as the history keeps, not Fast DDS's 100.
  q.resource_limits().allocated_samples = std::max(qos.history_depth, 1);
  return q;
}

std::string policy_name(fd::QosPolicyId_t id) {
  if (const char* n = detail::standard_policy_name(static_cast<int>(id))) return n;
  switch (id) {
    case fd::DATAREPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case fd::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY_ENFORCEMENT";
    default: return "policy " + std::to_string(static_cast<int>(id));
  }
}

}  // namespace gpgstack::transport::fastdds
