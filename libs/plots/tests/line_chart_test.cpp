// Line charts read back from their SVG: one polyline per series inside the plot
// area, values in the right order on the page, fixed ranges, equal aspect, charts
// side by side, round ticks, escaped labels.
#include "gpgstack/plots/line_chart.hpp"
#include "gpgstack/plots/svg_text.hpp"

#include "gpgstack/plots/svg_points.hpp"

#include <gtest/gtest.h>

#include <array>
#include <regex>
#include <sstream>

namespace gpgstack::plots {
namespace {

using plots::testing::polylines;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(LineChart, EverySeriesIsOnePolylineInsideThePlotArea) {
  const PlotOptions options{.title = "t", .x_label = "x", .y_label = "y"};
  const std::vector<PlotSeries> series{
      {.name = "a", .x = {0, 1, 2, 3}, .y = {5, 7, 6, 9}},
      {.name = "b <&>", .x = {0, 3}, .y = {-2, 1}, .dashed = true}};
  const std::string svg = line_chart_svg(options, series);
  const auto lines = polylines(svg);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].size(), 4u);
  EXPECT_EQ(lines[1].size(), 2u);
  const PlotArea area = plot_area(options);
  for (const auto& l : lines)
    for (const auto& p : l) {
      EXPECT_GE(p[0], area.left - 1e-9);
      EXPECT_LE(p[0], area.right + 1e-9);
      EXPECT_GE(p[1], area.top - 1e-9);
      EXPECT_LE(p[1], area.bottom + 1e-9);
    }
  // The highest value is drawn highest, the lowest lowest (SVG y grows downwards).
  EXPECT_LT(lines[0][3][1], lines[0][0][1]);
  EXPECT_GT(lines[1][0][1], lines[0][0][1]);
  EXPECT_NE(svg.find("data-label=\"b &lt;&amp;&gt;\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"plot\""), 1);
}

TEST(LineChart, AFixedRangeClampsAndPutsItsEndsOnTheFrame) {
  const PlotOptions options{.title = "t", .x_label = "x", .y_label = "y", .y_range = {{0, 10}}};
  const auto lines = polylines(line_chart_svg(
      options, {{.name = "a", .x = {0, 1, 2, 3}, .y = {0, 10, 20, -5}, .colour = "black"}}));
  const PlotArea area = plot_area(options);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0][0][1], area.bottom, 0.06);
  EXPECT_NEAR(lines[0][1][1], area.top, 0.06);
  EXPECT_NEAR(lines[0][2][1], area.top, 0.06);     // 20 clamped to 10
  EXPECT_NEAR(lines[0][3][1], area.bottom, 0.06);  // -5 clamped to 0
}

TEST(LineChart, EqualAspectDrawsAUnitEquallyLongOnBothAxes) {
  const PlotOptions options{.title = "t", .x_label = "x", .y_label = "y", .equal_aspect = true};
  const auto lines =
      polylines(line_chart_svg(options, {{.name = "a", .x = {0, 100, 100}, .y = {0, 0, 4}}}));
  ASSERT_EQ(lines.size(), 1u);
  const double dx = lines[0][1][0] - lines[0][0][0];  // 100 m
  const double dy = lines[0][1][1] - lines[0][2][1];  // 4 m
  EXPECT_NEAR(dy / dx, 0.04, 1e-3);
}

TEST(LineChart, ChartsSideBySideAreOneGroupEach) {
  const PlotOptions left{.title = "left", .x_label = "x", .y_label = "y", .width = 500};
  const PlotOptions right{.title = "right", .x_label = "x", .y_label = "y", .width = 400};
  const std::string svg = line_charts_svg(
      {{left, {{.name = "a", .x = {0, 1}, .y = {0, 1}}, {.name = "b", .x = {0, 1}, .y = {1, 0}}}},
       {right, {{.name = "c", .x = {0, 1}, .y = {2, 2}, .mark_end = true}}}});
  EXPECT_EQ(count(svg, "class=\"plot\""), 2);
  EXPECT_EQ(count(svg, "class=\"series\""), 3);
  EXPECT_NE(svg.find("width=\"900.0\""), std::string::npos);
  EXPECT_NE(svg.find("translate(500.0,0)"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 1);
}

TEST(LineChart, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 10), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = nice_ticks(0.013, 0.087);
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t.front(), 0.02, 1e-12);
  EXPECT_NEAR(t[1] - t[0], 0.02, 1e-12);  // 0.074 / 6 rounds up to 0.02
}

TEST(SvgText, EscapesAndShortNumbers) {
  EXPECT_EQ(svg_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  EXPECT_EQ(tick_label(2.5), "2.5");
  EXPECT_EQ(tick_label(-1e-15), "0");
  EXPECT_EQ(tick_label(10), "10");
  EXPECT_EQ(svg_number(1.25), "1.2");
}

}  // namespace
}  // namespace gpgstack::plots
