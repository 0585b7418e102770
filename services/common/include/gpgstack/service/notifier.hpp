#pragma once
// How a service tells whoever started it what state it is in, as sd_notify does:
// when its environment names a file descriptor in GPGSTACK_NOTIFY_FD (a pipe or a
// file the launcher holds the other end of), the service writes one event per
// line to it, in a fixed grammar that launchers and tests read instead of log
// wording:
//
//   participant VENDOR open|secure IDENTITY    its DDS participant exists
//   scheduling fifo P|normal refused           SCHED_FIFO as asked, or refused
//   ready                          its endpoints exist (telemetry: its readers)
//   matched writer|reader TOPIC N  one of its endpoints matches N peers now
//   cycle N                        perception finished cycle N
//   new-run N                      a world state of cycle N began a new run
//                                  (perception restarted: planner, learner)
//   plan N STATUS WHY              the planner published for cycle N: solved,
//                                  fallback-shifted or safe-stop; why not the solved
//                                  plan: none, check, status, not_finite, late,
//                                  invalid or no_state
//   shared accepted CAR CHANGES RUN_MS AGE_MS  a new version of CAR's shared
//                                  parameters (CHANGES since its start at
//                                  RUN_MS), sent AGE_MS ago
//   shared in-use CAR CHANGES RUN_MS CYCLE     the first cycle solved with it
//   own NAME VALUE CYCLE           this car's own parameter changed (test option)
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
  /// "plan N STATUS WHY". Allocates nothing (the planner's cycle thread).
  void plan(std::uint64_t cycle, std::string_view status, std::string_view why) const;
  void stopped() const { line("stopped"); }
  /// Any other event of the grammar above, as its line.
  void event(std::string_view line_text) const { line(line_text); }

 private:
  void line(std::string_view text) const;
  int fd_ = -1;
};

}  // namespace gpgstack::service
