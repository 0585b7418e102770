#include "gpgstack/transport/log_rate.hpp"

#include <gtest/gtest.h>

namespace gpgstack::transport {
namespace {

TEST(LogRate, TheFirstFiveThenEveryHundredth) {
  int logged = 0;
  for (std::uint64_t n = 1; n <= 1000; ++n) logged += worth_logging(n) ? 1 : 0;
  EXPECT_EQ(logged, 5 + 10);
  EXPECT_TRUE(worth_logging(1));
  EXPECT_TRUE(worth_logging(5));
  EXPECT_FALSE(worth_logging(6));
  EXPECT_TRUE(worth_logging(200));
  EXPECT_FALSE(worth_logging(201));
}

}  // namespace
}  // namespace gpgstack::transport
