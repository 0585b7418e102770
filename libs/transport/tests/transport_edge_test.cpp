// Bad input stops at the edge, counted, with a reason that names the field:
//   * our Publisher refuses an invalid message and sends nothing;
//   * a malformed sample written by a raw vendor writer (the vendor's own API and
//     generated types, so no gpgstack validation on the way out) is dropped by our
//     Subscriber on both vendors: not delivered, counted in status().rejected,
//     named in status().last_rejection and in the log, and reported as
//     MessageRejected; a valid sample sent afterwards still arrives.
//
// Raw participants get the same loopback-only network settings as ours: the raw
// Cyclone participant attaches to the domain our Cyclone participant created (with
// gpgstack's loopback XML), so ours must exist first; the raw Fast DDS participant
// is built from the transport's own participant_qos(), never from vendor defaults.
#include "raw_cdr.hpp"
#include "raw_fastdds_participant.hpp"
#include "transport_test_support.hpp"

#include "gpgstack/messages/limits.hpp"

#include "cyclonedds/cyclone_conversions.hpp"  // private: domain message -> raw C sample
#include "cyclonedds/cyclone_qos.hpp"          // private: the transport's endpoint QoS
#include "fastdds/fastdds_conversions.hpp"     // private: domain message -> raw C++ sample
#include "fastdds/fastdds_qos.hpp"             // private: loopback participant, endpoint QoS

#include "cyclone_idl/plan.h"
#include "cyclone_idl/telemetry.h"
#include "cyclone_idl/world_state.h"
#include "fastdds_idl/planPubSubTypes.h"
#include "fastdds_idl/telemetryPubSubTypes.h"
#include "fastdds_idl/world_statePubSubTypes.h"

#include <dds/dds.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;

namespace fd = eprosima::fastdds::dds;
namespace gd = ::gpgstack::dds;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kBadRole = 7;  // VehicleRole has 0 … 2
constexpr int kRawDepth = 16;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Polls `done` every 10 ms until it holds or `timeout` passes.
template <class F>
bool eventually(std::chrono::milliseconds timeout, F&& done) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(10ms);
  }
}

/// The events one endpoint reported.
class EventLog {
 public:
  static EventHandler handler(const std::shared_ptr<EventLog>& log) {
    return [log](const Event& e) {
      std::lock_guard lock(log->mutex_);
      log->events_.push_back(e);
    };
  }
  std::vector<Event> of(EventKind kind) const {
    std::lock_guard lock(mutex_);
    std::vector<Event> out;
    for (const Event& e : events_)
      if (e.kind == kind) out.push_back(e);
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<Event> events_;
};

/// Keeps what the transport logs while it exists (the default logger gets one more
/// sink); create it before any participant, destroy it after every endpoint.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(512)) {
    spdlog::default_logger()->sinks().push_back(sink_);
  }
  ~LogCapture() {
    auto& sinks = spdlog::default_logger()->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  /// Logged lines that contain all of `parts`.
  int count(const std::vector<std::string>& parts) const {
    int n = 0;
    for (const std::string& line : sink_->last_formatted()) {
      bool all = true;
      for (const std::string& p : parts) all = all && line.find(p) != std::string::npos;
      n += all ? 1 : 0;
    }
    return n;
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
};

// --- raw Cyclone DDS (C API) ---------------------------------------------------------

/// A Cyclone participant made with the C API directly, on domain 0. It attaches to
/// the domain our Cyclone participant created with the loopback settings, which
/// is why it asks for one: without it, Cyclone would make a default (multicast,
/// every interface) domain.
/// The raw writers' QoS, built by the transport's own QoS mapping (the same as our
/// readers'): reliable, volatile, keep-last kRawDepth, no deadline.
Qos raw_qos() {
  Qos q = qos_profile("telemetry");
  q.history_depth = kRawDepth;
  return q;
}
fd::DataWriterQos raw_writer_qos() { return fastdds::writer_qos(raw_qos()); }

class RawCyclone {
 public:
  explicit RawCyclone(Participant& ours_on_cyclone) {
    if (ours_on_cyclone.vendor() != Vendor::CycloneDds || ours_on_cyclone.config().domain_id != 0)
      throw std::logic_error("RawCyclone needs our Cyclone participant on domain 0 first");
    participant_ = dds_create_participant(0, nullptr, nullptr);
  }
  ~RawCyclone() {
    if (participant_ > 0) dds_delete(participant_);  // and everything in it
  }
  RawCyclone(const RawCyclone&) = delete;
  RawCyclone& operator=(const RawCyclone&) = delete;

  dds_entity_t participant() const { return participant_; }

  /// A writer with the QoS our endpoints use, set explicitly: reliable, volatile,
  /// keep-last, no deadline, automatic liveliness with an infinite lease.
  dds_entity_t writer(const dds_topic_descriptor_t* descriptor, const std::string& topic) {
    const dds_entity_t t =
        dds_create_topic(participant_, descriptor, topic.c_str(), nullptr, nullptr);
    if (t < 0) return t;
    const dds_entity_t w =
        dds_create_writer(participant_, t, cyclonedds::endpoint_qos(raw_qos()).get(), nullptr);
    return w;
  }

  static int matched(dds_entity_t writer) {
    dds_publication_matched_status_t s{};
    if (dds_get_publication_matched_status(writer, &s) < 0) return -1;
    return static_cast<int>(s.current_count);
  }

 private:
  dds_entity_t participant_ = -1;
};

// --- raw Fast DDS (C++ API) ----------------------------------------------------------

// --- the malformed samples ---------------------------------------------------------

// Each starts from a valid sample and breaks one field; the reason must name it.
messages::WorldState valid_world(int seed) { return messages::samples::world_state(seed); }
messages::Plan valid_plan(int seed) { return messages::samples::plan(seed); }

constexpr const char* kNaNPxField = "vehicles[1].px";
constexpr const char* kInputsField = "inputs";

/// Our reader endpoint of one raw-writer test case, with what it saw.
template <class T>
struct OurReader {
  std::string topic;
  std::shared_ptr<EventLog> log = std::make_shared<EventLog>();
  std::unique_ptr<Subscriber<T>> sub;
};

class EdgeTest : public DdsTest {
 protected:
  template <class T>
  OurReader<T> our_reader(Vendor vendor, const std::string& topic) {
    OurReader<T> r;
    r.topic = topic;
    SubscriberOptions<T> options;
    options.on_event = EventLog::handler(r.log);
    options.queue_depth = kRawDepth;
    r.sub = std::make_unique<Subscriber<T>>(
        participant(vendor, 1).template create_subscriber<T>(topic, qos(), std::move(options)));
    return r;
  }
  static Qos qos() { return raw_qos(); }
};

/// Why a sample was rejected: every part must appear in the reason.
using Reason = std::vector<std::string>;

const Reason kNaNPxReason = {"vehicles[1].px = nan", "is not finite"};
const Reason kInputsReason = {"inputs has 29 entries", "horizon 15 needs 30"};

bool names(const std::string& text, const Reason& parts) {
  return std::all_of(parts.begin(), parts.end(),
                     [&](const std::string& p) { return contains(text, p); });
}

std::string joined(const Reason& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "'" : " + '") + p + "'";
  return out;
}

