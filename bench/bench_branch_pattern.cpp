// Benchmark: how long a random branch pattern this CPU's branch predictor learns. A loop over n
// random 0/1 flags (half of them 1) takes a branch on each, and runs over the same flags again and
// again, as the force pass runs over the same listed pairs step after step (whether a pair
// touches changes little from one step to the next). Prints the time per flag for each n: where
// it is low, the predictor has learned the whole pattern and the branch costs nearly nothing;
// past that length every other flag is a misprediction. The force pass's test of every listed
// pair (about 3 per grain) is such a branch: a 3.6k-grain system's pattern (~11k pairs) is short
// enough to be learned on this machine, a 57.8k-grain system's (~170k) is not, which is why the
// force pass has a loop that tests pairs without a branch (dem/force_loop.h, by block).
//   bench_branch_pattern [--max-flags 200000]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::size_t max_flags = 200000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--max-flags") max_flags = std::size_t(std::atol(argv[i + 1]));
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::printf("flags  ns per flag (branch)  ns per flag (no branch)\n");
  for (std::size_t n = 1000; n <= max_flags; n = n * 3 / 2) {
    std::mt19937 rng(1);
    std::vector<double> value(n), out(n, 0.0);
    std::vector<unsigned char> flag(n);
    for (std::size_t i = 0; i < n; ++i) value[i] = double(rng() % 1000), flag[i] = (rng() & 1u) != 0;
    const std::size_t repeats = 40000000 / n + 1;
    auto time_loop = [&](auto&& body) {
      body();  // a first pass to learn from
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t r = 0; r < repeats; ++r) body();
      const auto t1 = std::chrono::steady_clock::now();
      return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(repeats * n);
    };
    const double with_branch = time_loop([&] {
      for (std::size_t i = 0; i < n; ++i)
        if (flag[i]) {
          out[i] = value[i] * 1.0001;
          asm volatile("" ::: "memory");  // keep the store conditional: a branch, not a select
        }
    });
    const double without = time_loop([&] {  // the force pass's way: write always, count by the flag
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i) {
        out[m] = value[i] * 1.0001;
        m += flag[i];
        asm volatile("" ::: "memory");
      }
    });
    double check = 0;
    for (double v : out) check += v;
    std::printf("%7zu  %6.2f  %6.2f%s\n", n, with_branch, without, check < 0 ? " ?" : "");
  }
  return 0;
}
