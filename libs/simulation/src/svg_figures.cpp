#include "gpgstack/simulation/svg_figures.hpp"

#include "gpgstack/game/geometry.hpp"
#include "gpgstack/plots/line_chart.hpp"
#include "gpgstack/plots/svg_text.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace gpgstack::simulation {

using plots::svg_escape;

std::string vehicle_colour(const std::string& name) {
  static const std::map<std::string, std::string> colours = {
      {"red", "#d62728"},   {"yellow", "#e6b800"}, {"blue", "#1f77b4"},
      {"white", "#f4f4f4"}, {"green", "#2ca02c"},  {"orange", "#ff7f0e"}};
  const auto it = colours.find(name);
  return it == colours.end() ? "#888888" : it->second;
}

namespace {

// World → panel pixels: x to the right, y up.
struct Frame {
  double ox, oy, scale, y_top;
  double px(double x) const { return ox + scale * x; }
  double py(double y) const { return oy + scale * (y_top - y); }
};

}  // namespace

std::string scene_grid_svg(const game::GameDefinition& def, const std::vector<ScenePanel>& panels,
                           int columns, double x_min, double x_max, const std::string& title) {
  const double panel_w = 560, margin = 12, title_h = 18;
  const double scale = panel_w / (x_max - x_min);
  const double y_top = def.road.upper_edge + 0.5, y_bottom = def.road.lower_edge - 0.5;
  const double panel_h = scale * (y_top - y_bottom) + title_h;
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const double width = columns * (panel_w + margin) + margin;
  const double height = rows * (panel_h + margin) + margin + 24;
  std::ostringstream svg;
  svg << std::fixed << std::setprecision(2);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << margin << "\" y=\"18\" font-size=\"15\">" << svg_escape(title)
      << "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const ScenePanel& panel = panels[i];
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    const double ox = margin + c * (panel_w + margin), oy = 24 + margin + r * (panel_h + margin);
    const Frame f{ox - scale * x_min, oy + title_h, scale, y_top};
    svg << "<g class=\"panel\" data-step=\"" << panel.step->step << "\">\n";
    svg << "<text x=\"" << ox << "\" y=\"" << oy + 13 << "\" font-size=\"12\">"
        << svg_escape(panel.title) << "</text>\n";
    // Road: asphalt, edges, dashed lane separators.
    svg << "<rect class=\"road\" x=\"" << ox << "\" y=\"" << f.py(def.road.upper_edge)
        << "\" width=\"" << panel_w << "\" height=\""
        << scale * (def.road.upper_edge - def.road.lower_edge) << "\" fill=\"#5a5a5a\"/>\n";
    for (std::size_t l = 0; l + 1 < def.road.lane_centres.size(); ++l) {
      const double y = 0.5 * (def.road.lane_centres[l] + def.road.lane_centres[l + 1]);
      svg << "<line x1=\"" << ox << "\" y1=\"" << f.py(y) << "\" x2=\"" << ox + panel_w
          << "\" y2=\"" << f.py(y)
          << "\" stroke=\"white\" stroke-width=\"1.5\" stroke-dasharray=\"12,10\"/>\n";
    }
    svg << "<clipPath id=\"clip" << i << "\"><rect x=\"" << ox << "\" y=\"" << oy + title_h
        << "\" width=\"" << panel_w << "\" height=\"" << panel_h - title_h << "\"/></clipPath>\n";
    svg << "<g clip-path=\"url(#clip" << i << ")\">\n";
    const StepRecord& step = *panel.step;
    // Predicted trajectories of the chosen planner, one per vehicle.
    if (panel.planner < static_cast<int>(step.plans.size())) {
      const auto& plan = step.plans[static_cast<std::size_t>(panel.planner)];
      for (std::size_t v = 0; v < plan.size(); ++v) {
        svg << "<polyline class=\"trajectory\" data-vehicle=\"" << svg_escape(def.vehicles[v].name)
            << "\" fill=\"none\" stroke=\"" << vehicle_colour(def.vehicles[v].name)
            << "\" stroke-width=\"2\" points=\"";
        for (const auto& x : plan[v]) svg << f.px(x[0]) << ',' << f.py(x[1]) << ' ';
        svg << "\"/>\n";
        for (std::size_t k = 1; k < plan[v].size(); ++k)
          svg << "<circle cx=\"" << f.px(plan[v][k][0]) << "\" cy=\"" << f.py(plan[v][k][1])
              << "\" r=\"2\" fill=\"" << vehicle_colour(def.vehicles[v].name) << "\"/>\n";
      }
    }
    // Vehicles at x_t.
    for (std::size_t v = 0; v < def.vehicles.size(); ++v) {
      const auto& x = step.states[v];
      const auto corners = game::corners<double>(x[0], x[1], x[2], def.vehicles[v].shape);
      svg << "<polygon class=\"vehicle\" data-vehicle=\"" << svg_escape(def.vehicles[v].name)
          << "\" fill=\"" << vehicle_colour(def.vehicles[v].name)
          << "\" stroke=\"black\" stroke-width=\"1\" points=\"";
      for (const auto& p : corners) svg << f.px(p[0]) << ',' << f.py(p[1]) << ' ';
      svg << "\"/>\n";
    }
    svg << "</g>\n";
    svg << "<rect x=\"" << ox << "\" y=\"" << oy + title_h << "\" width=\"" << panel_w
        << "\" height=\"" << panel_h - title_h << "\" fill=\"none\" stroke=\"" << panel.frame
        << "\" stroke-width=\"3\"/>\n</g>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string line_plots_svg(const std::vector<std::pair<std::string, std::vector<Series>>>& panels,
                           const std::string& x_label, const std::string& y_label, double y_min,
                           double y_max) {
  std::vector<std::pair<plots::PlotOptions, std::vector<plots::PlotSeries>>> charts;
  for (const auto& [title, series] : panels) {
    plots::PlotOptions options{.title = title,
                               .x_label = x_label,
                               .y_label = y_label,
                               .width = 680,
                               .height = 320,
                               .legend_width = 190,
                               .y_range = std::pair{y_min, y_max}};
    std::vector<plots::PlotSeries> lines;
    for (const Series& s : series) {
      plots::PlotSeries line{.name = s.label, .dashed = s.dashed, .colour = s.colour};
      for (std::size_t t = 0; t < s.values.size(); ++t) {
        line.x.push_back(static_cast<double>(t));
        line.y.push_back(s.values[t]);
      }
      lines.push_back(std::move(line));
    }
    charts.emplace_back(std::move(options), std::move(lines));
  }
  return plots::line_charts_svg(charts);
}

}  // namespace gpgstack::simulation
