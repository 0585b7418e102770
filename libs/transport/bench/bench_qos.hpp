#pragma once
// The QoS of every case, ours and raw alike, so that the two differ in API only;
// and the line the report describes it with.
#include "gpgstack/transport/qos.hpp"

#include <string>

namespace gpgstack::transport::bench {

namespace gt = gpgstack::transport;

/// The QoS every case uses, ours and raw alike. "bench" is the setting of the
/// earlier measurements (reliable, volatile, keep-last 10, no deadline); any
/// other name is one of the transport's topic profiles.
gt::Qos bench_qos(const std::string& name);

/// E.g. "reliable, volatile, keep-last 10, no deadline".
std::string describe(const gt::Qos& q);

}  // namespace gpgstack::transport::bench
