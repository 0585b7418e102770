#pragma once
// What the ping sends and the pong echoes: one of two sample messages of quite
// different sizes (--message), on a ping and a pong topic per case.
#include "gpgstack/messages/sample_messages.hpp"

#include "fastdds/fastdds_conversions.hpp"

#include <cstddef>
#include <string>

namespace gpgstack::transport::bench {

namespace gm = gpgstack::messages;
namespace tf = gpgstack::transport::fastdds;

template <class T>
struct BenchMessage;

template <>
struct BenchMessage<gm::Plan> {
  static gm::Plan make() { return gm::samples::plan(1, 15); }
  static const char* describe() { return "Plan (sample_messages.hpp, horizon 15)"; }
};

template <>
struct BenchMessage<gm::WorldState> {
  static gm::WorldState make() { return gm::samples::world_state(1); }
  static const char* describe() { return "WorldState (sample_messages.hpp, 4 vehicles)"; }
};

/// Both message types carry a 64-bit `cycle`: the round trip's sequence number.
struct Topics {
  std::string ping;  ///< ping → pong
  std::string pong;  ///< pong → ping
  explicit Topics(const std::string& prefix) : ping(prefix + "/ping"), pong(prefix + "/pong") {}
};

/// The message's size on the wire, for the report: Fast DDS's CDR serialization
/// of the generated type, encapsulation included.
template <class T>
std::size_t serialized_size(const T& message) {
  typename tf::FastBinding<T>::Sample sample;
  tf::to_fast(message, sample);
  typename tf::FastBinding<T>::PubSubType type;
  return type.getSerializedSizeProvider(&sample)();
}

}  // namespace gpgstack::transport::bench
