// The QoS behaviour gpgstack relies on, through the transport interface only, on
// every vendor pair (Fast→Fast, Fast→Cyclone, Cyclone→Fast, Cyclone→Cyclone; the
// writer on participant slot 0, the reader on slot 1, so a same-vendor pair uses
// two participants):
//   * transient-local: a reader created after the writes still gets the last
//     sample of every instance;
//   * deadline: no miss while the writer is on time, both sides report a miss (to
//     the event handler and in status()) once it goes silent;
//   * incompatible QoS (deadline, reliability): both sides report it, naming the
//     policy, and the endpoints never match.
// All endpoints of the four pairs are created before any wait, so the four
// discoveries overlap; every wait is bounded.
#include "transport_test_support.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;

namespace {

// Every kind, up to the last enumerator.
constexpr std::size_t kEventKinds = static_cast<std::size_t>(EventKind::SecurityError) + 1;

/// Counts the events an endpoint reports and keeps their details. Shared with the
/// handler, so it outlives the endpoint whatever the destruction order.
class EventLog {
 public:
  static std::shared_ptr<EventLog> make() { return std::make_shared<EventLog>(); }

  static EventHandler handler(const std::shared_ptr<EventLog>& log) {
    return [log](const Event& e) { log->record(e); };
  }

  int count(EventKind kind) const { return counts_[index(kind)].load(); }

  /// Details of every event of `kind`, oldest first.
  std::vector<std::string> details(EventKind kind) const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (const Event& e : events_)
      if (e.kind == kind) out.push_back(e.detail);
    return out;
  }

  /// Topics named by the events of `kind` that are not `topic` (should be none).
  std::vector<std::string> foreign_topics(EventKind kind, const std::string& topic) const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (const Event& e : events_)
      if (e.kind == kind && e.topic != topic) out.push_back(e.topic);
    return out;
  }

 private:
  static std::size_t index(EventKind kind) { return static_cast<std::size_t>(kind); }
  void record(const Event& e) {
    {
      std::lock_guard lock(mutex_);
      events_.push_back(e);
    }
    counts_[index(e.kind)].fetch_add(1);
  }

  std::array<std::atomic<int>, kEventKinds> counts_{};
  mutable std::mutex mutex_;
  std::vector<Event> events_;
};

std::string pair_name(Vendor writer, Vendor reader) {
  return std::string(to_string(writer)) + " -> " + to_string(reader);
}

/// Polls `done` every 10 ms until it holds or `timeout` passes; returns its last value.
bool eventually(std::chrono::milliseconds timeout, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(10ms);
  }
}

/// One writer and one reader of the same topic, with their event logs.
template <class T>
struct Pair {
  Vendor writer_vendor, reader_vendor;
  std::string topic;
  std::shared_ptr<EventLog> writer_log = EventLog::make();
  std::shared_ptr<EventLog> reader_log = EventLog::make();
  std::unique_ptr<Publisher<T>> pub;
  std::unique_ptr<Subscriber<T>> sub;

  std::string name() const { return pair_name(writer_vendor, reader_vendor); }
};

class QosTest : public DdsTest {
 protected:
  template <class T>
  std::unique_ptr<Publisher<T>> make_publisher(Pair<T>& p, const Qos& qos) {
    Participant& writer = participant(p.writer_vendor, 0);
    return std::make_unique<Publisher<T>>(
        writer.create_publisher<T>(p.topic, qos, EventLog::handler(p.writer_log)));
  }
  template <class T>
  std::unique_ptr<Subscriber<T>> make_subscriber(Pair<T>& p, const Qos& qos) {
    SubscriberOptions<T> options;
    options.on_event = EventLog::handler(p.reader_log);
    Participant& reader = participant(p.reader_vendor, 1);
    return std::make_unique<Subscriber<T>>(
        reader.create_subscriber<T>(p.topic, qos, std::move(options)));
  }

