#!/usr/bin/env bash
# The continuum side as a user gets it (issue 15): the run time that `nlgran predict` records for one
# solve in a fresh process (the prediction file's runtime_seconds: the solve and its allocations,
# not the process start or the file), against the same solve repeated in one process
# (bench_continuum). Steady ngf on 1000 cells of the PF H = 40 statics; median of N processes.
#   bash bench/predict_first_solve.sh build/nlgran [N]
# Measured (2-core VM, idle): ngf 381 us, local 280 us, scaling 247 us, gradient 1876 us (medians of
# 15); in one process bench_continuum gives 37 us for the same ngf predict. Of the difference about
# 300 us are first-touch page faults (~6 us per 4 KiB page here) and ~45 us the first execution of
# the code path: mapping the code (MADV_POPULATE_READ) and 4 MiB of heap at start-up brought ngf to
# 82 us and local to 41 us, a 4-cell warm-up solve on top to 34 and 8.5 us, but the whole command
# became slower (64.9 -> 73.7 ms median wall time), so neither was kept.
set -eu
nlgran=${1:-build/nlgran} n=${2:-21}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for model in ngf local scaling gradient; do
  for k in $(seq "$n"); do
    "$nlgran" predict "$here/../scenes/validation/pf-H40-G0.036.toml" --models "$model" --grid 1000 -o "$work/p$k.h5" -q
  done
  /usr/bin/python3 - "$work" "$n" "$model" <<'PY'
import sys, h5py, numpy as np
w, n, model = sys.argv[1], int(sys.argv[2]), sys.argv[3]
t = [h5py.File(f"{w}/p{k}.h5", "r")[f"models/{model}"].attrs["runtime_seconds"] for k in range(1, n + 1)]
print(f"predict {model:9s} PF H=40, 1000 cells, first solve in a fresh process: median {np.median(t) * 1e6:8.1f} us "
      f"(quartiles {np.percentile(t, 25) * 1e6:.1f}-{np.percentile(t, 75) * 1e6:.1f}, {n} processes)")
PY
done
