#include "cyclone_security_watch.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <string>
#include <vector>

namespace gpgstack::transport::cyclonedds {
namespace {

struct Watch {
  const void* id;
  std::weak_ptr<detail::ParticipantEvents> events;
};

// Never destroyed: Cyclone may still log while the process exits.
std::mutex& mutex() {
  static auto* m = new std::mutex;
  return *m;
}
std::vector<Watch>& watches() {
  static auto* w = new std::vector<Watch>;
  return *w;
}

}  // namespace

bool is_security_failure(std::uint32_t priority, std::string_view line) {
  if (!(priority & (DDS_LC_FATAL | DDS_LC_ERROR | DDS_LC_WARNING))) return false;
  // What the builtin plugins and the security core print, as measured with
  // foreign identities, foreign permissions, expired certificates and refused
  // grants (config/dds/README.md).
  static constexpr std::array markers{
      std::string_view("ecurity"),     std::string_view("andshake"),
      std::string_view("ertificate"),  std::string_view("ermission"),
      std::string_view("overnance"),   std::string_view("uthenticat"),
      std::string_view("ASN1"),        std::string_view("Not Allowed"),
      std::string_view("not allowed"), std::string_view("Subject name")};
  return std::any_of(markers.begin(), markers.end(),
                     [&](std::string_view m) { return line.find(m) != std::string_view::npos; });
}

void watch_security(const void* id, std::weak_ptr<detail::ParticipantEvents> events) {
  std::lock_guard lock(mutex());
  watches().push_back(Watch{id, std::move(events)});
}

void unwatch_security(const void* id) {
  std::lock_guard lock(mutex());
  auto& w = watches();
  w.erase(std::remove_if(w.begin(), w.end(), [&](const Watch& x) { return x.id == id; }), w.end());
}

void report_security_line(std::uint32_t priority, std::string_view line) {
  if (!is_security_failure(priority, line)) return;
  std::vector<std::shared_ptr<detail::ParticipantEvents>> targets;
  {
    std::lock_guard lock(mutex());
    for (const Watch& w : watches())
      if (auto e = w.events.lock()) targets.push_back(std::move(e));
  }
  std::string detail(line);
  if (line.find("Failed to convert octet sequence to ASN1 integer") != std::string_view::npos)
    detail +=
        " (a Fast DDS 2.9.1 participant started a secure handshake, which Cyclone DDS "
        "0.10.2 cannot complete: the secure domain must run one vendor, "
        "config/dds/README.md)";
  for (const auto& e : targets) e->report(EventKind::SecurityError, detail);
}

}  // namespace gpgstack::transport::cyclonedds
