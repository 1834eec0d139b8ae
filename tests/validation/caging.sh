#!/usr/bin/env bash
# Validation (ctest -L validation) of the MSD measurements: PSG H = 30 (the study's Fig. 2b flow)
# at L = 20 and 40 and 3000 and 10000 t_i in the breathing frame, L = 20 / 3000 t_i in the lab
# frame too, and PF H = 40 (Fig. 2c). 19 minutes on 2 cores (measured). Writes OUT/measurements.md
# and .json (caging verdicts and their agreement between runs, caged fractions, mu_0 from
# caging, onset strain of diffusion, D/(dv d), steadiness) and the MSD figure of the two frames.
# Fails when the caged/not-caged verdict of one flow differs between runs in more than 20% of
# the strips, or when a run of one flow is not steady.
set -eu
nlgran=$1
scenes=$2
out=$3
here=$(dirname "$0")
mkdir -p "$out"
mu_s=$(sed -n 's/^mu_s = //p' "$scenes/psg-H30-v0.316.toml")
scene() {  # name length duration frame: a variant of the validation PSG
  sed "s/^length = .*/length = $2/; s/^duration = .*/duration = $3/; s/^name = .*/name = \"$1\"/;
       s/^\[model\]/[measure]\nmsd_frame = \"$4\"\n\n[model]/" "$scenes/psg-H30-v0.316.toml" >"$out/$1.toml"
}
scene psg-L20-T3000 20 3000 breathing
scene psg-L20-T3000-lab 20 3000 lab
scene psg-L40-T3000 40 3000 breathing
scene psg-L20-T10000 20 10000 breathing
scene psg-L40-T10000 40 10000 breathing
cp "$scenes/pf-H40-G0.036.toml" "$out/pf-H40.toml"
printf '%s\n' psg-L20-T3000 psg-L20-T3000-lab psg-L40-T3000 psg-L20-T10000 psg-L40-T10000 pf-H40 |
  xargs -P 2 -I{} sh -c "[ -s '$out/{}.h5' ] || '$nlgran' run '$out/{}.toml' -o '$out/{}.h5' --quiet --threads 1"
/usr/bin/python3 "$here/plot_msd_frames.py" "$out/psg-L20-T3000-lab.h5" "lab frame" "$out/psg-L20-T3000.h5" \
  "breathing frame" "$mu_s" "$out/msd-frames.png" "PSG H = 30, L = 20, 3000 t_i"
/usr/bin/python3 "$here/plot_msd_frames.py" "$out/psg-L40-T10000.h5" "PSG H = 30 (L = 40, 10000 t_i)" \
  "$out/pf-H40.h5" "PF H = 40 (10000 t_i)" "$mu_s" "$out/msd-flows.png" "breathing frame"
/usr/bin/python3 "$here/measurements_report.py" "$mu_s" "$out/measurements.json" \
  "PSG H=30:L20 T3000:$out/psg-L20-T3000.h5" "PSG H=30:L20 T3000 lab frame:$out/psg-L20-T3000-lab.h5" \
  "PSG H=30:L40 T3000:$out/psg-L40-T3000.h5" "PSG H=30:L20 T10000:$out/psg-L20-T10000.h5" \
  "PSG H=30:L40 T10000:$out/psg-L40-T10000.h5" "PF H=40:L40 T10000:$out/pf-H40.h5" | tee "$out/measurements.md"
/usr/bin/python3 - "$out/measurements.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
bad = [f"{a['flow']} {a['runs']}: {100 * a['same_verdict']:.0f}%" for a in r["agreement"] if a["same_verdict"] < 0.8]
bad += [f"{e['flow']} {e['label']}: not steady" for e in r["runs"] if e["steady"] is False]
print("FAIL " + "; ".join(bad) if bad else "ok   caging verdicts agree in >= 80% of strips between runs; every run steady")
sys.exit(1 if bad else 0)
PY
