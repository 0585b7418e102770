#pragma once
// Which physical bounds a service checks shared parameters against: the file
// given on the command line, else the file its config names (relative to that
// config file), else, with no config file at all, the built-in defaults (the
// same values as config/sharing/parameter_bounds.yaml). A config's relative
// default path means nothing without the config: resolving it against the
// working directory made a service started by hand fail to start.
#include "gpgstack/sharing/parameter_bounds.hpp"

#include <optional>
#include <string>

namespace gpgstack::service {

/// Throws config::ConfigError naming the file and key of a bad bounds file.
sharing::ParameterBounds parameter_bounds_for(const std::optional<std::string>& command_line_file,
                                              const std::string& config_file,
                                              const std::string& configured_file);

}  // namespace gpgstack::service