  /// The four pairs of one test, with topics but no endpoints yet.
  template <class T>
  static std::vector<Pair<T>> four_pairs(const std::string& what) {
    std::vector<Pair<T>> pairs;
    for (Vendor w : kVendors)
      for (Vendor r : kVendors) {
        Pair<T> p;
        p.writer_vendor = w;
        p.reader_vendor = r;
        p.topic = test_topic(what, w, r);
        pairs.push_back(std::move(p));
      }
    return pairs;
  }

  /// Offered `writer_qos` against requested `reader_qos` (an RxO violation of
  /// `policy`) on every pair: both sides must report it and never match.
  void expect_incompatible(const Qos& writer_qos, const Qos& reader_qos, const std::string& policy);
};

// --- transient-local late joiner -----------------------------------------------

// The key of the keyed types the transient-local profiles are for.
int key_of(const messages::VehicleParameters& m) { return m.vehicle_id; }
int key_of(const messages::ParameterEstimates& m) { return m.estimator_id; }
void set_key(messages::VehicleParameters& m, int key) { m.vehicle_id = key; }
void set_key(messages::ParameterEstimates& m, int key) { m.estimator_id = key; }

template <class T>
class QosTransientLocal : public QosTest {};

// The type each transient-local profile exists for.
template <class T>
const char* transient_profile();
template <>
const char* transient_profile<messages::VehicleParameters>() {
  return "vehicle_parameters";
}
template <>
const char* transient_profile<messages::ParameterEstimates>() {
  return "estimates";
}

using KeyedTransientTypes =
    ::testing::Types<messages::VehicleParameters, messages::ParameterEstimates>;
TYPED_TEST_SUITE(QosTransientLocal, KeyedTransientTypes);

TYPED_TEST(QosTransientLocal, LateJoinerGetsTheLastSampleOfEveryInstance) {
  using T = TypeParam;
  const Qos qos = qos_profile(transient_profile<T>());
  ASSERT_EQ(qos.durability, Durability::TransientLocal);
  ASSERT_EQ(qos.history_depth, 1);

  // Instance A is written twice (only the second may reach the late joiner),
  // instance B once.
  T a_old = sample<T>(1);
  T a_new = sample<T>(3);
  set_key(a_new, key_of(a_old));
  ASSERT_FALSE(a_new == a_old);
  const T b = sample<T>(2);
  ASSERT_NE(key_of(b), key_of(a_old));

  auto pairs = this->template four_pairs<T>("late_joiner");
  // Writers first, and write without waiting for anyone.
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    p.pub = this->make_publisher(p, qos);
    for (const T* m : std::initializer_list<const T*>{&a_old, &a_new, &b}) {
      const WriteResult r = p.pub->write(*m);
      ASSERT_TRUE(r.ok) << r.error;
    }
    EXPECT_EQ(p.pub->status().written, 3);
    EXPECT_EQ(p.pub->status().matched, 0) << "a reader matched before any was created";
  }
  // Then the late joiners.
  for (auto& p : pairs) p.sub = this->make_subscriber(p, qos);

  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    std::vector<T> got;
    const auto end = std::chrono::steady_clock::now() + kMatchTimeout + kDataTimeout;
    while (got.size() < 2 && std::chrono::steady_clock::now() < end) {
      if (auto m = p.sub->take(100ms)) got.push_back(std::move(*m));
    }
    ASSERT_EQ(got.size(), 2u) << "the late joiner got " << got.size()
                              << " of the 2 instances' last samples";
    // Nothing else may follow (in particular not the overwritten a_old).
    EXPECT_FALSE(p.sub->take(200ms).has_value()) << "more than the last sample per instance";
    std::sort(got.begin(), got.end(), [](const T& x, const T& y) { return key_of(x) < key_of(y); });
    const T& first = key_of(a_new) < key_of(b) ? a_new : b;
    const T& second = key_of(a_new) < key_of(b) ? b : a_new;
    EXPECT_TRUE(got[0] == first) << "instance " << key_of(got[0]) << ": a field differs";
    EXPECT_TRUE(got[1] == second) << "instance " << key_of(got[1]) << ": a field differs";
    EXPECT_FALSE(got[0] == a_old || got[1] == a_old) << "got the overwritten sample";
    const EndpointStatus s = p.sub->status();
    EXPECT_EQ(s.received, 2);
    EXPECT_EQ(s.rejected, 0);
    EXPECT_EQ(s.matched, 1);
  }
}

