// The PS driver: reproducibility for a seed and thread count, and pressure control; the
// engine's threading (its team of threads, progress waits between phases).
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "core/scene.h"
#include "dem/contact_law.h"
#include "dem/grains.h"
#include "dem/simulation.h"
#include "dem/team_progress.h"
#include "dem/thread_team.h"

namespace {
nlgran::Scene small_scene(std::uint64_t seed) {
  nlgran::Scene s;
  s.geometry = nlgran::Geometry::plane_shear;
  s.seed = seed;
  s.box.height = 12;
  s.box.length = 12;
  s.drive.inertial_number = 0.05;
  s.run.warmup = 2;
  s.run.duration = 4;
  s.measure.msd_origins = 10;
  return s;
}

std::vector<double> final_state(const nlgran::Scene& scene, int threads) {
  const auto sim = nlgran::dem::make_simulation(scene, threads);
  sim->drive_steps(3000);
  const auto& g = sim->grains();
  std::vector<double> state;
  for (std::size_t i = 0; i < g.size(); ++i) {
    state.push_back(g.x[i]);
    state.push_back(g.vy[i]);
    state.push_back(g.omega[i]);
  }
  state.push_back(sim->extent());
  return state;
}
}  // namespace

TEST_CASE("a run is identical for a seed and thread count", "[plane-shear][determinism]") {
  for (int threads : {1, 2}) {
    INFO("threads " << threads);
    const auto a = final_state(small_scene(5), threads);
    const auto b = final_state(small_scene(5), threads);
    REQUIRE(a.size() == b.size());
    CHECK(a == b);  // bitwise
  }
  CHECK(final_state(small_scene(5), 1) != final_state(small_scene(6), 1));
}

TEST_CASE("two engines of two threads each, run at once, give the runs of one alone", "[plane-shear][determinism][threads]") {
  // Each engine has its own team (dem/thread_team.h): nothing is shared between two runs in one
  // process (the Python module, a test), and four threads on fewer cores only take turns.
  const auto alone = final_state(small_scene(5), 2);
  std::vector<double> first, second;
  std::thread other([&] { second = final_state(small_scene(5), 2); });
  first = final_state(small_scene(5), 2);
  other.join();
  CHECK(first == alone);  // bitwise
  CHECK(second == alone);
  CHECK(alone != final_state(small_scene(5), 1));  // a different row split sums differently
}

TEST_CASE("a team runs every part once, each on its own thread, and wakes after sleeping", "[threads]") {
  // Part 0 runs on the caller; run() returns when every part has, with its writes visible. Between
  // jobs the workers spin, then sleep (after 20 ms idle): a job after a pause must still run.
  constexpr int kThreads = 3;
  nlgran::dem::ThreadTeam team(kThreads);
  REQUIRE(team.threads() == kThreads);
  std::vector<int> slot(kThreads, -1);
  std::vector<std::thread::id> who(kThreads);
  int stale = 0, shared = 0;
  auto job = [&](int r) {
    team.run([&](int t) { slot[std::size_t(t)] = r, who[std::size_t(t)] = std::this_thread::get_id(); });
    for (int t = 0; t < kThreads; ++t) {
      if (slot[std::size_t(t)] != r) ++stale;
      for (int u = 0; u < t; ++u)
        if (who[std::size_t(u)] == who[std::size_t(t)]) ++shared;
    }
    if (who[0] != std::this_thread::get_id()) ++shared;
  };
  for (int r = 0; r < 4000; ++r) job(r);  // back to back: the workers spin (three threads on two cores: they take turns)
  for (int r = 0; r < 5; ++r) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the workers go to sleep (after 20 ms)
    job(4000 + r);
  }
  CHECK(stale == 0);
  CHECK(shared == 0);
}

TEST_CASE("a worker put on the caller's CPU moves off it at its next job", "[threads]") {
  // The scheduler puts a woken thread beside the thread that woke it, and two threads that never
  // stop running stay there. Here the caller is pinned to one CPU and the worker put on it (its
  // CPUs then restored): at the next job it must run elsewhere.
  cpu_set_t all;
  REQUIRE(::sched_getaffinity(0, sizeof all, &all) == 0);
  if (CPU_COUNT(&all) < 2) return;  // one CPU: nowhere to move
  const int cpu = ::sched_getcpu();
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  REQUIRE(::pthread_setaffinity_np(::pthread_self(), sizeof one, &one) == 0);
  int beside = 0, worker_cpu = -1;
  {
    nlgran::dem::ThreadTeam team(2);
    for (int r = 0; r < 20; ++r) {
      team.run([&](int t) {
        if (t == 1) {
          ::pthread_setaffinity_np(::pthread_self(), sizeof one, &one);  // now on the caller's CPU
          ::pthread_setaffinity_np(::pthread_self(), sizeof all, &all);  // free to go, but hot here
        }
      });
      team.run([&](int t) {
        if (t == 1) worker_cpu = ::sched_getcpu();
      });
      if (worker_cpu == cpu) ++beside;
    }
  }
  ::pthread_setaffinity_np(::pthread_self(), sizeof all, &all);
  CHECK(beside == 0);
}

