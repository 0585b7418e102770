#pragma once
// Stage-cost terms, composable: each is weight × feature, evaluated at stage k on
// the states after the input, x_{k+1}, and on the inputs u_k. A player's cost is its
// private terms plus the shared terms; the potential is all private terms plus the
// shared terms once, so ∂P/∂u^ν = ∂J^ν/∂u^ν (the GPG condition, Definition 1).
#include "gpgstack/game/geometry.hpp"

#include <cmath>
#include <variant>

namespace gpgstack::game {

/// A weight: θ[parameter] when parameter ≥ 0 (learnable, shareable), else constant.
struct Weight {
  int parameter = -1;
  double constant = 1.0;
};

/// weight · (py − lane_y)²: squared lateral distance to a straight lane along x.
struct LaneCost {
  int vehicle = 0;
  double lane_y = 0.0;
  Weight weight;
};

/// weight · u_i²: effort of one input of a player.
struct InputCost {
  int vehicle = 0;
  int input = 0;
  Weight weight;
};

/// weight · (desired_gap − gap)², gap = px_leader − px_follower − lr_leader −
/// lf_follower: bumper-to-bumper headway to a vehicle ahead.
struct HeadwayCost {
  int follower = 0;
  int leader = 0;
  double desired_gap = 3.0;
  Weight weight;
};

/// weight · κ·exp(−½[(Δx/σx)² + (Δy/σy)²]) with Δ the difference of the two
/// vehicles' positions: axis-aligned Gaussian proximity cost.
struct ProximityCost {
  int a = 0;
  int b = 1;
  double kappa = 4.0;
  double sigma_x = 2.0;
  double sigma_y = 1.5;
  Weight weight;
};

/// weight · (v − speed)²: keeps a vehicle near a reference speed, so that a car
/// behind a slower one has a reason to overtake it.
struct SpeedCost {
  int vehicle = 0;
  double speed = 0.0;
  Weight weight;
};

using CostTerm = std::variant<LaneCost, InputCost, HeadwayCost, ProximityCost, SpeedCost>;

/// The vehicles whose state a term reads: (first, second), −1 where unused. The
/// input a term reads, if any, belongs to `first`.
struct TermSupport {
  int first = -1;
  int second = -1;
  int input = -1;
};

inline TermSupport support(const CostTerm& term) {
  struct Visitor {
    TermSupport operator()(const LaneCost& t) const { return {t.vehicle, -1, -1}; }
    TermSupport operator()(const InputCost& t) const { return {t.vehicle, -1, t.input}; }
    TermSupport operator()(const HeadwayCost& t) const { return {t.follower, t.leader, -1}; }
    TermSupport operator()(const ProximityCost& t) const { return {t.a, t.b, -1}; }
    TermSupport operator()(const SpeedCost& t) const { return {t.vehicle, -1, -1}; }
  };
  return std::visit(Visitor{}, term);
}

inline const Weight& weight_of(const CostTerm& term) {
  return std::visit([](const auto& t) -> const Weight& { return t.weight; }, term);
}

/// The feature (the term without its weight). xa and xb are the states of
/// support().first and .second, u the input of .first (when the term reads one);
/// shapes of the two vehicles for the headway.
template <class T>
T feature(const CostTerm& term, const T* xa, const T* xb, const T* u, const VehicleShape& sa,
          const VehicleShape& sb) {
  using std::exp;
  if (const auto* t = std::get_if<LaneCost>(&term)) {
    const T d = xa[1] - T(t->lane_y);
    return d * d;
  }
  if (const auto* t = std::get_if<InputCost>(&term)) {
    return u[t->input] * u[t->input];
  }
  if (const auto* t = std::get_if<HeadwayCost>(&term)) {
    const T d = T(t->desired_gap) - (xb[0] - xa[0] - T(sb.lr) - T(sa.lf));
    return d * d;
  }
  if (const auto* t = std::get_if<SpeedCost>(&term)) {
    const T d = xa[3] - T(t->speed);
    return d * d;
  }
  const auto& t = std::get<ProximityCost>(term);
  const T dx = (xa[0] - xb[0]) / T(t.sigma_x);
  const T dy = (xa[1] - xb[1]) / T(t.sigma_y);
  return T(t.kappa) * exp(T(-0.5) * (dx * dx + dy * dy));
}

/// Adds scale·∂feature/∂xa to ga (4), ·∂/∂xb to gb (4) and ·∂/∂u to gu, with the
/// arguments of feature(); closed-form derivatives of each term.
template <class T>
void add_feature_gradient(const CostTerm& term, const T* xa, const T* xb, const T* u,
                          const VehicleShape& sa, const VehicleShape& sb, const T& scale, T* ga,
                          T* gb, T* gu) {
  using std::exp;
  if (const auto* t = std::get_if<LaneCost>(&term)) {
    ga[1] += scale * T(2.0) * (xa[1] - T(t->lane_y));
    return;
  }
  if (const auto* t = std::get_if<InputCost>(&term)) {
    gu[t->input] += scale * T(2.0) * u[t->input];
    return;
  }
  if (const auto* t = std::get_if<HeadwayCost>(&term)) {
    const T d = T(t->desired_gap) - (xb[0] - xa[0] - T(sb.lr) - T(sa.lf));
    ga[0] += scale * T(2.0) * d;
    gb[0] -= scale * T(2.0) * d;
    return;
  }
  if (const auto* t = std::get_if<SpeedCost>(&term)) {
    ga[3] += scale * T(2.0) * (xa[3] - T(t->speed));
    return;
  }
  const auto& t = std::get<ProximityCost>(term);
  const T dx = (xa[0] - xb[0]) / T(t.sigma_x);
  const T dy = (xa[1] - xb[1]) / T(t.sigma_y);
  const T f = T(t.kappa) * exp(T(-0.5) * (dx * dx + dy * dy));
  const T gx = -scale * f * dx / T(t.sigma_x), gy = -scale * f * dy / T(t.sigma_y);
  ga[0] += gx;
  ga[1] += gy;
  gb[0] -= gx;
  gb[1] -= gy;
}

/// The weight's value for parameter vector θ.
template <class Theta>
double weight_value(const Weight& w, const Theta& theta) {
  return w.parameter >= 0 ? theta[static_cast<std::size_t>(w.parameter)] : w.constant;
}

}  // namespace gpgstack::game
