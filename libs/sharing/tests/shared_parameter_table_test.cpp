// What a car shares about itself, and every check a received value must pass:
// each refusal is counted by its reason and leaves the last good value in use.
#include "gpgstack/sharing/shared_parameter_table.hpp"
#include "gpgstack/config/config_error.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/sharing/parameter_version.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace gpgstack;
using sharing::Rejection;

namespace {

constexpr std::int64_t kNow = 1'000'000'000'000;  // 1000 s, the receiver's clock
constexpr std::int64_t kSecond = 1'000'000'000;

const scenario::Scenario& two_cars() {
  static const scenario::Scenario s = scenario::load_scenario(
      std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging-two-autonomous.yaml");
  return s;
}
int id(const std::string& name) { return two_cars().game.vehicle_index(name); }

// What yellow shares: its own values, valid for 2 s from now.
messages::VehicleParameters yellow(std::uint64_t version = 1) {
  const auto& def = two_cars().game;
  messages::VehicleParameters m =
      sharing::own_parameters(def, id("yellow"), def.parameter_values());
  m.stamp_ns = kNow;
  m.valid_until_ns = kNow + 2 * kSecond;
  m.version = version;
  return m;
}

sharing::SharedParameterTable red_table() {
  return sharing::SharedParameterTable(two_cars().game, id("red"), sharing::ParameterBounds{});
}

}  // namespace

TEST(OwnParameters, DescribeTheCarAsItsGameHasIt) {
  const auto& def = two_cars().game;
  const messages::VehicleParameters m = yellow();
  EXPECT_EQ(m.vehicle_id, id("yellow"));
  ASSERT_EQ(m.cost_weights.size(), 4u);  // headway, lane, acceleration, steering
  EXPECT_EQ(m.cost_weights[0], def.parameters[def.parameter_index(id("yellow"), "headway")].value);
  EXPECT_EQ(m.length, 4.0);
  EXPECT_EQ(m.width, 2.0);
  EXPECT_EQ(m.input_bounds.steer_max, 0.5);
  EXPECT_EQ(m.collision_epsilon, def.collision.margin);  // the exact model's margin
  EXPECT_EQ(sharing::game_mismatch(def, m), "");
  EXPECT_EQ(messages::validate(m), "");

  // The weights land in yellow's entries of θ and nowhere else.
  messages::VehicleParameters changed = m;
  changed.cost_weights[0] = 7.5;
  std::vector<double> theta = def.parameter_values();
  EXPECT_TRUE(sharing::write_cost_weights(def, changed, theta));
  EXPECT_EQ(theta[def.parameter_index(id("yellow"), "headway")], 7.5);
  std::vector<double> expected = def.parameter_values();
  expected[def.parameter_index(id("yellow"), "headway")] = 7.5;
  EXPECT_EQ(theta, expected);
  EXPECT_FALSE(sharing::write_cost_weights(def, changed, theta));
}

TEST(OwnParameters, AnotherStructureIsNotTheGame) {
  const auto& def = two_cars().game;
  messages::VehicleParameters m = yellow();
  m.length = 4.5;
  EXPECT_NE(sharing::game_mismatch(def, m).find("length = 4.5 differs from the game's 4"),
            std::string::npos);
  m = yellow();
  m.cost_weights.pop_back();
  EXPECT_NE(sharing::game_mismatch(def, m).find("3 cost weights, 'yellow' has 4"),
            std::string::npos);
  m = yellow();
  m.vehicle_id = id("green");  // a human driver
  EXPECT_NE(sharing::game_mismatch(def, m).find("is not an autonomous car"), std::string::npos);
}

TEST(SharedParameterTable, AcceptsAValidValueAndAppliesItsWeights) {
  sharing::SharedParameterTable table = red_table();
  EXPECT_EQ(table.others(), std::vector<int>{id("yellow")});
  EXPECT_FALSE(table.valid(id("yellow"), kNow));
  messages::VehicleParameters m = yellow();
  m.cost_weights[0] = 3.0;
  const auto& v = table.offer(m, id("yellow"), kNow);
  EXPECT_TRUE(v.accepted) << v.detail;
  EXPECT_TRUE(v.new_version);
  EXPECT_TRUE(table.valid(id("yellow"), kNow + kSecond));
  std::vector<double> theta = two_cars().game.parameter_values();
  EXPECT_TRUE(table.apply(theta, kNow));
  EXPECT_EQ(theta[two_cars().game.parameter_index(id("yellow"), "headway")], 3.0);
  EXPECT_EQ(table.counters().accepted, 1u);
}

TEST(SharedParameterTable, RefusesEveryBadValueByReasonAndKeepsTheLastGood) {
  sharing::SharedParameterTable table = red_table();
  ASSERT_TRUE(table.offer(yellow(5), id("yellow"), kNow).accepted);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* what;
    Rejection reason;
    const char* detail;
    messages::VehicleParameters m;
    int sender;
  };
  std::vector<Case> cases;
  auto add = [&](const char* what, Rejection r, const char* detail, auto edit, int sender = -1) {
    messages::VehicleParameters m = yellow(6);
    edit(m);
    cases.push_back({what, r, detail, m, sender < 0 ? id("yellow") : sender});
  };
  add("another car's id on yellow's topic", Rejection::WrongSender, "but came on the topic",
      [&](auto& m) { m.vehicle_id = id("red"); });
  add(
      "red's own id on red's topic", Rejection::WrongSender, "this car's own id",
      [&](auto& m) { m.vehicle_id = id("red"); }, id("red"));
  add(
      "a human's id", Rejection::NotTheGame, "is not an autonomous car",
      [&](auto& m) { m.vehicle_id = id("green"); }, id("green"));
  add(
      "an unknown id", Rejection::NotTheGame, "is not in the game",
      [&](auto& m) { m.vehicle_id = 40; }, 40);
  add("a wider car", Rejection::NotTheGame, "width = 2.5 differs", [](auto& m) { m.width = 2.5; });
  add("a NaN weight", Rejection::Malformed, "cost_weights[1]",
      [&](auto& m) { m.cost_weights[1] = nan; });
  add("an infinite bound", Rejection::Malformed, "accel_max",
      [](auto& m) { m.input_bounds.accel_max = std::numeric_limits<double>::infinity(); });
  add("a huge weight", Rejection::OutOfBounds, "cost_weights[0] = 1e+06 is outside [0, 1000]",
      [](auto& m) { m.cost_weights[0] = 1e6; });
  add("a year of validity", Rejection::OutOfBounds, "is longer than 60000 ms",
      [](auto& m) { m.valid_until_ns = m.stamp_ns + 365 * 24 * 3600 * kSecond; });
  add("a stamp a minute ahead", Rejection::FutureStamp, "s in the future", [](auto& m) {
    m.stamp_ns = kNow + 60 * kSecond;
    m.valid_until_ns = m.stamp_ns + kSecond;
  });
  add("expired on arrival", Rejection::Expired, "expired 1 s ago", [](auto& m) {
    m.stamp_ns = kNow - 3 * kSecond;
    m.valid_until_ns = kNow - kSecond;
  });
  add("an older version", Rejection::OldVersion, "version 4 is older than the accepted 5",
      [](auto& m) { m.version = 4; });
  add("version 5 with other weights", Rejection::ConflictingVersion, "version 5 again",
      [](auto& m) {
        m.version = 5;
        m.cost_weights[0] = 9.0;
      });
  for (const Case& c : cases) {
    const sharing::SharedParameterTable::Verdict v = table.offer(c.m, c.sender, kNow);
    EXPECT_FALSE(v.accepted) << c.what;
    EXPECT_EQ(v.reason, c.reason) << c.what << ": " << v.detail;
    EXPECT_NE(v.detail.find(c.detail), std::string::npos) << c.what << ": " << v.detail;
  }
  const sharing::SharingCounters& n = table.counters();
  EXPECT_EQ(n.rejected_total(), cases.size());
  EXPECT_EQ(n.rejected_for(Rejection::WrongSender), 2u);
  EXPECT_EQ(n.rejected_for(Rejection::NotTheGame), 3u);
  EXPECT_EQ(n.rejected_for(Rejection::Malformed), 2u);
  EXPECT_EQ(n.rejected_for(Rejection::OutOfBounds), 2u);
  table.reject_malformed();
  EXPECT_EQ(table.counters().rejected_for(Rejection::Malformed), 3u);
  // The last good value is still the one in use.
  ASSERT_NE(table.value(id("yellow")), nullptr);
  EXPECT_EQ(*table.value(id("yellow")), yellow(5));
  EXPECT_TRUE(table.valid(id("yellow"), kNow));
}

