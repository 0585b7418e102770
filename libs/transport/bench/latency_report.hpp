#pragma once
// The results of a run on stdout: the table of ours against raw per vendor pair,
// the per-round medians, every failure and loss, and the verdict; and the same
// numbers as CSV with --csv, for comparing runs.
#include "bench_options.hpp"
#include "case_result.hpp"

#include <string>
#include <vector>

namespace gpgstack::transport::bench {

/// `v` printed with `format`; "-" for NaN (no round trip measured).
std::string num(const char* format, double v);

/// Prints the report of `cases` (ours and raw of each pair, in that order, pair
/// after pair), run in `elapsed` seconds. True when no round trip was lost and
/// no case failed. Throws std::runtime_error when the CSV file cannot be written.
bool report_results(const std::vector<Case>& cases, const Options& o, double elapsed);

}  // namespace gpgstack::transport::bench
