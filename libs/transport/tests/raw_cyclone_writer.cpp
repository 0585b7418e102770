// transport_raw_cyclone_writer WORLD_TOPIC TELEMETRY_TOPIC: a raw Cyclone DDS writer
// of hand-built CDR streams (raw_cdr.hpp), in its own process so that its samples
// reach a Cyclone reader over the network (in one process Cyclone delivers locally,
// without deserializing). Started by transport_edge_test, inside its network
// namespace; driven over stdin/stdout:
//   it prints "matched" once every writer has a reader, then writes valid probes
//   every 100 ms until it reads "stop" (prints "stopped"); on "send" it writes the
//   malformed samples of each topic followed by a valid one (prints "sent"); it
//   exits on "quit" or end of input.
// Each stream is the sample of a type that is just an array of its bytes, named
// as the IDL type and without type information (Cyclone then matches by name, as
// with Fast DDS writers); one participant per distinct size, since a participant
// has one type per topic. Its domain has Cyclone's default MaxSampleSize (2 GiB).
#include "raw_cdr.hpp"

#include "cyclonedds/cyclone_core.hpp"
#include "cyclonedds/cyclone_qos.hpp"
#include "gpgstack/transport/qos.hpp"

#include <dds/dds.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;

namespace {

using Bytes = std::vector<unsigned char>;

/// A type of exactly n bytes named `type_name`: its CDR body is those bytes.
struct RawType {
  std::vector<std::uint32_t> ops;
  std::unique_ptr<dds_topic_descriptor_t> desc;
  RawType(const char* type_name, std::uint32_t n)
      : ops{static_cast<std::uint32_t>(DDS_OP_ADR) | static_cast<std::uint32_t>(DDS_OP_TYPE_ARR) |
                static_cast<std::uint32_t>(DDS_OP_SUBTYPE_1BY),
            0u, n, static_cast<std::uint32_t>(DDS_OP_RTS)} {
    desc.reset(new dds_topic_descriptor_t{n,
                                          1,
                                          0,
                                          0,
                                          type_name,
                                          nullptr,
                                          static_cast<std::uint32_t>(ops.size()),
                                          ops.data(),
                                          "",
                                          {nullptr, 0},
                                          {nullptr, 0},
                                          0});
  }
};

struct Writer {
  dds_entity_t entity;
  Bytes body;  // the stream without its 4-byte encapsulation (Cyclone writes that)
};

std::deque<RawType> types;
std::map<std::pair<std::string, std::size_t>, dds_entity_t> writers;  // (topic, size)
std::vector<dds_entity_t> participants;

dds_entity_t writer_for(const std::string& topic, const char* type_name, std::size_t size,
                        std::size_t slot) {
  const auto key = std::make_pair(topic, size);
  if (auto it = writers.find(key); it != writers.end()) return it->second;
  while (participants.size() <= slot)
    participants.push_back(dds_create_participant(0, nullptr, nullptr));
  types.emplace_back(type_name, static_cast<std::uint32_t>(size));
  const dds_entity_t t = dds_create_topic(participants[slot], types.back().desc.get(),
                                          topic.c_str(), nullptr, nullptr);
  Qos qos = qos_profile("telemetry");
  qos.history_depth = 16;
  const dds_entity_t w =
      dds_create_writer(participants[slot], t, cyclonedds::endpoint_qos(qos).get(), nullptr);
  if (t < 0 || w < 0) {
    std::cerr << "raw cyclone writer: cannot create a writer on " << topic << ": "
              << dds_strretcode(t < 0 ? t : w) << std::endl;
    std::exit(3);
  }
  writers.emplace(key, w);
  return w;
}

void write(dds_entity_t w, const Bytes& stream) {
  if (dds_write(w, stream.data() + 4) < 0) std::cerr << "raw cyclone writer: write failed\n";
}

bool read_line(std::string& line, int timeout_ms) {
  pollfd p{0, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return false;
  if (!std::getline(std::cin, line)) {
    line = "quit";
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " WORLD_TOPIC TELEMETRY_TOPIC\n";
    return 2;
  }
  const std::string world_topic = argv[1], telemetry_topic = argv[2];
  std::string xml = cyclonedds::domain_config_xml(NetworkConfig::loopback());
  xml = xml.substr(0, xml.find("<Internal>"));  // no sample-size limit on this side
  const dds_entity_t domain = dds_create_domain(0, xml.c_str());
  if (domain < 0) return 3;

  // One participant per distinct size of each topic (slot i: the i-th size).
  struct Stream {
    dds_entity_t writer;
    Bytes bytes;
  };
  auto streams = [&](const std::string& topic, const char* type, const std::vector<Bytes>& all) {
    std::vector<Stream> out;
    std::map<std::size_t, std::size_t> slots;
    for (const Bytes& b : all) {
      const std::size_t body = b.size() - 4;
      const std::size_t slot = slots.emplace(body, slots.size()).first->second;
      out.push_back({writer_for(topic, type, body, slot), b});
    }
    return out;
  };
  std::vector<Bytes> world = {world_state_cdr(world_probe())};
  for (Bytes& b : malformed_world_states()) world.push_back(std::move(b));
  world.push_back(world_state_cdr(world_after()));
  std::vector<Bytes> telemetry = {telemetry_cdr(telemetry_probe())};
  for (Bytes& b : malformed_telemetries()) telemetry.push_back(std::move(b));
  telemetry.push_back(telemetry_cdr(telemetry_after()));
  const std::vector<Stream> w = streams(world_topic, "gpgstack::dds::WorldState", world);
  const std::vector<Stream> t = streams(telemetry_topic, "gpgstack::dds::Telemetry", telemetry);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  for (const auto& [key, writer] : writers) {
    for (;;) {
      dds_publication_matched_status_t s{};
      dds_get_publication_matched_status(writer, &s);
      if (s.current_count > 0) break;
      if (std::chrono::steady_clock::now() > deadline) {
        std::cerr << "raw cyclone writer: no reader matched " << key.first << "\n";
        return 4;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  std::cout << "matched" << std::endl;
  std::string line;
  for (;;) {
    write(w.front().writer, w.front().bytes);
    write(t.front().writer, t.front().bytes);
    if (read_line(line, 100) && (line == "stop" || line == "quit")) break;
  }
  if (line == "quit") return 0;
  std::cout << "stopped" << std::endl;
  while (read_line(line, 60000) && line != "send" && line != "quit") {
  }
  if (line != "send") return 0;
  for (std::size_t i = 1; i < w.size(); ++i) write(w[i].writer, w[i].bytes);
  for (std::size_t i = 1; i < t.size(); ++i) write(t[i].writer, t[i].bytes);
  std::cout << "sent" << std::endl;
  while (read_line(line, 60000) && line != "quit") {
  }
  dds_delete(domain);
  return 0;
}
