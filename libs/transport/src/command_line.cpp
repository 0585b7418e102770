#include "gpgstack/transport/command_line.hpp"

#include "gpgstack/transport/config_file.hpp"

#include <stdexcept>

namespace gpgstack::transport {

void add_dds_options(CLI::App& app, DdsCommandLine& options) {
  app.add_option("--dds", options.vendor, "DDS implementation of this process")
      ->check(CLI::IsMember({std::string(kVendorNames.name(Vendor::FastDds)),
                             std::string(kVendorNames.name(Vendor::CycloneDds))}));
  app.add_option("--dds-config", options.config_file,
                 "DDS config file (config/dds/*.yaml); default: loopback only")
      ->check(CLI::ExistingFile);
  app.add_option("--dds-fleet", options.fleet,
                 "with a secure --dds-config: the fleet folder of deploy/make-fleet-pki.sh")
      ->check(CLI::ExistingDirectory);
  app.add_option("--dds-identity", options.identity,
                 "with a secure --dds-config: the fleet identity to take");
}

ParticipantConfig participant_config(const DdsCommandLine& options, const std::string& name,
                                     const std::string& default_identity) {
  ParticipantConfig config;
  if (!options.config_file.empty()) config = load_participant_config(options.config_file);
  if (!options.vendor.empty()) config.vendor = parse_vendor(options.vendor);
  config.name = name;
  if (!config.security && (!options.fleet.empty() || !options.identity.empty()))
    throw std::invalid_argument(
        "--dds-fleet and --dds-identity need a --dds-config with a security section (e.g. "
        "config/dds/secure-vehicle.yaml)");
  if (config.security) {
    if (!options.fleet.empty()) config.security->fleet = options.fleet;
    if (!options.identity.empty())
      config.security->identity = options.identity;
    else if (config.security->identity.empty())
      config.security->identity = default_identity;
  }
  return config;
}

}  // namespace gpgstack::transport
