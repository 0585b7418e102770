// transport_oversize_probe: how much memory a reader needs for one sample whose
// length field claims far more entries than the IDL bound (issue #8).
//
//   tests/netns/run-in-private-netns.sh build/libs/transport/tests/transport_oversize_probe \
//       --reader fastdds|cyclonedds [--unbounded] [--claim 10000000] [--bytes 10485760]
//
// A forked child (before any DDS runs) is a raw Fast DDS writer that sends a
// WorldState of --bytes bytes whose vehicles length field says --claim, then valid
// WorldStates. The parent is the reader: gpgstack's Subscriber, or with
// --unbounded what gpgstack had before (a Fast DDS reader of the generated type
// with Fast DDS's default payload policy; a Cyclone domain without MaxSampleSize).
// It prints its peak resident memory (VmHWM) before and after, and what its reader
// counted.
#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/private_network_namespace.hpp"

#include "cyclonedds/cyclone_core.hpp"
#include "fastdds/fastdds_qos.hpp"
#include "raw_fastdds_cdr_type.hpp"

#include "cyclone_idl/world_state.h"
#include "fastdds_idl/world_statePubSubTypes.h"

#include <dds/dds.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

using namespace gpgstack;
using namespace std::chrono_literals;
namespace fd = eprosima::fastdds::dds;
namespace gt = gpgstack::transport;

