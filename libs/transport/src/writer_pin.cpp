#include "gpgstack/transport/detail/writer_pin.hpp"

#include <algorithm>

namespace gpgstack::transport::detail {

WriterPin::WriterPin(WriterTrust trust) : trust_(trust) { entries_.reserve(kMaxKeys); }

WriterPin::Verdict WriterPin::admit(std::int64_t key, const WriterGuid& writer,
                                    Clock::time_point now) {
  if (trust_.mode == WriterTrust::Mode::AnyWriter) return {};
  if (!trust_.only.empty()) {
    if (writer == trust_.only) return {};
    return {false, trust_.only, false};
  }
  const auto found =
      std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (found != entries_.end()) {
    if (found->writer == writer || released(*found, now)) {
      found->writer = writer;
      found->last = now;
      return {};
    }
    return {false, found->writer, false};
  }
  if (entries_.size() < kMaxKeys) {
    entries_.push_back({key, writer, now});
    return {};
  }
  const auto stale = std::find_if(entries_.begin(), entries_.end(),
                                  [&](const Entry& e) { return released(e, now); });
  if (stale == entries_.end()) return {false, {}, true};
  *stale = {key, writer, now};
  return {};
}

}  // namespace gpgstack::transport::detail
