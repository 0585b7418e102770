#pragma once
// Player dynamics: continuous models and their RK4 discretization with the input
// held over the step. Every model has the state x = (px, py, ψ, v): position of the
// centre of mass, heading, speed. Written as templates on the scalar type so that
// the same code gives values (double) and exact Jacobians (Jet).
#include "gpgstack/names/name_table.hpp"

#include <Eigen/Core>

#include <array>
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

/// The models' names in scenario files and logs.
inline constexpr names::NameTable kDynamicsModelNames{
    std::pair{DynamicsModel::KinematicBicycle, std::string_view("kinematic_bicycle")},
    std::pair{DynamicsModel::DoubleIntegrator, std::string_view("double_integrator")},
    std::pair{DynamicsModel::ConstantVelocity, std::string_view("constant_velocity")},
    std::pair{DynamicsModel::Stationary, std::string_view("stationary")}};

int input_size(DynamicsModel model);
inline std::string_view to_string(DynamicsModel model) { return kDynamicsModelNames.name(model); }
/// The model named `name` (kDynamicsModelNames); throws std::invalid_argument
/// naming the accepted values.
DynamicsModel parse_dynamics_model(std::string_view name);

struct DynamicsParameters {
  double lr = 2.0;        ///< centre of mass to rear axle [m]
  double lf = 2.0;        ///< centre of mass to front axle [m]
  double friction = 0.0;  ///< μ in v̇ = a − μv [1/s]
};

template <class T>
using State = Eigen::Matrix<T, kStateSize, 1>;

/// What the dynamics need of the inputs, computed once per step (the input is held
/// over the step): for the bicycle the slip angle β, its sine and cosine and dβ/dδ.
template <class T>
struct InputTerms {
  T accel{0.0};
  T sin_beta{0.0}, cos_beta{1.0}, dbeta_ddelta{0.0};
};

template <class T>
InputTerms<T> input_terms(DynamicsModel model, const DynamicsParameters& p, const T* u) {
  using std::sqrt, std::tan;
  InputTerms<T> in;
  if (model == DynamicsModel::KinematicBicycle) {
    const T c(p.lr / (p.lf + p.lr));
    const T t = tan(u[1]);
    in.accel = u[0];
    // β = atan(c·tan δ), so cos β = 1/√(1 + c²tan²δ) and sin β = c·tan δ·cos β: no
    // atan, sin or cos (trigonometry is the largest cost of a simulation).
    in.cos_beta = T(1.0) / sqrt(T(1.0) + c * c * t * t);
    in.sin_beta = c * t * in.cos_beta;
    in.dbeta_ddelta = c * (T(1.0) + t * t) / (T(1.0) + c * c * t * t);
  } else if (model == DynamicsModel::DoubleIntegrator) {
    in.accel = u[0];
  }
  return in;
}

/// cos and sin of the velocity's angle, ψ + β for the bicycle (by the angle sum,
/// with β's cos/sin from the input terms), ψ for the others.
template <class T>
void velocity_direction(DynamicsModel model, const State<T>& x, const InputTerms<T>& in, T& cos_out,
                        T& sin_out) {
  using std::cos, std::sin;
  const T c = cos(x[2]), s = sin(x[2]);
  if (model == DynamicsModel::KinematicBicycle) {
    cos_out = c * in.cos_beta - s * in.sin_beta;
    sin_out = s * in.cos_beta + c * in.sin_beta;
  } else {
    cos_out = c;
    sin_out = s;
  }
}

/// ẋ = f(x, u) with the input's terms and cos/sin of the velocity heading given.
template <class T>
State<T> continuous_dynamics(DynamicsModel model, const DynamicsParameters& p, const State<T>& x,
                             const InputTerms<T>& in, const T& ch, const T& sh) {
  State<T> dx;
  const T& v = x[3];
  switch (model) {
    case DynamicsModel::KinematicBicycle:
      dx[0] = v * ch;
      dx[1] = v * sh;
      dx[2] = v * in.sin_beta / T(p.lr);
      dx[3] = in.accel - T(p.friction) * v;
      break;
    case DynamicsModel::DoubleIntegrator:
      dx[0] = v * ch;
      dx[1] = v * sh;
      dx[2] = T(0.0);
      dx[3] = in.accel - T(p.friction) * v;
      break;
    case DynamicsModel::ConstantVelocity:
      dx[0] = v * ch;
      dx[1] = v * sh;
      dx[2] = T(0.0);
      dx[3] = T(0.0);
      break;
    case DynamicsModel::Stationary: dx.setConstant(T(0.0)); break;
  }
  return dx;
}

