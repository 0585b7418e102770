#include "gpgstack/solver/problem.hpp"

#include <stdexcept>

namespace gpgstack::solver {

const Box& Problem::constraint_bounds() const {
  static const Box empty{Vec(0), Vec(0)};
  if (dimensions().m != 0)
    throw std::logic_error("Problem with m > 0 constraints must override constraint_bounds()");
  return empty;
}

void Problem::eval_g(crvec, rvec) {}
void Problem::eval_grad_g_prod(crvec, crvec, rvec out) { out.setZero(); }
void Problem::eval_h(crvec, rvec) {}
void Problem::eval_grad_h_prod(crvec, crvec, rvec out) { out.setZero(); }

double Problem::eval_f_g_h(crvec x, rvec g, rvec h) {
  const ProblemDimensions dims = dimensions();
  if (dims.m > 0) eval_g(x, g);
  if (dims.p > 0) eval_h(x, h);
  return eval_f(x);
}

void Problem::eval_grad_lagrangian(crvec x, crvec y, crvec v, rvec grad, rvec work) {
  const ProblemDimensions dims = dimensions();
  eval_grad_f(x, grad);
  if (dims.m > 0) {
    eval_grad_g_prod(x, y, work);
    grad += work;
  }
  if (dims.p > 0) {
    eval_grad_h_prod(x, v, work);
    grad += work;
  }
}

void Problem::eval_gauss_newton_prod(crvec, crvec, crvec, crvec, rvec) {
  throw std::logic_error("this problem provides no Gauss-Newton products");
}

}  // namespace gpgstack::solver
