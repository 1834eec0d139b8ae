#pragma once
// An allocator for the large arrays that one loop streams through together (the grains' structure
// of arrays, the engine's buffers): each allocation of 64 KiB or more starts at a different offset
// within a 4 KiB page, in steps of one cache line.
//
// Why: glibc serves every allocation of 128 KiB or more with its own mmap, so all large arrays
// start 16 bytes into a page, and element i of every array has the same address modulo 4096. The
// L1 data cache picks its set from those 12 bits (Zen 3: 64 sets of 8 ways), so a loop over i that
// touches 14 such arrays (the drift) evicts its own lines on every iteration (loads that alias
// earlier stores at the same page offset may add to it; not measured apart). Measured on an AMD
// EPYC of family 25 (Zen 3: 32 KiB 8-way L1), the plane-shear bench on one thread: 291k grains
// 7.7e6 particle-steps/s with page-aligned arrays, 1.5e7 with staggered ones; 1.04e6 grains 7.75e6
// -> 1.14e7 (docs/performance-log.md, "Arrays that share a cache set").
// Small allocations are passed to the heap as they are (aligned to 64 bytes).
// Every allocation has a guard of 4 KiB before and after it, which no loop touches. The hardware
// prefetcher runs ahead of a streaming loop past the end of its array (within the 4 KiB page),
// and the heap packs small arrays back to back: a thread streaming to the end of its grains in
// one array pulled the first lines of the next array, another thread's grains, into its cache
// while that thread wrote them. Measured (900 grains, two threads, AMD EPYC of family 26): the
// first thread's drift of its own grains took as long as one thread's drift of all of them.
// Stateless: any two instances are equal, so vectors swap, move and copy as with std::allocator.
#include <cstddef>
#include <cstdint>
#include <new>

namespace nlgran {

namespace detail {
inline std::size_t next_stagger() {
  // 61 lines apart from one allocation to the next (61 is prime to the 64 lines of a page), so
  // that any 64 consecutive large allocations start in 64 different L1 sets
  thread_local std::size_t k = 0;
  k = (k + 61) % 64;
  return k;
}
}  // namespace detail

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  static constexpr std::size_t kLine = 64, kLarge = 64 * 1024, kGuard = 4096;
  /// the guards, the largest offset (63 lines), the line in front, the rounding
  static constexpr std::size_t kPad = 2 * kGuard + 63 * kLine + 2 * kLine;

  StaggeredAllocator() noexcept = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > (SIZE_MAX - kPad) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    const std::size_t offset = bytes >= kLarge ? detail::next_stagger() * kLine : 0;
    // the guard, one line for the raw pointer, the offset, aligned to a line; the guard after
    char* raw = static_cast<char*>(::operator new(bytes + offset + 2 * kLine + 2 * kGuard));  // <= bytes + kPad
    const std::uintptr_t start = (reinterpret_cast<std::uintptr_t>(raw) + kGuard + kLine) / kLine * kLine + offset;
    char* p = reinterpret_cast<char*>(start);
    reinterpret_cast<char**>(p)[-1] = raw;
    return reinterpret_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(reinterpret_cast<char**>(p)[-1]); }

  template <class U>
  bool operator==(const StaggeredAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const StaggeredAllocator<U>&) const noexcept { return false; }
};

}  // namespace nlgran
