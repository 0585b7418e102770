#pragma once
// Line charts as SVG: axes with round ticks, one polyline per series
// (class="series", data-label=its name) and a legend; one chart per <g
// class="plot">. A document holds one chart or several side by side, so tests can
// count charts and series and read every point back.
//
//   std::string svg = line_chart_svg({.title = "Latency", .x_label = "s", .y_label = "ms"},
//                                    {{.name = "state → plan", .x = t, .y = ms}});
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gpgstack::plots {

struct PlotSeries {
  std::string name{};
  std::vector<double> x{}, y{};  ///< points (x[k], y[k]); non-finite points are skipped
  bool dashed = false;
  /// A dot at the last point (where a vehicle ended; a parked one is only a dot).
  bool mark_end = false;
  /// Stroke colour; empty: the next of a colour-blind-safe palette (Okabe–Ito).
  std::string colour{};
};

struct PlotOptions {
  std::string title{}, x_label{}, y_label{};
  int width = 900, height = 480;  ///< of one chart, px
  int legend_width = 150;         ///< px right of the plot area for the legend
  /// The y axis covers exactly this range (values outside are clamped); otherwise
  /// it fits the data with 5 % headroom.
  std::optional<std::pair<double, double>> y_range{};
  /// Axes start at 0 when the data are positive (latencies), instead of fitting.
  bool y_from_zero = false;
  /// One unit is as long on both axes (trajectories); the plot area keeps its size.
  bool equal_aspect = false;
};

/// The plot area inside a chart placed at (0, 0): series are drawn inside it.
struct PlotArea {
  double left = 0, top = 0, right = 0, bottom = 0;
};
PlotArea plot_area(const PlotOptions& options);

/// One chart as an SVG document.
std::string line_chart_svg(const PlotOptions& options, const std::vector<PlotSeries>& series);

/// Charts side by side in one document, each with its own options and series.
std::string line_charts_svg(
    const std::vector<std::pair<PlotOptions, std::vector<PlotSeries>>>& charts);

/// "Round" tick values covering [lo, hi]: steps of 1, 2 or 5 × 10^k, about `count`.
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

}  // namespace gpgstack::plots
