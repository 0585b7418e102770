#include "gpgstack/transport/security_config.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>

namespace gpgstack::transport {
namespace {

namespace fs = std::filesystem;

bool is_name(const std::string& s) {
  if (s.empty() || s.size() > 31 || !std::islower(static_cast<unsigned char>(s.front())))
    return false;
  for (char c : s)
    if (!(std::islower(static_cast<unsigned char>(c)) ||
          std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}

std::string file_problem(const char* what, const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return std::string("security: ") + what + " " + path +
           " does not exist (make the fleet with deploy/make-fleet-pki.sh)";
  if (!std::ifstream(path).good())
    return std::string("security: ") + what + " " + path + " cannot be read";
  return {};
}

}  // namespace

SecurityFiles SecurityConfig::files() const {
  std::error_code ec;
  fs::path root = fs::absolute(fs::path(fleet), ec).lexically_normal();
  const fs::path vehicle = root / "vehicles" / identity;
  return {.identity_ca = (root / "ca" / "fleet_ca.pem").string(),
          .identity_certificate = (vehicle / "identity.pem").string(),
          .private_key = (vehicle / "identity_key.pem").string(),
          .permissions_ca = (root / "ca" / "fleet_ca.pem").string(),
          .governance = (root / "governance.p7s").string(),
          .permissions = (vehicle / "permissions.p7s").string()};
}

std::string SecurityConfig::check(Vendor vendor) const {
  if (domain_vendor && *domain_vendor != vendor)
    return std::string("security: the secure domain runs ") + to_string(*domain_vendor) +
           " only (security.domain_vendor), and this participant is " + to_string(vendor) +
           ": secure handshakes between Fast DDS 2.9.1 and Cyclone DDS 0.10.2 fail whenever "
           "the Fast DDS side starts them (config/dds/README.md); start it with --dds " +
           to_string(*domain_vendor);
  if (!authenticated()) return {};
  if (!is_name(identity))
    return "security: identity '" + identity +
           "' is not a fleet name (lower-case letter, then letters, digits or '_', at most 31)";
  if (fleet.empty()) return "security: no fleet folder given (security.fleet or --dds-fleet)";
  const SecurityFiles f = files();
  for (auto [what, path] :
       {std::pair{"the fleet CA", &f.identity_ca},
        std::pair{"the identity certificate", &f.identity_certificate},
        std::pair{"the private key", &f.private_key}, std::pair{"the governance", &f.governance},
        std::pair{"the permissions", &f.permissions}})
    if (std::string e = file_problem(what, *path); !e.empty()) return e;
  return {};
}

}  // namespace gpgstack::transport
