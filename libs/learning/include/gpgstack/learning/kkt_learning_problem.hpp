#pragma once
// Inverse optimal control on the KKT conditions of the penalized GPG (the paper's
// section IV): find parameters θ of the human players, completions of the observed
// first inputs over the horizon, and multipliers, such that the observed inputs
// are (nearly) optimal:
//
//   minimize   Σ_l ‖∇_u L_l(u_l, μ_l, μb_l; θ)‖² + ξ‖θ − θ_t‖²
//   over       θ ≥ 0 (the learned entries), and per observation l: the inputs u_l
//              except the observed first stage, μ_l ≥ 0, μb_l ≥ 0
//   subject to s·μ_l∘h(u_l) = 0, s·μb_l∘hb(u_l) = 0 (complementarity),
//              s·h(u_l) ≥ 0 (primal feasibility)
//
// with L_l = P(u; θ) + ½‖H(u)‖²_Σ̃ − μᵀh(u) − μbᵀhb(u), H the collision constraints
// (penalty weights Σ̃ from the car's own GPG solve), h the road constraints and
// hb_i(u) = (ub_i − u_i)(u_i − lb_i) the input bounds in product form (for the
// bounded entries of u; the exact collision model's separators are free).
//
// ∇_u L is one adjoint sweep of the game; the objective's gradient needs ∇²_uu L·r
// and rᵀ∇Φ_j with r = ∇_u L: one more sweep of the same code on Jets seeded along
// r gives both exactly (forward-over-reverse).
#include "gpgstack/game/gpg_evaluator.hpp"
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/game/jet.hpp"
#include "gpgstack/solver/alm_solver.hpp"
#include "gpgstack/solver/problem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gpgstack::learning {

using solver::crvec;
using solver::Index;
using solver::rvec;
using solver::Vec;

/// One observed step: the states at t, the first inputs every player applied, the
/// penalties Σ̃ of the car's GPG solve at t, and the warm start for the completion.
struct Observation {
  std::vector<Eigen::Vector4d> states;       ///< x_t, all vehicles
  std::vector<Eigen::Vector2d> held_inputs;  ///< inputs obstacles hold
  Vec applied_first_inputs;                  ///< per player its first-stage inputs, players order
  Vec collision_penalties;                   ///< Σ̃ (size p of the game)
  Vec plan;                                  ///< the car's GPG solution at t (size n): warm start
  Vec road_multipliers;                      ///< the car's ALM y at t (size m): warm start
};

/// The observation an autonomous car makes after its own GPG solve: `car` is its
/// problem (states and held inputs of that solve), `solution` its result, and
/// `applied` the input every vehicle actually applied (per vehicle, as in the
/// game's vehicle list). The players' first-stage inputs are taken from `applied`.
Observation make_observation(const game::GpgProblem& car, const solver::AlmIterate& solution,
                             const std::vector<Eigen::Vector2d>& applied);

class KktLearningProblem final : public solver::Problem {
 public:
  using Dual = game::Jet<double, 1>;

  /// What is learned and how the learning problem is posed.
  struct Options {
    std::vector<int> learned;        ///< indices into θ of the inferred parameters
    int observations = 1;            ///< L: observations in the problem, newest first
    double regularization = 0.5;     ///< ξ in ξ‖θ − θ_t‖²
    double constraint_scale = 10.0;  ///< s: every learning constraint is multiplied by it

    /// Empty when valid for a game with `parameter_count` parameters, else the
    /// field and why ("learning.observations = 0 is out of range: >= 1").
    std::string check(std::size_t parameter_count) const;
  };

  /// Throws std::invalid_argument naming the field when the options are invalid.
  KktLearningProblem(std::shared_ptr<const game::GameDefinition> def,
                     std::shared_ptr<const game::GameLayout> layout, Options options);

  const Options& options() const { return options_; }

  /// θ_t (full vector) and the observations, newest first (count = observations()).
  void set_data(const std::vector<double>& theta_now, const std::vector<const Observation*>& obs);

  int observations() const { return static_cast<int>(blocks_.size()); }
  /// The warm start z₀ of the data: θ_t, the plans without their first stage,
  /// μ = max(0, −y) (negate_multipliers) or max(0, y) (the authors' code), μb = 0.
  Vec warm_start(bool negate_multipliers) const;
  /// Sets the bound multipliers μb of z: for inputs on a bound the value that
  /// cancels their stationarity residual (≥ 0), zero for the others.
  void fit_bound_multipliers(rvec z);
  /// Pins to zero (by their box, and in z) the multipliers of the constraints that
  /// are inactive at z by more than `threshold`: road constraints with h_i > threshold
  /// and input bounds with hb_i > threshold. Their KKT multipliers are zero (the
  /// complementarity s·μ_i·h_i = 0 forces them there), but as free variables they
  /// make the problem stiff: each costs a penalty term of curvature (s·h_i)²σ_i that
  /// the solver must resolve before it can move θ. The others are freed again, so
  /// the call decides afresh for every update. Returns how many are pinned.
  int pin_inactive_multipliers(rvec z, double threshold);
  /// θ with the learned entries taken from z.
  std::vector<double> parameters(crvec z) const;

