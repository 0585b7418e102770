#include "gpgstack/simulation/sample_summary.hpp"

#include <algorithm>
#include <numeric>

namespace gpgstack::simulation {

SampleSummary summarize(std::vector<double> v) {
  SampleSummary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.max = v.back();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
  return s;
}

}  // namespace gpgstack::simulation
