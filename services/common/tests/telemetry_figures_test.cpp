// A service's figures stay a valid telemetry message whatever is set: names beyond
// the bound and figures beyond the count are dropped and counted, not sent.
#include "gpgstack/service/telemetry_figures.hpp"

#include "gpgstack/messages/validation.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gpgstack::service {
namespace {

TEST(TelemetryFigures, FiguresBeyondTheBoundsAreDroppedAndCountedNotSent) {
  TelemetryFigures f("planner/red");
  f.set("cycles", 1);
  f.set("cycles", 2);  // set again: updated in place
  f.set(std::string(messages::limits::kMaxFigureName + 1, 'x'), 3);
  for (std::size_t i = 0; i < messages::limits::kMaxFigures + 5; ++i)
    f.set("figure_" + std::to_string(i), 4);
  const messages::Telemetry& m = f.message(42);
  EXPECT_EQ(m.figures.size(), messages::limits::kMaxFigures);
  EXPECT_EQ(messages::validate(m), "");
  EXPECT_EQ(m.figures.front().name, "cycles");
  EXPECT_EQ(m.figures.front().value, 2);
  // The long name and the figures beyond the 62 that fit beside "cycles" and the count.
  const std::uint64_t expected =
      1 + (messages::limits::kMaxFigures + 5) - (messages::limits::kMaxFigures - 2);
  EXPECT_EQ(f.dropped(), expected);
  EXPECT_EQ(m.figures[1].name, "figures_dropped");
  EXPECT_EQ(m.figures[1].value, static_cast<double>(expected));
  EXPECT_EQ(m.sequence_number, 1u);
}

}  // namespace
}  // namespace gpgstack::service
