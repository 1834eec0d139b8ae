#!/usr/bin/env bash
# Validation (ctest -L validation): do the error bars hold? Five seeds of the quick PSG (H = 20,
# 400 t_i) and five of PS at I = 0.002 (H = L = 20, 10000 t_i = 20 strains); the RMS of the
# pooled z-scores of mu, I and D over strips and seeds must lie within [0.77, 1.3].
# Writes OUT/error_bars.md and .json. About 12 minutes on 2 cores (measured).
set -eu
nlgran=$1
scenes=$2   # the scenes/ folder
out=$3
here=$(dirname "$0")
mkdir -p "$out"
for s in 1 2 3 4 5; do
  sed "s/^seed = .*/seed = $s/; s/^name = .*/name = \"psg-H20-s$s\"/" "$scenes/quick/psg-H20.toml" >"$out/psg-H20-s$s.toml"
  sed "s/^seed = .*/seed = $s/; s/^name = .*/name = \"ps-H20-I0.002-s$s\"/; s/^height = .*/height = 20.0/;
       s/^length = .*/length = 20.0/" "$scenes/validation/ps-H40-I0.002.toml" >"$out/ps-H20-I0.002-s$s.toml"
done
ls "$out"/ps-H20-I0.002-s*.toml "$out"/psg-H20-s*.toml | sed 's/\.toml$//' |
  xargs -P 2 -I{} sh -c "[ -s '{}.h5' ] || '$nlgran' run '{}.toml' -o '{}.h5' --quiet --threads 1"
list() { echo "$out"/$1-s{1,2,3,4,5}.h5 | tr ' ' ','; }
/usr/bin/python3 "$here/error_bars.py" "$out/error_bars.json" 0.77 1.3 \
  "PSG H=20 (400 t_i):$(list psg-H20)" "PS H=20 I=0.002 (10000 t_i):$(list ps-H20-I0.002)" | tee "$out/error_bars.md"
exit "${PIPESTATUS[0]}"
