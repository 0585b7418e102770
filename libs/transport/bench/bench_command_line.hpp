#pragma once
// The benchmark's command line. The pong role's options are hidden from --help:
// only the ping starts a pong (this executable with --pong), never a person.
#include "bench_options.hpp"

#include <CLI/CLI.hpp>

namespace gpgstack::transport::bench {

/// Gives `app` the benchmark's description and all its options, bound to `o`.
void configure_command_line(CLI::App& app, Options& o);

}  // namespace gpgstack::transport::bench