/// ẋ = f(x, u) with the input's terms precomputed.
template <class T>
State<T> continuous_dynamics(DynamicsModel model, const DynamicsParameters& p, const State<T>& x,
                             const InputTerms<T>& in) {
  T c, s;
  velocity_direction(model, x, in, c, s);
  return continuous_dynamics<T>(model, p, x, in, c, s);
}

/// ẋ = f(x, u). `u` points to input_size(model) inputs.
template <class T>
State<T> continuous_dynamics(DynamicsModel model, const DynamicsParameters& p, const State<T>& x,
                             const T* u) {
  return continuous_dynamics<T>(model, p, x, input_terms<T>(model, p, u));
}

/// The points where RK4 evaluates f after the first: z2 = x + h/2·k1,
/// z3 = x + h/2·k2, z4 = x + h·k3 (z1 = x), and cos/sin of the velocity heading at
/// the four points, and the input's terms (the bicycle's slip angle β). Kept by the
/// forward pass so the adjoint needs no trigonometry.
template <class T>
struct Rk4Stages {
  State<T> z2, z3, z4;
  std::array<T, 4> cos_heading, sin_heading;
  InputTerms<T> inputs;
};

/// One classic RK4 step of length ts with the input held (zero-order hold);
/// optionally records the stage points.
template <class T>
State<T> rk4_step(DynamicsModel model, const DynamicsParameters& p, double ts, const State<T>& x,
                  const T* u, Rk4Stages<T>* stages = nullptr) {
  if (model == DynamicsModel::Stationary) {
    if (stages != nullptr) {
      stages->z2 = stages->z3 = stages->z4 = x;
      stages->cos_heading.fill(T(1.0));
      stages->sin_heading.fill(T(0.0));
      stages->inputs = InputTerms<T>{};
    }
    return x;
  }
  const InputTerms<T> in = input_terms<T>(model, p, u);
  const T h(ts), half(0.5 * ts);
  // Without the bicycle's yaw rate ψ stays constant over the step: one cos/sin.
  const bool turns = model == DynamicsModel::KinematicBicycle;
  std::array<T, 4> c, s;
  auto trig = [&](int i, const State<T>& z) {
    if (turns || i == 0) {
      velocity_direction(model, z, in, c[static_cast<std::size_t>(i)],
                         s[static_cast<std::size_t>(i)]);
    } else {
      c[static_cast<std::size_t>(i)] = c[0];
      s[static_cast<std::size_t>(i)] = s[0];
    }
  };
  trig(0, x);
  const State<T> k1 = continuous_dynamics<T>(model, p, x, in, c[0], s[0]);
  const State<T> z2 = x + k1 * half;
  trig(1, z2);
  const State<T> k2 = continuous_dynamics<T>(model, p, z2, in, c[1], s[1]);
  const State<T> z3 = x + k2 * half;
  trig(2, z3);
  const State<T> k3 = continuous_dynamics<T>(model, p, z3, in, c[2], s[2]);
  const State<T> z4 = x + k3 * h;
  trig(3, z4);
  const State<T> k4 = continuous_dynamics<T>(model, p, z4, in, c[3], s[3]);
  if (stages != nullptr) *stages = {z2, z3, z4, c, s, in};
  return x + (k1 + k2 * T(2.0) + k3 * T(2.0) + k4) * T(ts / 6.0);
}

