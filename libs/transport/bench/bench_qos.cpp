#include "bench_qos.hpp"

#include <chrono>

namespace gpgstack::transport::bench {

gt::Qos bench_qos(const std::string& name) {
  if (name == "bench") {
    gt::Qos q;
    q.reliability = gt::Reliability::Reliable;
    q.durability = gt::Durability::Volatile;
    q.history_depth = 10;
    return q;
  }
  return gt::qos_profile(name);
}

std::string describe(const gt::Qos& q) {
  std::string s = q.reliability == gt::Reliability::Reliable ? "reliable" : "best-effort";
  s += q.durability == gt::Durability::Volatile ? ", volatile" : ", transient-local";
  s += ", keep-last " + std::to_string(q.history_depth);
  s += q.deadline.count() == 0
           ? std::string(", no deadline")
           : ", deadline " +
                 std::to_string(
                     std::chrono::duration_cast<std::chrono::milliseconds>(q.deadline).count()) +
                 " ms";
  return s;
}

}  // namespace gpgstack::transport::bench
