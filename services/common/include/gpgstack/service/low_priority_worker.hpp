#pragma once
// Runs work on one thread of its own at a higher nice value (lower priority) than
// the caller, and waits for it. For work that must be done but has no deadline of
// its own and should not take the CPU from a process that has one: perception
// replay simulates the human drivers this way, so that on a small machine the
// planner's solve, started by the same world state, gets the CPU first.
//
//   LowPriorityWorker humans(10);
//   humans.run([&] { sim.plan_humans(); });   // blocks until done
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace gpgstack::service {

class LowPriorityWorker {
 public:
  /// `nice`: the thread's nice value (0 … 19; 0 keeps the caller's priority);
  /// `cpu`: the CPU it runs on (−1: wherever the caller may run).
  explicit LowPriorityWorker(int nice, int cpu = -1);
  ~LowPriorityWorker();
  LowPriorityWorker(const LowPriorityWorker&) = delete;
  LowPriorityWorker& operator=(const LowPriorityWorker&) = delete;

  /// Runs `job` on the worker thread and returns when it is done; an exception it
  /// throws is rethrown here.
  void run(const std::function<void()>& job);
  /// What setting the nice value did, for the log.
  const std::string& setup() const { return setup_; }

 private:
  void loop(int nice, int cpu);

  std::mutex mutex_;
  std::condition_variable changed_;
  const std::function<void()>* job_ = nullptr;
  bool done_ = false, stop_ = false, started_ = false;
  std::exception_ptr error_;
  std::string setup_;
  std::thread thread_;
};

}  // namespace gpgstack::service
