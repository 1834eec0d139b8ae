#!/usr/bin/env bash
# Validation (ctest -L validation): error bars against the scatter of independent seeds, and the
# plane-shear box size at low I. 96 core-minutes (the sum of the runs' measured wall times), about
# 50 minutes on 2 cores.
# - Five seeds each of the quick PSG (H = 20) at 400 and 4000 t_i, and of PS at I = 0.002 with
#   H = L = 20 and 30 (10000 t_i = 20 strains): the RMS of the pooled z-scores of mu, I and D over
#   strips and seeds (error_bars.py) should lie within [0.77, 1.3].
# - PS at I = 0.002 with H = L = 60 and at I = 0.005 with H = L = 20, 40 and 80 (one seed each):
#   mu, D and dv against the box size, and dv and D against I beside the PS local-law series
#   and the strips of the walled validation runs when OUT/../ holds them (dv_and_diffusion.py).
# Writes OUT/error_bars.{md,json}, OUT/low_inertial_number.md, OUT/dv-and-diffusion.{png,json}.
# Fails when an RMS z is outside the range (the error bars do not hold).
set -u
nlgran=$1
scenes=$2   # the scenes/ folder
out=$3
here=$(dirname "$0")
mkdir -p "$out"
variant() {  # source name seed height duration
  local src=$1 name=$2 seed=$3 h=$4 duration=$5
  sed "s/^seed = .*/seed = $seed/; s/^name = .*/name = \"$name\"/; s/^height = .*/height = $h/;
       s/^length = .*/length = $h/; s/^duration = .*/duration = $duration/" "$src" >"$out/$name.toml"
}
quick=$scenes/quick/psg-H20.toml
ps2=$scenes/validation/ps-H40-I0.002.toml
ps5=$scenes/validation/ps-H40-I0.005.toml
for s in 1 2 3 4 5; do
  variant "$quick" psg-H20-s$s $s 20.0 400.0
  variant "$quick" psg-H20-T4000-s$s $s 20.0 4000.0
  variant "$ps2" ps-H20-I0.002-s$s $s 20.0 10000
  variant "$ps2" ps-H30-I0.002-s$s $s 30.0 10000
done
variant "$ps2" ps-H60-I0.002 1 60.0 10000
for h in 20 40 80; do variant "$ps5" ps-H$h-I0.005 1 $h.0 4000; done
ls "$out"/*.toml | sed 's/\.toml$//' |
  xargs -P 2 -I{} sh -c "[ -s '{}.h5' ] || '$nlgran' run '{}.toml' -o '{}.h5' --quiet --threads 1" || exit 1
list() { echo "$out"/$1-s{1,2,3,4,5}.h5 | tr ' ' ','; }
/usr/bin/python3 "$here/error_bars.py" "$out/error_bars.json" 0.77 1.3 \
  "PSG H=20, 400 t_i:$(list psg-H20)" "PSG H=20, 4000 t_i:$(list psg-H20-T4000)" \
  "PS H=20, I=0.002:$(list ps-H20-I0.002)" "PS H=30, I=0.002:$(list ps-H30-I0.002)" | tee "$out/error_bars.md"
status=${PIPESTATUS[0]}
# the box size at low I: mu, D, dv of the whole cell (mean +- error over seeds where there are several)
/usr/bin/python3 - "$out" <<'PY' | tee "$out/low_inertial_number.md"
import sys, glob, h5py, numpy as np
out = sys.argv[1]
mus = {}
print("| I | H = L | seeds | μ | D / (d² γ̇) | δv / (γ̇ d) | D / (δv d) | steady runs |")
print("|---|---|---|---|---|---|---|---|")
for I, sizes in [("0.002", [20, 30, 60]), ("0.005", [20, 40, 80])]:
    for h in sizes:
        files = sorted(glob.glob(f"{out}/ps-H{h}-I{I}-s*.h5")) or sorted(glob.glob(f"{out}/ps-H{h}-I{I}.h5"))
        if not files:
            continue
        rows = []
        for fn in files:
            with h5py.File(fn, "r") as f:
                b = {k: float(f["bulk"][k][()]) for k in ("mu", "mu_err", "diffusivity", "diffusivity_err", "dv", "shear_rate")}
                b["steady"] = bool(f["steadiness"].attrs["steady"]) if "steadiness" in f else False
            rows.append(b)
        def stat(key, err=None):
            v = np.array([r[key] for r in rows])
            if len(v) > 1:
                return v.mean(), v.std(ddof=1) / np.sqrt(len(v))
            return v[0], rows[0][err] if err else float("nan")
        mu, mue = stat("mu", "mu_err")
        rate = np.mean([abs(r["shear_rate"]) for r in rows])
        D, De = stat("diffusivity", "diffusivity_err")
        dv, _ = stat("dv")
        print(f"| {I} | {h} | {len(rows)} | {mu:.4f} ± {mue:.4f} | {D / rate:.3f} ± {De / rate:.3f} | {dv / rate:.2f} | "
              f"{D / dv:.3f} | {sum(r['steady'] for r in rows)} of {len(rows)} |")
        mus[(I, h)] = (mu, mue)
# the target: mu at I = 0.002 within 0.26 +- 0.01 (mean over the seeds of H = 30), at a box size
# beyond which it no longer changes (H = 60 within 2 errors of H = 30)
(m30, e30), (m60, e60) = mus.get(("0.002", 30), (np.nan, np.nan)), mus.get(("0.002", 60), (np.nan, np.nan))
ok = abs(m30 - 0.26) <= 0.01 and abs(m60 - m30) <= 2 * np.hypot(e30, e60)
print(f"\nmu(I = 0.002): H = 30 {m30:.4f} ± {e30:.4f} (5 seeds), H = 60 {m60:.4f} ± {e60:.4f}: "
      f"{'ok' if ok else 'FAIL'} (target 0.26 ± 0.01, no change with the box beyond 2 errors)")
sys.exit(0 if ok else 1)
PY
[ "${PIPESTATUS[0]}" = 0 ] || status=1
args=()
for f in "$out"/ps-H*-I0.00[25]*.h5 "$out"/../ps-H40-I*.h5; do
  [ -s "$f" ] && args+=("PS:H=$(basename "$f" | sed 's/ps-H\([0-9]*\)-.*/\1/'):$f")
done
[ -s "$out/../psg-H30-v0.316.h5" ] && args+=("WALLED:PSG H = 30:$out/../psg-H30-v0.316.h5")
[ -s "$out/../pf-H40-G0.036.h5" ] && args+=("WALLED:PF H = 40:$out/../pf-H40-G0.036.h5")
mu_s=$(sed -n 's/^mu_s = //p' "$scenes/validation/psg-H30-v0.316.toml")
/usr/bin/python3 "$here/dv_and_diffusion.py" "$mu_s" "$out/dv-and-diffusion.png" "$out/dv-and-diffusion.json" \
  "${args[@]}" >"$out/dv-and-diffusion.md" || status=1
exit "$status"
