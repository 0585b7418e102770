#include "gpgstack/transport/command_line.hpp"

#include "gpgstack/transport/config_file.hpp"

namespace gpgstack::transport {

void add_dds_options(CLI::App& app, DdsCommandLine& options) {
  app.add_option("--dds", options.vendor, "DDS implementation of this process")
      ->check(CLI::IsMember({std::string(kVendorNames.name(Vendor::FastDds)),
                             std::string(kVendorNames.name(Vendor::CycloneDds))}));
  app.add_option("--dds-config", options.config_file,
                 "DDS config file (config/dds/*.yaml); default: loopback only")
      ->check(CLI::ExistingFile);
}

ParticipantConfig participant_config(const DdsCommandLine& options, const std::string& name) {
  ParticipantConfig config;
  if (!options.config_file.empty()) config = load_participant_config(options.config_file);
  if (!options.vendor.empty()) config.vendor = parse_vendor(options.vendor);
  config.name = name;
  return config;
}

}  // namespace gpgstack::transport
