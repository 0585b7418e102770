// θ of a car's game per player: own config, shared, learned, scenario default,
// and the hand-over when a shared value expires.
#include "gpgstack/sharing/parameter_composer.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/own_parameters.hpp"

#include <gtest/gtest.h>

using namespace gpgstack;
using messages::ParameterSource;

namespace {

const scenario::Scenario& two_cars() {
  static const scenario::Scenario s = scenario::load_scenario(
      std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging-two-autonomous.yaml");
  return s;
}
int id(const std::string& name) { return two_cars().game.vehicle_index(name); }
int index(const std::string& vehicle, const std::string& parameter) {
  return two_cars().game.parameter_index(id(vehicle), parameter);
}

messages::ParameterEstimates estimate(const std::string& vehicle, double first,
                                      std::int64_t stamp) {
  messages::ParameterEstimates e;
  e.stamp_ns = stamp;
  messages::ParameterEstimate one;
  one.vehicle_id = id(vehicle);
  for (const game::Parameter& p : two_cars().game.parameters)
    if (p.vehicle == id(vehicle)) one.parameters.push_back(p.value);
  one.parameters[0] = first;
  e.estimates.push_back(one);
  return e;
}

}  // namespace

TEST(ParameterComposer, TakesEachPlayersBestValuesAndSaysWhereTheyCameFrom) {
  const auto& def = two_cars().game;
  const std::vector<double> base = def.parameter_values();
  sharing::ParameterComposer c(def, id("red"), base, 100);
  EXPECT_EQ(c.source(id("red")), ParameterSource::OwnConfig);
  EXPECT_EQ(c.source(id("yellow")), ParameterSource::ScenarioDefault);
  EXPECT_EQ(c.source(id("green")), ParameterSource::ScenarioDefault);
  EXPECT_EQ(c.theta(), base);

  // Yellow shares a headway of 0.5; green is estimated; an estimate of yellow
  // while it shares is not used.
  messages::VehicleParameters y = sharing::own_parameters(def, id("yellow"), base);
  y.cost_weights[0] = 0.5;
  y.stamp_ns = 2'000'000'000;
  y.valid_until_ns = 4'000'000'000;
  std::vector<messages::VehicleParameters> valid{y};
  c.set_shared(valid, 1);
  c.apply_estimates(estimate("green", 3.0, 2'500'000'000));
  c.apply_estimates(estimate("yellow", 9.0, 2'600'000'000));
  EXPECT_EQ(c.source(id("yellow")), ParameterSource::Shared);
  EXPECT_EQ(c.theta()[static_cast<std::size_t>(index("yellow", "headway"))], 0.5);
  EXPECT_EQ(c.source(id("green")), ParameterSource::Learned);
  EXPECT_EQ(c.theta()[static_cast<std::size_t>(index("green", "headway"))], 3.0);
  EXPECT_DOUBLE_EQ(c.age_s(id("yellow"), 3'000'000'000), 1.0);
  EXPECT_DOUBLE_EQ(c.age_s(id("green"), 3'000'000'000), 0.5);
  EXPECT_EQ(c.theta()[static_cast<std::size_t>(index("red", "lane"))],
            base[static_cast<std::size_t>(index("red", "lane"))]);

  // Yellow's value expires: yellow is learned from its last shared value on.
  c.set_shared(valid, 0);
  EXPECT_FALSE(c.shared(id("yellow")));
  EXPECT_EQ(c.source(id("yellow")), ParameterSource::Learned);
  EXPECT_EQ(c.theta()[static_cast<std::size_t>(index("yellow", "headway"))], 0.5);
  c.apply_estimates(estimate("yellow", 0.8, 5'000'000'000));
  EXPECT_EQ(c.theta()[static_cast<std::size_t>(index("yellow", "headway"))], 0.8);
  EXPECT_EQ(c.made_ns(id("yellow")), 5'000'000'000);
  // And shared again once it comes back.
  c.set_shared(valid, 1);
  EXPECT_EQ(c.theta()[static_cast<std::size_t>(index("yellow", "headway"))], 0.5);
  EXPECT_EQ(c.source(id("yellow")), ParameterSource::Shared);
}

TEST(ParameterComposer, RefusesAnEstimateOfTheCarItselfAndChangesNothing) {
  const auto& def = two_cars().game;
  sharing::ParameterComposer c(def, id("red"), def.parameter_values(), 0);
  messages::ParameterEstimates e = estimate("green", 3.0, 1);
  e.estimates.push_back(estimate("red", 7.0, 1).estimates[0]);
  try {
    c.apply_estimates(e);
    ADD_FAILURE() << "accepted an estimate of the car itself";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("this car's own parameters"), std::string::npos);
  }
  EXPECT_EQ(c.theta(), def.parameter_values());
  EXPECT_EQ(c.source(id("green")), ParameterSource::ScenarioDefault);
  EXPECT_THROW(sharing::ParameterComposer(def, id("green"), def.parameter_values(), 0),
               std::invalid_argument);
}
