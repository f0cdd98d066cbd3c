#pragma once
// CPU time of the calling thread: the speech path's speed "on one core" (PocketSphinx and the
// synthesis run on the calling thread), unaffected by the other eval worker or other jobs
// sharing the machine, which wall time is not.
#include <ctime>

namespace likeness::eval {

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace likeness::eval
