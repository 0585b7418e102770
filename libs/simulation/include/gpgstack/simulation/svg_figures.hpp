#pragma once
// Pictures of closed-loop runs as SVG: the scene with every vehicle's predicted
// trajectory in one GPG vehicle's plan (the paper's Figures 3 and 4), and a
// parameter estimate over time (Figure 5).
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/simulation/closed_loop.hpp"

#include <string>
#include <vector>

namespace gpgstack::simulation {

/// One scene panel: the road, every vehicle at x_t (rectangle) and, for every
/// vehicle, the states the planner `planner` predicted for it (a dotted path).
struct ScenePanel {
  std::string title;
  const StepRecord* step = nullptr;  ///< must hold plans (ClosedLoopOptions::record_plans)
  int planner = 0;                   ///< index into the game's players
  std::string frame = "green";       ///< panel border colour (the paper marks outcomes)
};

/// A grid of scene panels, `columns` wide, covering x ∈ [x_min, x_max].
std::string scene_grid_svg(const game::GameDefinition& def, const std::vector<ScenePanel>& panels,
                           int columns, double x_min, double x_max, const std::string& title);

/// Named series y(t) on shared axes.
struct Series {
  std::string label;
  std::vector<double> values;  ///< one per step
  std::string colour = "black";
  bool dashed = false;
};

/// Line plots, one panel per group of series (e.g. the courteous and the stubborn
/// human), with a common y range [y_min, y_max].
std::string line_plots_svg(const std::vector<std::pair<std::string, std::vector<Series>>>& panels,
                           const std::string& x_label, const std::string& y_label, double y_min,
                           double y_max);

/// The vehicle colours by name (red, yellow, blue, white, …); grey otherwise.
std::string vehicle_colour(const std::string& name);

}  // namespace gpgstack::simulation
