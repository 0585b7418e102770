#pragma once
// A line chart as an SVG document: axes with round ticks, one polyline per series
// and a legend. Enough for the telemetry report's latency-over-time and
// trajectory plots, and simple to check in a test (one <polyline> per series,
// every point inside the plot area).
#include <string>
#include <vector>

namespace gpgstack::telemetry {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;
  /// A dot at the last point (where a vehicle ended; a parked one is only a dot).
  bool mark_end = false;
};

struct PlotOptions {
  std::string title, x_label, y_label;
  int width = 900, height = 480;
  /// Axes start at 0 when the data are positive (latencies), instead of fitting.
  bool y_from_zero = false;
  /// One metre is as long on both axes (trajectories); the plot area keeps its size.
  bool equal_aspect = false;
};

/// The plot area inside the SVG: series are drawn inside it.
struct PlotArea {
  double left = 70, top = 40, right = 0, bottom = 0;
};
PlotArea plot_area(const PlotOptions& options);

std::string render_svg(const PlotOptions& options, const std::vector<PlotSeries>& series);

/// "Round" tick values covering [lo, hi]: steps of 1, 2 or 5 × 10^k, about `count`.
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

}  // namespace gpgstack::telemetry
