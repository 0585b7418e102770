#include "prometheus_text.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace gpgstack::telemetry {
namespace {

class Exposition {
 public:
  explicit Exposition(std::size_t window) : window_(window) {}
  void family(const char* name, const char* type, const char* help) {
    out_ += "# HELP ";
    out_ += name;
    out_ += ' ';
    out_ += help;
    out_ += "\n# TYPE ";
    out_ += name;
    out_ += ' ';
    out_ += type;
    out_ += '\n';
  }
  /// name{labels} value; `labels` already formatted (k="v",...), may be empty.
  void sample(const std::string& name, const std::string& labels, double value) {
    out_ += name;
    if (!labels.empty()) out_ += '{' + labels + '}';
    char text[40];
    if (std::isnan(value))
      std::snprintf(text, sizeof text, " NaN\n");  // the format's spelling
    else if (std::isinf(value))
      std::snprintf(text, sizeof text, value > 0 ? " +Inf\n" : " -Inf\n");
    else
      std::snprintf(text, sizeof text, " %.9g\n", value);
    out_ += text;
  }
  /// A summary's quantiles, sum and count, scaled (ms → s).
  void summary(const std::string& name, const std::string& labels, const LatencySeries& series,
               double scale) {
    const Percentiles p = series.recent_percentiles(window_);
    const std::string sep = labels.empty() ? "" : ",";
    const std::pair<const char*, double> quantiles[] = {
        {"0.5", p.p50}, {"0.9", p.p90}, {"0.99", p.p99}, {"0.999", p.p999}};
    for (const auto& [q, v] : quantiles)
      sample(name, labels + sep + "quantile=\"" + q + "\"", v * scale);
    sample(name + "_sum", labels, p.sum * scale);
    sample(name + "_count", labels, static_cast<double>(p.count));
  }
  std::string take() { return std::move(out_); }

 private:
  std::size_t window_;
  std::string out_;
};

std::string label(const char* key, const std::string& value) {
  return std::string(key) + "=\"" + escape_label(value) + "\"";
}

}  // namespace

std::string escape_label(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '"')
      out += "\\\"";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

std::string render_prometheus(const TelemetryCore& core, const std::vector<ReaderCounters>& readers,
                              double uptime_s, std::size_t window) {
  Exposition e(window);
  e.family("gpgstack_latency_seconds", "summary",
           "Latency of each hop, from the stamps of the messages (whole run).");
  for (std::size_t h = 0; h < kHopCount; ++h)
    for (const auto& [vehicle, series] : core.hop(static_cast<Hop>(h)))
      e.summary("gpgstack_latency_seconds",
                label("hop", hop_name(static_cast<Hop>(h))) + "," + label("vehicle", vehicle),
                series, 1e-3);
  e.family("gpgstack_solve_seconds", "summary", "Solve time of the solved plans.");
  for (const auto& [vehicle, series] : core.solve_ms())
    e.summary("gpgstack_solve_seconds", label("vehicle", vehicle), series, 1e-3);
  e.family("gpgstack_solve_iterations", "summary", "Inner iterations of the solved plans.");
  for (const auto& [vehicle, series] : core.solve_iterations())
    e.summary("gpgstack_solve_iterations", label("vehicle", vehicle), series, 1.0);
  e.family("gpgstack_learning_seconds", "summary", "Time of the learner's updates.");
  for (const auto& [vehicle, series] : core.learning_ms())
    e.summary("gpgstack_learning_seconds", label("vehicle", vehicle), series, 1e-3);

  e.family("gpgstack_plans_total", "counter", "Plans received, by the status they carry.");
  for (const auto& [vehicle, o] : core.outcomes()) {
    const std::pair<const char*, std::uint64_t> counts[] = {{"solved", o.solved},
                                                            {"fallback_shifted", o.shifted},
                                                            {"safe_stop", o.safe_stop},
                                                            {"failed", o.failed}};
    for (const auto& [status, n] : counts)
      e.sample("gpgstack_plans_total", label("vehicle", vehicle) + "," + label("status", status),
               static_cast<double>(n));
  }
  e.family("gpgstack_plans_late_total", "counter",
           "Plans received later than the deadline after their world state's stamp.");
  for (const auto& [vehicle, o] : core.outcomes())
    e.sample("gpgstack_plans_late_total", label("vehicle", vehicle), static_cast<double>(o.late));
  e.family("gpgstack_world_states_total", "counter", "Distinct world states received.");
  e.sample("gpgstack_world_states_total", "", static_cast<double>(core.world_states()));
  e.family("gpgstack_messages_received_total", "counter", "Messages received, by topic.");
  for (const auto& [topic, n] : core.received())
    e.sample("gpgstack_messages_received_total", label("topic", topic), static_cast<double>(n));
  e.family("gpgstack_messages_rejected_total", "counter",
           "Samples telemetry's readers dropped at the edge (failed conversion or validation).");
  for (const ReaderCounters& r : readers)
    e.sample("gpgstack_messages_rejected_total", label("topic", r.topic),
             static_cast<double>(r.rejected));
  e.family("gpgstack_samples_lost_total", "counter", "Samples DDS reports lost, by topic.");
  for (const ReaderCounters& r : readers)
    e.sample("gpgstack_samples_lost_total", label("topic", r.topic),
             static_cast<double>(r.samples_lost));
  e.family("gpgstack_messages_foreign_total", "counter",
           "Valid samples telemetry's readers refused from a writer they do not accept "
           "(a second source of a single-source topic).");
  for (const ReaderCounters& r : readers)
    e.sample("gpgstack_messages_foreign_total", label("topic", r.topic),
             static_cast<double>(r.foreign));
  e.family("gpgstack_telemetry_overflow_total", "counter",
           "Entries telemetry did not keep because a bound was reached (services, figures, "
           "vehicles), and tracks thinned.");
  const TelemetryCore::Overflow& o = core.overflow();
  for (const auto& [kind, n] :
       {std::pair{"services", o.services}, std::pair{"figures", o.figures},
        std::pair{"vehicles", o.vehicles}, std::pair{"track_thinnings", o.track_thinnings}})
    e.sample("gpgstack_telemetry_overflow_total", label("kind", kind), static_cast<double>(n));
  e.family("gpgstack_service_figure", "gauge", "The last value of every figure services publish.");
  for (const auto& [service, figures] : core.figures())
    for (const auto& [name, value] : figures)
      e.sample("gpgstack_service_figure", label("service", service) + "," + label("figure", name),
               value);
  e.family("gpgstack_telemetry_uptime_seconds", "gauge", "Time since telemetry started.");
  e.sample("gpgstack_telemetry_uptime_seconds", "", uptime_s);
  return e.take();
}

}  // namespace gpgstack::telemetry
