#include "gpgstack/messages/validation.hpp"
#include "gpgstack/messages/limits.hpp"
#include "gpgstack/messages/sample_messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace gpgstack::messages;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

::testing::AssertionResult Rejected(const std::string& reason, const std::string& must_name) {
  if (reason.empty()) return ::testing::AssertionFailure() << "accepted";
  if (reason.find(must_name) == std::string::npos)
    return ::testing::AssertionFailure()
           << "reason '" << reason << "' does not name '" << must_name << "'";
  return ::testing::AssertionSuccess();
}
}  // namespace

TEST(Validation, SamplesAreValid) {
  EXPECT_EQ(validate(samples::world_state()), "");
  EXPECT_EQ(validate(samples::plan()), "");
  EXPECT_EQ(validate(samples::parameter_estimates()), "");
  EXPECT_EQ(validate(samples::vehicle_parameters()), "");
  EXPECT_EQ(validate(samples::telemetry()), "");
}

TEST(Validation, WorldState) {
  auto m = samples::world_state();
  m.vehicles[2].px = kNaN;
  EXPECT_TRUE(Rejected(validate(m), "vehicles[2].px"));
  m = samples::world_state();
  m.vehicles[1].speed = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(Rejected(validate(m), "vehicles[1].speed"));
  m = samples::world_state();
  m.vehicles[3].id = m.vehicles[0].id;
  EXPECT_TRUE(Rejected(validate(m), "appears twice"));
  m = samples::world_state();
  m.vehicles[0].width = 0.0;
  EXPECT_TRUE(Rejected(validate(m), "vehicles[0].width"));
  m = samples::world_state();
  m.stamp_ns = -5;
  EXPECT_TRUE(Rejected(validate(m), "stamp_ns"));
  // Found by tests/fuzz's fuzz_messages (corpus/messages/regression-unnamed-role):
  // a cast integer passed as a role.
  m = samples::world_state();
  m.vehicles[2].role = static_cast<VehicleRole>(122);
  EXPECT_TRUE(Rejected(validate(m), "vehicles[2].role = 122 is not a VehicleRole"));
  m.vehicles.assign(300, m.vehicles[0]);
  EXPECT_FALSE(validate(m).empty());
}

TEST(Validation, PlanSizesMustMatchTheHorizon) {
  auto m = samples::plan(1, 15);
  m.inputs.pop_back();
  EXPECT_TRUE(Rejected(validate(m), "inputs has 29 entries"));
  m = samples::plan(1, 15);
  m.predictions[1].states.push_back(0.0);
  EXPECT_TRUE(Rejected(validate(m), "predictions[1].states"));
  m = samples::plan(1, 15);
  m.horizon = 0;
  EXPECT_TRUE(Rejected(validate(m), "horizon"));
  m = samples::plan(1, 15);
  m.step_time = -0.2;
  EXPECT_TRUE(Rejected(validate(m), "step_time"));
  m = samples::plan(1, 15);
  m.inputs[7] = kNaN;
  EXPECT_TRUE(Rejected(validate(m), "inputs[7]"));
  m = samples::plan(1, 15);
  m.solver.stationarity = std::numeric_limits<double>::infinity();  // a failed solve: allowed
  EXPECT_EQ(validate(m), "");
  m.solver.constraint_violation = kNaN;
  EXPECT_TRUE(Rejected(validate(m), "constraint_violation"));
}

TEST(Validation, PlanStatusAndFallbackAge) {
  auto m = samples::plan(1, 15);
  m.status = static_cast<PlanStatus>(9);  // a cast integer from a hostile peer
  EXPECT_TRUE(Rejected(validate(m), "status = 9 is not a PlanStatus"));
  m = samples::plan(1, 15);
  m.status = PlanStatus::Solved;
  m.fallback_age = 3;
  EXPECT_TRUE(Rejected(validate(m), "fallback_age = 3 in a solved plan"));
  m.fallback_age = 0;
  EXPECT_EQ(validate(m), "");
  m.status = PlanStatus::SafeStop;
  m.fallback_age = 12;
  EXPECT_EQ(validate(m), "");
}

TEST(Validation, ParameterEstimates) {
  auto m = samples::parameter_estimates();
  m.estimates[0].learned.push_back(9);
  EXPECT_TRUE(Rejected(validate(m), "estimates[0].learned[2] = 9"));
  m = samples::parameter_estimates();
  m.estimates[1].parameters[0] = kNaN;
  EXPECT_TRUE(Rejected(validate(m), "estimates[1].parameters[0]"));
}

TEST(Validation, VehicleParameters) {
  auto m = samples::vehicle_parameters();
  m.input_bounds.accel_min = 10.0;
  EXPECT_TRUE(Rejected(validate(m), "accel_min"));
  m = samples::vehicle_parameters();
  m.valid_until_ns = m.stamp_ns - 1;
  EXPECT_TRUE(Rejected(validate(m), "valid_until_ns"));
  m = samples::vehicle_parameters();
  m.cost_weights[2] = -1.0;
  EXPECT_TRUE(Rejected(validate(m), "cost_weights[2]"));
  m = samples::vehicle_parameters();
  m.collision_epsilon = 0.0;
  EXPECT_TRUE(Rejected(validate(m), "collision_epsilon"));
}

