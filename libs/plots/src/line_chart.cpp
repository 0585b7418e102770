#include "gpgstack/plots/line_chart.hpp"

#include "gpgstack/plots/svg_text.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace gpgstack::plots {
namespace {

// A colour-blind-safe palette (Okabe–Ito), cycled.
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#000000", "#F0E442"};

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void settle() {
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  }
};

std::string document_start(double width, double height) {
  const std::string w = svg_number(width), h = svg_number(height);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n"
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

/// One chart as a <g class="plot">, translated by `offset_x`.
std::string chart_group(const PlotOptions& o, const std::vector<PlotSeries>& series,
                        double offset_x) {
  const PlotArea a = plot_area(o);
  Range xr, yr;
  for (const PlotSeries& s : series) {
    for (const double v : s.x) xr.add(v);
    for (const double v : s.y) yr.add(v);
  }
  xr.settle();
  if (o.y_range) {
    yr.lo = o.y_range->first, yr.hi = o.y_range->second;
  } else {
    if (o.y_from_zero && yr.lo > 0) yr.lo = 0;
    yr.settle();
    if (!o.equal_aspect) yr.hi += 0.05 * (yr.hi - yr.lo);  // headroom above the highest point
  }
  const double w = a.right - a.left, h = a.bottom - a.top;
  if (o.equal_aspect) {  // widen the range that is short for its side
    const double scale = std::max((xr.hi - xr.lo) / w, (yr.hi - yr.lo) / h);
    const double xc = 0.5 * (xr.lo + xr.hi), yc = 0.5 * (yr.lo + yr.hi);
    xr.lo = xc - 0.5 * scale * w, xr.hi = xc + 0.5 * scale * w;
    yr.lo = yc - 0.5 * scale * h, yr.hi = yc + 0.5 * scale * h;
  }
  const auto px = [&](double x) { return a.left + (x - xr.lo) / (xr.hi - xr.lo) * w; };
  const auto py = [&](double y) {
    return a.bottom - (std::clamp(y, yr.lo, yr.hi) - yr.lo) / (yr.hi - yr.lo) * h;
  };

  std::string g =
      "<g class=\"plot\"" +
      (offset_x != 0 ? " transform=\"translate(" + svg_number(offset_x) + ",0)\"" : std::string()) +
      ">\n";
  g += "<text x=\"" + svg_number(a.left) + "\" y=\"24\" font-size=\"15\">" + svg_escape(o.title) +
       "</text>\n";
  for (const double t : nice_ticks(xr.lo, xr.hi)) {  // grid and ticks
    const std::string x = svg_number(px(t));
    g += "<line x1=\"" + x + "\" y1=\"" + svg_number(a.top) + "\" x2=\"" + x + "\" y2=\"" +
         svg_number(a.bottom) + "\" stroke=\"#ddd\"/>\n";
    g += "<text class=\"xtick\" x=\"" + x + "\" y=\"" + svg_number(a.bottom + 16) +
         "\" text-anchor=\"middle\">" + tick_label(t) + "</text>\n";
  }
  for (const double t : nice_ticks(yr.lo, yr.hi)) {
    const std::string y = svg_number(py(t));
    g += "<line x1=\"" + svg_number(a.left) + "\" y1=\"" + y + "\" x2=\"" + svg_number(a.right) +
         "\" y2=\"" + y + "\" stroke=\"#ddd\"/>\n";
    g += "<text class=\"ytick\" x=\"" + svg_number(a.left - 6) + "\" y=\"" + svg_number(py(t) + 4) +
         "\" text-anchor=\"end\">" + tick_label(t) + "</text>\n";
  }
  g += "<rect x=\"" + svg_number(a.left) + "\" y=\"" + svg_number(a.top) + "\" width=\"" +
       svg_number(w) + "\" height=\"" + svg_number(h) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  g += "<text x=\"" + svg_number(a.left + w / 2) + "\" y=\"" + svg_number(a.bottom + 36) +
       "\" text-anchor=\"middle\">" + svg_escape(o.x_label) + "</text>\n";
  g += "<text transform=\"translate(18," + svg_number(a.top + h / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + svg_escape(o.y_label) + "</text>\n";
  for (std::size_t i = 0; i < series.size(); ++i) {  // series and legend
    const PlotSeries& s = series[i];
    const std::string colour = s.colour.empty() ? kPalette[i % std::size(kPalette)] : s.colour;
    const std::string dash = s.dashed ? " stroke-dasharray=\"6 4\"" : "";
    g += "<polyline class=\"series\" data-label=\"" + svg_escape(s.name) +
         "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"" + dash + " points=\"";
    for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      g += svg_number(px(s.x[k])) + "," + svg_number(py(s.y[k])) + " ";
    }
    g += "\"/>\n";
    if (s.mark_end && !s.x.empty() && !s.y.empty() && std::isfinite(s.x.back()) &&
        std::isfinite(s.y.back()))
      g += "<circle cx=\"" + svg_number(px(s.x.back())) + "\" cy=\"" + svg_number(py(s.y.back())) +
           "\" r=\"4\" fill=\"" + colour + "\"/>\n";
    const double ly = a.top + 10 + 18.0 * static_cast<double>(i);
    g += "<line x1=\"" + svg_number(a.right + 12) + "\" y1=\"" + svg_number(ly) + "\" x2=\"" +
         svg_number(a.right + 36) + "\" y2=\"" + svg_number(ly) + "\" stroke=\"" + colour +
         "\" stroke-width=\"2\"" + dash + "/>\n";
    g += "<text x=\"" + svg_number(a.right + 42) + "\" y=\"" + svg_number(ly + 4) + "\">" +
         svg_escape(s.name) + "</text>\n";
  }
  return g + "</g>\n";
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo) || !std::isfinite(hi - lo)) return {lo};  // a fixed range of one value
  const double raw = (hi - lo) / std::max(count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(t);
  return ticks;
}

PlotArea plot_area(const PlotOptions& o) {
  // Room for the title above, tick labels and axis labels left and below, and the
  // legend on the right.
  return {70, 40, static_cast<double>(o.width - o.legend_width - 20),
          static_cast<double>(o.height) - 50};
}

std::string line_chart_svg(const PlotOptions& options, const std::vector<PlotSeries>& series) {
  return document_start(options.width, options.height) + chart_group(options, series, 0) +
         "</svg>\n";
}

std::string line_charts_svg(
    const std::vector<std::pair<PlotOptions, std::vector<PlotSeries>>>& charts) {
  double width = 0, height = 0;
  for (const auto& [options, series] : charts) {
    width += options.width;
    height = std::max(height, static_cast<double>(options.height));
  }
  std::string svg = document_start(width, height);
  double offset = 0;
  for (const auto& [options, series] : charts) {
    svg += chart_group(options, series, offset);
    offset += options.width;
  }
  return svg + "</svg>\n";
}

}  // namespace gpgstack::plots
