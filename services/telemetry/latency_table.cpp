// gpgstack-latency-table: the latency benchmark's table, from telemetry's records.
//
//   gpgstack-latency-table cyclonedds=a/record.gpgrec,b/record.gpgrec fastdds=c/record.gpgrec
//
// Each argument is one row: a label, '=', and the record files of its runs, whose
// messages are replayed (with the times telemetry received them) through the
// telemetry service's own measurements (TelemetryCore) and pooled. A row gives
// end-to-end latency world state → plan received (median, p99, max) next to the
// solve time of the solved cycles, the margin e2e p99 − solve p99 against the
// target of 2 ms, and the hop latencies. Exit 2 for a file that is not a record.
#include "telemetry_core.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace gpgstack;

namespace {

struct Row {
  std::string label;
  std::vector<std::string> files;
};

Row parse_row(const std::string& arg) {
  Row row;
  std::string files = arg;
  if (const auto eq = arg.find('='); eq != std::string::npos) {
    row.label = arg.substr(0, eq);
    files = arg.substr(eq + 1);
  }
  std::istringstream in(files);
  for (std::string f; std::getline(in, f, ',');)
    if (!f.empty()) row.files.push_back(f);
  if (row.files.empty()) throw std::runtime_error("'" + arg + "' names no record file");
  if (row.label.empty()) row.label = row.files.front();
  return row;
}

/// The percentiles of the first vehicle's series (the benchmark's scenario has
/// one planner), pooled over the row's runs.
telemetry::Percentiles first(const std::map<std::string, telemetry::LatencySeries>& series) {
  return series.empty() ? telemetry::Percentiles{} : series.begin()->second.percentiles();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::puts(
        "usage: gpgstack-latency-table LABEL=RECORD[,RECORD...]...  (telemetry's record.gpgrec)");
    return argc < 2 ? 2 : 0;
  }
  // Every file is read before anything is printed: a bad one ends with its error only.
  std::vector<std::pair<Row, telemetry::TelemetryCore>> rows;
  for (int i = 1; i < argc; ++i) {
    try {
      Row row = parse_row(argv[i]);
      telemetry::TelemetryCore core({});
      for (const std::string& file : row.files) {
        records::RecordReader in(file);
        while (std::optional<records::RecordEntry> e = in.next()) core.observe(*e);
        if (in.error()) throw std::runtime_error(in.error()->message);
      }
      rows.emplace_back(std::move(row), std::move(core));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gpgstack-latency-table: %s\n", e.what());
      return 2;
    }
  }
  std::printf(
      "End-to-end latency, world state stamp -> plan received (ms), next to the solve time "
      "of the solved cycles; target: e2e p99 <= solve p99 + 2 ms\n");
  std::printf(
      "%-12s %5s %5s | %7s %7s %7s | %7s %7s %7s | %7s %-4s | %7s %7s | %7s %7s | %7s %7s\n", "run",
      "runs", "plans", "e2e p50", "p99", "max", "solve50", "p99", "max", "p99 gap", "<=2",
      "state50", "p99", "plan50", "p99", "est50", "p99");
  for (const auto& [row, core] : rows) {
    using telemetry::Hop;
    const telemetry::Percentiles e2e = first(core.hop(Hop::WorldStateToPlan));
    const telemetry::Percentiles solve = first(core.solve_ms());
    const telemetry::Percentiles state = first(core.hop(Hop::WorldStateTransit));
    const telemetry::Percentiles plan = first(core.hop(Hop::PlanTransit));
    const telemetry::Percentiles est = first(core.hop(Hop::EstimatesTransit));
    const double gap = e2e.p99 - solve.p99;
    std::printf(
        "%-12s %5zu %5llu | %7.3f %7.3f %7.3f | %7.3f %7.3f %7.3f | %7.3f %-4s | %7.3f %7.3f "
        "| %7.3f %7.3f | %7.3f %7.3f\n",
        row.label.c_str(), row.files.size(), static_cast<unsigned long long>(e2e.count), e2e.p50,
        e2e.p99, e2e.max, solve.p50, solve.p99, solve.max, gap, gap <= 2.0 ? "yes" : "no",
        state.p50, state.p99, plan.p50, plan.p99, est.p50, est.p99);
  }
  std::printf(
      "state: perception -> telemetry; plan: planner publish -> telemetry; est: learner "
      "publish -> telemetry (percentiles pooled over the runs, nearest rank)\n");
  return 0;
}
