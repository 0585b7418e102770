#include "child_process.hpp"

#include "bench_clock.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace gpgstack::transport::bench {

using namespace std::chrono_literals;

ChildProcess::ChildProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  if (const int rc = posix_spawn(&pid_, "/proc/self/exe", nullptr, nullptr, argv.data(), environ);
      rc != 0) {
    pid_ = -1;
    throw std::runtime_error(std::string("cannot start the pong process: ") + std::strerror(rc));
  }
}

std::string ChildProcess::exited() {
  if (pid_ <= 0) return ended_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    ended_ = describe(status);
  }
  return ended_;
}

std::string ChildProcess::stop() {
  if (pid_ <= 0) return ended_ == "exited with status 0" ? std::string() : ended_;
  kill(pid_, SIGTERM);
  int status = 0;
  const auto give_up = Clock::now() + 10s;
  pid_t r = 0;
  while ((r = waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < give_up)
    std::this_thread::sleep_for(5ms);
  if (r == 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
    ended_ = "did not stop within 10 s of SIGTERM; killed";
  } else {
    ended_ = describe(status);
  }
  pid_ = -1;
  return ended_ == "exited with status 0" ? std::string() : ended_;
}

std::string ChildProcess::describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

}  // namespace gpgstack::transport::bench
