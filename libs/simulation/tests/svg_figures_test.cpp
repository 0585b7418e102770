#include "gpgstack/simulation/svg_figures.hpp"

#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace gpgstack::simulation {
namespace {

int count(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

// Points of the first polyline whose opening tag matches `tag`.
std::vector<std::pair<double, double>> points_of(const std::string& svg, const std::string& tag) {
  const std::regex re(tag + "[^>]*points=\"([^\"]*)\"");
  std::smatch m;
  std::vector<std::pair<double, double>> out;
  if (!std::regex_search(svg, m, re)) return out;
  std::istringstream in(m[1].str());
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

TEST(SvgFigures, SceneShowsEveryVehicleAndEveryPredictedTrajectory) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  options.record_plans = true;
  scenario::Scenario short_run = s;
  short_run.steps = 2;
  const RunResult r = run_closed_loop(short_run, {"courteous", "courteous", false}, options, {});
  const std::string svg = scene_grid_svg(
      s.game, {{"step 1", &r.steps[0], 0, "green"}, {"step 2", &r.steps[1], 0, "green"}}, 2, -5, 70,
      "test");
  EXPECT_EQ(count(svg, "class=\"panel\""), 2);
  EXPECT_EQ(count(svg, "class=\"vehicle\""), 2 * 4);
  EXPECT_EQ(count(svg, "class=\"trajectory\""), 2 * 4);
  // Red's predicted path has N + 1 points, starts at red's position and, in this
  // run (courteous human and belief), ends lower: red plans to merge right.
  const auto red = points_of(svg, "class=\"trajectory\" data-vehicle=\"red\"");
  ASSERT_EQ(red.size(), 16u);
  EXPECT_GT(red.back().second, red.front().second + 5);  // SVG y grows downwards
  EXPECT_GT(red.back().first, red.front().first);
  // Yellow, in the lower lane, is drawn below red; white stands still (no motion).
  const auto white = points_of(svg, "class=\"trajectory\" data-vehicle=\"white\"");
  ASSERT_EQ(white.size(), 16u);
  EXPECT_DOUBLE_EQ(white.front().first, white.back().first);
  const auto yellow_body = points_of(svg, "class=\"vehicle\" data-vehicle=\"yellow\"");
  const auto red_body = points_of(svg, "class=\"vehicle\" data-vehicle=\"red\"");
  ASSERT_EQ(yellow_body.size(), 4u);
  EXPECT_GT(yellow_body[0].second, red_body[0].second);
}

TEST(SvgFigures, LinePlotHasOnePointPerStepAndLabelledAxes) {
  const std::string svg = line_plots_svg(
      {{"left", {{"a", {0, 5, 10}, "black", false}, {"b", {10, 10, 10}, "black", true}}},
       {"right", {{"c", {2, 2, 2}, "black", false}}}},
      "time step", "theta", 0, 10);
  EXPECT_EQ(count(svg, "class=\"plot\""), 2);
  EXPECT_EQ(count(svg, "class=\"series\""), 3);
  const auto a = points_of(svg, "class=\"series\" data-label=\"a\"");
  ASSERT_EQ(a.size(), 3u);
  // Rising values rise on the page (smaller SVG y), and the top value sits on the
  // top tick 10.
  EXPECT_GT(a[0].second, a[1].second);
  EXPECT_GT(a[1].second, a[2].second);
  const auto b = points_of(svg, "class=\"series\" data-label=\"b\"");
  EXPECT_DOUBLE_EQ(b[0].second, a[2].second);
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find(">theta</text>"), std::string::npos);
}

}  // namespace
}  // namespace gpgstack::simulation