TEST(Validation, TelemetryNamesFitTheirBounds) {
  auto m = samples::telemetry();
  m.service = std::string(33, 's');
  EXPECT_TRUE(Rejected(validate(m), "service"));
  m = samples::telemetry();
  m.figures[0].name += std::string(48, 'x');
  EXPECT_TRUE(Rejected(validate(m), "figures[0].name"));
  m = samples::telemetry();
  m.figures[1].value = kNaN;
  EXPECT_TRUE(Rejected(validate(m), "figures[1].value"));
  // Names are UTF-8 text (a record file could not be read back past one that is
  // not: found with tests/fuzz's record reader, whose inputs made Protobuf log it).
  m = samples::telemetry();
  m.service = "plan\xffner";
  EXPECT_TRUE(Rejected(validate(m), "service is not UTF-8 text (byte 4 of 8)"));
  for (const char* bad :
       {"\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "x\xe2\x82"}) {
    m = samples::telemetry();
    m.figures[2].name = bad;  // overlong, overlong, a surrogate, past U+10FFFF, cut
    EXPECT_TRUE(Rejected(validate(m), "figures[2].name is not UTF-8 text")) << bad;
  }
  m = samples::telemetry();
  m.service = "planner-\xc3\xa9t\xc3\xa9";  // "été": text
  m.figures[0].name = "\xf0\x9f\x9a\x97_count";
  EXPECT_EQ(validate(m), "");
}

TEST(Validation, IdsMustNotBeNegative) {
  auto w = samples::world_state();
  w.vehicles[2].id = -1;
  EXPECT_TRUE(Rejected(validate(w), "vehicles[2].id = -1 is negative"));
  auto p = samples::plan();
  p.vehicle_id = -3;
  EXPECT_TRUE(Rejected(validate(p), "vehicle_id = -3 is negative"));
  p = samples::plan();
  p.predictions[1].vehicle_id = -2;
  EXPECT_TRUE(Rejected(validate(p), "predictions[1].vehicle_id = -2 is negative"));
  auto e = samples::parameter_estimates();
  e.estimator_id = -4;
  EXPECT_TRUE(Rejected(validate(e), "estimator_id = -4 is negative"));
  e = samples::parameter_estimates();
  e.estimates[1].vehicle_id = -5;
  EXPECT_TRUE(Rejected(validate(e), "estimates[1].vehicle_id = -5 is negative"));
  auto v = samples::vehicle_parameters();
  v.vehicle_id = -6;
  EXPECT_TRUE(Rejected(validate(v), "vehicle_id = -6 is negative"));
  // 0 is an id like any other.
  w = samples::world_state();
  w.vehicles[0].id = 0;
  EXPECT_EQ(validate(w), "");
}

// Every bound of limits.hpp (the IDL's) is enforced, and a message exactly at
// the bound is valid.
TEST(Validation, SizesAtMostTheDomainBounds) {
  namespace l = limits;
  auto w = samples::world_state();
  w.vehicles.resize(l::kMaxVehicles);
  for (std::size_t i = 0; i < w.vehicles.size(); ++i) {
    w.vehicles[i] = samples::world_state().vehicles[i % 4];
    w.vehicles[i].id = static_cast<int>(i);
  }
  EXPECT_EQ(validate(w), "");
  w.vehicles.push_back(w.vehicles[0]);
  w.vehicles.back().id = 1000;
  EXPECT_TRUE(Rejected(validate(w), "vehicles has 65 entries, more than the limit 64"));

  auto p = samples::plan(1, l::kMaxHorizon);
  while (p.predictions.size() < l::kMaxPlayers) {
    p.predictions.push_back(p.predictions[0]);
    p.predictions.back().vehicle_id = 200 + static_cast<int>(p.predictions.size());
  }
  EXPECT_EQ(validate(p), "");
  EXPECT_EQ(p.inputs.size(), l::kMaxPlanInputs);
  EXPECT_EQ(p.predictions[0].states.size(), l::kMaxPredictedStates);
  p.predictions.push_back(p.predictions[0]);
  p.predictions.back().vehicle_id = 999;
  EXPECT_TRUE(Rejected(validate(p), "predictions has 17 entries, more than the limit 16"));
  p = samples::plan(1, l::kMaxHorizon + 1);
  EXPECT_TRUE(Rejected(validate(p), "horizon = 101 is out of range: must be in [1, 100]"));

  auto e = samples::parameter_estimates();
  e.estimates[0].parameters.resize(l::kMaxParameters, 1.0);
  EXPECT_EQ(validate(e), "");
  e.estimates[0].parameters.push_back(1.0);
  EXPECT_TRUE(
      Rejected(validate(e), "estimates[0].parameters has 33 entries, more than the limit 32"));
  e = samples::parameter_estimates();
  while (e.estimates.size() <= l::kMaxPlayers) {
    e.estimates.push_back(e.estimates[1]);
    e.estimates.back().vehicle_id = 10 + static_cast<int>(e.estimates.size());
  }
  EXPECT_TRUE(Rejected(validate(e), "estimates has 17 entries, more than the limit 16"));

  auto v = samples::vehicle_parameters();
  v.cost_weights.resize(l::kMaxParameters + 1, 1.0);
  EXPECT_TRUE(Rejected(validate(v), "cost_weights has 33 entries, more than the limit 32"));

  auto t = samples::telemetry();
  t.service = std::string(l::kMaxServiceName, 's');
  t.figures.resize(l::kMaxFigures, t.figures[0]);
  EXPECT_EQ(validate(t), "");
  t.figures.push_back(t.figures[0]);
  EXPECT_TRUE(Rejected(validate(t), "figures has 65 entries, more than the limit 64"));
}
