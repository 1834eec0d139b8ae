#!/usr/bin/env bash
# The quick scenes on one thread give run files identical, dataset for dataset and bit for bit, to
# the references in tests/golden (wall time and version aside): a refactoring of the engine, the
# driver or the measurements that changes any result shows here. The references are made by this
# build configuration (Release, -march=native) on a CPU with FMA; without FMA the engine's products
# round otherwise, so the test is skipped (exit 77). The statistics are compiled without FMA
# contraction (CMakeLists.txt), so that the CPU's tuning does not change their last bits.
# --threads N runs them on N threads (tests/golden/two-threads: a two-thread run is reproducible
# too, its force sums reduced in a fixed order, but not bit for bit the one-thread run).
# Regenerate after an intended change of results (and say why in the commit):
#   tests/golden_runs.sh build/nlgran scenes/quick tests/golden --update
#   tests/golden_runs.sh build/nlgran scenes/quick tests/golden/two-threads --threads 2 --update
set -euo pipefail
nlgran=$1 scenes=$2 golden=$3
shift 3
mode= threads=1
while (($#)); do
  case $1 in
    --update) mode=--update ;;
    --threads) (($# > 1)) || { echo "golden_runs.sh: --threads needs a count" >&2; exit 2; }; threads=$2; shift ;;
    *) echo "golden_runs.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
here=$(cd "$(dirname "$0")" && pwd)
if ! grep -qw fma /proc/cpuinfo; then
  echo "skipped: the references were made on a CPU with FMA"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for ref in "$golden"/*.h5; do
  name=$(basename "$ref" .h5)
  "$nlgran" run "$scenes/$name.toml" -o "$work/$name.h5" --threads "$threads" --quiet 2>"$work/$name.err" || {
    echo "$name: the run failed: $(cat "$work/$name.err")"; status=1; continue; }
  if [[ $mode == --update ]]; then
    cp "$work/$name.h5" "$ref"
    echo "$name: reference updated"
  elif ! /usr/bin/python3 "$here/run_files_identical.py" "$ref" "$work/$name.h5"; then
    status=1
  fi
done
exit $status
