#!/usr/bin/env bash
# run -> predict -> compare on a tiny PSG flow: the files exist, report.json has the documented
# schema (README), and a run file with a dataset removed gives one line and no report.
set -u
nlgran=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
"$nlgran" run "$data/psg_tiny.toml" -o "$work/run.h5" --quiet --threads 1 || { echo "FAIL run"; exit 1; }
"$nlgran" predict "$data/psg_tiny.toml" --from "$work/run.h5" -o "$work/pred.h5" --quiet || { echo "FAIL predict"; exit 1; }
"$nlgran" compare "$work/run.h5" -o "$work/report" --statics --quiet || { echo "FAIL compare"; exit 1; }
for f in report.json report.md plots/profiles_I.gp plots/model_ngf.dat plots/dem.dat; do
  [[ -s "$work/report/$f" ]] || { echo "FAIL missing $f"; fail=1; }
done
# every figure as a PNG and a PDF (checked by their signatures), each named in report.md
for fig in profiles_I profiles_D profiles_flow diffusivity_scaling msd series error_vs_runtime; do
  head -c 4 "$work/report/plots/$fig.png" 2>/dev/null | grep -q PNG || { echo "FAIL plots/$fig.png is not a PNG"; fail=1; }
  head -c 4 "$work/report/plots/$fig.pdf" 2>/dev/null | grep -q PDF || { echo "FAIL plots/$fig.pdf is not a PDF"; fail=1; }
  grep -q "(plots/$fig.png)" "$work/report/report.md" || { echo "FAIL report.md does not show $fig"; fail=1; }
done
# predict --plots: the models' profiles, the convergence table and the transient drawn
"$nlgran" predict "$data/psg_tiny.toml" --from "$work/run.h5" -o "$work/pred2.h5" --quiet --convergence \
  --transient 10 --models ngf,ngf-dynamic --plots "$work/pplots" || { echo "FAIL predict --plots"; fail=1; }
for fig in prediction_profiles convergence transient_ngf-dynamic; do
  head -c 4 "$work/pplots/$fig.png" 2>/dev/null | grep -q PNG || { echo "FAIL predict --plots: $fig.png"; fail=1; }
done
# fit-local --plots: mu(I) of two plane-shear runs with the fit
here=$(cd "$(dirname "$0")" && pwd)
"$nlgran" run "$here/../scenes/quick/ps-H20-I0.05.toml" --set drive.inertial_number=0.2 --set run.duration=20 \
  --set run.warmup=20 -o "$work/ps2.h5" --quiet --threads 1 || { echo "FAIL PS run"; fail=1; }
"$nlgran" fit-local "$here/golden/ps-H20-I0.05.h5" "$work/ps2.h5" --plots "$work/fplots" -q || { echo "FAIL fit-local --plots"; fail=1; }
head -c 4 "$work/fplots/mu_I.png" 2>/dev/null | grep -q PNG || { echo "FAIL fit-local --plots: mu_I.png"; fail=1; }
/usr/bin/python3 - "$work/report/report.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
need = {"models": dict, "fitted_models": dict, "dem": dict, "fits": dict, "checks": dict, "parameters": dict}
for k, t in need.items():
    assert isinstance(r.get(k), t), f"report.json: {k} missing"
for name in ("local", "ngf", "ngf-dynamic", "scaling", "local@scene"):
    m = r["models"][name]
    for key in ("mode", "I_log_rms", "I_log_rms_below", "I_log_rms_above", "D_log_rms", "runtime_seconds"):
        assert key in m, f"report.json: models.{name}.{key} missing"
    assert m["mode"] == ("scene-stress" if "@scene" in name else "dem-stress")
for key in ("wall_seconds", "simulated_time", "I_rel_err", "D_rel_err"):
    assert key in r["dem"], f"report.json: dem.{key} missing"
for key in ("A", "scaling_A", "scaling_B"):
    assert "value" in r["fits"][key] and "err" in r["fits"][key]
for key in ("D_over_d2_shear_rate_above", "D_over_dv_d_above", "caged_fraction_below", "mu_0_from_caging"):
    assert key in r["checks"], f"report.json: checks.{key} missing"
print("ok   report.json schema")
PY
/usr/bin/python3 - "$work/run.h5" "$work/broken.h5" "$(dirname "$0")" <<'PY'
import sys, shutil, h5py
sys.path.insert(0, sys.argv[3])
import h5seal
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "a") as f:
    del f["profiles/diffusivity"]
h5seal.reseal(sys.argv[2])  # edited on purpose: its checksum recorded
PY
"$nlgran" compare "$work/broken.h5" -o "$work/report2" >"$work/out" 2>"$work/err"
rc=$?
if [[ $rc -eq 0 || $(wc -l <"$work/err") -ne 1 ]] || ! grep -q "missing dataset /profiles/diffusivity" "$work/err" || [[ -e "$work/report2" ]]; then
  echo "FAIL broken run: rc $rc, $(cat "$work/err")"; fail=1
else
  echo "ok   broken run: $(cat "$work/err")"
fi
exit $fail