/// The reason a reader of `vendor` gives for the out-of-range role in vehicles[2].
/// Fast DDS hands the sample to our conversion, which names the field; Cyclone DDS
/// refuses it in its own deserializer, which says neither field nor value: the
/// transport counts it from Cyclone's log and names what Cyclone checks in the type.
Reason bad_role_reason(Vendor vendor) {
  if (vendor == Vendor::FastDds) return {"vehicles[2].role = 7", "is not a VehicleRole"};
  return {"Cyclone DDS could not deserialize", "role", "VehicleRole"};
}

/// What a reader must show after malformed samples with these reasons and then
/// the valid `expected`: only `expected` delivered, every bad one counted, logged
/// and reported in order, the last reason kept.
/// Data can trail both sides' match reports on a cross-vendor pair (seen under
/// load: a raw Fast DDS writer's first samples never reached a Cyclone reader).
/// So `write` sends a valid probe until one is delivered; returns how many were.
template <class T, class Write>
int probe_until_delivered(OurReader<T>& r, Write&& write) {
  int delivered = 0;
  const bool arrived = eventually(kMatchTimeout, [&] {
    write();
    if (!r.sub->take(200ms).has_value()) return false;
    ++delivered;
    return true;
  });
  if (!arrived) ADD_FAILURE() << "no probe arrived on '" << r.topic << "'";
  while (r.sub->take(300ms).has_value()) ++delivered;  // probes still in flight
  return delivered;
}

