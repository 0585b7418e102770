#include "latency_series.hpp"

#include <algorithm>
#include <cmath>

namespace gpgstack::telemetry {

void LatencySeries::add(double time_s, double value_ms) {
  if (count_ == 0 || value_ms > max_) max_ = value_ms;
  ++count_;
  sum_ += value_ms;
  if (capacity_ == 0) return;
  if (samples_.size() >= capacity_)  // the older half goes; the storage stays
    samples_.erase(samples_.begin(),
                   samples_.begin() + static_cast<std::ptrdiff_t>((samples_.size() + 1) / 2));
  samples_.push_back({static_cast<float>(time_s), static_cast<float>(value_ms)});
}

void LatencySeries::preallocate() {
  const std::size_t kept = samples_.size();
  samples_.resize(capacity_);  // written: the pages are resident now, not one by one later
  samples_.resize(kept);
}

namespace {
/// The nearest-rank q-quantile (0 < q ≤ 1) of `sorted` (ascending, not empty).
double nearest_rank(const std::vector<double>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}
}  // namespace

Percentiles LatencySeries::percentiles() const { return over(0); }

Percentiles LatencySeries::recent_percentiles(std::size_t window) const {
  return over(samples_.size() > window ? samples_.size() - window : 0);
}

Percentiles LatencySeries::over(std::size_t first) const {
  Percentiles p;
  p.count = count_;
  p.kept = samples_.size() - first;
  p.capped = count_ > samples_.size();
  if (count_ == 0) return p;
  p.sum = sum_;
  p.mean = sum_ / static_cast<double>(count_);
  p.max = max_;  // the whole run's
  if (first >= samples_.size()) return p;
  std::vector<double> sorted(samples_.size() - first);
  std::transform(samples_.begin() + static_cast<std::ptrdiff_t>(first), samples_.end(),
                 sorted.begin(), [](const Sample& s) { return static_cast<double>(s.value_ms); });
  std::sort(sorted.begin(), sorted.end());
  p.p50 = nearest_rank(sorted, 0.5);
  p.p90 = nearest_rank(sorted, 0.9);
  p.p99 = nearest_rank(sorted, 0.99);
  p.p999 = nearest_rank(sorted, 0.999);
  return p;
}

}  // namespace gpgstack::telemetry
