#pragma once
// The DDS options every gpgstack process takes:
//   --dds fastdds|cyclonedds   the vendor of this process (overrides the file)
//   --dds-config FILE          a config/dds/*.yaml file; default: loopback only
#include "gpgstack/transport/participant.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace gpgstack::transport {

struct DdsCommandLine {
  std::string vendor;       ///< empty: the file's, else Cyclone DDS
  std::string config_file;  ///< empty: built-in loopback defaults
};

void add_dds_options(CLI::App& app, DdsCommandLine& options);

/// The participant config the options describe, named `name`. Throws
/// std::invalid_argument for a bad file or vendor name.
ParticipantConfig participant_config(const DdsCommandLine& options, const std::string& name);

}  // namespace gpgstack::transport
