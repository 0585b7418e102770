#include "gpgstack/game/dynamics.hpp"

#include "gpgstack/game/jet.hpp"

#include <stdexcept>

namespace gpgstack::game {

int input_size(DynamicsModel model) {
  switch (model) {
    case DynamicsModel::KinematicBicycle: return 2;
    case DynamicsModel::DoubleIntegrator: return 1;
    case DynamicsModel::ConstantVelocity:
    case DynamicsModel::Stationary: return 0;
  }
  return 0;
}

std::string_view to_string(DynamicsModel model) {
  switch (model) {
    case DynamicsModel::KinematicBicycle: return "kinematic_bicycle";
    case DynamicsModel::DoubleIntegrator: return "double_integrator";
    case DynamicsModel::ConstantVelocity: return "constant_velocity";
    case DynamicsModel::Stationary: return "stationary";
  }
  return "invalid";
}

DynamicsModel parse_dynamics_model(std::string_view name) {
  for (DynamicsModel m : {DynamicsModel::KinematicBicycle, DynamicsModel::DoubleIntegrator,
                          DynamicsModel::ConstantVelocity, DynamicsModel::Stationary})
    if (to_string(m) == name) return m;
  throw std::invalid_argument("unknown dynamics model '" + std::string(name) +
                              "': expected kinematic_bicycle, double_integrator, "
                              "constant_velocity or stationary");
}

LinearizedStep linearized_rk4_step(DynamicsModel model, const DynamicsParameters& p, double ts,
                                   const Eigen::Vector4d& x, const double* u) {
  // Seed the 4 states and up to 2 inputs: one forward pass gives [A B] exactly.
  using J = Jet<double, kStateSize + kMaxInputSize>;
  State<J> xj;
  for (int i = 0; i < kStateSize; ++i) xj[i] = J(x[i], i);
  J uj[kMaxInputSize];
  const int nu = input_size(model);
  for (int i = 0; i < nu; ++i) uj[i] = J(u[i], kStateSize + i);
  const State<J> next = rk4_step<J>(model, p, ts, xj, uj);
  LinearizedStep out;
  for (int r = 0; r < kStateSize; ++r) {
    out.next[r] = next[r].a;
    for (int c = 0; c < kStateSize; ++c) out.A(r, c) = next[r].v[c];
    for (int c = 0; c < kMaxInputSize; ++c) out.B(r, c) = next[r].v[kStateSize + c];
  }
  return out;
}

}  // namespace gpgstack::game
