#include "gpgstack/solver/gradient_check.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace gpgstack::solver {

double GradientCheckResult::max() const {
  return std::max({grad_f, grad_g_prod, grad_h_prod, fused});
}

namespace {

double max_error(crvec analytic, crvec numeric) {
  double err = 0;
  for (Index i = 0; i < analytic.size(); ++i)
    err = std::max(err, std::abs(analytic[i] - numeric[i]) / std::max(1.0, std::abs(numeric[i])));
  return err;
}

// Central differences of a scalar function of x.
template <class F>
Vec numeric_gradient(F&& fun, crvec x, double step) {
  Vec grad(x.size());
  Vec xp = x;
  for (Index i = 0; i < x.size(); ++i) {
    const double h = step * std::max(1.0, std::abs(x[i]));
    xp[i] = x[i] + h;
    const double up = fun(xp);
    xp[i] = x[i] - h;
    const double down = fun(xp);
    xp[i] = x[i];
    grad[i] = (up - down) / (2 * h);
  }
  return grad;
}

}  // namespace

GradientCheckResult check_gradients(Problem& problem, crvec x,
                                    const GradientCheckOptions& options) {
  const ProblemDimensions dims = problem.dimensions();
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Vec y = Vec::NullaryExpr(dims.m, [&] { return uniform(rng); });
  Vec v = Vec::NullaryExpr(dims.p, [&] { return uniform(rng); });
  Vec g(dims.m), h(dims.p), analytic(dims.n), work(dims.n);

  GradientCheckResult result;
  problem.eval_grad_f(x, analytic);
  result.grad_f = max_error(
      analytic, numeric_gradient([&](crvec z) { return problem.eval_f(z); }, x, options.step));
  Vec gy(dims.n), hv(dims.n);
  gy.setZero();
  hv.setZero();
  if (dims.m > 0) {
    problem.eval_grad_g_prod(x, y, gy);
    const Vec num = numeric_gradient(
        [&](crvec z) {
          problem.eval_g(z, g);
          return y.dot(g);
        },
        x, options.step);
    result.grad_g_prod = max_error(gy, num);
  }
  if (dims.p > 0) {
    problem.eval_grad_h_prod(x, v, hv);
    const Vec num = numeric_gradient(
        [&](crvec z) {
          problem.eval_h(z, h);
          return v.dot(h);
        },
        x, options.step);
    result.grad_h_prod = max_error(hv, num);
  }

  // The fused calls must agree with the separate ones (exactly, up to rounding).
  Vec g_sep(dims.m), h_sep(dims.p);
  if (dims.m > 0) problem.eval_g(x, g_sep);
  if (dims.p > 0) problem.eval_h(x, h_sep);
  const double f_sep = problem.eval_f(x);
  const double f_fused = problem.eval_f_g_h(x, g, h);
  Vec fused_grad(dims.n);
  problem.eval_grad_lagrangian(x, y, v, fused_grad, work);
  const Vec sep_grad = analytic + gy + hv;
  double fused = std::abs(f_fused - f_sep) / std::max(1.0, std::abs(f_sep));
  if (dims.m > 0) fused = std::max(fused, max_error(g, g_sep));
  if (dims.p > 0) fused = std::max(fused, max_error(h, h_sep));
  result.fused = std::max(fused, max_error(fused_grad, sep_grad));
  return result;
}

}  // namespace gpgstack::solver