// --- deadline --------------------------------------------------------------------

class QosDeadline : public QosTest {};

TEST_F(QosDeadline, MissedOnBothSidesWhenTheWriterGoesSilent) {
  using T = messages::WorldState;
  Qos qos = qos_profile("telemetry");  // reliable, volatile
  qos.history_depth = 1;
  qos.deadline = 100ms;
  constexpr auto kPeriod = 30ms;  // well inside the deadline
  constexpr int kOnTimeSamples = 6;
  constexpr auto kSilence = 400ms;  // four deadline periods

  auto pairs = four_pairs<T>("deadline");
  for (auto& p : pairs) {
    p.sub = make_subscriber(p, qos);
    p.pub = make_publisher(p, qos);
  }
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    ASSERT_TRUE(p.pub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(p.sub->wait_for_matched(1, kMatchTimeout));
  }

  // On time: every pair gets a sample every 30 ms, on a fixed schedule.
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < kOnTimeSamples; ++i) {
    for (auto& p : pairs) {
      const WriteResult r = p.pub->write(sample<T>(i + 1));
      ASSERT_TRUE(r.ok) << p.name() << ": " << r.error;
    }
    next += kPeriod;
    std::this_thread::sleep_until(next);
  }
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    EXPECT_EQ(p.writer_log->count(EventKind::OfferedDeadlineMissed), 0);
    EXPECT_EQ(p.reader_log->count(EventKind::RequestedDeadlineMissed), 0);
    EXPECT_EQ(p.pub->status().deadline_missed, 0);
    EXPECT_EQ(p.sub->status().deadline_missed, 0);
  }

  // Silent: both sides must notice.
  std::this_thread::sleep_for(kSilence);
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    const bool reported = eventually(2000ms, [&] {
      return p.writer_log->count(EventKind::OfferedDeadlineMissed) > 0 &&
             p.reader_log->count(EventKind::RequestedDeadlineMissed) > 0 &&
             p.pub->status().deadline_missed > 0 && p.sub->status().deadline_missed > 0;
    });
    EXPECT_TRUE(reported);
    EXPECT_GT(p.writer_log->count(EventKind::OfferedDeadlineMissed), 0) << "writer handler";
    EXPECT_GT(p.reader_log->count(EventKind::RequestedDeadlineMissed), 0) << "reader handler";
    EXPECT_GT(p.pub->status().deadline_missed, 0) << "writer status";
    EXPECT_GT(p.sub->status().deadline_missed, 0) << "reader status";
    // Each side reports its own kind only, for its own topic.
    EXPECT_EQ(p.writer_log->count(EventKind::RequestedDeadlineMissed), 0);
    EXPECT_EQ(p.reader_log->count(EventKind::OfferedDeadlineMissed), 0);
    EXPECT_TRUE(p.writer_log->foreign_topics(EventKind::OfferedDeadlineMissed, p.topic).empty());
    EXPECT_TRUE(p.reader_log->foreign_topics(EventKind::RequestedDeadlineMissed, p.topic).empty());
    // Everything written on time arrived.
    EXPECT_EQ(p.sub->status().rejected, 0);
  }
}

// --- incompatible QoS ------------------------------------------------------------