/// Vector–Jacobian product of the continuous dynamics at (x, u): adds wᵀ∂f/∂x to
/// x_bar and wᵀ∂f/∂u to u_bar, with cos/sin of the velocity heading given.
/// Closed-form derivatives of each model.
template <class T>
void continuous_vjp(DynamicsModel model, const DynamicsParameters& p, const State<T>& x,
                    const InputTerms<T>& in, const T& ch, const T& sh, const State<T>& w,
                    State<T>& x_bar, T* u_bar) {
  const T& v = x[3];
  switch (model) {
    case DynamicsModel::KinematicBicycle: {
      const T lr(p.lr);
      // ∂f/∂ψ and ∂f/∂β share the heading terms.
      const T heading = -w[0] * v * sh + w[1] * v * ch;
      x_bar[2] += heading;
      x_bar[3] += w[0] * ch + w[1] * sh + w[2] * in.sin_beta / lr - w[3] * T(p.friction);
      u_bar[1] += (heading + w[2] * v * in.cos_beta / lr) * in.dbeta_ddelta;
      u_bar[0] += w[3];
      break;
    }
    case DynamicsModel::DoubleIntegrator:
    case DynamicsModel::ConstantVelocity:
      x_bar[2] += -w[0] * v * sh + w[1] * v * ch;
      x_bar[3] += w[0] * ch + w[1] * sh;
      if (model == DynamicsModel::DoubleIntegrator) {
        x_bar[3] -= w[3] * T(p.friction);
        u_bar[0] += w[3];
      }
      break;
    case DynamicsModel::Stationary: break;
  }
}

/// Reverse mode through one RK4 step: given λ = ∂ℓ/∂x⁺, writes Aᵀλ to x_bar and
/// adds Bᵀλ to u_bar, with A = ∂F/∂x and B = ∂F/∂u. Uses the stage points and
/// headings the forward step recorded; no Jacobian is formed.
template <class T>
void rk4_vjp(DynamicsModel model, const DynamicsParameters& p, double ts, const State<T>& x,
             const T* /*u: its terms are in the stages*/, const Rk4Stages<T>& stages,
             const State<T>& lambda, State<T>& x_bar, T* u_bar) {
  x_bar = lambda;
  if (model == DynamicsModel::Stationary) return;
  const InputTerms<T>& in = stages.inputs;
  const T h(ts), half(0.5 * ts);
  const auto& c = stages.cos_heading;
  const auto& s = stages.sin_heading;
  // x⁺ = x + h/6 (k1 + 2k2 + 2k3 + k4): seed the stage adjoints, then unwind the
  // stages k4 = f(z4), z4 = x + h·k3, … in reverse.
  State<T> k3_bar = lambda * T(ts / 3.0), k2_bar = k3_bar, k1_bar = lambda * T(ts / 6.0);
  const State<T> k4_bar = k1_bar;
  State<T> z_bar;
  z_bar.setConstant(T(0.0));
  continuous_vjp<T>(model, p, stages.z4, in, c[3], s[3], k4_bar, z_bar, u_bar);
  x_bar += z_bar;
  k3_bar += z_bar * h;
  z_bar.setConstant(T(0.0));
  continuous_vjp<T>(model, p, stages.z3, in, c[2], s[2], k3_bar, z_bar, u_bar);
  x_bar += z_bar;
  k2_bar += z_bar * half;
  z_bar.setConstant(T(0.0));
  continuous_vjp<T>(model, p, stages.z2, in, c[1], s[1], k2_bar, z_bar, u_bar);
  x_bar += z_bar;
  k1_bar += z_bar * half;
  z_bar.setConstant(T(0.0));
  continuous_vjp<T>(model, p, x, in, c[0], s[0], k1_bar, z_bar, u_bar);
  x_bar += z_bar;
}

/// The same without recorded stages: recomputes them.
template <class T>
void rk4_vjp(DynamicsModel model, const DynamicsParameters& p, double ts, const State<T>& x,
             const T* u, const State<T>& lambda, State<T>& x_bar, T* u_bar) {
  Rk4Stages<T> stages;
  rk4_step<T>(model, p, ts, x, u, &stages);
  rk4_vjp<T>(model, p, ts, x, u, stages, lambda, x_bar, u_bar);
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