TEST(SharedParameterTable, ARefreshExtendsTheValidityAndExpiryIsReportedOnce) {
  sharing::SharedParameterTable table = red_table();
  ASSERT_TRUE(table.offer(yellow(1), id("yellow"), kNow).accepted);
  EXPECT_TRUE(table.newly_expired(kNow).empty());
  messages::VehicleParameters refresh = yellow(1);
  refresh.stamp_ns = kNow + kSecond;
  refresh.valid_until_ns = kNow + 3 * kSecond;
  const auto& v = table.offer(refresh, id("yellow"), kNow + kSecond);
  EXPECT_TRUE(v.accepted);
  EXPECT_FALSE(v.new_version);
  EXPECT_EQ(table.counters().refreshed, 1u);
  EXPECT_TRUE(table.valid(id("yellow"), kNow + 2 * kSecond + 1));
  EXPECT_TRUE(table.newly_expired(kNow + 2 * kSecond).empty());
  EXPECT_EQ(table.newly_expired(kNow + 3 * kSecond), std::vector<int>{id("yellow")});
  EXPECT_TRUE(table.newly_expired(kNow + 4 * kSecond).empty());
  EXPECT_EQ(table.counters().expirations, 1u);
  // Expired values are not applied.
  std::vector<double> theta(two_cars().game.parameters.size(), -1.0);
  EXPECT_FALSE(table.apply(theta, kNow + 3 * kSecond));
  EXPECT_EQ(theta, std::vector<double>(theta.size(), -1.0));
}