template <class T>
void expect_rejected_then_delivered(OurReader<T>& r, const std::vector<Reason>& reasons,
                                    const T& expected, const LogCapture& logs,
                                    int probes_delivered) {
  const std::optional<T> got = r.sub->take(kDataTimeout);
  ASSERT_TRUE(got.has_value()) << "the valid sample after the malformed ones did not arrive ("
                               << r.sub->status().rejected << " rejected, matched "
                               << r.sub->status().matched << ", last rejection '"
                               << r.sub->status().last_rejection << "')";
  EXPECT_TRUE(*got == expected) << "the first delivered sample is not the valid one";
  EXPECT_FALSE(r.sub->take().has_value()) << "more than the valid sample was delivered";
  const EndpointStatus s = r.sub->status();
  EXPECT_EQ(s.received, 1 + probes_delivered);
  EXPECT_EQ(s.rejected, static_cast<std::int64_t>(reasons.size()));
  EXPECT_TRUE(names(s.last_rejection, reasons.back()))
      << "last_rejection '" << s.last_rejection << "' does not name " << joined(reasons.back());
  const std::vector<Event> rejected = r.log->of(EventKind::MessageRejected);
  ASSERT_EQ(rejected.size(), reasons.size()) << "MessageRejected events";
  for (std::size_t i = 0; i < reasons.size(); ++i) {
    EXPECT_TRUE(names(rejected[i].detail, reasons[i]))
        << "rejection " << i << ": '" << rejected[i].detail << "' does not name "
        << joined(reasons[i]);
    EXPECT_EQ(rejected[i].topic, r.topic);
    EXPECT_EQ(rejected[i].total_count, static_cast<std::int32_t>(i + 1));
    Reason logged = reasons[i];
    logged.push_back("'" + r.topic + "': rejected a received sample");
    EXPECT_EQ(logs.count(logged), 1)
        << "the rejection naming " << joined(reasons[i]) << " was not logged once";
  }
}

// --- our Publisher refuses ---------------------------------------------------------

TEST_F(EdgeTest, OurPublisherRefusesInvalidMessagesAndSendsNothing) {
  struct Case {
    Vendor writer, reader;
    std::unique_ptr<Publisher<messages::WorldState>> world_pub;
    std::unique_ptr<Subscriber<messages::WorldState>> world_sub;
    std::unique_ptr<Publisher<messages::Plan>> plan_pub;
    std::unique_ptr<Subscriber<messages::Plan>> plan_sub;
  };
  std::vector<Case> cases;
  for (Vendor w : kVendors)
    for (Vendor r : kVendors) {
      Case c{w, r, nullptr, nullptr, nullptr, nullptr};
      const std::string wt = test_topic("world_state", w, r), pt = test_topic("plan", w, r);
      c.world_sub = std::make_unique<Subscriber<messages::WorldState>>(
          participant(r, 1).create_subscriber<messages::WorldState>(wt, qos()));
      c.world_pub = std::make_unique<Publisher<messages::WorldState>>(
          participant(w, 0).create_publisher<messages::WorldState>(wt, qos()));
      c.plan_sub = std::make_unique<Subscriber<messages::Plan>>(
          participant(r, 1).create_subscriber<messages::Plan>(pt, qos()));
      c.plan_pub = std::make_unique<Publisher<messages::Plan>>(
          participant(w, 0).create_publisher<messages::Plan>(pt, qos()));
      cases.push_back(std::move(c));
    }
  messages::WorldState nan_px = valid_world(1);
  nan_px.vehicles[1].px = kNaN;
  messages::Plan short_inputs = valid_plan(1);
  short_inputs.inputs.pop_back();  // 2N - 1 entries

  for (Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.writer)) + " -> " + to_string(c.reader));
    ASSERT_TRUE(c.world_pub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(c.world_sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(c.plan_pub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(c.plan_sub->wait_for_matched(1, kMatchTimeout));

    const WriteResult w = c.world_pub->write(nan_px);
    EXPECT_FALSE(w.ok);
    EXPECT_TRUE(contains(w.error, kNaNPxField)) << w.error;
    EXPECT_TRUE(contains(w.error, c.world_pub->topic())) << w.error;
    const WriteResult p = c.plan_pub->write(short_inputs);
    EXPECT_FALSE(p.ok);
    EXPECT_TRUE(contains(p.error, kInputsField)) << p.error;
    EXPECT_TRUE(contains(p.error, "horizon")) << p.error;
    EXPECT_EQ(c.world_pub->status().refused, 1);
    EXPECT_EQ(c.world_pub->status().written, 0);
    EXPECT_EQ(c.plan_pub->status().refused, 1);
    EXPECT_EQ(c.plan_pub->status().written, 0);
  }
  // Matched readers get nothing (all four pairs waited on at once).
  std::this_thread::sleep_for(300ms);
  for (Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.writer)) + " -> " + to_string(c.reader));
    EXPECT_FALSE(c.world_sub->take().has_value()) << "a refused WorldState was sent";
    EXPECT_FALSE(c.plan_sub->take().has_value()) << "a refused Plan was sent";
    EXPECT_EQ(c.world_sub->status().rejected, 0) << "it reached the reader";
    EXPECT_EQ(c.plan_sub->status().rejected, 0) << "it reached the reader";
  }
  // Control: the same endpoints do carry a valid message.
  for (Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.writer)) + " -> " + to_string(c.reader));
    ASSERT_TRUE(c.world_pub->write(valid_world(2)).ok);
    ASSERT_TRUE(c.plan_pub->write(valid_plan(2)).ok);
    const auto world = c.world_sub->take(kDataTimeout);
    const auto plan = c.plan_sub->take(kDataTimeout);
    ASSERT_TRUE(world.has_value() && plan.has_value());
    EXPECT_TRUE(*world == valid_world(2));
    EXPECT_TRUE(*plan == valid_plan(2));
    EXPECT_EQ(c.world_pub->status().written, 1);
    EXPECT_EQ(c.plan_pub->status().written, 1);
  }
}

