#include "gpgstack/game/dynamics.hpp"

#include "gpgstack/game/linearization.hpp"

#include <optional>
#include <stdexcept>
#include <string>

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

DynamicsModel parse_dynamics_model(std::string_view name) {
  if (const std::optional<DynamicsModel> m = kDynamicsModelNames.parse(name)) return *m;
  throw std::invalid_argument("unknown dynamics model '" + std::string(name) + "': expected " +
                              kDynamicsModelNames.alternatives());
}

LinearizedStep linearized_rk4_step(DynamicsModel model, const DynamicsParameters& p, double ts,
                                   const Eigen::Vector4d& x, const double* u) {
  const LinearizedStepT<double> l = linearize_rk4_step<double>(model, p, ts, x, u);
  return {l.next, l.A, l.B};
}

}  // namespace gpgstack::game
