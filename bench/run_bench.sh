#!/usr/bin/env bash
# PS benchmark: particle-steps/s at ~3600 grains on 1 and 2 threads, and at ~900,
# 14400 and 57600 grains on 1 thread; peak memory per grain. Medians of 5 blocks each.
#   bash bench/run_bench.sh build/bench/bench_plane_shear
set -eu
bench=${1:-build/bench/bench_plane_shear}
for t in 1 2; do "$bench" --height 60 --threads "$t" --steps 10000 --repeats 5 | tail -1; done
for h in 30 120 240; do
  steps=$((10000 * 3600 / (h * h) + 500))
  "$bench" --height "$h" --threads 1 --steps "$steps" --repeats 5 | tail -1
done
