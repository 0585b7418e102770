#pragma once
// One measured quantity over a run (a hop's latency, a solve time), as the
// telemetry service keeps it: the newest samples up to a capacity for percentiles
// and plots (when full, the older half goes, so the samples stay in time order and
// the newest are always there), and an exact count, sum and maximum however long
// the run. Its memory is the capacity's: preallocate() takes it at once, so a
// long-running service does not grow.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gpgstack::telemetry {

/// Nearest-rank percentiles of a series (all 0 when it is empty).
struct Percentiles {
  std::uint64_t count = 0;  ///< samples seen (also beyond the capacity)
  double mean = 0, p50 = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;
  double sum = 0;
  /// The percentiles cover only the newest `kept` samples (the capacity was reached).
  bool capped = false;
  std::uint64_t kept = 0;
};

class LatencySeries {
 public:
  struct Sample {
    float time_s;    ///< since the telemetry service's first message
    float value_ms;  ///< the value, ms
  };

  explicit LatencySeries(std::size_t capacity = 500000) : capacity_(capacity) {}

  void add(double time_s, double value_ms);
  /// Takes (and touches) the memory of `capacity` samples now.
  void preallocate();
  /// Over every kept sample (the report).
  Percentiles percentiles() const;
  /// Quantiles over the newest `window` kept samples; count, sum, mean and max stay
  /// the whole run's (the live metrics: a scrape sorts a bounded number of samples, and the
  /// quantiles follow the present rather than hours of history).
  Percentiles recent_percentiles(std::size_t window) const;
  const std::vector<Sample>& samples() const { return samples_; }
  std::uint64_t count() const { return count_; }

 private:
  std::size_t capacity_;
  Percentiles over(std::size_t first) const;

  std::vector<Sample> samples_;
  std::uint64_t count_ = 0;
  double sum_ = 0, max_ = 0;
};

}  // namespace gpgstack::telemetry
