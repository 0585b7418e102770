// The order of world states: next, repeat, stale, and the new run of a restarted
// perception (a lower cycle with a newer stamp).
#include "gpgstack/service/world_state_order.hpp"

#include <gtest/gtest.h>

namespace gpgstack::service {
namespace {

TEST(WorldStateOrder, NextRepeatStaleAndANewRun) {
  EXPECT_EQ(order_of(0, 100, std::nullopt), StateOrder::First);
  const LastState last{.cycle = 40, .stamp_ns = 1000};
  EXPECT_EQ(order_of(41, 1200, last), StateOrder::Next);
  EXPECT_EQ(order_of(45, 1900, last), StateOrder::Next);    // states lost between
  EXPECT_EQ(order_of(40, 1100, last), StateOrder::Repeat);  // lockstep: stamped anew
  EXPECT_EQ(order_of(39, 900, last), StateOrder::Stale);    // delivered late
  EXPECT_EQ(order_of(39, 1000, last), StateOrder::Stale);
  EXPECT_EQ(order_of(0, 5000, last), StateOrder::NewRun);  // perception restarted
  EXPECT_STREQ(to_string(StateOrder::NewRun), "new run");
}

}  // namespace
}  // namespace gpgstack::service
