#pragma once
// The pong role: the child process the ping starts for each case (this executable
// with --pong). It echoes until the ping stops it, and never outlives the ping.
#include "bench_api.hpp"
#include "bench_options.hpp"
#include "ping_pong_sides.hpp"

#include "gpgstack/transport/vendor.hpp"

#include <memory>

namespace gpgstack::transport::bench {

/// make_pong<T> (ping_pong_factory.hpp) for the message type of the run.
using PongFactory = std::unique_ptr<PongSide> (*)(gt::Vendor vendor, Api api, const Setup& s);

/// Runs the pong that --pong asks for (made by `make`) until SIGTERM, SIGINT or
/// SIGHUP. Exit code: 0 stopped cleanly, 2 setup failed, 3 the parent is not
/// --parent-pid, 4 not stopped within --child-timeout, 5 echoes failed to write.
int run_pong(const Options& o, PongFactory make);

}  // namespace gpgstack::transport::bench
