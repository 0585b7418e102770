#include "gpgstack/game/dynamics.hpp"

#include "gpgstack/game/linearization.hpp"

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
  const LinearizedStepT<double> l = linearize_rk4_step<double>(model, p, ts, x, u);
  return {l.next, l.A, l.B};
}

}  // namespace gpgstack::game
