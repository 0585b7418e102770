#pragma once
// Reading a picture back in tests: the points of every <polyline> of an SVG
// document, in document order, as the tests of the charts and of the telemetry
// report check them.
#include <array>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace gpgstack::plots::testing {

inline std::vector<std::vector<std::array<double, 2>>> polylines(const std::string& svg) {
  std::vector<std::vector<std::array<double, 2>>> out;
  const std::regex line(R"(<polyline[^>]*points="([^"]*)\")");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator();
       ++it) {
    std::vector<std::array<double, 2>> points;
    std::istringstream in((*it)[1].str());
    std::string pair;
    while (in >> pair) {
      const auto comma = pair.find(',');
      points.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
    }
    out.push_back(std::move(points));
  }
  return out;
}

}  // namespace gpgstack::plots::testing
