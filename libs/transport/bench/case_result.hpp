#pragma once
// What a case gathers over all rounds; the statistics, the table and the exit
// code are made from it.
#include "bench_api.hpp"
#include "vendor_pairs.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gpgstack::transport::bench {

struct CaseResult {
  std::vector<std::vector<double>> rounds;  ///< µs per measured round trip, per round
  std::int64_t lost = 0;                    ///< warm-up and measured round trips without echo
  std::int64_t late = 0;                    ///< echoes that arrived after their timeout
  std::vector<std::string> failures;
};

/// One (vendor pair, API) combination and what it gathered.
struct Case {
  const Pair* pair;
  Api api;
  CaseResult result;
};

}  // namespace gpgstack::transport::bench
