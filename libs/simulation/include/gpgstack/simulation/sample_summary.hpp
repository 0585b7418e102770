#pragma once
// Mean, p99 (the sorted sample at index ⌊0.99·n⌋) and max of a run's per-step samples (solve times,
// evaluations): the figures the experiment tool and the speed benchmark print.
#include <vector>

namespace gpgstack::simulation {

struct SampleSummary {
  double mean = 0, p99 = 0, max = 0;
};

/// Zeros for no samples.
SampleSummary summarize(std::vector<double> samples);

}  // namespace gpgstack::simulation
