#pragma once
// The ping or pong of a case, chosen by API and vendor at run time. The one place
// that knows every implementation; the roles get these as factories (main wires
// them), so that only the main translation unit instantiates the templates.
#include "bench_api.hpp"
#include "echo_waiter.hpp"
#include "our_ping_pong.hpp"
#include "ping_pong_sides.hpp"
#include "raw_cyclone_ping_pong.hpp"
#include "raw_fastdds_ping_pong.hpp"

#include "gpgstack/transport/vendor.hpp"

#include <memory>

namespace gpgstack::transport::bench {

template <class T>
std::unique_ptr<PingSide> make_ping(gt::Vendor vendor, Api api, const Setup& s, EchoWaiter& waiter,
                                    const T& message) {
  if (api == Api::Ours) return std::make_unique<OurPing<T>>(vendor, s, waiter, message);
  if (vendor == gt::Vendor::FastDds) return std::make_unique<RawFastPing<T>>(s, waiter, message);
  return std::make_unique<RawCyclonePing<T>>(s, waiter, message);
}

template <class T>
std::unique_ptr<PongSide> make_pong(gt::Vendor vendor, Api api, const Setup& s) {
  if (api == Api::Ours) return std::make_unique<OurPong<T>>(vendor, s);
  if (vendor == gt::Vendor::FastDds) return std::make_unique<RawFastPong<T>>(s);
  return std::make_unique<RawCyclonePong<T>>(s);
}

}  // namespace gpgstack::transport::bench
