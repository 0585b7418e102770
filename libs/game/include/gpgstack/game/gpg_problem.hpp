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
// adjoint sweep (GpgEvaluator), exact to rounding. Work storage is sized at
// construction: evaluations do not allocate.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/game/game_layout.hpp"
#include "gpgstack/game/gpg_evaluator.hpp"
#include "gpgstack/game/jet.hpp"
#include "gpgstack/solver/problem.hpp"

#include <memory>
#include <vector>

namespace gpgstack::game {

using solver::crvec;
using solver::rvec;
using solver::Vec;

class GpgProblem final : public solver::Problem {
 public:
  using Index = solver::Index;

  /// θ defaults to the definition's parameter values. Throws std::invalid_argument
  /// for an inconsistent definition.
  explicit GpgProblem(GameDefinition definition);

  const GameDefinition& definition() const { return *def_; }
  const GameLayout& layout() const { return *layout_; }
  /// The evaluator (for the separator model's margins and reference points).
  const GpgEvaluator<double>& evaluator() const { return eval_; }
  std::shared_ptr<const GameDefinition> shared_definition() const { return def_; }
  std::shared_ptr<const GameLayout> shared_layout() const { return layout_; }

  /// Measured states of all vehicles (x_0), and the inputs obstacles hold over the
  /// horizon (empty: zero). Rolls the obstacles out. Throws std::invalid_argument on
  /// a wrong count or a non-finite state.
  void set_initial_states(const std::vector<Eigen::Vector4d>& states,
                          const std::vector<Eigen::Vector2d>& held_inputs = {});
  const std::vector<Eigen::Vector4d>& initial_states() const { return initial_states_; }
  const std::vector<Eigen::Vector2d>& held_inputs() const { return held_inputs_; }
  /// θ (size = definition().parameters.size()). Throws on size or non-finite values.
  void set_parameters(const std::vector<double>& theta);
  const std::vector<double>& parameters() const { return theta_; }

  // --- solver::Problem ---
  solver::ProblemDimensions dimensions() const override { return layout_->dims; }
  /// The layout's box, with the separators' angles bounded while their sides are
  /// held (hold_separator_sides).
  const solver::Box& variable_bounds() const override { return box_; }
  const solver::Box& constraint_bounds() const override { return road_box_; }
  double eval_f(crvec u) override;
  void eval_grad_f(crvec u, rvec grad) override;
  void eval_g(crvec u, rvec g) override;
  void eval_grad_g_prod(crvec u, crvec y, rvec out) override;
  void eval_h(crvec u, rvec h) override;
  void eval_grad_h_prod(crvec u, crvec v, rvec out) override;
  double eval_f_g_h(crvec u, rvec g, rvec h) override;
  void eval_grad_lagrangian(crvec u, crvec y, crvec v, rvec grad, rvec work) override;
  /// Curvature products for PANOC's Gauss–Newton CG direction:
  ///   out = ∇²P(u)·v + J_gᵀ(w_g ∘ J_g·v) + J_hᵀ(w_h ∘ J_h·v),
  /// exact, from one forward-over-reverse sweep on dual numbers seeded along v (the
  /// constraint weights enter as derivatives of zero multipliers). ∇²P is the potential's exact Hessian:
  /// positive semidefinite for the quadratic terms (lane, inputs), not for the
  /// Gaussian proximity terms; CG stops at the first negative curvature it meets.
  bool provides_gauss_newton_products() const override { return true; }
  void eval_gauss_newton_prod(crvec u, crvec v, crvec w_g, crvec w_h, rvec out) override;

  // --- layout and inspection ---
  /// Offset of player `p` (index into definition().players) in u, and its input count.
  Index input_offset(int p) const { return layout_->input_offsets[p]; }
  int input_count(int p) const { return layout_->input_sizes[p]; }
  /// Separating-hyperplane model: sets the separator of each pair and step in u to
  /// the best separating edge normal at the step's end, on the trajectories u's
  /// inputs give (game::best_separating_axis): the start of a solve without a
  /// previous plan.
  /// Nothing to do for the product form.
  void initialize_separators(rvec u);
  /// Separating-hyperplane model: bounds every separator's angle to its value in u
  /// ± half_width, so that a solve keeps each pair on the side u gives it (the side
  /// guide, planning::SideGuide); release_separator_sides() lifts the bounds.
  /// Nothing to do for the other models. Does not allocate.
  void hold_separator_sides(crvec u, double half_width);
  void release_separator_sides();
  /// States x_0 … x_N of a vehicle under u.
  const std::vector<Eigen::Vector4d>& trajectory(crvec u, int vehicle);
  /// Cost of one player, J^ν(u) = its private terms + the shared terms (for the
  /// GPG-condition check and for metrics). `player` indexes definition().players.
  double player_cost(crvec u, int player);

 private:
  // Simulates the players unless u is the last simulated input.
  void simulate(crvec u);

  std::shared_ptr<const GameDefinition> def_;
  std::shared_ptr<const GameLayout> layout_;
  GpgEvaluator<double> eval_;
  // Curvature products: the same game on dual numbers, and its work vectors.
  using Dual = Jet<double, 1>;
  GpgEvaluator<Dual> dual_;
  std::vector<Dual> u_dual_, grad_dual_, g_dual_, h_dual_;
  Vec jacobian_g_v_, jacobian_h_v_;  // J_g·v, J_h·v
  solver::Box road_box_;
  solver::Box box_;  // the layout's box, the separators' angles bounded while held
  std::vector<double> theta_;
  std::vector<Eigen::Vector4d> initial_states_;
  std::vector<Eigen::Vector2d> held_inputs_;
  Vec simulated_u_;  // u of the evaluator's trajectories
  bool simulated_ = false;
  Vec g_work_, h_work_;
};

}  // namespace gpgstack::game
