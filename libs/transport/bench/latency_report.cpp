#include "latency_report.hpp"

#include "latency_stats.hpp"

#include "gpgstack/transport/vendor.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace gpgstack::transport::bench {

std::string num(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

bool report_results(const std::vector<Case>& cases, const Options& o, double elapsed) {
  // The table: one row per pair.
  std::printf(
      "Round-trip time in microseconds, pooled over rounds (median, p99 by nearest rank, max)\n\n");
  std::printf("%-20s | %-31s | %-31s | %s\n", "", "   ours (gpgstack transport)",
              "       raw vendor API", "  ours/raw");
  std::printf("%-20s | %7s %7s %8s %6s | %7s %7s %8s %6s | %6s %6s\n", "pair (ping <-> pong)",
              "median", "p99", "max", "lost", "median", "p99", "max", "lost", "median", "p99");
  std::printf("%s\n", std::string(20 + 3 + 31 + 3 + 31 + 3 + 13, '-').c_str());
  bool ok = true;
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw std::runtime_error("cannot write " + o.csv);
    csv << "pair,ping,pong,message,count,rounds,ours_median_us,ours_p99_us,ours_max_us,"
           "ours_lost,ours_round_medians_us,raw_median_us,raw_p99_us,raw_max_us,raw_lost,"
           "raw_round_medians_us,ratio_median,ratio_p99\n";
  }
  auto join = [](const std::vector<double>& v, const char* sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + num("%.1f", v[i]);
    return s;
  };
  for (std::size_t i = 0; i < cases.size(); i += 2) {
    const Case& ours = cases[i];
    const Case& raw = cases[i + 1];
    const Stats a = stats(pooled(ours.result));
    const Stats b = stats(pooled(raw.result));
    const double rm = a.median / b.median, rp = a.p99 / b.p99;
    std::printf("%-20s | %7s %7s %8s %6lld | %7s %7s %8s %6lld | %6s %6s\n", ours.pair->label,
                num("%.1f", a.median).c_str(), num("%.1f", a.p99).c_str(),
                num("%.1f", a.max).c_str(), static_cast<long long>(ours.result.lost),
                num("%.1f", b.median).c_str(), num("%.1f", b.p99).c_str(),
                num("%.1f", b.max).c_str(), static_cast<long long>(raw.result.lost),
                num("%.2f", rm).c_str(), num("%.2f", rp).c_str());
    if (csv.is_open())
      csv << ours.pair->tag << ',' << gt::to_string(ours.pair->ping) << ','
          << gt::to_string(ours.pair->pong) << ',' << o.message << ',' << o.count << ',' << o.rounds
          << ',' << num("%.2f", a.median) << ',' << num("%.2f", a.p99) << ',' << num("%.2f", a.max)
          << ',' << ours.result.lost << ',' << join(round_medians(ours.result), ";") << ','
          << num("%.2f", b.median) << ',' << num("%.2f", b.p99) << ',' << num("%.2f", b.max) << ','
          << raw.result.lost << ',' << join(round_medians(raw.result), ";") << ','
          << num("%.3f", rm) << ',' << num("%.3f", rp) << '\n';
  }
  std::printf("\nPer-round medians (us), in round order\n");
  for (std::size_t i = 0; i < cases.size(); i += 2)
    std::printf("%-20s | ours %-24s | raw %s\n", cases[i].pair->label,
                join(round_medians(cases[i].result), " / ").c_str(),
                join(round_medians(cases[i + 1].result), " / ").c_str());

  std::int64_t late = 0;
  for (const Case& c : cases) {
    late += c.result.late;
    const Stats st = stats(pooled(c.result));
    const std::size_t expected =
        static_cast<std::size_t>(o.count) * static_cast<std::size_t>(o.rounds);
    if (c.result.lost > 0 || !c.result.failures.empty() || st.n != expected) ok = false;
    for (const std::string& f : c.result.failures)
      std::printf("FAILED %s %s: %s\n", c.pair->tag, to_string(c.api), f.c_str());
    if (c.result.lost > 0)
      std::printf("LOST   %s %s: %lld round trip(s) without echo within %d ms\n", c.pair->tag,
                  to_string(c.api), static_cast<long long>(c.result.lost), o.rtt_timeout_ms);
  }
  std::printf("\n%s: %s, %lld late echo(es), %.1f s\n", ok ? "OK" : "FAILED",
              ok ? "no round trip lost" : "see above", static_cast<long long>(late), elapsed);
  if (csv.is_open()) std::printf("CSV written to %s\n", o.csv.c_str());
  return ok;
}

}  // namespace gpgstack::transport::bench