// --- raw vendor writers, our Subscriber rejects --------------------------------------

TEST_F(EdgeTest, MalformedSamplesFromRawCycloneWritersAreRejectedByBothVendors) {
  const LogCapture logs;
  // Ours first: it creates domain 0 with the loopback settings the raw one joins.
  Participant& ours_on_cyclone = participant(Vendor::CycloneDds, 1);
  RawCyclone raw(ours_on_cyclone);
  ASSERT_GT(raw.participant(), 0) << dds_strretcode(raw.participant());

  struct Case {
    Vendor reader;
    OurReader<messages::WorldState> world;
    OurReader<messages::Plan> plan;
    dds_entity_t world_writer = 0, plan_writer = 0;
    int world_probes = 0, plan_probes = 0;
  };
  std::vector<Case> cases;
  for (Vendor r : kVendors) {
    Case c{r,
           our_reader<messages::WorldState>(r, test_topic("world_state", Vendor::CycloneDds, r)),
           our_reader<messages::Plan>(r, test_topic("plan", Vendor::CycloneDds, r)),
           0,
           0,
           0,
           0};
    c.world_writer = raw.writer(&gpgstack_dds_WorldState_desc, c.world.topic);
    c.plan_writer = raw.writer(&gpgstack_dds_Plan_desc, c.plan.topic);
    ASSERT_GT(c.world_writer, 0) << dds_strretcode(c.world_writer);
    ASSERT_GT(c.plan_writer, 0) << dds_strretcode(c.plan_writer);
    cases.push_back(std::move(c));
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw cyclonedds -> ") + to_string(c.reader));
    ASSERT_TRUE(c.world.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(c.plan.sub->wait_for_matched(1, kMatchTimeout));
    // Volatile: the raw writer must see our reader before it writes.
    ASSERT_TRUE(eventually(kMatchTimeout, [&] {
      return RawCyclone::matched(c.world_writer) >= 1 && RawCyclone::matched(c.plan_writer) >= 1;
    }));

    // The raw samples come from the transport's own conversion of domain messages
    // that were broken first: the conversion does not validate, the writer is raw.
    cyclonedds::CycloneOutbound<messages::WorldState> world_out;
    cyclonedds::CycloneOutbound<messages::Plan> plan_out;
    const messages::WorldState probe_world = valid_world(3);
    const messages::Plan probe_plan = valid_plan(3);
    c.world_probes = probe_until_delivered(
        c.world, [&] { dds_write(c.world_writer, &world_out.fill(probe_world)); });
    c.plan_probes = probe_until_delivered(
        c.plan, [&] { dds_write(c.plan_writer, &plan_out.fill(probe_plan)); });
    messages::WorldState nan_px = valid_world(1);
    nan_px.vehicles[1].px = kNaN;
    ASSERT_EQ(dds_write(c.world_writer, &world_out.fill(nan_px)), DDS_RETCODE_OK);
    // Cyclone's serializer checks enum values: a Cyclone writer cannot send an
    // out-of-range role at all (the raw Fast DDS writer below does).
    messages::WorldState bad_role = valid_world(1);
    bad_role.vehicles[2].role = static_cast<messages::VehicleRole>(kBadRole);
    EXPECT_EQ(dds_write(c.world_writer, &world_out.fill(bad_role)), DDS_RETCODE_BAD_PARAMETER);
    ASSERT_EQ(dds_write(c.world_writer, &world_out.fill(valid_world(2))), DDS_RETCODE_OK);

    messages::Plan short_inputs = valid_plan(1);
    short_inputs.inputs.pop_back();
    ASSERT_EQ(dds_write(c.plan_writer, &plan_out.fill(short_inputs)), DDS_RETCODE_OK);
    const messages::Plan good_plan = valid_plan(2);  // fill borrows its vectors
    ASSERT_EQ(dds_write(c.plan_writer, &plan_out.fill(good_plan)), DDS_RETCODE_OK);
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw cyclonedds -> ") + to_string(c.reader));
    expect_rejected_then_delivered(c.world, {kNaNPxReason}, valid_world(2), logs, c.world_probes);
    expect_rejected_then_delivered(c.plan, {kInputsReason}, valid_plan(2), logs, c.plan_probes);
  }
}

TEST_F(EdgeTest, MalformedSamplesFromRawFastDdsWritersAreRejectedByBothVendors) {
  const LogCapture logs;
  RawFast raw;
  ASSERT_TRUE(raw.ok()) << "the raw Fast DDS participant could not be created";

  struct Case {
    Vendor reader;
    OurReader<messages::WorldState> world;
    OurReader<messages::Plan> plan;
    fd::DataWriter* world_writer = nullptr;
    fd::DataWriter* plan_writer = nullptr;
    int world_probes = 0, plan_probes = 0;
  };
  std::vector<Case> cases;
  for (Vendor r : kVendors) {
    Case c{r,
           our_reader<messages::WorldState>(r, test_topic("world_state", Vendor::FastDds, r)),
           our_reader<messages::Plan>(r, test_topic("plan", Vendor::FastDds, r)),
           nullptr,
           nullptr,
           0,
           0};
    c.world_writer = raw.writer(fd::TypeSupport(new gd::WorldStatePubSubType()), c.world.topic,
                                raw_writer_qos());
    c.plan_writer =
        raw.writer(fd::TypeSupport(new gd::PlanPubSubType()), c.plan.topic, raw_writer_qos());
    ASSERT_NE(c.world_writer, nullptr);
    ASSERT_NE(c.plan_writer, nullptr);
    cases.push_back(std::move(c));
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw fastdds -> ") + to_string(c.reader));
    ASSERT_TRUE(c.world.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(c.plan.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(eventually(kMatchTimeout, [&] {
      return RawFast::matched(c.world_writer) >= 1 && RawFast::matched(c.plan_writer) >= 1;
    }));

    // Raw samples from the transport's conversion of broken domain messages.
    messages::WorldState nan_px = valid_world(1);
    nan_px.vehicles[1].px = kNaN;
    messages::WorldState bad_role = valid_world(1);
    bad_role.vehicles[2].role = static_cast<messages::VehicleRole>(kBadRole);
    messages::Plan short_inputs = valid_plan(1);
    short_inputs.inputs.pop_back();
    gd::WorldState world_sample;
    gd::Plan plan_sample;
    fastdds::to_fast(valid_world(3), world_sample);
    c.world_probes = probe_until_delivered(c.world, [&] { c.world_writer->write(&world_sample); });
    fastdds::to_fast(valid_plan(3), plan_sample);
    c.plan_probes = probe_until_delivered(c.plan, [&] { c.plan_writer->write(&plan_sample); });
    for (const messages::WorldState& m : {nan_px, bad_role, valid_world(2)}) {
      fastdds::to_fast(m, world_sample);
      ASSERT_TRUE(c.world_writer->write(&world_sample));
    }
    for (const messages::Plan& m : {short_inputs, valid_plan(2)}) {
      fastdds::to_fast(m, plan_sample);
      ASSERT_TRUE(c.plan_writer->write(&plan_sample));
    }
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw fastdds -> ") + to_string(c.reader));
    expect_rejected_then_delivered(c.world, {kNaNPxReason, bad_role_reason(c.reader)},
                                   valid_world(2), logs, c.world_probes);
    expect_rejected_then_delivered(c.plan, {kInputsReason}, valid_plan(2), logs, c.plan_probes);
  }
}

// --- every message bounded on the wire (issue #8) --------------------------------
//
// Samples the bounds of limits.hpp (the IDL's) forbid, written by raw writers:
//   * a negative vehicle id, from the vendors' own typed writers (all four pairs);
//   * CDR streams no gpgstack writer can produce, from a raw Fast DDS writer whose
//     type writes given bytes under the IDL type's name (Fast DDS writers check
//     nothing): an overlong bounded string, a sequence with more entries than its
//     bound, a sample larger than the type's maximum, a length field that claims
//     10 million entries in a 300-byte sample, and one in a 1 MB sample (which the
//     old Fast DDS reader sized its sequence to: 72 MB per sample).
// Each is dropped, counted, logged with its reason and reported, the next valid
// sample still arrives, and the reader process's peak memory (VmHWM) grows by less
// than 32 MB across them.

/// What must show after malformed samples with these reasons and then the valid
/// `expected`: as expect_rejected_then_delivered, except that the order of the
/// reports is not checked (Fast DDS reports refused payloads from its log thread).
template <class T>
void expect_all_rejected_then_delivered(OurReader<T>& r, const std::vector<Reason>& reasons,
                                        const T& expected, const LogCapture& logs,
                                        int probes_delivered) {
  const std::optional<T> got = r.sub->take(kDataTimeout);
  ASSERT_TRUE(got.has_value()) << "the valid sample after the malformed ones did not arrive ("
                               << r.sub->status().rejected << " rejected, last rejection '"
                               << r.sub->status().last_rejection << "')";
  EXPECT_TRUE(*got == expected) << "the first delivered sample is not the valid one";
  EXPECT_FALSE(r.sub->take().has_value()) << "more than the valid sample was delivered";
  const auto n = static_cast<std::int64_t>(reasons.size());
  // The counter and the event of one refusal are two steps of the reporting
  // thread: wait for both (seen in a clean-clone CI run: the counter at 2, the
  // second event 100 ms later).
  eventually(3s, [&] {
    return r.sub->status().rejected >= n &&
           r.log->of(EventKind::MessageRejected).size() >= reasons.size();
  });
  const EndpointStatus s = r.sub->status();
  EXPECT_EQ(s.received, 1 + probes_delivered);
  EXPECT_EQ(s.rejected, n);
  const std::vector<Event> rejected = r.log->of(EventKind::MessageRejected);
  ASSERT_EQ(rejected.size(), reasons.size()) << "MessageRejected events";
  for (std::size_t i = 0; i < reasons.size(); ++i) {
    const auto same = std::count(reasons.begin(), reasons.end(), reasons[i]);
    const auto events = std::count_if(rejected.begin(), rejected.end(), [&](const Event& e) {
      return e.topic == r.topic && names(e.detail, reasons[i]);
    });
    EXPECT_GE(events, same) << "no MessageRejected event names " << joined(reasons[i]);
    Reason logged = reasons[i];
    logged.push_back("'" + r.topic + "': rejected a received sample");
    EXPECT_GE(logs.count(logged), same)
        << "the rejection naming " << joined(reasons[i]) << " was not logged";
  }
  for (const Event& e : rejected)
    std::cout << "  [" << r.topic << "] rejected: " << e.detail << "\n";
}

const Reason kNegativeIdReason = {"vehicles[1].id = -7 is negative"};

TEST_F(EdgeTest, NegativeIdsFromRawWritersAreRejectedOnAllFourPairs) {
  const LogCapture logs;
  Participant& ours_on_cyclone = participant(Vendor::CycloneDds, 1);
  RawCyclone raw_cyclone(ours_on_cyclone);
  ASSERT_GT(raw_cyclone.participant(), 0);
  RawFast raw_fast;
  ASSERT_TRUE(raw_fast.ok());
  messages::WorldState negative = valid_world(1);
  negative.vehicles[1].id = -7;

  for (Vendor r : kVendors) {
    SCOPED_TRACE(std::string("raw cyclonedds -> ") + to_string(r));
    auto reader =
        our_reader<messages::WorldState>(r, test_topic("world_state", Vendor::CycloneDds, r));
    const dds_entity_t w = raw_cyclone.writer(&gpgstack_dds_WorldState_desc, reader.topic);
    ASSERT_GT(w, 0);
    ASSERT_TRUE(reader.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(eventually(kMatchTimeout, [&] { return RawCyclone::matched(w) >= 1; }));
    cyclonedds::CycloneOutbound<messages::WorldState> out;
    const messages::WorldState probe = valid_world(3);
    const int probes = probe_until_delivered(reader, [&] { dds_write(w, &out.fill(probe)); });
    ASSERT_EQ(dds_write(w, &out.fill(negative)), DDS_RETCODE_OK);
    // Cyclone's writer checks the bounds: it cannot send more vehicles than that.
    messages::WorldState too_many = valid_world(1);
    too_many.vehicles.resize(messages::limits::kMaxVehicles + 1, too_many.vehicles[0]);
    EXPECT_LT(dds_write(w, &out.fill(too_many)), 0) << "a Cyclone writer sent 65 vehicles";
    ASSERT_EQ(dds_write(w, &out.fill(valid_world(2))), DDS_RETCODE_OK);
    expect_rejected_then_delivered(reader, {kNegativeIdReason}, valid_world(2), logs, probes);
  }
  for (Vendor r : kVendors) {
    SCOPED_TRACE(std::string("raw fastdds -> ") + to_string(r));
    auto reader =
        our_reader<messages::WorldState>(r, test_topic("world_state", Vendor::FastDds, r));
    fd::DataWriter* w = raw_fast.writer(fd::TypeSupport(new gd::WorldStatePubSubType()),
                                        reader.topic, raw_writer_qos());
    ASSERT_NE(w, nullptr);
    ASSERT_TRUE(reader.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(eventually(kMatchTimeout, [&] { return RawFast::matched(w) >= 1; }));
    gd::WorldState sample;
    fastdds::to_fast(valid_world(3), sample);
    const int probes = probe_until_delivered(reader, [&] { w->write(&sample); });
    for (const messages::WorldState& m : {negative, valid_world(2)}) {
      fastdds::to_fast(m, sample);
      ASSERT_TRUE(w->write(&sample));
    }
    expect_rejected_then_delivered(reader, {kNegativeIdReason}, valid_world(2), logs, probes);
  }
}

/// What each reader says about malformed_world_states() / malformed_telemetries().
/// Fast DDS names the field or the size; Cyclone's log line names neither.
const Reason kCycloneBad = {"Cyclone DDS could not deserialize"};
const std::vector<Reason> kFastReasonsWorld = {
    {"Fast DDS refused it before allocating", "payload of 4708 bytes",
     "larger than the largest valid gpgstack::dds::WorldState"},
    {"vehicles has 10000000 entries, more than the bound 64"},
    {"Fast DDS refused it before allocating", "larger than the largest valid"}};
const std::vector<Reason> kCycloneReasonsWorld = {
    kCycloneBad, kCycloneBad, {"Cyclone DDS refused it before allocating", "MaxSampleSize"}};
const std::vector<Reason> kFastReasonsTelemetry = {
    {"service has 40 characters, more than the bound 32"},
    {"figures has 65 entries, more than the bound 64"}};
const std::vector<Reason> kCycloneReasonsTelemetry = {kCycloneBad, kCycloneBad};

TEST_F(EdgeTest, OversizedAndLyingSamplesFromRawFastDdsWritersAreRefusedBeforeAllocating) {
  const LogCapture logs;
  RawFast raw;
  ASSERT_TRUE(raw.ok());
  struct Case {
    Vendor reader;
    OurReader<messages::WorldState> world;
    OurReader<messages::Telemetry> telemetry;
    fd::DataWriter* world_writer = nullptr;
    fd::DataWriter* telemetry_writer = nullptr;
    int world_probes = 0, telemetry_probes = 0;
  };
  std::vector<Case> cases;
  for (Vendor r : kVendors) {
    Case c{r,
           our_reader<messages::WorldState>(r, test_topic("world_state", Vendor::FastDds, r)),
           our_reader<messages::Telemetry>(r, test_topic("telemetry", Vendor::FastDds, r)),
           nullptr,
           nullptr,
           0,
           0};
    c.world_writer = raw.cdr_writer("gpgstack::dds::WorldState", c.world.topic, raw_qos());
    c.telemetry_writer = raw.cdr_writer("gpgstack::dds::Telemetry", c.telemetry.topic, raw_qos());
    ASSERT_NE(c.world_writer, nullptr);
    ASSERT_NE(c.telemetry_writer, nullptr);
    cases.push_back(std::move(c));
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw fastdds bytes -> ") + to_string(c.reader));
    ASSERT_TRUE(c.world.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(c.telemetry.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(eventually(kMatchTimeout, [&] {
      return RawFast::matched(c.world_writer) >= 1 && RawFast::matched(c.telemetry_writer) >= 1;
    }));
    std::vector<unsigned char> probe_world = world_state_cdr(world_probe());
    std::vector<unsigned char> probe_telemetry = telemetry_cdr(telemetry_probe());
    c.world_probes = probe_until_delivered(c.world, [&] { c.world_writer->write(&probe_world); });
    c.telemetry_probes =
        probe_until_delivered(c.telemetry, [&] { c.telemetry_writer->write(&probe_telemetry); });
  }
  const long peak_before = peak_rss_kb();
  for (Case& c : cases) {
    for (std::vector<unsigned char>& bytes : malformed_world_states())
      ASSERT_TRUE(c.world_writer->write(&bytes));
    std::vector<unsigned char> world_valid = world_state_cdr(world_after());
    ASSERT_TRUE(c.world_writer->write(&world_valid));
    for (std::vector<unsigned char>& bytes : malformed_telemetries())
      ASSERT_TRUE(c.telemetry_writer->write(&bytes));
    std::vector<unsigned char> telemetry_valid = telemetry_cdr(telemetry_after());
    ASSERT_TRUE(c.telemetry_writer->write(&telemetry_valid));
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw fastdds bytes -> ") + to_string(c.reader));
    const bool fast = c.reader == Vendor::FastDds;
    expect_all_rejected_then_delivered(c.world, fast ? kFastReasonsWorld : kCycloneReasonsWorld,
                                       world_after(), logs, c.world_probes);
    expect_all_rejected_then_delivered(c.telemetry,
                                       fast ? kFastReasonsTelemetry : kCycloneReasonsTelemetry,
                                       telemetry_after(), logs, c.telemetry_probes);
  }
  const long growth_kb = peak_rss_kb() - peak_before;
  std::cout << "  peak memory (VmHWM) grew by " << growth_kb
            << " kB across the malformed samples\n";
  EXPECT_LT(growth_kb, 32 * 1024) << "the readers allocated for what the samples claim";
}

/// transport_raw_cyclone_writer as a child process (same network namespace), driven
/// over pipes: see raw_cyclone_writer.cpp.
class RawCycloneProcess {
 public:
  RawCycloneProcess(const std::string& world_topic, const std::string& telemetry_topic) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      close(in[1]);
      close(out[0]);
      execl(GPGSTACK_RAW_CYCLONE_WRITER, GPGSTACK_RAW_CYCLONE_WRITER, world_topic.c_str(),
            telemetry_topic.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_ = in[1];
    from_ = out[0];
  }
  ~RawCycloneProcess() {
    if (pid_ <= 0) return;
    send("quit");
    close(to_);
    int status = 0;
    for (int i = 0; i < 100 && waitpid(pid_, &status, WNOHANG) == 0; ++i)
      std::this_thread::sleep_for(50ms);
    if (waitpid(pid_, &status, WNOHANG) == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
    }
    close(from_);
  }
  RawCycloneProcess(const RawCycloneProcess&) = delete;
  RawCycloneProcess& operator=(const RawCycloneProcess&) = delete;

  void send(const std::string& command) {
    const std::string line = command + "\n";
    if (write(to_, line.data(), line.size()) < 0) ADD_FAILURE() << "the raw Cyclone writer is gone";
  }
  /// Waits for the child to print `expected`.
  bool expect(const std::string& expected, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
        const std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        if (line == expected) return true;
        continue;
      }
      pollfd p{from_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char chunk[256];
      const ssize_t n = read(from_, chunk, sizeof(chunk));
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
    return false;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  std::string buffer_;
};

TEST_F(EdgeTest, MalformedStreamsFromARawCycloneWriterInAnotherProcessAreRefusedByBothVendors) {
  const LogCapture logs;
  struct Case {
    Vendor reader;
    OurReader<messages::WorldState> world;
    OurReader<messages::Telemetry> telemetry;
    std::unique_ptr<RawCycloneProcess> writer;
    int world_probes = 0, telemetry_probes = 0;
  };
  std::vector<Case> cases;
  for (Vendor r : kVendors) {
    Case c{r,
           our_reader<messages::WorldState>(r, test_topic("world_state", Vendor::CycloneDds, r)),
           our_reader<messages::Telemetry>(r, test_topic("telemetry", Vendor::CycloneDds, r)),
           nullptr,
           0,
           0};
    c.writer = std::make_unique<RawCycloneProcess>(c.world.topic, c.telemetry.topic);
    cases.push_back(std::move(c));
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw cyclonedds process -> ") + to_string(c.reader));
    ASSERT_TRUE(c.writer->expect("matched", kMatchTimeout + 5s)) << "the raw writer never matched";
    // It writes valid probes until told to stop: wait for one on each topic.
    ASSERT_TRUE(eventually(kMatchTimeout, [&] {
      if (c.world_probes == 0 && c.world.sub->take(10ms)) ++c.world_probes;
      if (c.telemetry_probes == 0 && c.telemetry.sub->take(10ms)) ++c.telemetry_probes;
      return c.world_probes > 0 && c.telemetry_probes > 0;
    }));
    c.writer->send("stop");
    ASSERT_TRUE(c.writer->expect("stopped", 5s));
    while (c.world.sub->take(300ms)) ++c.world_probes;  // probes still in flight
    while (c.telemetry.sub->take(10ms)) ++c.telemetry_probes;
  }
  const long peak_before = peak_rss_kb();
  for (Case& c : cases) {
    c.writer->send("send");
    ASSERT_TRUE(c.writer->expect("sent", 10s));
  }
  for (Case& c : cases) {
    SCOPED_TRACE(std::string("raw cyclonedds process -> ") + to_string(c.reader));
    const bool fast = c.reader == Vendor::FastDds;
    expect_all_rejected_then_delivered(c.world, fast ? kFastReasonsWorld : kCycloneReasonsWorld,
                                       world_after(), logs, c.world_probes);
    expect_all_rejected_then_delivered(c.telemetry,
                                       fast ? kFastReasonsTelemetry : kCycloneReasonsTelemetry,
                                       telemetry_after(), logs, c.telemetry_probes);
  }
  const long growth_kb = peak_rss_kb() - peak_before;
  std::cout << "  peak memory (VmHWM) grew by " << growth_kb
            << " kB across the malformed samples\n";
  EXPECT_LT(growth_kb, 32 * 1024) << "the readers allocated for what the samples claim";
}

}  // namespace
