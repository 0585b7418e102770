#include "fastdds_bounded_type.hpp"

#include "gpgstack/messages/limits.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/log/Log.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>

namespace gpgstack::transport::fastdds {

namespace l = messages::limits;

namespace {

// Walks a CDR stream (XCDR1, as the generated code writes it) without
// allocating: reads every primitive (fastcdr keeps the alignment) and checks every
// sequence and string length against its IDL bound before skipping its contents.
// The first problem ends the walk; fastcdr's exception for a read past the end is
// turned into "ends inside <field>".
class CdrWalk {
 public:
  CdrWalk(const unsigned char* data, std::uint32_t length)
      : buffer_(reinterpret_cast<char*>(const_cast<unsigned char*>(data)), length),
        cdr_(buffer_, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR) {}

  bool ok() const { return error_.empty(); }
  std::string take() { return std::move(error_); }

  template <class F>
  void guarded(const std::string& where, F&& read) {
    if (!ok()) return;
    try {
      read();
    } catch (const eprosima::fastcdr::exception::Exception&) {
      if (ok()) error_ = "a malformed CDR stream: it ends inside " + where;
    }
  }

  void encapsulation() {
    guarded("the encapsulation", [&] { cdr_.read_encapsulation(); });
  }

  template <class P>
  void skip(const std::string& field, std::size_t count = 1) {
    guarded(field, [&] {
      P v{};
      for (std::size_t i = 0; i < count; ++i) cdr_ >> v;
    });
  }

  /// A sequence's length, checked against its bound; 0 after a problem.
  std::uint32_t length(const std::string& field, std::size_t bound) {
    std::uint32_t n = 0;
    guarded(field, [&] { cdr_ >> n; });
    if (ok() && n > bound) {
      error_ = field + " has " + std::to_string(n) + " entries, more than the bound " +
               std::to_string(bound);
    }
    return ok() ? n : 0;
  }

  /// A bounded string: its length (the terminator included on the wire) is checked
  /// against the bound before its characters are skipped.
  void string(const std::string& field, std::size_t bound) {
    std::uint32_t n = 0;
    guarded(field, [&] { cdr_ >> n; });
    if (!ok()) return;
    if (n == 0) return;  // some writers send 0 for the empty string
    if (n - 1 > bound) {
      error_ = field + " has " + std::to_string(n - 1) + " characters, more than the bound " +
               std::to_string(bound);
      return;
    }
    if (!cdr_.jump(n)) error_ = "a malformed CDR stream: it ends inside " + field;
  }

