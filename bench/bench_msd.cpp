// Benchmark: memory of the MSD recording per grain (the target: at most 400 B per grain at 100
// origins), and the time of its events. Synthetic random walks of `--grains` grains over a
// measurement of `--steps` steps with the run's schedule (msd_schedule: 100 origins, 48 lags, the
// longest half the measurement, lags past a tenth of it from a thinned subset of the origins,
// 10 groups); prints the peak of the recorder's snapshot bytes per grain and the
// mean time per event.
//   bench_msd --grains 57845 --steps 77640 --origins 100
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "dem/flow_measurement.h"
#include "dem/msd_recorder.h"

int main(int argc, char** argv) {
  long grains = 57845, steps = 77640;
  int origins = 100, strips = 240;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--grains") grains = std::atol(argv[i + 1]);
    else if (k == "--steps") steps = std::atol(argv[i + 1]);
    else if (k == "--origins") origins = std::atoi(argv[i + 1]);
    else if (k == "--strips") strips = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  nlgran::dem::MeasurementPlan plan;
  plan.msd_origins = origins, plan.msd_lags = 48, plan.steps = steps, plan.dt = 0.001288, plan.strips = strips;
  const nlgran::dem::MsdSchedule s = nlgran::dem::msd_schedule(plan);  // the run's schedule
  std::mt19937_64 rng(7);
  nlgran::dem::MsdRecorder rec(s, rng);
  std::vector<double> y(static_cast<std::size_t>(grains));
  std::vector<int> strip(static_cast<std::size_t>(grains));
  std::uniform_real_distribution<double> unit(0, double(strips));
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = unit(rng);
  std::normal_distribution<double> normal(0, 1);
  std::size_t peak = 0;
  long events = 0;
  double seconds = 0;
  std::int64_t last = 0;
  while (rec.next_step() != INT64_MAX) {
    const std::int64_t k = rec.next_step();
    const double step = std::sqrt(2 * 0.01 * double(k - last) * s.dt);  // D = 0.01 d^2/t_i
    for (std::size_t i = 0; i < y.size(); ++i) {
      y[i] += step * normal(rng);
      const int st = int(std::floor(y[i])) % strips;
      strip[i] = st < 0 ? st + strips : st;
    }
    last = k;
    const auto t0 = std::chrono::steady_clock::now();
    rec.process(k, y, strip);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++events;
    peak = std::max(peak, rec.snapshot_bytes());
  }
  std::printf("grains %ld origins %d steps %ld: peak MSD snapshots %.1f MB (%.0f bytes/grain), %ld event steps, "
              "%.3g s per event step (%.3g s per grain-event)\n",
              grains, origins, steps, double(peak) / 1e6, double(peak) / double(grains), events,
              seconds / double(events), seconds / double(events) / double(grains));
  return 0;
}
