#include "latency_stats.hpp"

#include <algorithm>

namespace gpgstack::transport::bench {

namespace {

double median_of_sorted(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

Stats stats(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = median_of_sorted(v);
  // Nearest rank.
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size())));
  s.p99 = v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
  s.max = v.back();
  return s;
}

std::vector<double> pooled(const CaseResult& r) {
  std::vector<double> all;
  for (const auto& round : r.rounds) all.insert(all.end(), round.begin(), round.end());
  return all;
}

std::vector<double> round_medians(const CaseResult& r) {
  std::vector<double> m;
  for (auto round : r.rounds) {
    std::sort(round.begin(), round.end());
    m.push_back(median_of_sorted(round));
  }
  return m;
}

}  // namespace gpgstack::transport::bench