  // --- solver::Problem ---
  solver::ProblemDimensions dimensions() const override { return dims_; }
  const solver::Box& variable_bounds() const override { return z_box_; }
  const solver::Box& constraint_bounds() const override { return c_box_; }
  double eval_f(crvec z) override;
  void eval_grad_f(crvec z, rvec grad) override;
  void eval_g(crvec z, rvec g) override;
  void eval_grad_g_prod(crvec z, crvec y, rvec out) override;
  double eval_f_g_h(crvec z, rvec g, rvec h) override;
  void eval_grad_lagrangian(crvec z, crvec y, crvec v, rvec grad, rvec work) override;
  /// Gauss–Newton: the objective's model is 2J_rᵀJ_r + 2ξI_θ with r = ∇_uL (linear
  /// in θ, μ, μb); each product costs two forward-over-reverse sweeps and two
  /// adjoint sweeps per observation.
  bool provides_gauss_newton_products() const override { return true; }
  void eval_gauss_newton_prod(crvec z, crvec v, crvec w_g, crvec w_h, rvec out) override;

  /// ‖∇_u L‖ of observation l at z (a diagnostic: how well z explains it).
  double stationarity_residual(crvec z, int l);
  /// r = ∇_u L of observation l at z (all the game's inputs).
  const Vec& stationarity_vector(crvec z, int l);

 private:
  struct Block {
    Block(game::GpgEvaluator<double> e, game::GpgEvaluator<Dual> d)
        : eval(std::move(e)), dual(std::move(d)) {}
    game::GpgEvaluator<double> eval;
    game::GpgEvaluator<Dual> dual;
    const Observation* obs = nullptr;
    Index z_offset = 0;  // start of (u_rest, μ, μb) of this block in z
    Vec u, r, h_coll, v_coll, y_road, w_road, h_road,
        g_work;  // double work: n, n, p, p, m, m, m, n
    std::vector<Dual> u_d, grad_d, h_coll_d, v_coll_d, y_road_d, g_road_d;
    std::vector<Dual> features_d;
    // Gauss–Newton products: ∇_uΦ_j of the learned parameters (n × learned) at the
    // residual point, and work vectors (n, n, n, m).
    Eigen::MatrixXd feature_grads;
    Vec du, jr_v, work_n, jh_du;
  };

  // Residuals r of every block at z, unless z is the point of the last call.
  void update_residuals(crvec z);
  // u of block b from z: observed first inputs + the completion.
  void assemble_inputs(Block& b, crvec z) const;
  void fill_theta(crvec z, std::vector<double>& theta) const;
  // r = ∇_u L of block b at z; returns ‖r‖². Leaves h_road in the block.
  double residual(Block& b, crvec z, const std::vector<double>& theta);
  // Gradient of ‖r‖² with respect to z's entries of block b and θ (accumulated).
  void add_residual_gradient(Block& b, crvec z, const std::vector<double>& theta, rvec grad);
  // One forward-over-reverse sweep at block b's u seeded along `direction` (size n):
  // leaves ∇²_uu(L without the box term)·direction in grad_d and J_h·direction in
  // g_road_d (the dual parts).
  void dual_sweep(Block& b, const std::vector<double>& theta, const Vec& direction);
  // ∇_uΦ_j of the learned parameters at the residual point (cached with it).
  void update_feature_gradients();
  void constraints(Block& b, crvec z, rvec c, Index c_offset) const;
  void add_constraint_gradient(Block& b, crvec z, const std::vector<double>& theta, crvec y,
                               Index c_offset, rvec grad);

  std::shared_ptr<const game::GameDefinition> def_;
  std::shared_ptr<const game::GameLayout> layout_;
  Options options_;
  const solver::Box* inputs_ =
      nullptr;  // the game's variable box (in layout_), for the completion and hb
  // Whether entry i of u has both bounds finite: only those have a box term hb_i
  // (the separators of the exact collision model are free).
  std::vector<bool> bounded_;
  double box_slope(Index i, double u) const {
    return bounded_[static_cast<std::size_t>(i)] ? inputs_->upper[i] + inputs_->lower[i] - 2 * u
                                                 : 0.0;
  }
  double box_product(Index i, double u) const {
    return bounded_[static_cast<std::size_t>(i)] ? (inputs_->upper[i] - u) * (u - inputs_->lower[i])
                                                 : 0.0;
  }
  std::vector<double> theta_now_;
  std::vector<Block> blocks_;
  std::vector<Index> first_stage_;  // indices of u that are observed (first stage of each player)
  std::vector<Index> free_;         // indices of u that are decided (the others)
  Index n_free_ = 0;
  solver::ProblemDimensions dims_;
  solver::Box z_box_, c_box_;
  std::vector<double> theta_work_;
  Vec g_work_{Vec(0)}, h_none_{Vec(0)};
  Vec residual_z_;
  double residual_sum_ = 0.0;
  bool residuals_valid_ = false;
  bool feature_gradients_valid_ = false;
  std::vector<double> theta_shift_;
  Vec y_gauss_newton_;
};

}  // namespace gpgstack::learning