TEST(SharedParameterTable, TheOwnValuesPassTheSameChecksOnTheOwnTopic) {
  // Yellow's table reading yellow's own topic (its learner does).
  sharing::SharedParameterTable t(two_cars().game, id("yellow"), {});
  EXPECT_EQ(t.own_value(), nullptr);
  EXPECT_TRUE(t.offer_own(yellow(1), kNow).accepted);
  ASSERT_NE(t.own_value(), nullptr);
  messages::VehicleParameters huge = yellow(7);
  huge.cost_weights[0] = 1e9;
  EXPECT_EQ(t.offer_own(huge, kNow).reason, Rejection::OutOfBounds);
  messages::VehicleParameters other = yellow(7);
  other.vehicle_id = id("red");
  EXPECT_EQ(t.offer_own(other, kNow).reason, Rejection::WrongSender);
  messages::VehicleParameters ahead = yellow(7);
  ahead.stamp_ns += 3600 * kSecond;
  ahead.valid_until_ns += 3600 * kSecond;
  EXPECT_EQ(t.offer_own(ahead, kNow).reason, Rejection::FutureStamp);
  messages::VehicleParameters expired = yellow(7);
  expired.stamp_ns -= 500 * kSecond;
  expired.valid_until_ns = expired.stamp_ns + kSecond;
  EXPECT_EQ(t.offer_own(expired, kNow).reason, Rejection::Expired);
  EXPECT_EQ(t.own_value()->version, 1u) << "a refused value never replaces the last good one";
  EXPECT_EQ(t.counters().rejected_total(), 4u);
  EXPECT_TRUE(t.offer_own(yellow(2), kNow).accepted);
  EXPECT_EQ(t.own_value()->version, 2u);
}

TEST(SharedParameterTable, RefusesAVehicleThatIsNoAutonomousCar) {
  EXPECT_THROW(sharing::SharedParameterTable(two_cars().game, id("green"), {}),
               std::invalid_argument);
  sharing::ParameterBounds bad;
  bad.length = {5.0, 1.0};
  EXPECT_THROW(sharing::SharedParameterTable(two_cars().game, id("red"), bad),
               std::invalid_argument);
}

