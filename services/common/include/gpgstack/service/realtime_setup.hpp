#pragma once
// Real-time settings a service may ask for: locked memory (mlockall), SCHED_FIFO
// priority and a CPU. Each returns what happened in one line for the log; without
// the privilege (CAP_IPC_LOCK, CAP_SYS_NICE, an rlimit) the call fails, the line
// says so, and the service runs on without it.
#include <string>
#include <thread>

namespace gpgstack::service {

struct SetupResult {
  bool ok = false;
  std::string message;
};

/// mlockall(MCL_CURRENT | MCL_FUTURE).
SetupResult lock_memory();
/// SCHED_FIFO at `priority` (1 … 99) for the thread.
SetupResult set_realtime_priority(std::thread::native_handle_type thread, int priority);
/// The calling thread's nice value (−20 … 19), inherited by the threads it creates
/// afterwards. Raising it (lower priority) needs no privilege; lowering it below the
/// current value needs CAP_SYS_NICE or RLIMIT_NICE.
SetupResult set_nice(int nice);
/// The calling thread back to normal (SCHED_OTHER) scheduling at `nice`: for a
/// thread of a process whose other threads inherited SCHED_FIFO.
SetupResult set_normal_scheduling(int nice);
/// Pins the thread to `cpu`.
SetupResult pin_to_cpu(std::thread::native_handle_type thread, int cpu);

}  // namespace gpgstack::service
