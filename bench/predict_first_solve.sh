#!/usr/bin/env bash
# The continuum side as a user gets it: the run times that `nlgran predict` records in a
# fresh process for steady ngf (and the other models) on 1000 cells of the PF H = 40 statics:
# runtime_seconds, the median of the warm repeats of the prediction (continuum::timed_prediction),
# and first_runtime_seconds, the process's first call (which also pays for the first touch of its
# memory and code); medians over N processes. bench_continuum times the same in one process.
#   bash bench/predict_first_solve.sh build/nlgran [N]
# Measured (2-core VM, idle), see docs/performance.md.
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
a = [h5py.File(f"{w}/p{k}.h5", "r")[f"models/{model}"].attrs for k in range(1, n + 1)]
warm = [x["runtime_seconds"] * 1e6 for x in a]
first = [x["first_runtime_seconds"] * 1e6 for x in a]
print(f"predict {model:9s} PF H=40, 1000 cells: runtime_seconds (warm repeats) median {np.median(warm):7.1f} us "
      f"(quartiles {np.percentile(warm, 25):.1f}-{np.percentile(warm, 75):.1f}); first call in a fresh process "
      f"{np.median(first):7.1f} us ({n} processes, {int(a[0]['runtime_repeats'])} repeats)")
PY
done
