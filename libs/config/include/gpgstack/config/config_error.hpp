#pragma once
#include <stdexcept>

namespace gpgstack::config {

/// A config file that cannot be used. what() reads "<file>:<line>: <key>: <reason>"
/// (line 0 when the problem has no place in the file, e.g. it cannot be opened).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gpgstack::config
