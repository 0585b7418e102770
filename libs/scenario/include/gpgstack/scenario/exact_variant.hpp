#pragma once
// A scene written for the paper's product form, with the exact collision model
// instead: the settings of merging.exact.yaml (separating lines, 0.3 m margin,
// the side guide with its defaults, the quadratic penalty starting at 10 since the
// separators' violations are in metres) and, optionally, every pair of vehicles
// with a player in it listed, as a user who does not prune pairs by hand would.
// For the benchmarks of the queue scale family, which exists in the product form.
#include "gpgstack/scenario/scenario.hpp"

namespace gpgstack::scenario {

struct ExactVariantOptions {
  double margin = 0.3;  ///< m, as merging.exact.yaml
  double initial_penalty = 10.0;
  /// s, the GPG's realtime cap (whole call and inner solves), as merging.exact.yaml:
  /// 9000 evaluations of the exact model take about 0.15 s on the 2-core machine.
  double max_time = 0.15;  ///< the quadratic penalty's start, as merging.exact.yaml
  bool every_pair = true;  ///< list every pair with a player in it
};

Scenario exact_variant(Scenario scene, const ExactVariantOptions& options = {});

}  // namespace gpgstack::scenario
