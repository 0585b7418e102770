#pragma once
// The GPG's optimal control problem in single shooting, as a solver::Problem:
//
//   minimize   P(u) = Σ_k [Σ_players private terms + shared terms](x_{k+1}, u_k)
//   over       u = (u^1_0 … u^1_{N−1}, u^2_0 …) in the players' input boxes
//   subject to road-boundary constraints ≥ 0           (ALM group g, D = [0, ∞))
//              collision constraints = 0 for every pair (quadratic-penalty group h)
//
// where x_{k+1} = F(x_k, u_k) is RK4 of each vehicle's dynamics; obstacles follow
// their own dynamics with a held input. Constraints act on x_1 … x_N (stage k on
// x_{k+1}). f, g, h come from one forward simulation; ∇f + J_gᵀy + J_hᵀv from one
// adjoint sweep whose local Jacobians are exact (forward-mode Jets). Work storage is
// sized at construction: evaluations do not allocate.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/solver/problem.hpp"

#include <vector>

namespace gpgstack::game {

using solver::crvec;
using solver::rvec;
using solver::Vec;

class GpgProblem final : public solver::Problem {
 public:
  using Index = solver::Index;

  /// θ defaults to the definition's parameter values.
  explicit GpgProblem(GameDefinition definition);

  const GameDefinition& definition() const { return def_; }

  /// Measured states of all vehicles (x_0), and the inputs obstacles hold over the
  /// horizon (empty: zero). Rolls the obstacles out. Throws std::invalid_argument on
  /// a wrong count or a non-finite state.
  void set_initial_states(const std::vector<Eigen::Vector4d>& states,
                          const std::vector<Eigen::Vector2d>& held_inputs = {});
  /// θ (size = definition().parameters.size()). Throws on size or non-finite values.
  void set_parameters(const std::vector<double>& theta);
  const std::vector<double>& parameters() const { return theta_; }

  // --- solver::Problem ---
  solver::ProblemDimensions dimensions() const override { return dims_; }
  const solver::Box& variable_bounds() const override { return input_box_; }
  const solver::Box& constraint_bounds() const override { return road_box_; }
  double eval_f(crvec u) override;
  void eval_grad_f(crvec u, rvec grad) override;
  void eval_g(crvec u, rvec g) override;
  void eval_grad_g_prod(crvec u, crvec y, rvec out) override;
  void eval_h(crvec u, rvec h) override;
  void eval_grad_h_prod(crvec u, crvec v, rvec out) override;
  double eval_f_g_h(crvec u, rvec g, rvec h) override;
  void eval_grad_lagrangian(crvec u, crvec y, crvec v, rvec grad, rvec work) override;

  // --- layout and inspection ---
  /// Offset of player `p` (index into definition().players) in u, and its input count.
  Index input_offset(int p) const { return offsets_[p]; }
  int input_count(int p) const { return input_sizes_[p]; }
  /// Index in g of the first road constraint of stage k for the r-th road vehicle.
  Index road_constraint_index(int k, int r) const;
  /// Index in h of the first collision constraint of stage k for pair q.
  Index collision_constraint_index(int k, int q) const;
  /// Vehicles with road constraints, in g's order.
  const std::vector<int>& road_vehicles() const { return road_vehicles_; }
  /// States x_0 … x_N of vehicle v after the last simulation of `u`.
  const std::vector<Eigen::Vector4d>& trajectory(crvec u, int vehicle);

  /// Cost of one player, J^ν(u) = its private terms + the shared terms (for the
  /// GPG-condition check and for metrics). `player` indexes definition().players.
  double player_cost(crvec u, int player);

 private:
  // Simulates the players (obstacles are rolled out once per set_initial_states).
  void simulate(crvec u);
  // Stage-k cost: all private terms (only_player < 0) or one player's, plus the
  // shared terms.
  double stage_cost(int k, crvec u, int only_player) const;
  void road_constraints(int k, rvec g) const;
  void collision_constraints(int k, rvec h) const;
  const double* input_ptr(crvec u, int vehicle, int k) const;
  // grad = cost_weight·∇P + J_gᵀy + J_hᵀv (y, v may be null: left out), one sweep.
  void adjoint_sweep(crvec u, double cost_weight, const double* y, const double* v, rvec grad);

  GameDefinition def_;
  solver::ProblemDimensions dims_;
  solver::Box input_box_, road_box_;
  std::vector<double> theta_;
  std::vector<int> player_of_vehicle_;  // −1 for obstacles
  std::vector<Index> offsets_;
  std::vector<int> input_sizes_;
  std::vector<int> road_vehicles_;
  std::vector<Eigen::Vector2d> held_inputs_;
  std::vector<std::vector<Eigen::Vector4d>> states_;  // [vehicle][k], k = 0..N
  std::vector<Eigen::Vector4d> adjoint_;              // λ per vehicle
  Vec simulated_u_;                                   // u of states_
  bool simulated_ = false;
  Vec zeros_m_, zeros_p_, g_work_, h_work_;
};

}  // namespace gpgstack::game
