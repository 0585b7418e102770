#include "gpgstack/service/parameter_bounds_file.hpp"

#include "gpgstack/service/service_options.hpp"

namespace gpgstack::service {

sharing::ParameterBounds parameter_bounds_for(const std::optional<std::string>& command_line_file,
                                              const std::string& config_file,
                                              const std::string& configured_file) {
  if (command_line_file) return sharing::load_parameter_bounds(*command_line_file);
  if (config_file.empty()) return {};
  return sharing::load_parameter_bounds(relative_to(config_file, configured_file));
}

}  // namespace gpgstack::service
