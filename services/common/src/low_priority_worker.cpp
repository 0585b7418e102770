#include "gpgstack/service/low_priority_worker.hpp"

#include "gpgstack/service/realtime_setup.hpp"

#include <pthread.h>

namespace gpgstack::service {

LowPriorityWorker::LowPriorityWorker(int nice, int cpu)
    : thread_([this, nice, cpu] { loop(nice, cpu); }) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return started_; });
}

LowPriorityWorker::~LowPriorityWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void LowPriorityWorker::loop(int nice, int cpu) {
  // The nice value and CPU of the thread only: the caller's other threads keep theirs.
  const SetupResult r =
      nice > 0 ? set_nice(nice) : SetupResult{true, "nice unchanged (the caller's)"};
  const SetupResult pinned =
      cpu >= 0 ? pin_to_cpu(pthread_self(), cpu) : SetupResult{true, "on any CPU"};
  std::unique_lock lock(mutex_);
  setup_ = r.message + ", " + pinned.message;
  started_ = true;
  changed_.notify_all();
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || job_ != nullptr; });
    if (stop_) return;
    const std::function<void()>* job = job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job)();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    job_ = nullptr;
    error_ = error;
    done_ = true;
    changed_.notify_all();
  }
}

void LowPriorityWorker::run(const std::function<void()>& job) {
  std::unique_lock lock(mutex_);
  job_ = &job;
  done_ = false;
  changed_.notify_all();
  changed_.wait(lock, [&] { return done_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace gpgstack::service
