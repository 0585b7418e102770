#include "solve_worker.hpp"

#include <pthread.h>

namespace gpgstack::planner {

SolveWorker::SolveWorker(PlannerCore& core, InjectedDelay delay)
    : core_(core), delay_(delay), thread_([this] { loop(); }) {
  // Named for top -H, perf and the allocation test.
  pthread_setname_np(thread_.native_handle(), "gpgstack-solve");
}

SolveWorker::~SolveWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  job_ready_.notify_all();
  thread_.join();
}

void SolveWorker::submit(SolveJob& job) {
  {
    std::lock_guard lock(mutex_);
    std::swap(job_, job);
    has_job_ = true;
  }
  job_ready_.notify_one();
}

bool SolveWorker::wait(std::uint64_t cycle, std::chrono::steady_clock::time_point until,
                       SolveResult& out) {
  std::unique_lock lock(mutex_);
  const bool ready =
      result_ready_.wait_until(lock, until, [&] { return has_result_ && result_.cycle == cycle; });
  if (ready) out = result_;
  return ready;
}

void SolveWorker::loop() {
  SolveJob job;
  SolveResult result;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      job_ready_.wait(lock, [&] { return stop_ || has_job_; });
      if (stop_) return;
      std::swap(job, job_);
      has_job_ = false;
    }
    const auto start = std::chrono::steady_clock::now();
    result.started = start;
    result.cycle = job.cycle;
    result.estimate_error.clear();
    if (job.own_change) core_.set_own_parameter(job.own_change->first, job.own_change->second);
    core_.set_shared(job.shared, job.shared_count);
    if (job.estimates) {
      try {
        core_.apply_estimates(*job.estimates);
      } catch (const std::invalid_argument& e) {
        result.estimate_error = e.what();
      }
    }
    result.error.clear();
    try {
      result.solved = core_.solve(job.state, job.cycle, job.world_stamp_ns, job.budget);
    } catch (const std::invalid_argument& e) {
      result.error = e.what();
    }
    result.injected = delay_.applies(job.cycle);
    if (result.injected) {
      ++injected_;
      std::this_thread::sleep_for(delay_.delay);
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard lock(mutex_);
      std::swap(result_, result);
      has_result_ = true;
    }
    result_ready_.notify_all();
  }
}

}  // namespace gpgstack::planner
