#pragma once
// How far each thread of the engine's team has come through the phases of one job of the team
// (thread_team.h), for waits between phases without a system call: a thread publishes each phase it finishes
// (release) and waits (acquire) for just the threads whose results its next phase reads, spinning
// and then yielding (spin_wait.h: so that more threads than free cores still progress). libgomp's
// `omp barrier` makes a futex system call at every barrier, 1.2-1.5 us on the 2-core VM this was
// measured on, where a spin wait on an atomic counter cost 0.4-0.6 us (a step of 900 grains takes
// about 30 us on two threads there).
//
// Use: the thread that starts the job calls begin() and shares the base it returns; in the
// job thread t calls done(t, base, k) after its phase k (1, 2, ...) and wait(u, base, k) for
// thread u's phase k. Every thread finishes the same phases, so all counters are equal again
// after the job.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "dem/spin_wait.h"

namespace nlgran::dem {

class TeamProgress {
 public:
  explicit TeamProgress(int threads = 1) : count_(std::size_t(std::max(1, threads))) {}
  // Movable (an Engine is returned by value), not copyable: the counters are atomics.
  TeamProgress(TeamProgress&&) noexcept = default;
  TeamProgress& operator=(TeamProgress&&) noexcept = default;

  int threads() const { return int(count_.size()); }

  /// Before a job, outside it: the base of its phase counts.
  std::uint64_t begin() const { return count_[0].phases.load(std::memory_order_relaxed); }

  /// Thread t has finished phase k of the job that began at `base`.
  void done(int t, std::uint64_t base, int k) { count_[std::size_t(t)].phases.store(base + std::uint64_t(k), std::memory_order_release); }

  /// Wait until thread u has finished phase k of the job that began at `base`.
  void wait(int u, std::uint64_t base, int k) const {
    const std::atomic<std::uint64_t>& c = count_[std::size_t(u)].phases;
    spin_until([&] { return c.load(std::memory_order_acquire) >= base + std::uint64_t(k); });
  }

 private:
  struct alignas(64) Counter {  // one cache line each: a thread's stores do not disturb the others'
    std::atomic<std::uint64_t> phases{0};
  };
  std::vector<Counter> count_;
};

}  // namespace nlgran::dem
