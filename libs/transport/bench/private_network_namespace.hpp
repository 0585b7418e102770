#pragma once
// DDS traffic of the benchmark must never leave the machine: it refuses to start
// outside a private network namespace (tests/netns/run-in-private-netns.sh).
namespace gpgstack::transport::bench {

/// True when the only network interface is loopback, as in the private network
/// namespace of tests/netns/run-in-private-netns.sh.
bool in_private_network_namespace();

}  // namespace gpgstack::transport::bench
