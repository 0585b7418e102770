#pragma once
// The table behind WriterTrust::Mode::OnePerKey: for each key, the writer whose
// samples are accepted and when it last delivered one. Bounded: at most kMaxKeys
// keys (more vehicles than a world state holds); a new key finds room by
// evicting a released one, else it is refused. Not thread-safe: ReaderQueue
// calls it under its lock.
#include "gpgstack/transport/writer_trust.hpp"

#include <chrono>
#include <vector>

namespace gpgstack::transport::detail {

class WriterPin {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxKeys = 64;

  explicit WriterPin(WriterTrust trust);

  struct Verdict {
    bool accepted = true;
    /// Refused: the writer that holds the key (empty for a full table or `only`).
    WriterGuid holder = {};
    bool table_full = false;
  };
  /// Whether a valid sample of `key` from `writer`, arriving at `now`, is
  /// accepted; an accepted one renews its writer's hold on the key.
  Verdict admit(std::int64_t key, const WriterGuid& writer, Clock::time_point now);

 private:
  struct Entry {
    std::int64_t key;
    WriterGuid writer;
    Clock::time_point last;
  };
  bool released(const Entry& e, Clock::time_point now) const {
    return now - e.last > trust_.release_after;
  }
  WriterTrust trust_;
  std::vector<Entry> entries_;  // reserved to kMaxKeys: no allocation per sample
};

}  // namespace gpgstack::transport::detail
