#pragma once
// Hand-built CDR streams of gpgstack's IDL types, for raw writers that send what no
// gpgstack writer can: lengths beyond the bounds, lying length fields, overlong
// strings. Shared by the edge tests and transport_raw_cyclone_writer.
#include "gpgstack/messages/limits.hpp"
#include "gpgstack/messages/sample_messages.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace gpgstack::transport::testing {

/// Peak resident memory of this process, kB (VmHWM).
inline long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

/// A little-endian XCDR1 stream (encapsulation CDR_LE), built field by field.
class CdrBytes {
 public:
  CdrBytes() : b_{0x00, 0x01, 0x00, 0x00} {}
  CdrBytes& u32(std::uint32_t v) { return put(v); }
  CdrBytes& i32(std::int32_t v) { return put(v); }
  CdrBytes& u64(std::uint64_t v) { return put(v); }
  CdrBytes& i64(std::int64_t v) { return put(v); }
  CdrBytes& f64(double v) { return put(v); }
  CdrBytes& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    b_.insert(b_.end(), s.begin(), s.end());
    b_.push_back(0);
    return *this;
  }
  const std::vector<unsigned char>& bytes() const { return b_; }

 private:
  template <class V>
  CdrBytes& put(V v) {
    while ((b_.size() - 4) % sizeof(V) != 0) b_.push_back(0);
    unsigned char raw[sizeof(V)];
    std::memcpy(raw, &v, sizeof(V));
    b_.insert(b_.end(), raw, raw + sizeof(V));
    return *this;
  }
  std::vector<unsigned char> b_;
};

/// A WorldState's CDR whose vehicles length field says `claimed` (its true count
/// if 0); `padding` bytes of zeros follow (a large sample that lies about its count).
inline std::vector<unsigned char> world_state_cdr(const messages::WorldState& m,
                                                  std::uint32_t claimed = 0,
                                                  std::size_t padding = 0) {
  CdrBytes c;
  c.u64(m.cycle).i64(m.stamp_ns);
  c.u32(claimed != 0 ? claimed : static_cast<std::uint32_t>(m.vehicles.size()));
  for (const messages::VehicleState& v : m.vehicles) {
    c.i32(v.id).u32(static_cast<std::uint32_t>(v.role));
    c.f64(v.px).f64(v.py).f64(v.heading).f64(v.speed).f64(v.length).f64(v.width);
    c.f64(v.last_input[0]).f64(v.last_input[1]);
  }
  std::vector<unsigned char> out = c.bytes();
  out.resize(out.size() + padding, 0);
  return out;
}

inline std::vector<unsigned char> telemetry_cdr(const messages::Telemetry& m) {
  CdrBytes c;
  c.str(m.service).u64(m.sequence_number).i64(m.stamp_ns);
  c.u32(static_cast<std::uint32_t>(m.figures.size()));
  for (const messages::Figure& f : m.figures) c.str(f.name).f64(f.value);
  return c.bytes();
}

// --- the cases, in the order they are sent; each is followed by a valid sample ---

inline messages::WorldState world_probe() { return messages::samples::world_state(3); }
inline messages::WorldState world_after() { return messages::samples::world_state(2); }
inline messages::Telemetry telemetry_probe() { return messages::samples::telemetry(3); }
inline messages::Telemetry telemetry_after() { return messages::samples::telemetry(2); }

/// WorldStates: 65 vehicles (more than the bound, and larger than the largest valid
/// sample), a length field claiming 10 million vehicles in a sample of ~300 bytes,
/// and one claiming a million in a 1 MB sample.
inline std::vector<std::vector<unsigned char>> malformed_world_states() {
  messages::WorldState too_many = messages::samples::world_state(1);
  for (std::size_t i = too_many.vehicles.size(); i <= messages::limits::kMaxVehicles; ++i) {
    too_many.vehicles.push_back(too_many.vehicles[0]);
    too_many.vehicles.back().id = static_cast<int>(100 + i);
  }
  return {world_state_cdr(too_many), world_state_cdr(messages::samples::world_state(1), 10'000'000),
          world_state_cdr(messages::samples::world_state(1), 1'000'000, (1u << 20) - 400)};
}

/// Telemetries: a 40-character service (bound 32), 65 figures (bound 64).
inline std::vector<std::vector<unsigned char>> malformed_telemetries() {
  messages::Telemetry long_service = messages::samples::telemetry(1);
  long_service.service = std::string(40, 's');
  messages::Telemetry too_many = messages::samples::telemetry(1);
  too_many.figures.assign(messages::limits::kMaxFigures + 1, {"f", 1.0});
  return {telemetry_cdr(long_service), telemetry_cdr(too_many)};
}

}  // namespace gpgstack::transport::testing
