#include "gpgstack/solver/box.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace gpgstack::solver {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Box, ProjectsComponentWiseWithInfiniteBounds) {
  const Box box{Eigen::Vector3d(-1, -inf, 0), Eigen::Vector3d(1, 2, inf)};
  Vec out(3);
  project(box, Eigen::Vector3d(-5, 7, -3), out);
  EXPECT_EQ(out, Eigen::Vector3d(-1, 2, 0));
  project(box, Eigen::Vector3d(0.5, -1e300, 1e300), out);
  EXPECT_EQ(out, Eigen::Vector3d(0.5, -1e300, 1e300));
  projection_difference(box, Eigen::Vector3d(-5, 7, 4), out);
  EXPECT_EQ(out, Eigen::Vector3d(-4, 5, 0));
}

TEST(Box, CheckNamesTheOffendingComponent) {
  EXPECT_EQ(Box::uniform(3, -1, 1).check("C"), "");
  EXPECT_EQ(Box::unbounded(2).check("C"), "");
  Box box = Box::uniform(3, -1, 1);
  box.lower[2] = 2;
  EXPECT_EQ(box.check("C"), "C[2]: lower bound 2 exceeds upper bound 1");
  box = Box::uniform(2, -1, 1);
  box.upper[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(box.check("D"), "D[1]: bound is NaN");
  box = Box::uniform(2, inf, inf);
  EXPECT_NE(box.check("D").find("D[0]: empty interval"), std::string::npos);
  EXPECT_NE((Box{Vec(2), Vec(3)}).check("C").find("lower bound has 2 components"),
            std::string::npos);
}

}  // namespace
}  // namespace gpgstack::solver
