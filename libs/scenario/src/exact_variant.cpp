#include "gpgstack/scenario/exact_variant.hpp"

namespace gpgstack::scenario {

Scenario exact_variant(Scenario scene, const ExactVariantOptions& options) {
  game::GameDefinition& g = scene.game;
  g.collision.model = game::CollisionModel::SeparatingHyperplane;
  g.collision.margin = options.margin;
  // As the reader sets it: each constraint may miss by δ on either side of the line.
  g.collision.tolerance_allowance = 2.0 * scene.solver.constraint_tolerance;
  g.collision.guide = {};
  scene.solver.quadratic_penalty.initial_penalty = options.initial_penalty;
  scene.solver.max_time = solver::Seconds(options.max_time);
  scene.solver.inner.max_time = solver::Seconds(options.max_time);
  if (options.every_pair) {
    g.collision_pairs.clear();
    const auto moves = [&](int v) {
      return g.vehicles[static_cast<std::size_t>(v)].role != game::VehicleRole::Obstacle;
    };
    const int n = static_cast<int>(g.vehicles.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (moves(a) || moves(b)) g.collision_pairs.push_back({a, b});
  }
  return scene;
}

}  // namespace gpgstack::scenario
