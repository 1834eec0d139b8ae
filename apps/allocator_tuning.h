#pragma once
// glibc returns freed heap to the system as soon as 128 KiB are free at the top, and takes it
// back page by page on the next allocation. Solvers that allocate and free profiles in a loop
// (the continuum models on fine grids) then spend most of their time in page faults: 3200 cells
// measured 0.32 ms per local-law prediction instead of 0.026 ms. Keeping 16 MiB of slack removes
// that; peak memory is unchanged.
#include <malloc.h>

namespace nlgran::apps {

inline void keep_heap_slack() {
  mallopt(M_TOP_PAD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
}

}  // namespace nlgran::apps
