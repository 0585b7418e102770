#pragma once
// The DDS options every gpgstack process takes:
//   --dds fastdds|cyclonedds   the vendor of this process (overrides the file)
//   --dds-config FILE          a config/dds/*.yaml file; default: loopback only
//   --dds-fleet DIR            with a secure config: the fleet folder (overrides the file)
//   --dds-identity NAME        with a secure config: the identity (overrides the file)
#include "gpgstack/transport/participant.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace gpgstack::transport {

struct DdsCommandLine {
  std::string vendor;       ///< empty: the file's, else Cyclone DDS
  std::string config_file;  ///< empty: built-in loopback defaults
  std::string fleet;        ///< empty: the file's
  std::string identity;     ///< empty: the file's, or the caller's default
};

void add_dds_options(CLI::App& app, DdsCommandLine& options);

/// The participant config the options describe, named `name`. With a security
/// section and no identity given (file or --dds-identity), the identity is
/// `default_identity` (a service's vehicle). Throws std::invalid_argument for a bad
/// file or vendor name, or --dds-fleet/--dds-identity without a security section.
ParticipantConfig participant_config(const DdsCommandLine& options, const std::string& name,
                                     const std::string& default_identity = {});

}  // namespace gpgstack::transport
