#pragma once
// A service's counters declared once: each entry names the counter's telemetry
// figure, the member it is kept in and what it counts. The service's report sets
// its figures from the table, its closing log line lists them, and the table in
// services/README.md is checked against it (services/common/tests), so that a
// counter cannot be reported under one name and documented under another.
#include "gpgstack/service/telemetry_figures.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace gpgstack::service {

/// A count (of events since the start).
template <class Counters>
struct Counter {
  std::string_view figure;
  std::uint64_t Counters::*member;
  std::string_view meaning;
};

/// A measured value (the last or the largest of something).
template <class Counters>
struct Gauge {
  std::string_view figure;
  double Counters::*member;
  std::string_view meaning;
};

/// Sets every figure of the tables from `c`.
template <class Counters, std::size_t N, std::size_t M>
void set_figures(TelemetryFigures& figures, const Counters& c,
                 const std::array<Counter<Counters>, N>& counters,
                 const std::array<Gauge<Counters>, M>& gauges) {
  for (const Counter<Counters>& e : counters)
    figures.set(e.figure, static_cast<double>(c.*e.member));
  for (const Gauge<Counters>& e : gauges) figures.set(e.figure, c.*e.member);
}

/// The Markdown table of the counters and gauges (services/README.md's):
/// | figure | kind | meaning |.
template <class Counters, std::size_t N, std::size_t M>
std::string counters_markdown(const std::array<Counter<Counters>, N>& counters,
                              const std::array<Gauge<Counters>, M>& gauges) {
  std::string out = "| figure | kind | meaning |\n|---|---|---|\n";
  for (const Counter<Counters>& e : counters)
    out += "| `" + std::string(e.figure) + "` | count | " + std::string(e.meaning) + " |\n";
  for (const Gauge<Counters>& e : gauges)
    out += "| `" + std::string(e.figure) + "` | ms or count | " + std::string(e.meaning) + " |\n";
  return out;
}

}  // namespace gpgstack::service
