// Liveliness reaches the caller: a reader sees a writer become alive and, when the
// writer goes away, not alive, on every vendor pair.
#include "transport_test_support.hpp"

#include <atomic>
#include <thread>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;

class Liveliness : public DdsTest {};

TEST_F(Liveliness, AReaderSeesItsWriterComeAndGo) {
  Qos qos = qos_profile("plan");
  qos.deadline = std::chrono::nanoseconds(0);
  qos.liveliness_lease = 500ms;
  struct Pair {
    Vendor writer = Vendor::FastDds, reader = Vendor::FastDds;
    std::shared_ptr<std::atomic<int>> alive = std::make_shared<std::atomic<int>>(-1);
    std::shared_ptr<std::atomic<int>> changes = std::make_shared<std::atomic<int>>(0);
    std::unique_ptr<Subscriber<messages::Plan>> sub;
    std::unique_ptr<Publisher<messages::Plan>> pub;
  };
  std::vector<Pair> pairs;
  for (Vendor w : kVendors)
    for (Vendor r : kVendors) {
      Pair p;
      p.writer = w;
      p.reader = r;
      SubscriberOptions<messages::Plan> options;
      options.on_event = [alive = p.alive, changes = p.changes](const Event& e) {
        if (e.kind != EventKind::LivelinessChanged) return;
        alive->store(e.total_count);
        ++*changes;
      };
      const std::string topic = test_topic("plan", w, r);
      p.sub = std::make_unique<Subscriber<messages::Plan>>(
          participant(r, 1).create_subscriber<messages::Plan>(topic, qos, options));
      p.pub = std::make_unique<Publisher<messages::Plan>>(
          participant(w, 0).create_publisher<messages::Plan>(topic, qos));
      pairs.push_back(std::move(p));
    }
  auto wait_for = [](const std::function<bool()>& done) {
    const auto end = std::chrono::steady_clock::now() + kMatchTimeout;
    while (!done() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(10ms);
    return done();
  };
  for (Pair& p : pairs) {
    SCOPED_TRACE(std::string(to_string(p.writer)) + " -> " + to_string(p.reader));
    // Both sides: a Fast DDS writer can report the match before a Cyclone reader
    // has discovered it, and a volatile sample written then is lost.
    ASSERT_TRUE(p.pub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(p.sub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(p.pub->write(messages::samples::plan(1)).ok);
    ASSERT_TRUE(p.sub->take(kDataTimeout).has_value());
    EXPECT_TRUE(wait_for([&] { return p.alive->load() == 1; }))
        << "alive count " << p.alive->load();
  }
  for (Pair& p : pairs) p.pub.reset();  // the writers go away
  for (Pair& p : pairs) {
    SCOPED_TRACE(std::string(to_string(p.writer)) + " -> " + to_string(p.reader));
    EXPECT_TRUE(wait_for([&] { return p.alive->load() == 0; }))
        << "alive count " << p.alive->load();
    EXPECT_GE(p.changes->load(), 2);
    EXPECT_GE(p.sub->status().liveliness_changes, 2);
  }
}
