#pragma once
// The planner's solve thread. The cycle thread hands it a world state and waits
// for the plan until the deadline; a solve that is still running then is left to
// finish (its plan is dropped: it answers an old state) while the cycle thread
// publishes the fallback. A newer job replaces a waiting one, so a slow solve never
// builds a queue.
#include "planner_core.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

namespace gpgstack::planner {

struct SolveJob {
  std::uint64_t cycle = 0;
  std::int64_t world_stamp_ns = 0;
  conversions::GameState state;  ///< the world state, converted and checked by the cycle thread
  std::optional<messages::ParameterEstimates> estimates;  ///< applied before the solve
  /// The other cars' shared values valid at the cycle, shared[0 .. shared_count)
  /// (the vector's storage is reused from job to job).
  std::vector<messages::VehicleParameters> shared;
  std::size_t shared_count = 0;
  /// This car's own parameter θ[first] changes to `second` from this cycle on.
  std::optional<std::pair<int, double>> own_change;
  std::optional<std::chrono::nanoseconds> budget;
};

struct SolveResult {
  std::uint64_t cycle = 0;
  car::SolvedPlan solved;  ///< the solve's plan, for the car to decide on (error empty)
  std::string error;       ///< why there is no plan: the solve refused the state
  double seconds = 0.0;    ///< wall time of the solve (the injected delay included)
  std::chrono::steady_clock::time_point started;  ///< when the solve thread took the job
  bool injected = false;                          ///< the injected delay was applied to this solve
  std::string estimate_error;  ///< why the job's estimates were refused, if they were
};

struct InjectedDelay {
  std::chrono::milliseconds delay{0};
  int every = 0;  ///< cycles k·every − 1 are delayed; 0: never
  bool applies(std::uint64_t cycle) const {
    return every > 0 && delay.count() > 0 && (cycle + 1) % static_cast<std::uint64_t>(every) == 0;
  }
};

class SolveWorker {
 public:
  SolveWorker(PlannerCore& core, InjectedDelay delay);
  ~SolveWorker();
  SolveWorker(const SolveWorker&) = delete;
  SolveWorker& operator=(const SolveWorker&) = delete;

  /// Queues the job (replacing one not yet started) by swapping it with the
  /// worker's spare: `job` comes back holding an older job's storage, so that the
  /// cycle thread can fill it again without allocating.
  void submit(SolveJob& job);
  /// Waits until the result of `cycle` is ready or `until` passes; copies it into
  /// `out` and returns true when ready.
  bool wait(std::uint64_t cycle, std::chrono::steady_clock::time_point until, SolveResult& out);
  /// The thread, for pinning and scheduling.
  std::thread::native_handle_type native_handle() { return thread_.native_handle(); }
  /// Solves the injected delay was applied to so far (also those whose result was
  /// never waited for).
  std::uint64_t injected() const { return injected_.load(); }

 private:
  void loop();

  PlannerCore& core_;
  InjectedDelay delay_;
  std::mutex mutex_;
  std::condition_variable job_ready_, result_ready_;
  SolveJob job_;  // the job not yet started, when has_job_
  bool has_job_ = false;
  SolveResult result_;
  bool has_result_ = false;
  bool stop_ = false;
  std::atomic<std::uint64_t> injected_{0};
  std::thread thread_;
};

}  // namespace gpgstack::planner
