#include "gpgstack/solver/lbfgs.hpp"

#include "option_check.hpp"

#include <cmath>

namespace gpgstack::solver {

std::string Lbfgs::Options::check() const {
  using namespace detail;
  return first_error(
      require(memory >= 1, "lbfgs.memory", memory, ">= 1"),
      require(min_curvature >= 0, "lbfgs.min_curvature", min_curvature, ">= 0"),
      require(min_step_squared >= 0, "lbfgs.min_step_squared", min_step_squared, ">= 0"),
      require(cautious_epsilon >= 0, "lbfgs.cautious_epsilon", cautious_epsilon, ">= 0"));
}

void Lbfgs::configure(Index n, const Options& options) {
  options_ = options;
  if (s_.rows() != n || s_.cols() != options.memory) {
    s_.resize(n, options.memory);
    y_.resize(n, options.memory);
    rho_.resize(options.memory);
    alpha_.resize(options.memory);
    rho_masked_.resize(options.memory);
  }
  reset();
}

void Lbfgs::reset() {
  newest_ = -1;
  count_ = 0;
}

bool Lbfgs::update(crvec s, crvec y, double residual_norm) {
  const double ss = s.squaredNorm();
  const double ys = y.dot(s);
  // Curvature safeguard: without yᵀs > 0 the update would not be positive definite.
  if (!(ss > options_.min_step_squared) || !std::isfinite(ys) ||
      !(ys > options_.min_curvature * ss))
    return false;
  if (options_.cautious_epsilon > 0 &&
      ys / ss < options_.cautious_epsilon * std::pow(residual_norm, options_.cautious_alpha))
    return false;
  const int memory = static_cast<int>(s_.cols());
  newest_ = (newest_ + 1) % memory;
  s_.col(newest_) = s;
  y_.col(newest_) = y;
  rho_[newest_] = 1.0 / ys;
  if (count_ < memory) ++count_;
  return true;
}

bool Lbfgs::apply(crvec v, rvec q) {
  if (count_ == 0) return false;
  const int memory = static_cast<int>(s_.cols());
  q = v;
  // First loop: newest to oldest.
  for (int k = 0, i = newest_; k < count_; ++k, i = (i + memory - 1) % memory) {
    alpha_[i] = rho_[i] * s_.col(i).dot(q);
    q -= alpha_[i] * y_.col(i);
  }
  // H₀ = (sᵀy / yᵀy) of the newest pair: the scale of the most recent curvature.
  q *= 1.0 / (rho_[newest_] * y_.col(newest_).squaredNorm());
  // Second loop: oldest to newest.
  const int oldest = (newest_ + memory - count_ + 1) % memory;
  for (int k = 0, i = oldest; k < count_; ++k, i = (i + 1) % memory) {
    const double beta = rho_[i] * y_.col(i).dot(q);
    q += (alpha_[i] - beta) * s_.col(i);
  }
  return true;
}

void Lbfgs::scale_y(double factor) {
  const int memory = static_cast<int>(s_.cols());
  for (int k = 0, i = newest_; k < count_; ++k, i = (i + memory - 1) % memory) {
    y_.col(i) *= factor;
    rho_[i] /= factor;
  }
}

bool Lbfgs::force_update(crvec s, crvec y) {
  const double ss = s.squaredNorm();
  const double ys = y.dot(s);
  if (!(ss > options_.min_step_squared) || !std::isfinite(ys) || !y.allFinite()) return false;
  const int memory = static_cast<int>(s_.cols());
  newest_ = (newest_ + 1) % memory;
  s_.col(newest_) = s;
  y_.col(newest_) = y;
  rho_[newest_] = ys != 0 ? 1.0 / ys : 0.0;
  if (count_ < memory) ++count_;
  return true;
}

bool Lbfgs::apply_masked(crvec v, const std::vector<bool>& free, rvec q) {
  if (count_ == 0) return false;
  const int memory = static_cast<int>(s_.cols());
  const Index n = v.size();
  auto dot = [&](const auto& a, const auto& b) {
    double sum = 0;
    for (Index i = 0; i < n; ++i)
      if (free[static_cast<std::size_t>(i)]) sum += a[i] * b[i];
    return sum;
  };
  for (Index i = 0; i < n; ++i) q[i] = free[static_cast<std::size_t>(i)] ? v[i] : 0.0;
  int newest_valid = -1;
  for (int k = 0, i = newest_; k < count_; ++k, i = (i + memory - 1) % memory) {
    const double ys = dot(s_.col(i), y_.col(i)), ss = dot(s_.col(i), s_.col(i));
    // The curvature safeguard on the free components only.
    if (!(ss > options_.min_step_squared) || !(ys > options_.min_curvature * ss)) {
      rho_masked_[i] = 0;
      continue;
    }
    rho_masked_[i] = 1.0 / ys;
    if (newest_valid < 0) newest_valid = i;
    alpha_[i] = rho_masked_[i] * dot(s_.col(i), q);
    for (Index j = 0; j < n; ++j)
      if (free[static_cast<std::size_t>(j)]) q[j] -= alpha_[i] * y_(j, i);
  }
  if (newest_valid < 0) return false;
  const double yy = dot(y_.col(newest_valid), y_.col(newest_valid));
  q *= 1.0 / (rho_masked_[newest_valid] * yy);
  const int oldest = (newest_ + memory - count_ + 1) % memory;
  for (int k = 0, i = oldest; k < count_; ++k, i = (i + 1) % memory) {
    if (rho_masked_[i] == 0) continue;
    const double beta = rho_masked_[i] * dot(y_.col(i), q);
    for (Index j = 0; j < n; ++j)
      if (free[static_cast<std::size_t>(j)]) q[j] += (alpha_[i] - beta) * s_(j, i);
  }
  return true;
}

}  // namespace gpgstack::solver
