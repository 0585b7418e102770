#pragma once
// One Cyclone DDS participant on a domain this process created with gpgstack's
// network settings, shared by the participant object and its endpoints.
//
// Cyclone reads its configuration when a domain is created. Creating the domain
// explicitly (dds_create_domain with our XML) before the first participant means
// CYCLONEDDS_URI is never consulted. A domain is created once per process and id:
// every participant on it must ask for the same settings.
#include "gpgstack/transport/participant.hpp"

#include <dds/dds.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace gpgstack::transport::cyclonedds {

/// The Cyclone configuration XML for a network config (General + Discovery).
std::string domain_config_xml(const NetworkConfig& network);

class CycloneDomain;

class CycloneCore {
 public:
  /// Throws TransportError.
  CycloneCore(const ParticipantConfig& config, std::shared_ptr<detail::ParticipantEvents> events);
  ~CycloneCore();
  CycloneCore(const CycloneCore&) = delete;
  CycloneCore& operator=(const CycloneCore&) = delete;

  dds_entity_t participant() const { return participant_; }
  /// The topic of that name and type, created on first use. Throws TransportError.
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t* descriptor);

 private:
  std::shared_ptr<CycloneDomain> domain_;
  std::shared_ptr<detail::ParticipantEvents> events_;
  dds_entity_t participant_ = 0;
  std::mutex mutex_;
  std::map<std::string, dds_entity_t> topics_;
};

/// A Cyclone return code as text, for error messages.
std::string cyclone_error(dds_return_t code);

}  // namespace gpgstack::transport::cyclonedds
