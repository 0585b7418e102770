#pragma once
// Statistics of round-trip times: median, p99 by nearest rank and max, pooled
// over all rounds of a case or per round (whose spread shows the machine's noise).
#include "case_result.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace gpgstack::transport::bench {

struct Stats {
  double median = NAN, p99 = NAN, max = NAN;
  std::size_t n = 0;
};

/// NaN statistics (n = 0) for no values.
Stats stats(std::vector<double> v);

/// The round trips of all rounds of a case.
std::vector<double> pooled(const CaseResult& r);

/// The median of each round of a case, in round order.
std::vector<double> round_medians(const CaseResult& r);

}  // namespace gpgstack::transport::bench
