#pragma once
// The engine's threads: a team of persistent threads that runs one job, f(t) for every part
// t = 0 .. threads-1 (part 0 on the calling thread), and returns when all parts are done. Between
// jobs a worker spins on the job's ticket, then yields (spin_wait.h), and after 20 ms idle
// sleeps on a condition variable (a run's steps come microseconds apart; its writing and analysis
// do not). An OpenMP region costs libgomp a futex system call at its start and end: a step's
// synchronisation took 0.3-0.5 us less on this team than in an OpenMP region with the cores
// 106-167 ns apart, 0.1-0.6 us less with them about 500 ns apart, where a two-thread step of
// 1 200 grains takes 12-20 us (bench/bench_team_sync, docs/performance-log.md).
//
// With OpenMP's thread binding on (OMP_PROC_BIND), worker t is bound to OpenMP place t (modulo
// the places), as libgomp binds its team; the calling thread keeps its own binding (place 0).
// Unbound, a worker that starts a job on the caller's CPU moves itself off it (move_off).
// A job must not throw: as in an OpenMP region, an exception ends the program.
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "dem/spin_wait.h"

namespace nlgran::dem {

/// Adds the CPUs of OpenMP place p to `set`.
inline void add_place_cpus(int p, cpu_set_t& set) {
  std::vector<int> ids(std::size_t(omp_get_place_num_procs(p)));
  omp_get_place_proc_ids(p, ids.data());
  for (int id : ids)
    if (id >= 0 && id < CPU_SETSIZE) CPU_SET(id, &set);
}

class ThreadTeam {
 public:
  explicit ThreadTeam(int threads)
      : threads_(std::max(1, threads)), bound_(omp_get_proc_bind() != omp_proc_bind_false && omp_get_num_places() > 0), done_(std::size_t(threads_)) {
    workers_.reserve(std::size_t(threads_ - 1));
    for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;
  ~ThreadTeam() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true, std::memory_order_seq_cst);
      ticket_.fetch_add(1, std::memory_order_seq_cst);
    }
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
  }

  int threads() const { return threads_; }

  /// f(t) for t = 0 .. threads-1, part 0 on this thread; returns when every part has returned,
  /// with their writes visible here.
  template <class F>
  void run(const F& f) {
    if (threads_ == 1) {
      f(0);
      return;
    }
    run_team(f);
  }

 private:
  static constexpr std::chrono::microseconds kIdleBeforeSleep{20000};
  static constexpr std::chrono::microseconds kLateWorker{1000};  ///< then the caller checks for a missed wake

  template <class F>
  void run_team(const F& f) noexcept {  // a part that throws ends the program, as in a worker
    job_ = [](const void* ctx, int t) { (*static_cast<const F*>(ctx))(t); };
    context_ = &f;
    caller_cpu_ = bound_ ? -1 : ::sched_getcpu();
    const std::uint64_t ticket = ticket_.load(std::memory_order_relaxed) + 1;
    // A release store, no fence: this thread goes on to its part while the line travels. A worker
    // that counted itself asleep just before the new ticket reached it is woken below, once its
    // part is late (the check here sees the usual case: a worker asleep since the last job).
    ticket_.store(ticket, std::memory_order_release);
    if (sleepers_.load(std::memory_order_relaxed) > 0) wake_sleepers();
    f(0);
    for (int u = 1; u < threads_; ++u) {
      const std::atomic<std::uint64_t>& d = done_[std::size_t(u)].ticket;
      while (!spin_until([&] { return d.load(std::memory_order_acquire) >= ticket; }, kLateWorker))
        if (sleepers_.load(std::memory_order_relaxed) > 0) wake_sleepers();
    }
  }

  void work(int t) {
    if (bound_) bind_to_place(t);
    std::uint64_t seen = 0;
    for (;;) {
      std::uint64_t ticket = wait_for_ticket(seen);
      if (stop_.load(std::memory_order_acquire)) return;
      if (caller_cpu_ >= 0 && ::sched_getcpu() == caller_cpu_) move_off(caller_cpu_);
      job_(context_, t);
      seen = ticket;
      done_[std::size_t(t)].ticket.store(ticket, std::memory_order_release);
    }
  }

  /// Wakes the workers asleep in wait_for_ticket (their wait checks the ticket under the mutex:
  /// after this lock, a ticket stored before it is what they see).
  void wake_sleepers() {
    { std::lock_guard<std::mutex> lock(mutex_); }
    wake_.notify_all();
  }

  /// Waits until the ticket differs from `seen`; returns it.
  std::uint64_t wait_for_ticket(std::uint64_t seen) {
    std::uint64_t now;
    if (spin_until([&] { return (now = ticket_.load(std::memory_order_acquire)) != seen; }, kIdleBeforeSleep)) return now;
    std::unique_lock<std::mutex> lock(mutex_);
    sleepers_.fetch_add(1, std::memory_order_relaxed);
    wake_.wait(lock, [&] { return (now = ticket_.load(std::memory_order_acquire)) != seen; });
    sleepers_.fetch_sub(1, std::memory_order_relaxed);
    return now;
  }

  /// This thread off `cpu`, to another CPU it may run on, which it keeps; its CPUs stay as they
  /// were. A thread woken from its sleep (or the caller from a file's write) is often put on the
  /// CPU of the thread that woke it, and two threads that never stop running stay together there
  /// (the scheduler does not move a task whose cache is hot), each phase waiting for the other's
  /// time on the CPU: 7 of 63 samples of two-thread PS runs had both on one CPU (with OpenMP's
  /// threads 0 of 56; with this, 1 of 99).
  static void move_off(int cpu) {
    cpu_set_t mine;
    if (::pthread_getaffinity_np(::pthread_self(), sizeof mine, &mine) != 0) return;
    if (!CPU_ISSET(cpu, &mine) || CPU_COUNT(&mine) < 2) return;
    cpu_set_t others = mine;
    CPU_CLR(cpu, &others);
    if (::pthread_setaffinity_np(::pthread_self(), sizeof others, &others) == 0)  // moves it now
      ::pthread_setaffinity_np(::pthread_self(), sizeof mine, &mine);
  }

  /// Under OMP_PROC_BIND, this thread to OpenMP place t (modulo the places).
  static void bind_to_place(int t) {
    cpu_set_t set;
    CPU_ZERO(&set);
    add_place_cpus(t % omp_get_num_places(), set);
    if (CPU_COUNT(&set) > 0) ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set);  // on failure: unbound
  }

  int threads_;
  bool bound_;  ///< OMP_PROC_BIND: the threads are bound to places, none moves off another
  struct alignas(64) Done {  // one cache line each
    std::atomic<std::uint64_t> ticket{0};
  };
  std::vector<Done> done_;
  alignas(64) std::atomic<std::uint64_t> ticket_{0};
  void (*job_)(const void*, int) = nullptr;
  const void* context_ = nullptr;
  int caller_cpu_ = -1;  ///< the CPU the caller started the job on (-1: bound threads)
  alignas(64) std::atomic<int> sleepers_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> workers_;
};

}  // namespace nlgran::dem
