// Fuzz target: DDS config files (config/dds/*.yaml), read by
// transport::parse_participant_config.
//
// Any text either reads or is refused with config::ConfigError naming the file
// ("<origin>:<line>: <key>: <reason>"); nothing else may escape. A config that reads
// is one a participant can be made with: the settings check() (what
// Participant::create checks first; the security files are checked at creation, not
// read here) and every address is a unicast IPv4 address.
#include "gpgstack/config/config_error.hpp"
#include "gpgstack/transport/config_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

namespace transport = gpgstack::transport;

const std::string kOrigin = "fuzz/dds.yaml";

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_dds_config: %s\n", what.c_str());
  std::abort();
}

void check(const transport::ParticipantConfig& c) {
  transport::ParticipantConfig plain = c;
  plain.security.reset();
  if (const std::string e = plain.check(); !e.empty())
    broken("accepted a config that fails check(): " + e);
  for (const auto* list : {&c.network.interfaces, &c.network.peers})
    for (const std::string& a : *list)
      if (const std::string why = transport::address_problem(a); !why.empty())
        broken("accepted the address '" + a + "', which " + why);
  if (transport::kVendorNames.name(c.vendor) == "invalid") broken("accepted an unnamed vendor");
  if (c.security && c.security->domain_vendor &&
      transport::kVendorNames.name(*c.security->domain_vendor) == "invalid")
    broken("accepted an unnamed security.domain_vendor");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(transport::parse_participant_config(text, kOrigin));
  } catch (const gpgstack::config::ConfigError& e) {
    if (std::string(e.what()).rfind(kOrigin + ":", 0) != 0)
      broken(std::string("an error that does not name the file: ") + e.what());
  }
  return 0;
}
