#pragma once
// DDS Security (the OMG standard's builtin plugins: PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC crypto) for one participant.
// The files are those of a fleet folder made by deploy/make-fleet-pki.sh:
//
//   <fleet>/ca/fleet_ca.pem                      identity CA and permissions CA
//   <fleet>/governance.p7s                       signed governance of the domain
//   <fleet>/vehicles/<identity>/identity.pem     the participant's certificate
//   <fleet>/vehicles/<identity>/identity_key.pem its private key (mode 600)
//   <fleet>/vehicles/<identity>/permissions.p7s  its signed permissions
//
// Policy for the two vendors (measured, config/dds/README.md): a secure handshake
// between Fast DDS 2.9.1 and Cyclone DDS 0.10.2 fails whenever the Fast DDS side
// starts it, which the pair of identities decides. So a secure domain runs one
// vendor: `domain_vendor` names it, and a participant of the other vendor is
// refused at creation with that reason, instead of never matching.
#include "gpgstack/transport/vendor.hpp"

#include <optional>
#include <string>

namespace gpgstack::transport {

struct SecurityFiles {
  std::string identity_ca, identity_certificate, private_key;
  std::string permissions_ca, governance, permissions;
};

struct SecurityConfig {
  /// The fleet folder (absolute, or relative to the working directory).
  std::string fleet;
  /// The vehicle or observer whose identity the participant takes: a name of the
  /// fleet ([a-z][a-z0-9_]*). Empty: no identity, an unauthenticated participant,
  /// which the fleet's governance lets reach the unprotected topics only.
  std::string identity;
  /// The one vendor of the secure domain; empty: not checked (one-vendor runs).
  std::optional<Vendor> domain_vendor;

  bool authenticated() const { return !identity.empty(); }
  /// The files of `identity` in `fleet`, as absolute paths.
  SecurityFiles files() const;
  /// Empty when a participant of `vendor` may use this config, else why not: a
  /// bad identity name, a missing or unreadable file (named), the vendor policy.
  std::string check(Vendor vendor) const;
};

}  // namespace gpgstack::transport
