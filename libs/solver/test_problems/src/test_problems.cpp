#include "gpgstack/solver/test_problems/test_problems.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace gpgstack::solver::test_problems {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

Mat random_matrix(Index rows, Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Mat::NullaryExpr(rows, cols, [&] { return normal(rng); });
}
}  // namespace

// --- Rosenbrock ------------------------------------------------------------------

Rosenbrock::Rosenbrock(Index n, double lower, double upper)
    : n_(n), box_(Box::uniform(n, lower, upper)) {}

Vec Rosenbrock::start() const {
  Vec x(n_);
  for (Index i = 0; i < n_; ++i) x[i] = i % 2 == 0 ? -1.2 : 1.0;
  return x;
}

double Rosenbrock::eval_f(crvec x) {
  double f = 0;
  for (Index i = 0; i + 1 < n_; ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
    f += 100 * a * a + b * b;
  }
  return f;
}

void Rosenbrock::eval_grad_f(crvec x, rvec grad) {
  grad.setZero();
  for (Index i = 0; i + 1 < n_; ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
    grad[i] += -400 * a * x[i] - 2 * b;
    grad[i + 1] += 200 * a;
  }
}

void Rosenbrock::eval_gauss_newton_prod(crvec x, crvec v, crvec, crvec, rvec out) {
  out.setZero();
  for (Index i = 0; i + 1 < n_; ++i) {
    const double ja = -20 * x[i] * v[i] + 10 * v[i + 1];  // row of 10(x_{i+1} − x_i²)
    const double jb = -v[i];                              // row of 1 − x_i
    out[i] += 2 * (-20 * x[i] * ja - jb);
    out[i + 1] += 2 * 10 * ja;
  }
}

// --- HS071 -----------------------------------------------------------------------

Hs071::Hs071()
    : c_(Box::uniform(4, 1.0, 5.0)), d_{Eigen::Vector2d(25.0, 40.0), Eigen::Vector2d(inf, 40.0)} {}

Vec Hs071::start() { return Eigen::Vector4d(1, 5, 5, 1); }
Vec Hs071::solution() { return Eigen::Vector4d(1.0, 4.7429994, 3.8211503, 1.3794082); }

double Hs071::eval_f(crvec x) { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }

void Hs071::eval_grad_f(crvec x, rvec grad) {
  const double s = x[0] + x[1] + x[2];
  grad[0] = x[3] * s + x[0] * x[3];
  grad[1] = x[0] * x[3];
  grad[2] = x[0] * x[3] + 1;
  grad[3] = x[0] * s;
}

void Hs071::eval_g(crvec x, rvec g) {
  g[0] = x[0] * x[1] * x[2] * x[3];
  g[1] = x.squaredNorm();
}

void Hs071::eval_grad_g_prod(crvec x, crvec y, rvec out) {
  out[0] = y[0] * x[1] * x[2] * x[3] + 2 * y[1] * x[0];
  out[1] = y[0] * x[0] * x[2] * x[3] + 2 * y[1] * x[1];
  out[2] = y[0] * x[0] * x[1] * x[3] + 2 * y[1] * x[2];
  out[3] = y[0] * x[0] * x[1] * x[2] + 2 * y[1] * x[3];
}

// --- ConvexQp --------------------------------------------------------------------

ConvexQp::ConvexQp(Index n, Index equalities, std::uint64_t seed, EqualityHandling handling)
    : handling_(handling), c_box_(Box::uniform(n, -1.0, 1.0)) {
  std::mt19937_64 rng(seed);
  const Mat m = random_matrix(n, n, rng);
  q_ = m.transpose() * m / static_cast<double>(n) + 0.5 * Mat::Identity(n, n);
  c_ = 4.0 * random_matrix(n, 1, rng);
  e_ = random_matrix(equalities, n, rng);
  std::uniform_real_distribution<double> inside(-0.5, 0.5);
  const Vec x_feasible = Vec::NullaryExpr(n, [&] { return inside(rng); });
  b_ = e_ * x_feasible;
  qx_.resize(n);
  if (handling_ == EqualityHandling::Alm) d_box_ = {b_, b_};
}

ProblemDimensions ConvexQp::dimensions() const {
  const Index k = e_.rows();
  return handling_ == EqualityHandling::Alm ? ProblemDimensions{q_.rows(), k, 0}
                                            : ProblemDimensions{q_.rows(), 0, k};
}

double ConvexQp::eval_f(crvec x) {
  qx_.noalias() = q_ * x;
  return 0.5 * x.dot(qx_) + c_.dot(x);
}
void ConvexQp::eval_grad_f(crvec x, rvec grad) {
  grad.noalias() = q_ * x;
  grad += c_;
}
void ConvexQp::eval_g(crvec x, rvec g) { g.noalias() = e_ * x; }
void ConvexQp::eval_grad_g_prod(crvec, crvec y, rvec out) { out.noalias() = e_.transpose() * y; }
void ConvexQp::eval_h(crvec x, rvec h) {
  h.noalias() = e_ * x;
  h -= b_;
}
void ConvexQp::eval_grad_h_prod(crvec, crvec v, rvec out) { out.noalias() = e_.transpose() * v; }

