#pragma once
// Programs that start DDS participants for tests and benchmarks refuse to run
// outside the private network namespace that tests/netns/run-in-private-netns.sh
// makes, so that their traffic can never leave the machine.
namespace gpgstack::transport {

/// True when the only network interface is loopback.
bool in_private_network_namespace();

}  // namespace gpgstack::transport
