#pragma once
// Exact Jacobians of one RK4 step by forward-mode AD, for any scalar type T (double
// for gradients; a Jet for directional derivatives of gradients).
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/jet.hpp"

namespace gpgstack::game {

template <class T>
struct LinearizedStepT {
  State<T> next;
  Eigen::Matrix<T, kStateSize, kStateSize> A;
  Eigen::Matrix<T, kStateSize, kMaxInputSize> B;
};

template <class T>
LinearizedStepT<T> linearize_rk4_step(DynamicsModel model, const DynamicsParameters& p, double ts,
                                      const State<T>& x, const T* u) {
  using J = Jet<T, kStateSize + kMaxInputSize>;
  State<J> xj;
  for (int i = 0; i < kStateSize; ++i) xj[i] = J(x[i], i);
  J uj[kMaxInputSize];
  const int nu = input_size(model);
  for (int i = 0; i < nu; ++i) uj[i] = J(u[i], kStateSize + i);
  const State<J> next = rk4_step<J>(model, p, ts, xj, uj);
  LinearizedStepT<T> out;
  for (int r = 0; r < kStateSize; ++r) {
    out.next[r] = next[r].a;
    for (int c = 0; c < kStateSize; ++c) out.A(r, c) = next[r].v[c];
    for (int c = 0; c < kMaxInputSize; ++c) out.B(r, c) = next[r].v[kStateSize + c];
  }
  return out;
}

}  // namespace gpgstack::game
