#pragma once
// What one run of the benchmark is told (bench_command_line.cpp parses it). The
// ping starts every pong with the part of its own options the pong needs, plus
// the pong role's internal ones.
#include <string>
#include <vector>

namespace gpgstack::transport::bench {

struct Options {
  int count = 1000;
  int rounds = 3;
  int warmup = 50;
  std::string message = "plan";
  std::string qos = "bench";
  std::string csv;
  std::vector<std::string> only;
  int domain = 0;
  int rtt_timeout_ms = 1000;
  int match_timeout_s = 20;
  int case_timeout_s = 90;
  bool verbose = false;
  // --pong role (internal)
  std::vector<std::string> pong;
  std::string topic_prefix;
  long parent_pid = 0;
  int child_timeout_s = 0;
};

}  // namespace gpgstack::transport::bench