void QosTest::expect_incompatible(const Qos& writer_qos, const Qos& reader_qos,
                                  const std::string& policy) {
  using T = messages::Plan;
  auto pairs = four_pairs<T>(policy);
  for (auto& p : pairs) {
    p.sub = make_subscriber(p, reader_qos);
    p.pub = make_publisher(p, writer_qos);
  }
  // One bound for all four: the discoveries run at the same time.
  const auto end = std::chrono::steady_clock::now() + kMatchTimeout;
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    const bool reported = eventually(std::max(left, 0ms), [&] {
      return p.writer_log->count(EventKind::OfferedIncompatibleQos) > 0 &&
             p.reader_log->count(EventKind::RequestedIncompatibleQos) > 0 &&
             p.pub->status().incompatible_qos > 0 && p.sub->status().incompatible_qos > 0;
    });
    EXPECT_TRUE(reported) << "incompatible QoS not reported on both sides within "
                          << kMatchTimeout.count() << " s";
    EXPECT_GT(p.writer_log->count(EventKind::OfferedIncompatibleQos), 0) << "writer handler";
    EXPECT_GT(p.reader_log->count(EventKind::RequestedIncompatibleQos), 0) << "reader handler";
    EXPECT_GT(p.pub->status().incompatible_qos, 0) << "writer status";
    EXPECT_GT(p.sub->status().incompatible_qos, 0) << "reader status";
    for (const std::string& d : p.writer_log->details(EventKind::OfferedIncompatibleQos))
      EXPECT_EQ(d, policy) << "writer event detail";
    for (const std::string& d : p.reader_log->details(EventKind::RequestedIncompatibleQos))
      EXPECT_EQ(d, policy) << "reader event detail";
    EXPECT_EQ(p.pub->status().last_incompatible_policy, policy);
    EXPECT_EQ(p.sub->status().last_incompatible_policy, policy);
  }
  // And no match, not even later: a sample written now does not arrive.
  for (auto& p : pairs) {
    const WriteResult r = p.pub->write(sample<T>(1));
    EXPECT_TRUE(r.ok) << p.name() << ": " << r.error;
  }
  std::this_thread::sleep_for(300ms);
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    EXPECT_FALSE(p.sub->take().has_value()) << "a sample crossed an incompatible match";
    EXPECT_EQ(p.pub->status().matched, 0);
    EXPECT_EQ(p.sub->status().matched, 0);
    EXPECT_EQ(p.writer_log->count(EventKind::Matched), 0);
    EXPECT_EQ(p.reader_log->count(EventKind::Matched), 0);
  }
}

class QosIncompatible : public QosTest {};

TEST_F(QosIncompatible, OfferedDeadlineLongerThanRequestedIsReportedOnBothSides) {
  Qos writer = qos_profile("plan");
  Qos reader = writer;
  writer.deadline = 500ms;
  reader.deadline = 100ms;
  expect_incompatible(writer, reader, "DEADLINE");
}

TEST_F(QosIncompatible, BestEffortWriterWithReliableReaderIsReportedOnBothSides) {
  Qos writer = qos_profile("plan");
  Qos reader = writer;
  writer.reliability = Reliability::BestEffort;
  reader.reliability = Reliability::Reliable;
  writer.deadline = reader.deadline = 0ns;  // only reliability differs
  expect_incompatible(writer, reader, "RELIABILITY");
}

// Control for the two above: the same endpoints with compatible QoS do match, so
// "no match" there is due to the QoS, not to discovery failing.
TEST_F(QosIncompatible, CompatibleQosOfTheSameShapeMatches) {
  using T = messages::Plan;
  Qos writer = qos_profile("plan");
  Qos reader = writer;
  writer.deadline = 100ms;  // offered ≤ requested: compatible
  reader.deadline = 500ms;
  writer.reliability = Reliability::Reliable;
  reader.reliability = Reliability::BestEffort;
  auto pairs = four_pairs<T>("compatible");
  for (auto& p : pairs) {
    p.sub = make_subscriber(p, reader);
    p.pub = make_publisher(p, writer);
  }
  for (auto& p : pairs) {
    SCOPED_TRACE(p.name());
    EXPECT_TRUE(p.pub->wait_for_matched(1, kMatchTimeout));
    EXPECT_TRUE(p.sub->wait_for_matched(1, kMatchTimeout));
    EXPECT_EQ(p.writer_log->count(EventKind::OfferedIncompatibleQos), 0);
    EXPECT_EQ(p.reader_log->count(EventKind::RequestedIncompatibleQos), 0);
    EXPECT_EQ(p.pub->status().incompatible_qos, 0);
    EXPECT_EQ(p.sub->status().incompatible_qos, 0);
  }
}

}  // namespace