TEST(ParameterBounds, TheShippedFileIsTheDefaultsAndBadFilesAreNamed) {
  const sharing::ParameterBounds b = sharing::load_parameter_bounds(
      std::string(GPGSTACK_CONFIG_DIR) + "/sharing/parameter_bounds.yaml");
  const sharing::ParameterBounds d;
  EXPECT_EQ(b.cost_weight.max, d.cost_weight.max);
  EXPECT_EQ(b.width.min, d.width.min);
  EXPECT_EQ(b.max_validity, d.max_validity);
  auto error = [](const std::string& text) {
    const std::string path = ::testing::TempDir() + "gpgstack_bounds.yaml";
    std::ofstream(path) << text;
    try {
      sharing::load_parameter_bounds(path);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("length: [5, 1]\n").find(":1: length: the lower bound exceeds the upper one"),
            std::string::npos);
  EXPECT_NE(error("lenght: [1, 5]\n").find("lenght: unknown key"), std::string::npos);
  EXPECT_NE(error("width: [1]\n").find("width"), std::string::npos);
}

TEST(ParameterBounds, AnEstimateOutsideTheCostWeightRangeIsNamed) {
  const sharing::ParameterBounds b;
  messages::ParameterEstimates m;
  m.estimates.push_back({.vehicle_id = 1, .parameters = {0.5, 2.0}, .learned = {0, 1}});
  EXPECT_EQ(b.violation(m), "");
  m.estimates.push_back({.vehicle_id = 2, .parameters = {0.5, 1e9}, .learned = {1}});
  EXPECT_EQ(b.violation(m), "estimates[1] (vehicle 2): parameters[1] = 1e+09 is outside [0, 1000]");
  m.estimates[1].parameters[1] = -0.1;
  EXPECT_NE(b.violation(m).find("parameters[1] = -0.1 is outside"), std::string::npos);
}

TEST(ScenarioLearning, AnUnsharedCarsListIsLearnedByTheOtherCarOnly) {
  const scenario::Scenario& s = two_cars();
  const auto& def = s.game;
  const int headway = def.parameter_index(id("yellow"), "headway");
  const int lane = def.parameter_index(id("red"), "lane");
  EXPECT_EQ(s.learned_when_unshared, (std::vector<int>{lane, headway}));
  const std::vector<int> humans = s.learning->problem.learned;
  EXPECT_EQ(s.learned_for(id("red"), {}), humans);
  std::vector<int> with_yellow = humans;
  with_yellow.push_back(headway);
  std::sort(with_yellow.begin(), with_yellow.end());
  EXPECT_EQ(s.learned_for(id("red"), {id("yellow")}), with_yellow);
  // Red never learns its own parameters, even when it is listed as unshared.
  EXPECT_EQ(s.learned_for(id("red"), {id("red")}), humans);
}

TEST(ParameterVersion, CarriesTheSendersStartTimeAboveItsChanges) {
  const std::int64_t start = 1'798'157'643'123'456'789;  // ns
  const std::uint64_t v = sharing::first_version(start);
  EXPECT_EQ(sharing::version_changes(v), 1u);
  EXPECT_EQ(sharing::version_start_ns(v), 1'798'157'643'123'000'000);  // to the ms
  EXPECT_EQ(sharing::version_changes(v + 4), 5u);
  EXPECT_EQ(sharing::version_text(v + 1), "2 (run of 1798157643.123 s)");
  EXPECT_EQ(sharing::version_text(7), "7");  // no start time: the bare number
  // A restart a millisecond later: every version of the new run is newer.
  EXPECT_GT(sharing::first_version(start + 1'000'000), v + 1'000'000);
}

TEST(SharedParameterTable, AVersionFromAFutureRunIsRefusedAndLocksNobodyOut) {
  // Without security one forged value with version 2^64-1 made every later real
  // value "old_version" for the rest of the run.
  sharing::SharedParameterTable table = red_table();
  const sharing::SharedParameterTable::Verdict& forged =
      table.offer(yellow(std::numeric_limits<std::uint64_t>::max()), id("yellow"), kNow);
  EXPECT_FALSE(forged.accepted);
  EXPECT_EQ(forged.reason, Rejection::ImplausibleVersion);
  EXPECT_NE(forged.detail.find("in the future"), std::string::npos) << forged.detail;
  // An hour ahead: refused; within the stamp tolerance (5 s): a real clock's skew.
  EXPECT_EQ(
      table.offer(yellow(sharing::first_version(kNow + 3600 * kSecond)), id("yellow"), kNow).reason,
      Rejection::ImplausibleVersion);
  EXPECT_TRUE(
      table.offer(yellow(sharing::first_version(kNow + 2 * kSecond)), id("yellow"), kNow).accepted);
  EXPECT_EQ(table.counters().rejected_for(Rejection::ImplausibleVersion), 2u);
}

TEST(SharedParameterTable, ACarRestartedAfterAChangeIsAcceptedAgain) {
  // Yellow changed a parameter (its second version), was killed and restarted, and
  // sends its first version again: from a later start, so it is newer.
  sharing::SharedParameterTable table = red_table();
  const std::uint64_t first_run = sharing::first_version(kNow - 60 * kSecond);
  ASSERT_TRUE(table.offer(yellow(first_run + 1), id("yellow"), kNow).accepted);
  const std::uint64_t second_run = sharing::first_version(kNow - 2 * kSecond);
  const sharing::SharedParameterTable::Verdict& v =
      table.offer(yellow(second_run), id("yellow"), kNow);
  EXPECT_TRUE(v.accepted) << v.detail;
  EXPECT_TRUE(v.new_version);
  EXPECT_EQ(table.counters().rejected_for(Rejection::OldVersion), 0u);
  // The old run's values, late: old.
  EXPECT_EQ(table.offer(yellow(first_run + 1), id("yellow"), kNow).reason, Rejection::OldVersion);
}
