#include "metrics_server.hpp"

#include <httplib.h>

#include <atomic>
#include <stdexcept>

namespace gpgstack::telemetry {

MetricsServer::MetricsServer(const std::string& address, int port, Render render)
    : server_(std::make_unique<httplib::Server>()) {
  server_->Get("/metrics",
               [render = std::move(render)](const httplib::Request&, httplib::Response& response) {
                 response.set_content(render(), "text/plain; version=0.0.4; charset=utf-8");
               });
  server_->Get("/", [](const httplib::Request&, httplib::Response& response) {
    response.set_content("gpgstack telemetry: see /metrics\n", "text/plain");
  });
  // Two worker threads are plenty for a scraper or two, and keep the process small.
  server_->new_task_queue = [] { return new httplib::ThreadPool(2); };
  port_ = port == 0 ? server_->bind_to_any_port(address) : port;
  if (port_ <= 0 || (port != 0 && !server_->bind_to_port(address, port)))
    throw std::runtime_error("cannot bind the metrics endpoint to " + address + ":" +
                             std::to_string(port) + " (address not on this host, or port in use)");
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

MetricsServer::~MetricsServer() {
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace gpgstack::telemetry
