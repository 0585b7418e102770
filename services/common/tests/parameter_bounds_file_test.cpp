#include "gpgstack/service/parameter_bounds_file.hpp"

#include "gpgstack/config/config_error.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace gpgstack::service {
namespace {

const std::string kConfigDir = GPGSTACK_CONFIG_DIR;

TEST(ParameterBoundsFile, WithoutAConfigFileTheBuiltInDefaultsWhereverTheServiceRuns) {
  const sharing::ParameterBounds b =
      parameter_bounds_for(std::nullopt, "", "../sharing/parameter_bounds.yaml");
  EXPECT_EQ(b.cost_weight.max, sharing::ParameterBounds{}.cost_weight.max);
}

TEST(ParameterBoundsFile, TheConfigsFileIsRelativeToTheConfigAndTheCommandLineWins) {
  const std::string config = kConfigDir + "/services/planner.yaml";
  EXPECT_EQ(
      parameter_bounds_for(std::nullopt, config, "../sharing/parameter_bounds.yaml").width.min,
      sharing::ParameterBounds{}.width.min);
  const std::string mine = ::testing::TempDir() + "gpgstack_bounds_file.yaml";
  std::ofstream(mine) << "width: [1.0, 2.0]\n";
  EXPECT_EQ(parameter_bounds_for(mine, config, "../sharing/parameter_bounds.yaml").width.min, 1.0);
  EXPECT_THROW(parameter_bounds_for(std::nullopt, config, "no-such-file.yaml"),
               config::ConfigError);
}

}  // namespace
}  // namespace gpgstack::service