// --- BoundActiveQp ---------------------------------------------------------------

BoundActiveQp::BoundActiveQp(Index n, std::uint64_t seed)
    : n_(n), box_(Box::uniform(n, -1.0, 1.0)) {
  std::mt19937_64 rng(seed);
  const Mat m = random_matrix(n, n, rng);
  q_ = m.transpose() * m / static_cast<double>(n) + Mat::Identity(n, n);
  std::uniform_real_distribution<double> interior(-0.5, 0.5), multiplier(0.5, 1.5);
  x_star_.resize(n);
  Vec residual(n);  // ∇f(x*): +z on a lower bound, −z on an upper bound, 0 inside
  for (Index i = 0; i < n; ++i) {
    switch (i % 3) {
      case 0:
        x_star_[i] = -1.0;
        residual[i] = multiplier(rng);
        break;
      case 1:
        x_star_[i] = 1.0;
        residual[i] = -multiplier(rng);
        break;
      default:
        x_star_[i] = interior(rng);
        residual[i] = 0.0;
        break;
    }
  }
  c_ = residual - q_ * x_star_;
  qx_.resize(n);
}

double BoundActiveQp::eval_f(crvec x) {
  qx_.noalias() = q_ * x;
  return 0.5 * x.dot(qx_) + c_.dot(x);
}
void BoundActiveQp::eval_grad_f(crvec x, rvec grad) {
  grad.noalias() = q_ * x;
  grad += c_;
}

void BoundActiveQp::eval_gauss_newton_prod(crvec, crvec v, crvec, crvec, rvec out) {
  out.noalias() = q_ * v;
}

// --- InfeasibleBox ---------------------------------------------------------------

InfeasibleBox::InfeasibleBox(EqualityHandling handling)
    : handling_(handling), c_(Box::uniform(2, 0.0, 1.0)) {
  if (handling_ == EqualityHandling::Alm) d_ = {Vec::Constant(1, 3.0), Vec::Constant(1, inf)};
}

ProblemDimensions InfeasibleBox::dimensions() const {
  return handling_ == EqualityHandling::Alm ? ProblemDimensions{2, 1, 0}
                                            : ProblemDimensions{2, 0, 1};
}

double InfeasibleBox::eval_f(crvec x) { return x.squaredNorm(); }
void InfeasibleBox::eval_grad_f(crvec x, rvec grad) { grad = 2 * x; }
void InfeasibleBox::eval_g(crvec x, rvec g) { g[0] = x[0] + x[1]; }
void InfeasibleBox::eval_grad_g_prod(crvec, crvec y, rvec out) { out.setConstant(y[0]); }
void InfeasibleBox::eval_h(crvec x, rvec h) { h[0] = x[0] + x[1] - 3.0; }
void InfeasibleBox::eval_grad_h_prod(crvec, crvec v, rvec out) { out.setConstant(v[0]); }

// --- NanProblem ------------------------------------------------------------------

namespace {
// Real root of s³ + s − 1/4 = 0 by Cardano's formula (one real root: Δ > 0).
double nan_problem_root() {
  const double half_q = -0.125, third_p = 1.0 / 3.0;
  const double sqrt_delta = std::sqrt(half_q * half_q + third_p * third_p * third_p);
  return std::cbrt(-half_q + sqrt_delta) + std::cbrt(-half_q - sqrt_delta);
}
}  // namespace

double NanProblem::partial_domain_solution() {
  const double s = nan_problem_root();
  return 2.0 - s * s;
}

double NanProblem::partial_domain_objective() {
  const double s = nan_problem_root();
  return (1.0 + s * s) * (1.0 + s * s) - s;
}

NanProblem::NanProblem(Kind kind) : kind_(kind), box_(Box::uniform(1, 0.0, 5.0)) {}

double NanProblem::eval_f(crvec x) {
  if (kind_ == Kind::AlwaysNan) return std::numeric_limits<double>::quiet_NaN();
  if (kind_ == Kind::NanOutsideBox) return std::pow(x[0], 1.5) + x[0];
  const double a = x[0] - 3.0;
  return a * a - std::sqrt(2.0 - x[0]);  // NaN for x > 2
}

void NanProblem::eval_grad_f(crvec x, rvec grad) {
  if (kind_ == Kind::NanGradient) {
    grad[0] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (kind_ == Kind::NanOutsideBox) {
    grad[0] = 1.5 * std::sqrt(x[0]) + 1.0;
    return;
  }
  grad[0] = 2.0 * (x[0] - 3.0) + 0.5 / std::sqrt(2.0 - x[0]);
}

}  // namespace gpgstack::solver::test_problems
