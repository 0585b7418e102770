#include "cyclone_deserialization_watch.hpp"

#include "cyclone_security_watch.hpp"

#include <dds/dds.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <mutex>
#include <string_view>
#include <vector>

namespace gpgstack::transport::cyclonedds {

namespace {

struct Watch {
  const void* id;
  std::string topic_and_type;  // as Cyclone logs them: "<topic>/<type>"
  std::string checks;
  std::weak_ptr<detail::EndpointState> reader;
};

// Never destroyed: Cyclone may still log while the process exits.
std::mutex& watch_mutex() {
  static auto* m = new std::mutex;
  return *m;
}
std::vector<Watch>& watches() {
  static auto* w = new std::vector<Watch>;
  return *w;
}

// "deserialization <topic>/<type> failed (<why>)": the sample failed Cyclone's
// checks of the CDR stream (dds_stream_normalize: lengths within the payload and
// within the IDL bounds, enums in range, strings within their bounds). The reason
// ends in ':' for the caller to complete with what the type checks.
bool undeserializable(std::string_view line, std::string_view& topic_and_type,
                      std::string& reason) {
  constexpr std::string_view begin = "deserialization ", end = " failed (";
  const std::size_t b = line.find(begin);
  const std::size_t e = b == std::string_view::npos ? b : line.find(end, b + begin.size());
  if (e == std::string_view::npos) return false;
  topic_and_type = line.substr(b + begin.size(), e - b - begin.size());
  std::string_view why = line.substr(e + end.size());
  if (!why.empty() && why.back() == ')') why.remove_suffix(1);
  reason = "Cyclone DDS could not deserialize it (" + std::string(why) + "):";
  return true;
}

// "dropping oversize (<size> > <max>) sample <seq> from remote writer <guid>
// <topic>/<type>": the sample is larger than the domain's Internal/MaxSampleSize
// (cyclone_core.cpp); Cyclone drops it when its first fragment arrives, before
// reassembling it, and logs this once per sample.
bool oversize(std::string_view line, std::string_view& topic_and_type, std::string& reason) {
  constexpr std::string_view begin = "dropping oversize (", writer = " from remote writer ";
  const std::size_t b = line.find(begin);
  if (b == std::string_view::npos) return false;
  const std::size_t close = line.find(')', b);
  const std::size_t w = line.find(writer, b);
  if (close == std::string_view::npos || w == std::string_view::npos) return false;
  const std::size_t space = line.find(' ', w + writer.size());  // after the GUID
  if (space == std::string_view::npos) return false;
  topic_and_type = line.substr(space + 1);
  while (!topic_and_type.empty() && topic_and_type.back() == ' ') topic_and_type.remove_suffix(1);
  const std::string_view sizes = line.substr(b + begin.size(), close - b - begin.size());
  const std::size_t gt = sizes.find(" > ");
  const std::string_view size = gt == std::string_view::npos ? sizes : sizes.substr(0, gt);
  const std::string_view max = gt == std::string_view::npos ? "" : sizes.substr(gt + 3);
  reason = "Cyclone DDS refused it before allocating: its payload of " + std::string(size) +
           " bytes is larger than the largest valid sample (MaxSampleSize " + std::string(max) +
           " bytes)";
  return true;
}

constexpr const char* kBoundsChecked =
    "a malformed CDR stream, a sequence or string longer than its IDL bound";

void cyclone_log_sink(void*, const dds_log_data_t* data) {
  std::string_view line(data->message, data->size);
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (data->priority & (DDS_LC_FATAL | DDS_LC_ERROR))
    spdlog::error("cyclonedds: {}", line);
  else if (data->priority & DDS_LC_WARNING)
    spdlog::warn("cyclonedds: {}", line);
  else
    spdlog::info("cyclonedds: {}", line);
  report_security_line(data->priority, line);

  std::string_view topic_and_type;
  std::string reason;
  if (!undeserializable(line, topic_and_type, reason) && !oversize(line, topic_and_type, reason))
    return;

  // Not filtered by domain: Cyclone 0.10.2 leaves data->domid unset on this path
  // (observed: garbage values), so a reader of the same topic and type on another
  // domain of this process would count it too.
  std::vector<std::pair<std::shared_ptr<detail::EndpointState>, std::string>> readers;
  {
    std::lock_guard lock(watch_mutex());
    for (const Watch& w : watches())
      if (w.topic_and_type == topic_and_type)
        if (auto reader = w.reader.lock()) readers.emplace_back(std::move(reader), w.checks);
  }
  for (const auto& [reader, checks] : readers)
    reader->reject(reason.back() != ':'
                       ? reason
                       : reason + " " + kBoundsChecked + (checks.empty() ? "" : ", or " + checks));
}

}  // namespace

void install_log_sink() {
  static std::once_flag installed;
  std::call_once(installed, [] { dds_set_log_sink(&cyclone_log_sink, nullptr); });
}

void watch_undeserializable(const void* id, const std::string& topic, const std::string& type_name,
                            std::string checks, std::weak_ptr<detail::EndpointState> reader) {
  install_log_sink();
  std::lock_guard lock(watch_mutex());
  watches().push_back(Watch{id, topic + "/" + type_name, std::move(checks), std::move(reader)});
}

void unwatch_undeserializable(const void* id) {
  std::lock_guard lock(watch_mutex());
  auto& w = watches();
  w.erase(std::remove_if(w.begin(), w.end(), [&](const Watch& x) { return x.id == id; }), w.end());
}

}  // namespace gpgstack::transport::cyclonedds
