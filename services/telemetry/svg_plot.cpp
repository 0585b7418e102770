#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gpgstack::telemetry {
namespace {

// A colour-blind-safe palette (Okabe–Ito), cycled.
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#000000", "#F0E442"};

std::string escape_xml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

std::string tick_label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return text;
}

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

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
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
  return {70, 40, static_cast<double>(o.width) - 170, static_cast<double>(o.height) - 50};
}

std::string render_svg(const PlotOptions& o, const std::vector<PlotSeries>& series) {
  const PlotArea a = plot_area(o);
  Range xr, yr;
  for (const PlotSeries& s : series) {
    for (const double v : s.x) xr.add(v);
    for (const double v : s.y) yr.add(v);
  }
  if (o.y_from_zero && yr.lo > 0) yr.lo = 0;
  xr.settle();
  yr.settle();
  if (!o.equal_aspect) yr.hi += 0.05 * (yr.hi - yr.lo);  // headroom above the highest point
  const double w = a.right - a.left, h = a.bottom - a.top;
  if (o.equal_aspect) {  // widen the range that is short for its side
    const double scale = std::max((xr.hi - xr.lo) / w, (yr.hi - yr.lo) / h);
    const double xc = 0.5 * (xr.lo + xr.hi), yc = 0.5 * (yr.lo + yr.hi);
    xr.lo = xc - 0.5 * scale * w, xr.hi = xc + 0.5 * scale * w;
    yr.lo = yc - 0.5 * scale * h, yr.hi = yc + 0.5 * scale * h;
  }
  const auto px = [&](double x) { return a.left + (x - xr.lo) / (xr.hi - xr.lo) * w; };
  const auto py = [&](double y) { return a.bottom - (y - yr.lo) / (yr.hi - yr.lo) * h; };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(o.width) +
                    "\" height=\"" + std::to_string(o.height) + "\" viewBox=\"0 0 " +
                    std::to_string(o.width) + " " + std::to_string(o.height) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + number(a.left) + "\" y=\"24\" font-size=\"15\">" + escape_xml(o.title) +
         "</text>\n";
  // Grid and ticks.
  for (const double t : nice_ticks(xr.lo, xr.hi)) {
    const std::string x = number(px(t));
    svg += "<line x1=\"" + x + "\" y1=\"" + number(a.top) + "\" x2=\"" + x + "\" y2=\"" +
           number(a.bottom) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + x + "\" y=\"" + number(a.bottom + 16) + "\" text-anchor=\"middle\">" +
           tick_label(t) + "</text>\n";
  }
  for (const double t : nice_ticks(yr.lo, yr.hi)) {
    const std::string y = number(py(t));
    svg += "<line x1=\"" + number(a.left) + "\" y1=\"" + y + "\" x2=\"" + number(a.right) +
           "\" y2=\"" + y + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + number(a.left - 6) + "\" y=\"" + number(py(t) + 4) +
           "\" text-anchor=\"end\">" + tick_label(t) + "</text>\n";
  }
  svg += "<rect x=\"" + number(a.left) + "\" y=\"" + number(a.top) + "\" width=\"" + number(w) +
         "\" height=\"" + number(h) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg += "<text x=\"" + number(a.left + w / 2) + "\" y=\"" + number(a.bottom + 36) +
         "\" text-anchor=\"middle\">" + escape_xml(o.x_label) + "</text>\n";
  svg += "<text transform=\"translate(18," + number(a.top + h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escape_xml(o.y_label) + "</text>\n";
  // Series and legend.
  for (std::size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    const std::string colour = kColours[i % std::size(kColours)];
    svg += "<polyline class=\"series\" data-name=\"" + escape_xml(s.name) +
           "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"" +
           (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + " points=\"";
    for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      svg += number(px(s.x[k])) + "," + number(py(s.y[k])) + " ";
    }
    svg += "\"/>\n";
    if (s.mark_end && !s.x.empty() && !s.y.empty() && std::isfinite(s.x.back()) &&
        std::isfinite(s.y.back()))
      svg += "<circle cx=\"" + number(px(s.x.back())) + "\" cy=\"" + number(py(s.y.back())) +
             "\" r=\"4\" fill=\"" + colour + "\"/>\n";
    const double ly = a.top + 10 + 18.0 * static_cast<double>(i);
    svg += "<line x1=\"" + number(a.right + 12) + "\" y1=\"" + number(ly) + "\" x2=\"" +
           number(a.right + 36) + "\" y2=\"" + number(ly) + "\" stroke=\"" + colour +
           "\" stroke-width=\"2\"" + (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
    svg += "<text x=\"" + number(a.right + 42) + "\" y=\"" + number(ly + 4) + "\">" +
           escape_xml(s.name) + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace gpgstack::telemetry
