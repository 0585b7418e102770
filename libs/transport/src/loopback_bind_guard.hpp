#pragma once
namespace gpgstack::transport::detail {

/// Makes every later IPv4/IPv6 wildcard bind() in this process bind to loopback
/// instead (see loopback_bind_guard.cpp). Idempotent.
void enable_loopback_bind_guard();
bool loopback_bind_guard_enabled();

}  // namespace gpgstack::transport::detail