 private:
  eprosima::fastcdr::FastBuffer buffer_;
  eprosima::fastcdr::Cdr cdr_;
  std::string error_;
};

std::string at(const char* field, std::size_t i) {
  return std::string(field) + "[" + std::to_string(i) + "]";
}

thread_local TakeRejections* current_rejections = nullptr;

}  // namespace

// --- the walks, member by member as in idl/*.idl -------------------------------

template <>
std::string check_cdr<messages::WorldState>(const unsigned char* data, std::uint32_t length) {
  CdrWalk w(data, length);
  w.encapsulation();
  w.skip<std::uint64_t>("cycle");
  w.skip<std::int64_t>("stamp_ns");
  const std::uint32_t n = w.length("vehicles", l::kMaxVehicles);
  for (std::uint32_t i = 0; i < n && w.ok(); ++i) {
    w.skip<std::int32_t>(at("vehicles", i) + ".id");
    w.skip<std::uint32_t>(at("vehicles", i) + ".role");
    w.skip<double>(at("vehicles", i), 6 + 2);  // px … width, last_input[2]
  }
  return w.take();
}

template <>
std::string check_cdr<messages::Plan>(const unsigned char* data, std::uint32_t length) {
  CdrWalk w(data, length);
  w.encapsulation();
  w.skip<std::int32_t>("vehicle_id");
  w.skip<std::uint64_t>("cycle");
  w.skip<std::int64_t>("stamp_ns", 2);  // stamp_ns, world_stamp_ns
  w.skip<std::uint32_t>("status");
  w.skip<std::uint32_t>("fallback_age");
  w.skip<std::int32_t>("horizon");
  w.skip<double>("step_time");
  w.skip<double>("inputs", w.length("inputs", l::kMaxPlanInputs));
  const std::uint32_t n = w.length("predictions", l::kMaxPlayers);
  for (std::uint32_t i = 0; i < n && w.ok(); ++i) {
    w.skip<std::int32_t>(at("predictions", i) + ".vehicle_id");
    const std::string states = at("predictions", i) + ".states";
    w.skip<double>(states, w.length(states, l::kMaxPredictedStates));
    w.skip<std::uint32_t>(at("predictions", i) + ".parameter_source");
    w.skip<double>(at("predictions", i) + ".parameter_age_s");
  }
  w.skip<double>("solver.solve_time_ms");
  w.skip<std::int32_t>("solver.iterations", 2);
  w.skip<double>("solver", 3);  // stationarity, constraint_violation, objective
  w.skip<std::int32_t>("solver.solver_status");
  return w.take();
}

template <>
std::string check_cdr<messages::ParameterEstimates>(const unsigned char* data,
                                                    std::uint32_t length) {
  CdrWalk w(data, length);
  w.encapsulation();
  w.skip<std::int32_t>("estimator_id");
  w.skip<std::uint64_t>("cycle");
  w.skip<std::int64_t>("stamp_ns", 2);
  const std::uint32_t n = w.length("estimates", l::kMaxPlayers);
  for (std::uint32_t i = 0; i < n && w.ok(); ++i) {
    w.skip<std::int32_t>(at("estimates", i) + ".vehicle_id");
    const std::string parameters = at("estimates", i) + ".parameters";
    w.skip<double>(parameters, w.length(parameters, l::kMaxParameters));
    const std::string learned = at("estimates", i) + ".learned";
    w.skip<std::int32_t>(learned, w.length(learned, l::kMaxParameters));
  }
  w.skip<double>("learner.solve_time_ms");
  w.skip<std::int32_t>("learner.iterations", 2);
  w.skip<double>("learner.residual");
  w.skip<std::int32_t>("learner.solver_status");
  return w.take();
}

template <>
std::string check_cdr<messages::VehicleParameters>(const unsigned char* data,
                                                   std::uint32_t length) {
  CdrWalk w(data, length);
  w.encapsulation();
  w.skip<std::int32_t>("vehicle_id");
  w.skip<std::int64_t>("stamp_ns … version", 3);
  w.skip<double>("cost_weights", w.length("cost_weights", l::kMaxParameters));
  w.skip<double>("collision_epsilon … width", 2 + 4 + 2);
  return w.take();
}

template <>
std::string check_cdr<messages::Telemetry>(const unsigned char* data, std::uint32_t length) {
  CdrWalk w(data, length);
  w.encapsulation();
  w.string("service", l::kMaxServiceName);
  w.skip<std::uint64_t>("sequence_number");
  w.skip<std::int64_t>("stamp_ns");
  const std::uint32_t n = w.length("figures", l::kMaxFigures);
  for (std::uint32_t i = 0; i < n && w.ok(); ++i) {
    w.string(at("figures", i) + ".name", l::kMaxFigureName);
    w.skip<double>(at("figures", i) + ".value");
  }
  return w.take();
}

// --- per-thread collection of take()'s failures --------------------------------

TakeRejections::TakeRejections() : previous_(current_rejections) { current_rejections = this; }
TakeRejections::~TakeRejections() { current_rejections = previous_; }

std::vector<std::string> TakeRejections::take() {
  std::vector<std::string> out;
  out.swap(reasons_);
  return out;
}

void TakeRejections::report(std::string reason) {
  if (current_rejections != nullptr) current_rejections->reasons_.push_back(std::move(reason));
}

// --- payloads Fast DDS refuses for their size -----------------------------------

namespace {

struct OversizeWatch {
  const void* id;
  std::string type_name;
  std::uint32_t type_max_size;
  std::weak_ptr<detail::EndpointState> reader;
};

// Never destroyed: Fast DDS's log thread may still run while the process exits.
std::mutex& oversize_mutex() {
  static auto* m = new std::mutex;
  return *m;
}
std::map<std::uint32_t, OversizeWatch>& oversize_watches() {
  static auto* w = new std::map<std::uint32_t, OversizeWatch>;
  return *w;
}

// Fast DDS 2.9 (ReaderHistory::can_change_be_added_nts), for a reader whose history
// is PREALLOCATED_MEMORY_MODE: "Change payload size of '<n>' bytes is larger than
// the history payload size of '<m>' bytes and cannot be resized." It is logged on
// Fast DDS's log thread once per refused sample (the writer proxy then marks the
// sample irrelevant, its remaining fragments are ignored).
class OversizeConsumer final : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    unsigned long payload = 0, history = 0;
    if (std::sscanf(entry.message.c_str(),
                    "Change payload size of '%lu' bytes is larger than the history payload "
                    "size of '%lu' bytes",
                    &payload, &history) != 2)
      return;
    std::shared_ptr<detail::EndpointState> reader;
    std::string type_name;
    std::uint32_t max = 0;
    {
      std::lock_guard lock(oversize_mutex());
      const auto it = oversize_watches().find(static_cast<std::uint32_t>(history));
      if (it == oversize_watches().end()) return;
      reader = it->second.reader.lock();
      type_name = it->second.type_name;
      max = it->second.type_max_size;
    }
    if (reader)
      reader->reject("Fast DDS refused it before allocating: its payload of " +
                     std::to_string(payload) + " bytes is larger than the largest valid " +
                     type_name + " (" + std::to_string(max) + " bytes)");
  }
};

}  // namespace

std::uint32_t watch_oversize(const void* id, std::string type_name, std::uint32_t type_max_size,
                             std::weak_ptr<detail::EndpointState> reader) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    // Besides the default consumer (stdout), which stays.
    eprosima::fastdds::dds::Log::RegisterConsumer(std::make_unique<OversizeConsumer>());
  });
  constexpr std::uint32_t kAlignment = 3;  // DataReaderHistory: m_typeSize + 3
  std::lock_guard lock(oversize_mutex());
  auto& w = oversize_watches();
  std::uint32_t type_size = type_max_size;
  while (w.count(type_size + kAlignment) != 0) ++type_size;
  w[type_size + kAlignment] =
      OversizeWatch{id, std::move(type_name), type_max_size, std::move(reader)};
  return type_size;
}

void unwatch_oversize(const void* id) {
  std::lock_guard lock(oversize_mutex());
  auto& w = oversize_watches();
  for (auto it = w.begin(); it != w.end();) it = it->second.id == id ? w.erase(it) : std::next(it);
}

}  // namespace gpgstack::transport::fastdds
