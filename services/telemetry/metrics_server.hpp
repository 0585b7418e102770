#pragma once
// The Prometheus endpoint: GET /metrics answers with what `render` returns, on an
// HTTP server (cpp-httplib) of its own thread, bound to one explicit address.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace gpgstack::telemetry {

class MetricsServer {
 public:
  using Render = std::function<std::string()>;
  /// Binds `address`:`port` (0: a free port) and starts serving; throws
  /// std::runtime_error naming the address when the bind fails.
  MetricsServer(const std::string& address, int port, Render render);
  ~MetricsServer();  // stops the server and joins its thread
  MetricsServer(const MetricsServer&) = delete;
  MetricsServer& operator=(const MetricsServer&) = delete;

  int port() const { return port_; }

 private:
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
};

}  // namespace gpgstack::telemetry
