#pragma once
#include <stdexcept>

namespace gpgstack::transport {

/// A DDS entity could not be created or configured (the message says which and why).
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gpgstack::transport
