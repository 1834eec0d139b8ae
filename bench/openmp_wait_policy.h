#pragma once
// For bench_team_sync's OpenMP regions, timed as the engine ran them until it had a team of its
// own (dem/thread_team.h): with libgomp's default wait policy the idle thread sleeps between
// regions, and on this class of (virtualised) machine waking it cost as much as a step's work.
// libgomp reads OMP_WAIT_POLICY only when it loads, so we set it and re-execute the program once,
// before anything else happens. A user's own OMP_WAIT_POLICY is respected.
// With OMP_PROC_BIND set, libgomp has already bound this thread to its first place when main
// starts, and an exec would keep that one place's CPUs as the whole process's: the new process
// would see one core (--threads limited to 1). So the CPUs of all places are restored first.
#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <cstdlib>

#include "dem/thread_team.h"

namespace nlgran::bench {

inline void ensure_active_openmp_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  ::setenv("OMP_WAIT_POLICY", "active", 1);
  if (omp_get_proc_bind() != omp_proc_bind_false && omp_get_num_places() > 0) {
    cpu_set_t all;
    CPU_ZERO(&all);
    for (int p = 0; p < omp_get_num_places(); ++p) nlgran::dem::add_place_cpus(p, all);
    if (CPU_COUNT(&all) > 0) ::sched_setaffinity(0, sizeof all, &all);  // on failure: as before
  }
  ::execv("/proc/self/exe", argv);  // returns only on failure: then run with the default policy
}

}  // namespace nlgran::bench
