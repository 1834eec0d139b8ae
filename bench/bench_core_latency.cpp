// The round trip of one cache line between two CPUs: two threads, each pinned to one CPU, pass a
// counter back and forth (each waits for the other's store, then stores). What the engine's
// threads pay each time one reads what the other wrote (a spin wait between phases, a grain
// across the row split). On the 2-core VM of docs/performance-log.md's runs 9-10 it moved between
// about 70 and 500 ns from minute to minute (the host places the VM's CPUs), while the two-thread
// speed of small systems ranged over 0.8-1.95x one thread (a single measurement before a run did
// not predict that run's speed): bench/targets.sh prints it beside the two-thread numbers.
//   bench_core_latency [--cpus A,B] [--round-trips N] [--repeats R]
// Prints the median over the repeats of the time per round trip, and the smallest and largest.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_options.h"

namespace {

constexpr const char* kProgram = "bench_core_latency";
[[noreturn]] void bad(const std::string& what) { nlgran::bench::bad(kProgram, what); }

bool pin(int cpu) {
  cpu_set_t s;
  CPU_ZERO(&s);
  CPU_SET(cpu, &s);
  return pthread_setaffinity_np(pthread_self(), sizeof s, &s) == 0;
}

alignas(64) std::atomic<long> ball{0};

/// Nanoseconds per round trip between CPUs a and b over n round trips.
double round_trip(int a, int b, long n) {
  ball.store(0);
  bool pinned_b = false;
  std::thread other([&] {
    pinned_b = pin(b);
    for (long i = 0; i < n; ++i) {
      while (ball.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      ball.store(2 * i + 2, std::memory_order_release);
    }
  });
  if (!pin(a)) bad("cannot run on CPU " + std::to_string(a));
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    ball.store(2 * i + 1, std::memory_order_release);
    while (ball.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  other.join();
  if (!pinned_b) bad("cannot run on CPU " + std::to_string(b));
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n);
}

}  // namespace

int main(int argc, char** argv) {
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof mask, &mask) != 0) bad("cannot read the CPUs of this process");
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &mask)) cpus.push_back(c);
  long n = 200000, repeats = 5;
  int a = -1, b = -1;
  nlgran::bench::parse_options(kProgram, argc, argv,
                               {{"--round-trips", &n, 1000, 100000000}, {"--repeats", &repeats, 1, 1000}},
                               "--cpus A,B --round-trips N --repeats R", [&](const std::string& name, const char* value) {
                                 if (name != "--cpus") return false;
                                 const std::string v = value;
                                 const auto comma = v.find(',');
                                 if (comma == std::string::npos) bad("--cpus: '" + v + "' is not two CPUs A,B");
                                 a = int(nlgran::bench::number(kProgram, v.substr(0, comma).c_str(), "--cpus", 0, CPU_SETSIZE - 1));
                                 b = int(nlgran::bench::number(kProgram, v.substr(comma + 1).c_str(), "--cpus", 0, CPU_SETSIZE - 1));
                                 if (a == b) bad("--cpus: two different CPUs, not " + v);
                                 return true;
                               });
  if (a < 0) {
    if (cpus.size() < 2) bad("this process may run on one CPU only: no round trip between two");
    a = cpus[0], b = cpus[1];
  }
  for (int c : {a, b})
    if (!CPU_ISSET(c, &mask)) bad("--cpus: this process may not run on CPU " + std::to_string(c));
  std::vector<double> t;
  for (long r = 0; r < repeats; ++r) t.push_back(round_trip(a, b, n));
  std::vector<double> s = t;
  std::sort(s.begin(), s.end());
  std::printf("CPUs %d and %d: round trip of a cache line median %.0f ns (%ld repeats of %ld: %.0f-%.0f ns)\n", a, b,
              s[s.size() / 2], repeats, n, s.front(), s.back());
  return 0;
}
