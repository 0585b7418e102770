#include "cyclone_core.hpp"

#include "../wire_limits.hpp"
#include "cyclone_deserialization_watch.hpp"
#include "cyclone_security_watch.hpp"
#include "gpgstack/transport/transport_error.hpp"

#include <array>
#include <sstream>

namespace gpgstack::transport::cyclonedds {

std::string cyclone_error(dds_return_t code) { return dds_strretcode(code); }

std::string domain_config_xml(const NetworkConfig& network) {
  std::ostringstream x;
  x << "<General><Interfaces>";
  for (const auto& a : network.interfaces) x << "<NetworkInterface address=\"" << a << "\"/>";
  x << "</Interfaces><AllowMulticast>" << (network.multicast ? "true" : "false")
    << "</AllowMulticast></General>"
    << "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>"
    << network.max_participants - 1 << "</MaxAutoParticipantIndex><Peers>";
  for (const auto& p : network.peers) x << "<Peer address=\"" << p << "\"/>";
  // Unicast discovery reaches a participant that starts later only through the
  // others' periodic announcements (Cyclone's default: every 30 s): a restarted
  // service would wait that long for its peers. 250 ms, as Fast DDS's below.
  x << "</Peers><SPDPInterval>250ms</SPDPInterval></Discovery>";
  // Samples larger than any valid gpgstack message are dropped (and logged, which
  // the deserialization watch counts) when their first fragment arrives, before
  // Cyclone reassembles them. Cyclone's default is 2 GiB.
  x << "<Internal><MaxSampleSize>" << kMaxSampleSize << "B</MaxSampleSize></Internal>";
  // Cyclone's receive buffers (1 MiB per receive thread by default, in 128 KiB
  // chunks) are a ring whose pages are touched for the first time as the ring
  // goes round: at a stack's few kB/s that took most of an hour, and the 1-hour
  // soak read it as 1.2 MB/h of growth (heaptrack: 3.2 MB in nn_rbufpool_new and
  // nn_rmsg_new, no live heap growth). 256 KiB per thread holds every in-flight
  // message here many times over (the largest sample is 53.6 kB) and is gone
  // round within the warm-up. The chunk stays 128 KiB: a Fast DDS peer sends
  // datagrams of up to 64 KiB, and a chunk must hold one.
  x << "<Sizing><ReceiveBufferSize>256KiB</ReceiveBufferSize>"
    << "<ReceiveBufferChunkSize>128KiB</ReceiveBufferChunkSize></Sizing>";
  return x.str();
}

// A domain created by this process, shared by its participants.
class CycloneDomain {
 public:
  CycloneDomain(int id, std::string xml) : id_(id), xml_(std::move(xml)) {
    handle_ = dds_create_domain(static_cast<dds_domainid_t>(id), xml_.c_str());
    if (handle_ < 0)
      throw TransportError("Cyclone DDS could not create domain " + std::to_string(id) +
                           " with gpgstack's network settings: " + cyclone_error(handle_) +
                           (handle_ == DDS_RETCODE_PRECONDITION_NOT_MET
                                ? " (the domain already exists in this process, created "
                                  "outside gpgstack's transport)"
                                : ""));
  }
  ~CycloneDomain() { dds_delete(handle_); }
  const std::string& xml() const { return xml_; }

  static std::shared_ptr<CycloneDomain> acquire(int id, const std::string& xml) {
    static std::mutex mutex;
    static std::map<int, std::weak_ptr<CycloneDomain>> domains;
    std::lock_guard lock(mutex);
    if (auto existing = domains[id].lock()) {
      if (existing->xml() != xml)
        throw TransportError("Cyclone DDS domain " + std::to_string(id) +
                             " is already in use in this process with other network settings");
      return existing;
    }
    auto created = std::make_shared<CycloneDomain>(id, xml);
    domains[id] = created;
    return created;
  }

 private:
  int id_;
  std::string xml_;
  dds_entity_t handle_ = 0;
};

namespace {

// The builtin plugins by their short names (Debian installs them in the
// library folder of libddsc) with the fleet's files as file: URIs.
void add_security(const SecurityConfig& security, dds_qos_t* qos) {
  const SecurityFiles f = security.files();
  auto prop = [qos](const char* name, const std::string& value) {
    dds_qset_prop(qos, name, value.c_str());
  };
  auto uri = [](const std::string& path) { return "file:" + path; };
  for (auto [plugin, library, init, finalize] :
       {std::array<const char*, 4>{"auth", "dds_security_auth", "init_authentication",
                                   "finalize_authentication"},
        std::array<const char*, 4>{"crypto", "dds_security_crypto", "init_crypto",
                                   "finalize_crypto"},
        std::array<const char*, 4>{"access", "dds_security_ac", "init_access_control",
                                   "finalize_access_control"}}) {
    const std::string base = std::string("dds.sec.") + plugin + ".library.";
    prop((base + "path").c_str(), library);
    prop((base + "init").c_str(), init);
    prop((base + "finalize").c_str(), finalize);
  }
  prop("dds.sec.auth.identity_ca", uri(f.identity_ca));
  prop("dds.sec.auth.identity_certificate", uri(f.identity_certificate));
  prop("dds.sec.auth.private_key", uri(f.private_key));
  prop("dds.sec.access.permissions_ca", uri(f.permissions_ca));
  prop("dds.sec.access.governance", uri(f.governance));
  prop("dds.sec.access.permissions", uri(f.permissions));
}

}  // namespace

CycloneCore::CycloneCore(const ParticipantConfig& config,
                         std::shared_ptr<detail::ParticipantEvents> events)
    : domain_(CycloneDomain::acquire(config.domain_id, domain_config_xml(config.network))),
      events_(std::move(events)) {
  const bool secure = config.security && config.security->authenticated();
  if (secure) {
    // Cyclone reports security failures only in its log: watch it from now on.
    install_log_sink();
    watch_security(this, events_);
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, config.name.c_str());
  if (secure) add_security(*config.security, qos);
  participant_ =
      dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (participant_ < 0) {
    if (secure) unwatch_security(this);
    throw TransportError("Cyclone DDS could not create participant '" + config.name +
                         "' on domain " + std::to_string(config.domain_id) + ": " +
                         cyclone_error(participant_) +
                         (secure ? " (DDS Security as '" + config.security->identity +
                                       "': Cyclone DDS logged why, see the lines above)"
                                 : ""));
  }
}

CycloneCore::~CycloneCore() {
  unwatch_security(this);
  dds_delete(participant_);
}

dds_entity_t CycloneCore::topic(const std::string& name, const dds_topic_descriptor_t* descriptor) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const dds_entity_t t = dds_create_topic(participant_, descriptor, name.c_str(), nullptr, nullptr);
  if (t < 0)
    throw TransportError("Cyclone DDS could not create topic '" + name + "' of type " +
                         descriptor->m_typename + ": " + cyclone_error(t));
  topics_.emplace(name, t);
  return t;
}

}  // namespace gpgstack::transport::cyclonedds
