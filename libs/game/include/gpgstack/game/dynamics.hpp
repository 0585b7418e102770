#pragma once
// Player dynamics: continuous models and their RK4 discretization with the input
// held over the step. Every model has the state x = (px, py, ψ, v): position of the
// centre of mass, heading, speed. Written as templates on the scalar type so that
// the same code gives values (double) and exact Jacobians (Jet).
#include <Eigen/Core>

#include <cmath>
#include <string>
#include <string_view>

namespace gpgstack::game {

inline constexpr int kStateSize = 4;
inline constexpr int kMaxInputSize = 2;

enum class DynamicsModel {
  /// Kinematic bicycle: inputs (a, δ); ṗx = v cos(ψ+β), ṗy = v sin(ψ+β),
  /// ψ̇ = (v/lr) sin β, v̇ = a − μv, β = atan(lr/(lf+lr)·tan δ).
  KinematicBicycle,
  /// Longitudinal double integrator along the heading: input a;
  /// ṗx = v cos ψ, ṗy = v sin ψ, ψ̇ = 0, v̇ = a − μv.
  DoubleIntegrator,
  /// No input: ṗx = v cos ψ, ṗy = v sin ψ, ψ̇ = 0, v̇ = 0.
  ConstantVelocity,
  /// No input, no motion.
  Stationary,
};

int input_size(DynamicsModel model);
std::string_view to_string(DynamicsModel model);
/// Parses "kinematic_bicycle", "double_integrator", "constant_velocity",
/// "stationary"; throws std::invalid_argument naming the accepted values.
DynamicsModel parse_dynamics_model(std::string_view name);

struct DynamicsParameters {
  double lr = 2.0;        ///< centre of mass to rear axle [m]
  double lf = 2.0;        ///< centre of mass to front axle [m]
  double friction = 0.0;  ///< μ in v̇ = a − μv [1/s]
};

template <class T>
using State = Eigen::Matrix<T, kStateSize, 1>;

/// ẋ = f(x, u). `u` points to input_size(model) inputs.
template <class T>
State<T> continuous_dynamics(DynamicsModel model, const DynamicsParameters& p, const State<T>& x,
                             const T* u) {
  using std::atan, std::cos, std::sin, std::tan;
  State<T> dx;
  const T& psi = x[2];
  const T& v = x[3];
  switch (model) {
    case DynamicsModel::KinematicBicycle: {
      const T beta = atan(T(p.lr / (p.lf + p.lr)) * tan(u[1]));
      dx[0] = v * cos(psi + beta);
      dx[1] = v * sin(psi + beta);
      dx[2] = v * sin(beta) / T(p.lr);
      dx[3] = u[0] - T(p.friction) * v;
      break;
    }
    case DynamicsModel::DoubleIntegrator:
      dx[0] = v * cos(psi);
      dx[1] = v * sin(psi);
      dx[2] = T(0.0);
      dx[3] = u[0] - T(p.friction) * v;
      break;
    case DynamicsModel::ConstantVelocity:
      dx[0] = v * cos(psi);
      dx[1] = v * sin(psi);
      dx[2] = T(0.0);
      dx[3] = T(0.0);
      break;
    case DynamicsModel::Stationary:
      dx.setConstant(T(0.0));
      break;
  }
  return dx;
}

/// One classic RK4 step of length ts with the input held (zero-order hold).
template <class T>
State<T> rk4_step(DynamicsModel model, const DynamicsParameters& p, double ts, const State<T>& x,
                  const T* u) {
  const T h(ts);
  const State<T> k1 = continuous_dynamics<T>(model, p, x, u);
  const State<T> k2 = continuous_dynamics<T>(model, p, State<T>(x + k1 * T(0.5 * ts)), u);
  const State<T> k3 = continuous_dynamics<T>(model, p, State<T>(x + k2 * T(0.5 * ts)), u);
  const State<T> k4 = continuous_dynamics<T>(model, p, State<T>(x + k3 * h), u);
  return x + (k1 + k2 * T(2.0) + k3 * T(2.0) + k4) * T(ts / 6.0);
}

/// x⁺ = F(x, u) together with A = ∂F/∂x and B = ∂F/∂u (columns beyond the
/// model's input size are zero).
struct LinearizedStep {
  Eigen::Vector4d next;
  Eigen::Matrix4d A;
  Eigen::Matrix<double, kStateSize, kMaxInputSize> B;
};

LinearizedStep linearized_rk4_step(DynamicsModel model, const DynamicsParameters& p, double ts,
                                   const Eigen::Vector4d& x, const double* u);

}  // namespace gpgstack::game
