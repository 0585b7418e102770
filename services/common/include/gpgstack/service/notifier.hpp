#pragma once
// How a service tells whoever started it what state it is in, as sd_notify does:
// when its environment names a file descriptor in GPGSTACK_NOTIFY_FD (a pipe or a
// file the launcher holds the other end of), the service writes one event per
// line to it, in a fixed grammar that launchers and tests read instead of log
// wording:
//
//   ready                          its endpoints exist (telemetry: its readers)
//   matched writer|reader TOPIC N  one of its endpoints matches N peers now
//   cycle N                        it finished cycle N (perception, planner)
//   stopped                        it shut down cleanly (after its summary file)
//
// Each event is one write(2) of one line below PIPE_BUF, so DDS listener threads
// may call it and lines never interleave. Without the variable nothing is
// written; a descriptor that is not open is reported once and then ignored.
#include <cstdint>
#include <string_view>

namespace gpgstack::service {

class Notifier {
 public:
  /// The process's notifier, from GPGSTACK_NOTIFY_FD (read once).
  static const Notifier& instance();
  explicit Notifier(int fd) : fd_(fd) {}
  bool enabled() const { return fd_ >= 0; }

  void ready() const { line("ready"); }
  /// `writer`: a writer matched (else a reader); `count`: its peers now.
  void matched(bool writer, std::string_view topic, std::int64_t count) const;
  void cycle(std::uint64_t cycle) const;
  void stopped() const { line("stopped"); }

 private:
  void line(std::string_view text) const;
  int fd_ = -1;
};

}  // namespace gpgstack::service
