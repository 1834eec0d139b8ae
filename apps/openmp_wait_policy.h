#pragma once
// The DEM step forks two short parallel regions per time step (~50-100 us apart). With libgomp's
// default wait policy the idle thread goes to sleep between them, and on this class of
// (virtualised) machine waking it costs as much as the work: 2-thread speedup 1.3 instead of 1.7.
// libgomp reads OMP_WAIT_POLICY only when it loads, so we set it and re-execute the program once,
// before anything else happens. A user's own OMP_WAIT_POLICY is respected.
#include <unistd.h>

#include <cstdlib>

namespace nlgran::apps {

inline void ensure_active_openmp_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  ::setenv("OMP_WAIT_POLICY", "active", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then run with the default policy
}

}  // namespace nlgran::apps
