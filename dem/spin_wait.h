#pragma once
// How the engine's threads wait for each other (team_progress.h, thread_team.h): spinning, with
// a pause in every turn (the spinning thread leaves the core's pipeline to a sibling), for up to
// kSpinBeforeYield; then yielding the CPU at every check, for when there are more threads than
// free cores and the thread waited for may need this one's CPU. A two-thread step of 1 200-3 600
// grains takes 12-65 us, and with a threshold of 20 000 bare spins (6.5 us) a two-thread run of
// 3 600 grains made 0.8 million yields (docs/performance-log.md); the yield's system call then
// only delays the thread that waits. Counted in time, not turns: a pause takes 32 ns on the AMD
// VM this was measured on, and other CPUs differ.
#include <chrono>
#include <thread>

namespace nlgran::dem {

inline void cpu_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

inline constexpr std::chrono::microseconds kSpinBeforeYield{200};

/// Waits until done() is true; with give_up, returns false once that long has passed without it
/// (true as soon as done()).
template <class Done>
bool spin_until(Done&& done, std::chrono::microseconds give_up = std::chrono::microseconds::max()) {
  if (done()) return true;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  bool yielding = false;
  for (unsigned k = 1;; ++k) {
    if (yielding) std::this_thread::yield();
    else cpu_pause();
    if (done()) return true;
    if (yielding || k % 64 == 0) {
      // in microseconds: give_up's default, microseconds::max(), overflows the clock's nanoseconds
      const auto waited = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start);
      if (waited > give_up) return false;
      yielding = waited > kSpinBeforeYield;
    }
  }
}

}  // namespace nlgran::dem
