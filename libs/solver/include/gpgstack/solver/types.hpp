#pragma once
// Vector aliases shared by the solver library. Eigen::Ref lets callers pass any
// contiguous vector (a VectorXd, a segment, a mapped buffer) without a copy.
#include <Eigen/Core>

#include <chrono>

namespace gpgstack::solver {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using crvec = Eigen::Ref<const Eigen::VectorXd>;
using rvec = Eigen::Ref<Eigen::VectorXd>;
using Index = Eigen::Index;

/// Wall-clock durations in seconds, as doubles; any std::chrono duration converts to it.
using Seconds = std::chrono::duration<double>;

}  // namespace gpgstack::solver
