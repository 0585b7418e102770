#pragma once
// What a case needs of its ping and its pong, whichever API and vendor implement
// them: the ping (this process) sends and is told of echoes, the pong (a child
// process) echoes every ping it takes.
#include "gpgstack/transport/qos.hpp"

#include <cstdint>
#include <string>

namespace gpgstack::transport::bench {

namespace gt = gpgstack::transport;

struct Setup {
  int domain = 0;
  gt::Qos qos;
  std::string ping_topic;
  std::string pong_topic;
  std::string name;  ///< participant name
};

class PingSide {
 public:
  virtual ~PingSide() = default;
  /// The writer has matched the pong's reader and the reader the pong's writer.
  virtual bool matched() = 0;
  /// Writes the message with cycle = seq; false (and error()) when the write failed.
  virtual bool send(std::uint64_t seq) = 0;
  const std::string& error() const { return error_; }

 protected:
  std::string error_;
};

class PongSide {
 public:
  virtual ~PongSide() = default;
  virtual std::int64_t failed_echoes() const = 0;
};

}  // namespace gpgstack::transport::bench
