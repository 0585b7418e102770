#include "gpgstack/service/realtime_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gpgstack::service {
namespace {
std::string why(int error) {
  return std::string(std::strerror(error)) +
         (error == EPERM ? " (needs the privilege: run as root or with the capability)" : "");
}
}  // namespace

SetupResult lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {true, "memory locked (mlockall)"};
  const int e = errno;
  return {false, "cannot lock memory: " + why(e) + "; running without"};
}

SetupResult set_realtime_priority(std::thread::native_handle_type thread, int priority) {
  sched_param p{};
  p.sched_priority = priority;
  if (const int e = pthread_setschedparam(thread, SCHED_FIFO, &p); e != 0)
    return {false, "cannot set SCHED_FIFO priority " + std::to_string(priority) + ": " + why(e) +
                       "; running with normal scheduling"};
  return {true, "SCHED_FIFO priority " + std::to_string(priority)};
}

SetupResult set_nice(int nice) {
  // PRIO_PROCESS with the thread id: on Linux a nice value belongs to a thread.
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  if (setpriority(PRIO_PROCESS, tid, nice) == 0) return {true, "nice " + std::to_string(nice)};
  const int e = errno;
  return {false, "cannot set nice " + std::to_string(nice) + ": " + why(e) + "; running at nice " +
                     std::to_string(getpriority(PRIO_PROCESS, tid))};
}

SetupResult set_normal_scheduling(int nice) {
  sched_param p{};
  p.sched_priority = 0;
  if (const int e = pthread_setschedparam(pthread_self(), SCHED_OTHER, &p); e != 0)
    return {false, "cannot return to normal scheduling: " + why(e)};
  return set_nice(nice);
}

SetupResult pin_to_cpu(std::thread::native_handle_type thread, int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (cpu < 0 || cpu >= CPU_SETSIZE)
    return {false, "cpu " + std::to_string(cpu) + " is out of range"};
  CPU_SET(cpu, &set);
  if (const int e = pthread_setaffinity_np(thread, sizeof(set), &set); e != 0)
    return {false,
            "cannot pin to cpu " + std::to_string(cpu) + ": " + why(e) + "; running unpinned"};
  return {true, "pinned to cpu " + std::to_string(cpu)};
}

}  // namespace gpgstack::service
