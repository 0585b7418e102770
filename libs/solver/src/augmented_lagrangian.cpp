#include "gpgstack/solver/augmented_lagrangian.hpp"

#include <algorithm>

namespace gpgstack::solver {

void AugmentedLagrangian::bind(Problem& problem, const Vec& y, const Vec& sigma,
                               const Vec& sigma_penalty) {
  problem_ = &problem;
  y_ = &y;
  sigma_ = &sigma;
  sigma_penalty_ = &sigma_penalty;
  dims_ = problem.dimensions();
  if (g_.size() != dims_.m) {
    g_.resize(dims_.m);
    d_.resize(dims_.m);
    y_hat_.resize(dims_.m);
  }
  if (h_.size() != dims_.p) {
    h_.resize(dims_.p);
    v_.resize(dims_.p);
  }
  if (work_.size() != dims_.n) work_.resize(dims_.n);
  if (w_g_.size() != dims_.m) w_g_.resize(dims_.m);
  if (curvature_x_.size() != dims_.n) curvature_x_.resize(dims_.n);
}

bool AugmentedLagrangian::provides_curvature() const {
  return problem_ != nullptr && problem_->provides_gauss_newton_products();
}

void AugmentedLagrangian::prepare_curvature(crvec x) {
  curvature_x_ = x;
  if (dims_.m == 0) return;
  problem_->eval_f_g_h(x, g_, h_);
  const Box& d = problem_->constraint_bounds();
  // ½Σ_i dist²(ζ_i, D_i) has curvature Σ_i along g_i where the projection is
  // constant (ζ_i outside D_i, or D_i a point) and none inside D_i.
  for (Index i = 0; i < dims_.m; ++i) {
    const double zeta = g_[i] + (*y_)[i] / (*sigma_)[i];
    const bool point = d.lower[i] == d.upper[i];
    const bool outside = zeta < d.lower[i] || zeta > d.upper[i];
    w_g_[i] = point || outside ? (*sigma_)[i] : 0.0;
  }
}

void AugmentedLagrangian::curvature_product(crvec v, rvec out) {
  problem_->eval_gauss_newton_prod(curvature_x_, v, w_g_, *sigma_penalty_, out);
}

double AugmentedLagrangian::forward(crvec x) {
  const double f = problem_->eval_f_g_h(x, g_, h_);
  double psi = f;
  if (dims_.m > 0) {
    const Box& d = problem_->constraint_bounds();
    // d = ζ − Π_D(ζ) with ζ = g + Σ⁻¹y: the (shifted) distance to D.
    double penalty = 0;
    for (Index i = 0; i < dims_.m; ++i) {
      const double zeta = g_[i] + (*y_)[i] / (*sigma_)[i];
      d_[i] = zeta - std::clamp(zeta, d.lower[i], d.upper[i]);
      penalty += (*sigma_)[i] * d_[i] * d_[i];
    }
    psi += 0.5 * penalty;
  }
  if (dims_.p > 0) psi += 0.5 * h_.dot(sigma_penalty_->cwiseProduct(h_));
  return psi;
}

double AugmentedLagrangian::value(crvec x) { return forward(x); }

double AugmentedLagrangian::value_and_gradient(crvec x, rvec grad) {
  const double psi = forward(x);
  if (dims_.m > 0) y_hat_ = sigma_->cwiseProduct(d_);
  if (dims_.p > 0) v_ = sigma_penalty_->cwiseProduct(h_);
  problem_->eval_grad_lagrangian(x, y_hat_, v_, grad, work_);
  return psi;
}

double AugmentedLagrangian::constraint_state(crvec x, rvec alm_error, rvec penalty_residual,
                                             rvec y_next) {
  const double f = problem_->eval_f_g_h(x, g_, h_);
  if (dims_.m > 0) {
    const Box& d = problem_->constraint_bounds();
    // e = g − Π_D(g + Σ⁻¹y), and ŷ = y + Σ∘e = Σ∘(ζ − Π_D ζ).
    for (Index i = 0; i < dims_.m; ++i) {
      const double zeta = g_[i] + (*y_)[i] / (*sigma_)[i];
      alm_error[i] = g_[i] - std::clamp(zeta, d.lower[i], d.upper[i]);
      y_next[i] = (*y_)[i] + (*sigma_)[i] * alm_error[i];
    }
  }
  if (dims_.p > 0) penalty_residual = h_;
  return f;
}

}  // namespace gpgstack::solver
