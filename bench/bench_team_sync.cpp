// What a step's synchronisation costs two threads, and what the grains on the boundary between
// them add: the engine gives its team one job per step and passes three phases between its
// threads with spin waits (dem/team_progress.h: after the drift every thread waits for the other,
// before the reduction the second waits for the first). This times that step without the work,
// once on the engine's team (dem/thread_team.h: a persistent thread that spins on a ticket
// between jobs), once in one OpenMP region per step, as the engine ran it before it had a team of
// its own. With --boundary-grains G it moves what G grains of thread 1 that thread 0's rows reach
// cost the engine: thread 1 writes 7 values of each in its drift (x, y, vx, vy, the end
// velocities, omega), thread 0 reads them in its force pass and adds 3 (fx, fy, torque) into
// thread 1's arrays, which thread 1 reads and zeroes in its reduction (docs/performance-log.md,
// "Threads").
//   bench_team_sync [--steps N] [--repeats R] [--boundary-grains G]
// Prints, for each, the median over the repeats of the wall time per step. The team runs first,
// before libgomp starts its threads (with OMP_WAIT_POLICY=active, set here as nlgran set it then,
// an idle libgomp thread spins and would take a core from the team's).
#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/openmp_wait_policy.h"
#include "bench/bench_options.h"
#include "dem/team_progress.h"
#include "dem/thread_team.h"

namespace {

constexpr const char* kProgram = "bench_team_sync";
[[noreturn]] void bad(const std::string& what) { nlgran::bench::bad(kProgram, what); }

using nlgran::dem::TeamProgress;

/// Thread 1's grains that thread 0's rows reach: 7 arrays it writes in its drift, 3 force arrays
/// thread 0 adds to (each in its own allocation, as the engine's arrays).
struct Boundary {
  explicit Boundary(long grains) : state(7, std::vector<double>(std::size_t(grains), 1.0)), force(3, std::vector<double>(std::size_t(grains), 0.0)) {}
  std::vector<std::vector<double>> state, force;
  double sink = 0;  ///< what thread 1 read of the forces (kept, so that the passes stay)
};

/// The engine's three phases with their waits (Engine::run_phases), thread t, step s.
void phases(TeamProgress& p, std::uint64_t base, int t, Boundary& b, long s) {
  if (t == 1)  // drift
    for (auto& a : b.state)
      for (double& v : a) v += 1e-9 * double(s);
  p.done(t, base, 1);
  p.wait(1 - t, base, 1);
  if (t == 0) {  // forces
    for (std::size_t i = 0; i < b.force[0].size(); ++i) {
      double f = 0;
      for (const auto& a : b.state) f += a[i];
      for (auto& a : b.force) a[i] += f;
    }
  }
  p.done(t, base, 2);
  if (t == 1) {  // reduction
    p.wait(0, base, 2);
    for (auto& a : b.force)
      for (double& v : a) b.sink += v, v = 0;
  }
  p.done(t, base, 3);
}

/// ns per step: one OpenMP region of two threads per step.
double openmp_steps(long n, Boundary& b) {
  TeamProgress p(2);
  bool team_of_two = true;
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < n && team_of_two; ++s) {
    const std::uint64_t base = p.begin();
#pragma omp parallel num_threads(2)
    {
      if (omp_get_num_threads() == 2) {
        phases(p, base, omp_get_thread_num(), b, s);
      } else {
        team_of_two = false;  // alone, a thread would wait for the other for ever
      }
    }
  }
  if (!team_of_two) bad("OpenMP gave a team of one thread (OMP_THREAD_LIMIT, OMP_DYNAMIC?): nothing to time");
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / double(n);
}

/// ns per step: the engine's own team (dem/thread_team.h), one job per step.
double team_steps(long n, Boundary& b) {
  TeamProgress p(2);
  nlgran::dem::ThreadTeam team(2);
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < n; ++s) {
    const std::uint64_t base = p.begin();
    team.run([&](int t) { phases(p, base, t, b, s); });
  }
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / double(n);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  nlgran::bench::ensure_active_openmp_wait(argv);
  long n = 200000, repeats = 5, grains = 0;
  nlgran::bench::parse_options(kProgram, argc, argv,
                               {{"--steps", &n, 1000, 100000000}, {"--repeats", &repeats, 1, 1000},
                                {"--boundary-grains", &grains, 0, 1000000}},
                               "--steps N --repeats R --boundary-grains G");
  cpu_set_t mask;  // two threads spinning on one CPU would take time slices, not round trips
  if (sched_getaffinity(0, sizeof mask, &mask) != 0 || CPU_COUNT(&mask) < 2)
    bad("this process may run on one CPU only: no second thread to wait for");
  std::vector<double> team, omp;
  Boundary b(grains);
  for (long r = 0; r < repeats; ++r) team.push_back(team_steps(n, b));
  for (long r = 0; r < repeats; ++r) omp.push_back(openmp_steps(n, b));
  if (!std::isfinite(b.sink)) bad("the boundary's sums are not finite");
  std::printf("a step of two threads without work, %ld boundary grains, median of %ld x %ld steps: OpenMP region %.0f ns (%.0f-%.0f), the engine's team %.0f ns (%.0f-%.0f)\n",
              grains, repeats, n, median(omp), *std::min_element(omp.begin(), omp.end()), *std::max_element(omp.begin(), omp.end()),
              median(team), *std::min_element(team.begin(), team.end()), *std::max_element(team.begin(), team.end()));
  return 0;
}
