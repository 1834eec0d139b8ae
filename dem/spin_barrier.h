#pragma once
// A barrier for the engine's threads inside one OpenMP region: the threads spin on a generation
// counter (yielding after a while, so that a machine with more threads than free cores still
// progresses) and make no system call. libgomp's `omp barrier` makes a futex system call at every
// barrier, which cost 1.2-1.5 us on the 2-core VM this was measured on (a step of 900 grains
// takes about 20 us on two threads). Release/acquire: what a thread wrote before wait() is
// visible to every thread after it.
#include <atomic>
#include <thread>

namespace nlgran::dem {

class SpinBarrier {
 public:
  explicit SpinBarrier(int threads = 1) : threads_(threads) {}
  // Copies start fresh: a barrier holds no state between uses.
  SpinBarrier(const SpinBarrier& o) : threads_(o.threads_) {}
  SpinBarrier& operator=(const SpinBarrier& o) {
    threads_ = o.threads_;
    return *this;
  }

  int threads() const { return threads_; }

  void wait() {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == threads_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);  // releases the others
      return;
    }
    for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins)
      if (spins > kSpinsBeforeYield) std::this_thread::yield();
  }

 private:
  static constexpr int kSpinsBeforeYield = 20000;  // ~20-50 us of spinning
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
  int threads_;
};

}  // namespace nlgran::dem