namespace {

const char* kTopic = "gpgstack_probe/world_state";

long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

/// A WorldState's CDR (little endian) with the vehicles length field `claimed`,
/// padded with zeros to `bytes`.
std::vector<unsigned char> world_cdr(const messages::WorldState& m, std::uint32_t claimed,
                                     std::size_t bytes) {
  std::vector<unsigned char> b{0x00, 0x01, 0x00, 0x00};
  auto put = [&](auto v) {
    while ((b.size() - 4) % sizeof(v) != 0) b.push_back(0);
    unsigned char raw[sizeof(v)];
    std::memcpy(raw, &v, sizeof(v));
    b.insert(b.end(), raw, raw + sizeof(v));
  };
  put(m.cycle);
  put(m.stamp_ns);
  put(claimed);
  for (const auto& v : m.vehicles) {
    put(std::int32_t{v.id});
    put(static_cast<std::uint32_t>(v.role));
    for (double d :
         {v.px, v.py, v.heading, v.speed, v.length, v.width, v.last_input[0], v.last_input[1]})
      put(d);
  }
  if (b.size() < bytes) b.resize(bytes, 0);
  return b;
}

gt::Qos probe_qos() {
  gt::Qos q = gt::qos_profile("telemetry");
  q.history_depth = 4;
  return q;
}

int run_writer(std::uint32_t claim, std::size_t bytes) {
  auto* factory = fd::DomainParticipantFactory::get_instance();
  fd::DomainParticipant* p = factory->create_participant(
      0, gt::fastdds::participant_qos("probe-writer", gt::NetworkConfig::loopback()));
  if (p == nullptr) return 2;
  fd::TypeSupport type(new gt::testing::RawCdrType("gpgstack::dds::WorldState", 64u << 20));
  type.register_type(p);
  fd::Topic* t = p->create_topic(kTopic, type.get_type_name(), fd::TopicQos());
  fd::Publisher* pub = p->create_publisher(fd::PublisherQos());
  fd::DataWriterQos q = gt::fastdds::writer_qos(probe_qos());
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  fd::DataWriter* w = pub->create_datawriter(t, q);
  for (int i = 0; i < 1500; ++i) {
    fd::PublicationMatchedStatus s;
    w->get_publication_matched_status(s);
    if (s.current_count > 0) break;
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(1s);
  std::vector<unsigned char> big = world_cdr(messages::samples::world_state(1), claim, bytes);
  w->write(&big);
  big.clear();
  big.shrink_to_fit();
  std::vector<unsigned char> valid = world_cdr(messages::samples::world_state(2), 4, 0);
  for (int i = 0; i < 20; ++i) {
    w->write(&valid);
    std::this_thread::sleep_for(200ms);
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  return 0;
}

// What gpgstack's Fast DDS reader was before: the generated type, Fast DDS's
// default payload policy (PREALLOCATED_WITH_REALLOC).
class UnboundedFastReader : public fd::DataReaderListener {
 public:
  std::atomic<int> valid{0};
  void on_data_available(fd::DataReader* r) override {
    gpgstack::dds::WorldState s;
    fd::SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) ++valid;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string reader = "fastdds";
  bool unbounded = false;
  std::uint32_t claim = 10'000'000;
  std::size_t bytes = 10u << 20;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reader" && i + 1 < argc)
      reader = argv[++i];
    else if (a == "--unbounded")
      unbounded = true;
    else if (a == "--claim" && i + 1 < argc)
      claim = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    else if (a == "--bytes" && i + 1 < argc)
      bytes = std::stoul(argv[++i]);
    else {
      std::cerr << "usage: " << argv[0]
                << " --reader fastdds|cyclonedds [--unbounded] [--claim N] [--bytes B]\n";
      return 2;
    }
  }
  if (!gt::in_private_network_namespace()) {
    std::cerr << "run it through tests/netns/run-in-private-netns.sh\n";
    return 2;
  }
  const pid_t child = fork();
  if (child == 0) _exit(run_writer(claim, bytes));

  const long before = peak_rss_kb();
  long matched_peak = 0;
  int valid = 0;
  std::int64_t rejected = 0;
  std::string last_rejection;
  const auto deadline = std::chrono::steady_clock::now() + 12s;
  if (!unbounded) {
    gt::ParticipantConfig config;
    config.vendor = gt::parse_vendor(reader);
    auto participant = gt::Participant::create(config);
    auto sub = participant->create_subscriber<messages::WorldState>(kTopic, probe_qos());
    sub.wait_for_matched(1, 15s);
    matched_peak = peak_rss_kb();
    while (std::chrono::steady_clock::now() < deadline)
      if (sub.take(100ms)) ++valid;
    rejected = sub.status().rejected;
    last_rejection = sub.status().last_rejection;
  } else if (reader == "fastdds") {
    auto* factory = fd::DomainParticipantFactory::get_instance();
    fd::DomainParticipant* p = factory->create_participant(
        0, gt::fastdds::participant_qos("probe-reader", gt::NetworkConfig::loopback()));
    fd::TypeSupport type(new gpgstack::dds::WorldStatePubSubType());
    type.register_type(p);
    fd::Topic* t = p->create_topic(kTopic, type.get_type_name(), fd::TopicQos());
    fd::Subscriber* s = p->create_subscriber(fd::SubscriberQos());
    fd::DataReaderQos q;  // as before: the endpoint policies, Fast DDS's payload policy
    const fd::DataReaderQos ours = gt::fastdds::reader_qos(probe_qos());
    q.reliability() = ours.reliability();
    q.durability() = ours.durability();
    q.history() = ours.history();
    q.data_sharing().off();
    UnboundedFastReader listener;
    fd::DataReader* r = s->create_datareader(t, q, &listener);
    (void)r;
    matched_peak = peak_rss_kb();
    while (std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(100ms);
    valid = listener.valid;
    p->delete_contained_entities();
    factory->delete_participant(p);
  } else {
    // Cyclone without MaxSampleSize (its default, 2 GiB), as before.
    std::string xml = gt::cyclonedds::domain_config_xml(gt::NetworkConfig::loopback());
    xml = xml.substr(0, xml.find("<Internal>"));
    const dds_entity_t domain = dds_create_domain(0, xml.c_str());
    const dds_entity_t p = dds_create_participant(0, nullptr, nullptr);
    const dds_entity_t t =
        dds_create_topic(p, &gpgstack_dds_WorldState_desc, kTopic, nullptr, nullptr);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 4);
    const dds_entity_t r = dds_create_reader(p, t, q, nullptr);
    dds_delete_qos(q);
    matched_peak = peak_rss_kb();
    while (std::chrono::steady_clock::now() < deadline) {
      void* samples[4] = {};
      dds_sample_info_t infos[4];
      const int n = dds_take(r, samples, infos, 4, 4);
      for (int i = 0; i < n; ++i) valid += infos[i].valid_data ? 1 : 0;
      if (n > 0) dds_return_loan(r, samples, n);
      std::this_thread::sleep_for(50ms);
    }
    dds_delete(domain);
  }
  int status = 0;
  waitpid(child, &status, 0);
  const long after = peak_rss_kb();
  std::cout << "reader " << reader << (unbounded ? " (unbounded, as before)" : " (gpgstack)")
            << ", one " << bytes << "-byte sample claiming " << claim << " vehicles:\n"
            << "  VmHWM before DDS " << before / 1024 << " MB, after setup " << matched_peak / 1024
            << " MB, after the sample " << after / 1024 << " MB (grew "
            << (after - matched_peak) / 1024 << " MB)\n"
            << "  valid samples delivered after it: " << valid
            << ", rejected (counted): " << rejected
            << (last_rejection.empty() ? "" : ", last: " + last_rejection) << "\n";
  return 0;
}
