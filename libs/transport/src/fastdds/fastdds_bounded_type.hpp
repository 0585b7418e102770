#pragma once
// Fast DDS's side of "every message bounded on the wire".
//
// fastddsgen 2.3 uses an IDL bound only for the type's maximum serialized size:
// its deserializers do not check it (a sequence is resized to whatever count its
// length field claims, an overlong bounded string is silently cut), and a sample
// that fails to deserialize is dropped inside DataReader::take without any status
// or log line. So gpgstack registers BoundedPubSubType<T> instead of the generated
// PubSubType: its deserialize() first walks the CDR stream and refuses a length
// above the IDL bound (or beyond the payload) before the generated code allocates
// anything, and reports every failure to the reader whose take() caused it
// (TakeRejections, a per-thread collector the FastReader opens around its takes).
//
// Samples whose payload exceeds the type's maximum serialized size never reach
// deserialize(): the readers' history is PREALLOCATED_MEMORY_MODE at that size
// (fastdds_qos.cpp), so Fast DDS refuses them when the first fragment arrives,
// before allocating, and logs an error naming the sizes only. watch_oversize()
// turns that log line into a rejection of the reader it concerns.
#include "fastdds_conversions.hpp"
#include "gpgstack/transport/detail/endpoint_state.hpp"

#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gpgstack::transport::fastdds {

/// Why a serialized sample of the domain type T is not within its IDL bounds or is
/// not a well-formed CDR stream of it; empty when it is. Reads the stream without
/// allocating. `data` starts with the 4-byte encapsulation header.
template <class T>
std::string check_cdr(const unsigned char* data, std::uint32_t length);

/// Collects, on the current thread and while it exists, the reasons of the
/// deserialization failures Fast DDS runs into (inside take_next_sample).
/// Failures on threads without one (Fast DDS also deserializes on its receive
/// thread to compute a key) are not reported: the same sample fails again in
/// take(), where it is dropped and reported once.
class TakeRejections {
 public:
  TakeRejections();
  ~TakeRejections();
  TakeRejections(const TakeRejections&) = delete;
  TakeRejections& operator=(const TakeRejections&) = delete;
  /// The reasons collected since the last call.
  std::vector<std::string> take();

  /// Called by BoundedPubSubType on a failure.
  static void report(std::string reason);

 private:
  TakeRejections* previous_;
  std::vector<std::string> reasons_;
};

template <class T>
class BoundedPubSubType final : public FastBinding<T>::PubSubType {
 public:
  using Base = typename FastBinding<T>::PubSubType;

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    const std::uint32_t max = max_serialized_size();
    if (payload->length > max) {
      TakeRejections::report("its payload of " + std::to_string(payload->length) +
                             " bytes is larger than the largest valid " + this->getName() + " (" +
                             std::to_string(max) + " bytes)");
      return false;
    }
    if (std::string why = check_cdr<T>(payload->data, payload->length); !why.empty()) {
      TakeRejections::report(std::move(why));
      return false;
    }
    if (!Base::deserialize(payload, data)) {
      TakeRejections::report("Fast DDS could not deserialize it: a malformed CDR stream");
      return false;
    }
    return true;
  }

  /// The generated maximum serialized size with the encapsulation, from the IDL
  /// bounds (m_typeSize may be raised per reader, see FastDdsCore::create_reader).
  std::uint32_t max_serialized_size() const { return bound_size_; }

 private:
  std::uint32_t bound_size_ = this->m_typeSize;
};

/// Counts the payloads Fast DDS refuses for being larger than a reader's history
/// payload size as rejections of that reader. The log line names only that size
/// (the reader's m_typeSize + 3 at creation), so each watched reader of the process
/// gets its own: the returned m_typeSize, type_max_size + k for the smallest free
/// k, with which the reader must be created (its history then holds samples up to
/// a few bytes above the bound; check_cdr refuses those). Installs a Fast DDS log
/// consumer on first use.
std::uint32_t watch_oversize(const void* id, std::string type_name, std::uint32_t type_max_size,
                             std::weak_ptr<detail::EndpointState> reader);
void unwatch_oversize(const void* id);

}  // namespace gpgstack::transport::fastdds