TEST_CASE("a thread waiting on another's phase sees what that phase wrote", "[threads]") {
  // Jobs of two phases, as the engine's step: each thread writes its slot in phase 1 and
  // reads every slot after waiting for the others' phase 1; in phase 2 thread 0 writes, thread 1
  // waits for it and reads. A wait that returned early would read an older job's value.
  constexpr int kThreads = 2, kRegions = 5000;
  nlgran::dem::TeamProgress progress(kThreads);
  std::vector<std::atomic<int>> slot(kThreads);
  for (auto& v : slot) v = -1;
  nlgran::dem::ThreadTeam team(kThreads);
  std::atomic<int> second{-1}, stale{0}, regions{0};
  for (int r = 0; r < kRegions; ++r) {
    const std::uint64_t base = progress.begin();
    team.run([&](int t) {
      slot[std::size_t(t)].store(r, std::memory_order_relaxed);
      progress.done(t, base, 1);
      for (int u = 0; u < kThreads; ++u) {
        progress.wait(u, base, 1);
        if (slot[std::size_t(u)].load(std::memory_order_relaxed) != r) ++stale;
      }
      if (t == 0) second.store(r, std::memory_order_relaxed);
      progress.done(t, base, 2);
      if (t == 1) {
        progress.wait(0, base, 2);
        if (second.load(std::memory_order_relaxed) != r) ++stale;
        ++regions;
      }
    });
  }
  CHECK(regions == kRegions);  // every job ran its two parts
  CHECK(stale == 0);
  CHECK(progress.begin() == 2 * std::uint64_t(kRegions));  // counters equal after each job
}

TEST_CASE("compaction brings the normal stress to P_w", "[plane-shear]") {
  const auto sim = nlgran::dem::make_simulation(small_scene(2), 1);
  sim->prepare();  // ends when the pressure has stayed within 2% of P_w for 10 t_i
  CHECK(sim->control_stress() == Approx(1.0).margin(0.05));
  // the loose packing was compressed (a frictional packing jams near the generated 0.80)
  CHECK(sim->extent() < 12.0);
}

TEST_CASE("a short run produces every profile with error bars and counts", "[plane-shear]") {
  auto scene = small_scene(3);
  scene.run.warmup = 5;
  scene.run.duration = 10;
  const auto data = nlgran::dem::make_simulation(scene, 1)->run();
  for (const char* name : {"phi", "vx", "shear_rate", "sigma_xx", "sigma_yy", "sigma_xy", "mu",
                           "inertial_number", "dv", "dvx", "dvy", "diffusivity", "caged", "alpha_min"}) {
    INFO(name);
    REQUIRE(data.profiles.columns.count(name));
    const auto& c = data.profiles.columns.at(name);
    CHECK(c.value.size() == data.profiles.y.size());
    CHECK(c.err.size() == c.value.size());
    CHECK(c.count.size() == c.value.size());
  }
  CHECK(data.profiles.y.size() == 12);
  CHECK(data.bulk.at("phi").value > 0.7);
  CHECK(data.bulk.at("phi").value < 0.9);
  CHECK(data.bulk.at("mu").err > 0);
  CHECK(data.stats.grains > 100);
  CHECK(data.msd.t.size() > 10);
  // the bulk diffusivity: NaN (its value, error and fit window), never 0, and a warning, when the
  // bulk MSD has no diffusive window: here its trusted lags end at a tenth of the 10 t_i, a strain
  // of 0.05 at I = 0.05, short of the fit's least strain of 0.1
  bool warned = false;
  for (const auto& w : data.warnings) warned = warned || w.find("bulk MSD has no diffusive window") != std::string::npos;
  CHECK(warned);
  CHECK(std::isnan(data.bulk.at("diffusivity").value));
  CHECK(std::isnan(data.bulk.at("diffusivity").err));
  CHECK(std::isnan(data.diffusivity_window.at("t_min")));
  CHECK(std::isnan(data.diffusivity_window.at("t_max")));
  // and the strips alike: a strip without a diffusivity has no fit window (it stored the fallback
  // fit's window over the last lags)
  const auto& strip_d = data.profiles.columns.at("diffusivity");
  for (const char* name : {"diffusivity_t_min", "diffusivity_t_max"}) {
    const auto& window = data.profiles.columns.at(name);
    for (std::size_t k = 0; k < strip_d.value.size(); ++k) {
      INFO(name << ", strip " << k);
      CHECK(std::isnan(window.value[k]) == std::isnan(strip_d.value[k]));
      CHECK((window.count[k] == 0) == std::isnan(strip_d.value[k]));
    }
  }
  int strips_without = 0;
  for (double d : strip_d.value) strips_without += std::isnan(d);
  CHECK(strips_without > 0);  // the strips' trusted lags end at the same strain
  // the time base: the compaction (at least 10 windows of about 1 t_i) stepped at four times the
  // run's dt, then the warm-up and the measurement at the run's dt; the series' times end at the
  // run's end and are spaced by whole run steps
  const double dt = nlgran::dem::time_step(scene);
  CHECK(data.stats.dt == dt);
  const double compaction = data.stats.simulated_time - scene.run.warmup - scene.run.duration;
  CHECK(compaction > 9.9);
  const double run_steps = std::round((scene.run.warmup + scene.run.duration) / dt);
  CHECK(double(data.stats.steps) - run_steps == Approx(compaction / (4 * dt)).margin(1.5));  // rounding of the phases
  const auto& t = data.series.at("t");
  REQUIRE(t.size() > 2);
  CHECK(t.back() <= data.stats.simulated_time + 1e-9);
  CHECK(t.back() > data.stats.simulated_time - 0.5);
  CHECK(t.front() > compaction + scene.run.warmup - 1e-9);
  const double spacing = (t[1] - t[0]) / dt;
  CHECK(std::fabs(spacing - std::round(spacing)) < 1e-6);
  // the whole-cell stress is the mean of the strip stresses (equal strips): in particular the
  // kinetic part counts fluctuations about each strip's mean flow, not the shear flow itself
  for (const char* name : {"sigma_xx", "sigma_xy", "sigma_yy"}) {
    double mean = 0;
    for (double v : data.profiles.columns.at(name).value) mean += v;
    mean /= double(data.profiles.y.size());
    INFO(name);
    CHECK(data.bulk.at(name).value == Approx(mean).epsilon(1e-9));
  }
}

