#pragma once
// What a raw Fast DDS ping and pong share: a participant, a publisher, a
// subscriber and the two topics, built with the transport's own (private) QoS
// functions, so that raw and ours share every QoS value and differ in API only.
#include "ping_pong_sides.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace gpgstack::transport::bench {

namespace fd = eprosima::fastdds::dds;
using FastReturn = eprosima::fastrtps::types::ReturnCode_t;

/// A Fast DDS participant with gpgstack's loopback-only participant QoS (never the
/// factory's default QoS, which uses every interface, multicast and shared memory).
class RawFastCore {
 public:
  RawFastCore(const Setup& s, fd::TypeSupport type);
  ~RawFastCore() { destroy(); }
  RawFastCore(const RawFastCore&) = delete;
  RawFastCore& operator=(const RawFastCore&) = delete;

  fd::Publisher* publisher() const { return publisher_; }
  fd::Subscriber* subscriber() const { return subscriber_; }
  fd::Topic* ping_topic() const { return ping_; }
  fd::Topic* pong_topic() const { return pong_; }

 private:
  void destroy();
  fd::TypeSupport type_;
  fd::DomainParticipant* participant_ = nullptr;
  fd::Publisher* publisher_ = nullptr;
  fd::Subscriber* subscriber_ = nullptr;
  fd::Topic* ping_ = nullptr;
  fd::Topic* pong_ = nullptr;
};

}  // namespace gpgstack::transport::bench
