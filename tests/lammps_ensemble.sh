#!/usr/bin/env bash
# nlgran against LAMMPS on a walled flow, as ensembles: SEEDS runs of the scene by each engine
# (LAMMPS through export-lammps / mpirun -np 2 lmp / import-lammps, each from nlgran's compacted
# packing of that seed), every run measured by nlgran's code. One run of a quick walled flow does
# not resolve its profiles: between two nlgran seeds of the quick PSG the RMS of log10 I ratio is
# 0.10-0.23 and of the quick PF 0.32-0.35 (the sub-yield creep and the plug). The ensembles compare
# the engines' means against their seed-to-seed scatter.
#   lammps_ensemble.sh NLGRAN SCENE SEEDS [OUT.json]
#   (env SET="--set KEY=VALUE ...": for both engines; KEEP=DIR: keep the run files there)
# Over the strips more than 2 d from the walls (the scores' margin), with se = the standard error
# of the difference of the two means from each engine's seed scatter:
#   asserted: I(y) within an RMS of log10(mean LAMMPS / mean nlgran) of 0.1, over the strips whose
#   mean I is resolved (above twice its standard error) in both engines (in PF's plug I -> 0 and
#   its log is noise); D(y) within an RMS of 2 se.
#   reported: mu(y), sigma_yy(y), phi(y), vx(y) as RMS of difference / se; the flow rate (mean vx),
#   the wall separation and the top wall's stress ratio, each mean +- standard error.
# Skipped (exit 77) without LAMMPS and mpirun.
set -u
nlgran=$1 scene=$2 seeds=$3 out=${4:-}
command -v lmp >/dev/null && command -v mpirun >/dev/null || { echo "skipped: needs lmp and mpirun"; exit 77; }
root=(--oversubscribe); [[ $(id -u) == 0 ]] && root+=(--allow-run-as-root)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
for ((s = 1; s <= seeds; ++s)); do
  "$nlgran" run "$scene" ${SET:-} --set seed=$s -o "$work/nlgran-$s.h5" --threads 2 -q 2>/dev/null ||
    { echo "FAIL nlgran run seed $s"; exit 1; }
  "$nlgran" export-lammps "$scene" ${SET:-} --set seed=$s -o "$work/case" --threads 2 -q || { echo "FAIL export-lammps seed $s"; exit 1; }
  (cd "$work/case" && mpirun "${root[@]}" -np 2 lmp -in in.lammps -log log.lammps > lammps.out 2>&1) ||
    { echo "FAIL LAMMPS seed $s:"; tail -20 "$work/case/lammps.out"; exit 1; }
  "$nlgran" import-lammps "$work/case" -o "$work/lammps-$s.h5" -q || { echo "FAIL import-lammps seed $s"; exit 1; }
  rm -rf "$work/case"
  [[ -n ${KEEP:-} ]] && mkdir -p "$KEEP" && cp "$work/nlgran-$s.h5" "$work/lammps-$s.h5" "$KEEP/"
  echo "     seed $s done ($(($(date +%s) - start)) s)"
done
/usr/bin/python3 - "$work" "$seeds" "$out" <<'PY'
import sys, json, h5py, numpy as np
work, seeds, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
runs = {e: [h5py.File(f"{work}/{e}-{s}.h5", "r") for s in range(1, seeds + 1)] for e in ("nlgran", "lammps")}
for f in runs["lammps"]:
    assert f["run"].attrs["engine"] == "lammps"
strips = min(len(f["profiles/y"]) for e in runs for f in runs[e])
y = runs["nlgran"][0]["profiles/y"][:strips]
top = y[-1] + 0.5 * (y[1] - y[0])
keep = (y > 2) & (y < top - 2)
def stack(e, q):
    return np.array([f["profiles/" + q][:strips] for f in runs[e]])
def mean_se(a):
    m = np.nanmean(a, axis=0)
    n = np.sum(np.isfinite(a), axis=0)
    s = np.nanstd(a, axis=0, ddof=1) if a.shape[0] > 1 else np.full(a.shape[1], np.nan)
    return m, s / np.sqrt(np.maximum(n, 1)), n
report, bad = {"scene": runs["nlgran"][0].attrs["name"], "seeds": seeds, "strips": int(keep.sum())}, []
def z_rms(q, log=False):
    a, b = stack("nlgran", q), stack("lammps", q)
    if log:
        a, b = np.log10(np.where(a > 0, a, np.nan)), np.log10(np.where(b > 0, b, np.nan))
    (ma, ea, na), (mb, eb, nb) = mean_se(a), mean_se(b)
    se = np.hypot(ea, eb)
    ok = keep & np.isfinite(ma) & np.isfinite(mb) & (se > 0) & (na >= 2) & (nb >= 2)
    z = (mb - ma)[ok] / se[ok]
    return float(np.sqrt(np.mean(z ** 2))) if len(z) else float("nan"), int(ok.sum())
# I(y): log ratio of the ensemble means over the resolved strips
Ia, Ib = stack("nlgran", "inertial_number"), stack("lammps", "inertial_number")
(ma, ea, _), (mb, eb, _) = mean_se(Ia), mean_se(Ib)
resolved = keep & (ma > 2 * ea) & (mb > 2 * eb)
rms_log = float(np.sqrt(np.mean(np.log10(mb[resolved] / ma[resolved]) ** 2)))
ok = rms_log <= 0.1
print(f"{'ok  ' if ok else 'FAIL'} I(y): RMS log10(LAMMPS / nlgran) of the means {rms_log:.3f} over {resolved.sum()} resolved "
      f"strips of {keep.sum()} (tolerance 0.1)")
report["I_rms_log10"], report["I_strips"] = rms_log, int(resolved.sum())
if not ok: bad.append("I(y)")
zD, nD = z_rms("diffusivity")
ok = zD <= 2
print(f"{'ok  ' if ok else 'FAIL'} D(y): RMS (LAMMPS - nlgran) / se {zD:.2f} over {nD} strips (tolerance 2)")
report["D_rms_z"], report["D_strips"] = zD, nD
if not ok: bad.append("D(y)")
for q, log in (("inertial_number", True), ("mu", False), ("sigma_yy", False), ("phi", False), ("vx_transport", False)):
    z, n = z_rms(q, log)
    print(f"     {q + ('(log)' if log else ''):20s}(y): RMS (LAMMPS - nlgran) / se {z:.2f} over {n} strips")
    report[q + "_rms_z"] = z
for name in ("mean_vx", "separation", "top_wall_stress_ratio", "kinetic_energy"):
    va = np.array([np.mean(f["series/" + name][:]) for f in runs["nlgran"]])
    vb = np.array([np.mean(f["series/" + name][:]) for f in runs["lammps"]])
    sa, sb = va.std(ddof=1) / np.sqrt(len(va)), vb.std(ddof=1) / np.sqrt(len(vb))
    z = (vb.mean() - va.mean()) / np.hypot(sa, sb)
    print(f"     {name:22s}: nlgran {va.mean():.4f} +- {sa:.4f}, LAMMPS {vb.mean():.4f} +- {sb:.4f} "
          f"({(vb.mean() / va.mean() - 1) * 100:+.1f}%, {z:+.2f} se)")
    report[name] = {"nlgran": [float(v) for v in va], "lammps": [float(v) for v in vb]}
if out:
    with open(out, "w") as fh:
        json.dump(report, fh, indent=1)
sys.exit(1 if bad else 0)
PY
