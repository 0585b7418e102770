// Each car's plans, estimates and shared parameters have a topic of their own:
// the names the fleet's permissions (deploy/make-fleet-pki.sh) grant, and one
// rule for the three kinds, so that the shared parameters' topic
// (sharing::parameters_topic, in the numerical core) and the transport's agree.
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/sharing/parameters_topic.hpp"

#include <gtest/gtest.h>

namespace gpgstack {
namespace {

TEST(CarTopics, EachCarHasItsOwnPlanEstimatesAndParameterTopic) {
  EXPECT_EQ(transport::car_topic<messages::Plan>("red"), "gpgstack/plan/red");
  EXPECT_EQ(transport::car_topic<messages::ParameterEstimates>("yellow"),
            "gpgstack/parameter_estimates/yellow");
  EXPECT_NE(transport::car_topic<messages::Plan>("red"),
            transport::car_topic<messages::Plan>("yellow"));
}

TEST(CarTopics, TheSharedParametersTopicIsTheTransportsCarTopic) {
  for (const char* car : {"red", "yellow", "car_7"})
    EXPECT_EQ(sharing::parameters_topic(car),
              transport::car_topic<messages::VehicleParameters>(car));
}

}  // namespace
}  // namespace gpgstack
