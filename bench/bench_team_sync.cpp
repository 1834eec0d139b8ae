// What a step's synchronisation costs two threads, without the work: the engine opens one OpenMP
// region per step and passes two phases between its threads with spin waits (dem/team_progress.h:
// after the drift every thread waits for the other, before the reduction the second waits for the
// first). This times that empty step, and the same step on a persistent thread of our own that
// spins on a ticket between steps instead of libgomp's region start and end: the most a team of
// our own could save per step (docs/performance.md, "Threads").
//   bench_team_sync [--steps N] [--repeats R]
// Prints, for each, the median over the repeats of the wall time per step. The own-thread team
// runs first, before libgomp starts its threads (with OMP_WAIT_POLICY=active, set here as nlgran
// sets it, an idle libgomp thread spins and would take a core from ours).
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "apps/openmp_wait_policy.h"
#include "dem/team_progress.h"

namespace {

[[noreturn]] void bad(const std::string& what) {
  std::fprintf(stderr, "bench_team_sync: %s\n", what.c_str());
  std::exit(2);
}

long number(const char* text, const char* option, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi)
    bad(std::string(option) + ": '" + text + "' is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

using nlgran::dem::TeamProgress;

/// The engine's three phases with their waits (Engine::run_phases, empty phases), thread t.
void phases(TeamProgress& p, std::uint64_t base, int t) {
  p.done(t, base, 1);  // drift
  p.wait(1 - t, base, 1);
  p.done(t, base, 2);  // forces
  if (t == 1) p.wait(0, base, 2);
  p.done(t, base, 3);  // reduction
}

/// ns per step: one OpenMP region of two threads per step.
double openmp_steps(long n) {
  TeamProgress p(2);
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < n; ++s) {
    const std::uint64_t base = p.begin();
#pragma omp parallel num_threads(2)
    phases(p, base, omp_get_thread_num());
  }
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / double(n);
}

/// ns per step: a thread of our own spins on a ticket per step; the caller waits for its end.
double own_thread_steps(long n) {
  TeamProgress p(2);
  alignas(64) std::atomic<std::int64_t> ticket{-1};
  alignas(64) std::atomic<std::int64_t> finished{-1};
  std::thread other([&] {
    for (long s = 0; s < n; ++s) {
      while (ticket.load(std::memory_order_acquire) < s) {
      }
      phases(p, std::uint64_t(3 * s), 1);
      finished.store(s, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < n; ++s) {
    ticket.store(s, std::memory_order_release);
    phases(p, std::uint64_t(3 * s), 0);
    while (finished.load(std::memory_order_acquire) < s) {
    }
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / double(n);
  other.join();
  return ns;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  nlgran::apps::ensure_active_openmp_wait(argv);
  long n = 200000, repeats = 5;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (k + 1 >= argc) bad(arg + ": needs a value (options: --steps N --repeats R)");
    if (arg == "--steps") {
      n = number(argv[++k], "--steps", 1000, 100000000);
    } else if (arg == "--repeats") {
      repeats = number(argv[++k], "--repeats", 1, 1000);
    } else {
      bad("unknown option " + arg + " (options: --steps N --repeats R)");
    }
  }
  if (std::thread::hardware_concurrency() < 2) bad("this machine has one CPU: no second thread to wait for");
  std::vector<double> own, omp;
  for (long r = 0; r < repeats; ++r) own.push_back(own_thread_steps(n));
  for (long r = 0; r < repeats; ++r) omp.push_back(openmp_steps(n));
  std::printf("empty step of two threads, median of %ld x %ld steps: OpenMP region %.0f ns (%.0f-%.0f), own thread %.0f ns (%.0f-%.0f)\n",
              repeats, n, median(omp), *std::min_element(omp.begin(), omp.end()), *std::max_element(omp.begin(), omp.end()),
              median(own), *std::min_element(own.begin(), own.end()), *std::max_element(own.begin(), own.end()));
  return 0;
}
