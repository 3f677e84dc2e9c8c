#pragma once
// CPU time of the calling thread. On a shared, loaded machine the wall time of a computation mostly
// measures waiting for a core; the thread's CPU time measures the computation.

#include <ctime>

namespace ompl_kino_ro::core {

/// Seconds of CPU time the calling thread has used (CLOCK_THREAD_CPUTIME_ID).
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace ompl_kino_ro::core
