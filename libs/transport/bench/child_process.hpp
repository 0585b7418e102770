#pragma once
// The pong of every case is a fresh child process (this executable with --pong),
// so that ping and pong talk across processes and no case inherits DDS state of
// an earlier one.
#include <sys/types.h>

#include <string>
#include <vector>

namespace gpgstack::transport::bench {

/// A pong child process; stopped (SIGTERM, then SIGKILL) and reaped at the latest
/// when this object goes away.
class ChildProcess {
 public:
  /// Starts this executable with `args` (args[0] is its argv[0]); throws on failure.
  explicit ChildProcess(const std::vector<std::string>& args);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  /// Empty while running, else how it ended.
  std::string exited();

  /// Stops and reaps it; empty when it ended cleanly (exit status 0).
  std::string stop();

 private:
  static std::string describe(int status);
  pid_t pid_ = -1;
  std::string ended_;
};

}  // namespace gpgstack::transport::bench
