#include "process_samples.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gpgstack::telemetry {

std::map<std::string, ProcessSeries> read_process_samples(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::map<std::string, ProcessSeries> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || (n == 1 && line.rfind("time_s", 0) == 0)) continue;
    std::stringstream row(line);
    std::string t, name, pid, cpu, rss;
    if (!std::getline(row, t, ',') || !std::getline(row, name, ',') ||
        !std::getline(row, pid, ',') || !std::getline(row, cpu, ',') || !std::getline(row, rss))
      throw std::runtime_error(path + ":" + std::to_string(n) +
                               ": expected time_s,process,pid,cpu_s,rss_kb");
    try {
      ProcessSeries& s = out[name];
      s.time_s.push_back(std::stod(t));
      s.cpu_s.push_back(std::stod(cpu));
      s.rss_mb.push_back(std::stod(rss) / 1024.0);
    } catch (const std::logic_error&) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": not a number in '" + line + "'");
    }
  }
  return out;
}

ProcessFigures process_figures(const ProcessSeries& s, double warmup_s) {
  ProcessFigures f;
  const std::size_t n = s.time_s.size();
  if (n == 0) return f;
  if (n > 1 && s.time_s.back() > s.time_s.front())
    f.cpu_percent_mean =
        100.0 * (s.cpu_s.back() - s.cpu_s.front()) / (s.time_s.back() - s.time_s.front());
  for (std::size_t i = 1; i < n; ++i)
    if (s.time_s[i] > s.time_s[i - 1])
      f.cpu_percent_max = std::max(f.cpu_percent_max, 100.0 * (s.cpu_s[i] - s.cpu_s[i - 1]) /
                                                          (s.time_s[i] - s.time_s[i - 1]));
  f.rss_mb_end = s.rss_mb.back();
  f.rss_mb_max = *std::max_element(s.rss_mb.begin(), s.rss_mb.end());
  // After the warm-up: least squares of RSS over time.
  const double t0 = s.time_s.front() + warmup_s;
  double st = 0, sr = 0, stt = 0, str = 0;
  std::size_t m = 0;
  bool first = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.time_s[i] < t0) continue;
    if (first) {
      f.rss_mb_start = s.rss_mb[i];
      first = false;
    }
    st += s.time_s[i];
    sr += s.rss_mb[i];
    stt += s.time_s[i] * s.time_s[i];
    str += s.time_s[i] * s.rss_mb[i];
    ++m;
  }
  if (m >= 2) {
    const double denom = static_cast<double>(m) * stt - st * st;
    if (denom > 0) f.growth_mb_per_hour = 3600.0 * (static_cast<double>(m) * str - st * sr) / denom;
    f.growth_mb = s.rss_mb.back() - f.rss_mb_start;
  }
  return f;
}

}  // namespace gpgstack::telemetry