TEST_CASE("a long measurement's series have 2000-4000 evenly spaced entries", "[plane-shear][series]") {
  // 450 t_i: more than 4000 sampling intervals of 0.1 t_i, so the series take every few samples
  auto scene = small_scene(3);
  scene.box.height = scene.box.length = 10;
  scene.run.warmup = 1;
  scene.run.duration = 450;
  const auto data = nlgran::dem::make_simulation(scene, 1)->run();
  const auto& t = data.series.at("t");
  INFO(t.size() << " entries");
  CHECK(t.size() >= 2000);
  CHECK(t.size() <= 4001);
  REQUIRE(t.size() > 2);
  const double spacing = t[1] - t[0];
  for (std::size_t k = 2; k < t.size(); ++k) REQUIRE(t[k] - t[k - 1] == Approx(spacing).epsilon(1e-9));
  CHECK(t.back() - t.front() > 0.99 * scene.run.duration - spacing);
}

TEST_CASE("large per-grain arrays start in different cache sets of a page, line aligned, small ones line aligned, "
          "each 4 KiB from any other",
          "[engine][allocator]") {
  using nlgran::dem::GrainArray;
  // 16 arrays of 32k doubles (256 KiB: glibc would mmap each one at the same offset in a page)
  std::vector<GrainArray<double>> arrays;
  for (int k = 0; k < 16; ++k) arrays.emplace_back(std::size_t(1) << 15, double(k));
  std::vector<std::uintptr_t> line_in_page;
  for (const auto& a : arrays) {
    const auto p = reinterpret_cast<std::uintptr_t>(a.data());
    CHECK(p % 64 == 0);
    line_in_page.push_back(p % 4096 / 64);
  }
  std::sort(line_in_page.begin(), line_in_page.end());
  CHECK(std::adjacent_find(line_in_page.begin(), line_in_page.end()) == line_in_page.end());
  // the contents survive copy, move, growth and swap (each reallocation takes a new offset)
  GrainArray<double> copy = arrays[3];
  copy.resize(copy.size() * 3, -1.0);
  CHECK(copy[0] == 3.0);
  CHECK(copy.back() == -1.0);
  GrainArray<double> moved = std::move(arrays[5]);
  moved.swap(arrays[6]);
  CHECK(moved.front() == 6.0);
  CHECK(arrays[6].back() == 5.0);
  GrainArray<std::uint8_t> small(100, 7);
  CHECK(reinterpret_cast<std::uintptr_t>(small.data()) % 64 == 0);
  CHECK(small[99] == 7);
  // the arrays of 900 grains (7 KiB, which the heap packs back to back): no array's data within
  // 4 KiB of another's, so that a prefetcher running past the end of one stays out of the next
  std::vector<GrainArray<double>> grains_arrays;
  for (int k = 0; k < 20; ++k) grains_arrays.emplace_back(900, 0.0);
  for (const auto& a : grains_arrays)
    for (const auto& b : grains_arrays) {
      if (&a == &b) continue;
      const auto a0 = reinterpret_cast<std::uintptr_t>(a.data()), a1 = a0 + a.size() * sizeof(double);
      const auto b0 = reinterpret_cast<std::uintptr_t>(b.data());
      CHECK((b0 >= a1 + 4096 || b0 + b.size() * sizeof(double) + 4096 <= a0));
    }
}
