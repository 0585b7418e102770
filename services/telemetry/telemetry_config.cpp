#include "telemetry_config.hpp"

#include "gpgstack/config/node.hpp"

#include <arpa/inet.h>

namespace gpgstack::telemetry {

TelemetryConfig load_telemetry_config(const std::string& path) {
  const config::Document doc = config::Document::load(path);
  config::Map m = doc.root().map();
  TelemetryConfig c;
  if (auto v = m.optional("scenario")) c.scenario = v->text();
  if (auto v = m.optional("http_bind")) c.http_bind = v->text();
  if (auto v = m.optional("http_port")) c.http_port = v->int_in(-1, 65535);
  if (auto v = m.optional("deadline_ms"))
    c.deadline = std::chrono::milliseconds(v->int_in(1, 60000));
  if (auto v = m.optional("summary_period_ms"))
    c.summary_period = std::chrono::milliseconds(v->int_in(100, 3600000));
  if (auto v = m.optional("record_flush_ms"))
    c.record_flush_period = std::chrono::milliseconds(v->int_in(10, 60000));
  if (auto v = m.optional("max_samples"))
    c.max_samples = static_cast<std::size_t>(v->integer_in(100, 100000000));
  if (auto v = m.optional("metrics_window_samples"))
    c.metrics_window = static_cast<std::size_t>(v->integer_in(10, 100000000));
  if (auto v = m.optional("processing_nice")) c.processing_nice = v->int_in(0, 19);
  if (auto v = m.optional("arrival_priority")) c.arrival_priority = v->int_in(0, 99);
  if (auto v = m.optional("record")) c.record = v->text();
  if (auto v = m.optional("report_dir")) c.report_dir = v->text();
  m.finish();
  if (const std::string e = check(c); !e.empty()) doc.root().fail(e);
  return c;
}

std::string check(const TelemetryConfig& c) {
  in_addr address{};
  if (inet_pton(AF_INET, c.http_bind.c_str(), &address) != 1)
    return "http_bind '" + c.http_bind + "' is not an IPv4 address";
  if (c.http_port < -1 || c.http_port > 65535) return "http_port must be -1 … 65535";
  if (c.deadline.count() <= 0) return "deadline_ms must be positive";
  if (c.summary_period.count() < 100) return "summary_period_ms must be at least 100";
  if (c.record_flush_period.count() < 10) return "record_flush_ms must be at least 10";
  if (c.max_samples < 100) return "max_samples must be at least 100";
  if (c.metrics_window < 10) return "metrics_window_samples must be at least 10";
  if (c.processing_nice < 0 || c.processing_nice > 19) return "processing_nice must be 0 … 19";
  if (c.arrival_priority < 0 || c.arrival_priority > 99) return "arrival_priority must be 0 … 99";
  return {};
}

}  // namespace gpgstack::telemetry
