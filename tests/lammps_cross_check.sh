#!/usr/bin/env bash
# nlgran against LAMMPS on the same scene, through export-lammps / mpirun -np 2 lmp / import-lammps:
# both engines start from nlgran's compacted packing and are measured by nlgran's code.
#   lammps_cross_check.sh NLGRAN SCENE [REFERENCE.h5] [--strict]
# REFERENCE: nlgran's run of SCENE (made here on 2 threads when not given).
# Walled flows (PSG, PF): over the strips more than 2 d from the walls, I(y) within an RMS of log10
# ratio 0.1 and D(y) within an RMS of 2 combined errors; mu, sigma_yy, phi, vx are reported.
# PS: bulk I within 5% (8% in the small case),
# sigma_yy within 1%, phi within 0.5%, D within twice the combined error, I(y) within an RMS of log10
# ratio 0.1. Bulk mu: within 3% with --strict (the validation case, PS H = L = 40: errors 0.3%),
# within 5% in the small case of the default suite: one 402-grain run resolves no better (measured:
# mu of nine runs of the quick PS, six nlgran and three LAMMPS from different packings, spans
# 0.3194-0.3357, and its block error understates that scatter by about 1.3x). Bulk I alike: in twelve
# nlgran runs of the quick PS (six seeds under each of two compaction protocols) it spans
# 0.0483-0.0523 (standard deviation 2.5%, so two runs differ by more than 5% about one time in six);
# with 5% the small case failed once at nlgran 0.0488, LAMMPS 0.0514, both inside that span.
# Skipped (exit 77) without LAMMPS and mpirun.
set -u
nlgran=$1 scene=$2 reference=${3:-} strict=${4:-}
[[ $reference == --strict ]] && { strict=--strict; reference=""; }
# refusals need no LAMMPS: what the bridge does not export (an inclined plane's start angle), a
# folder without a case (exit 2, one line)
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
"$nlgran" export-lammps "$here/../scenes/quick/ip-H12.toml" --set drive.start_angle=30 --set drive.start_time=10 -o "$tmp/x" -q 2>"$tmp/err"; rc=$?
{ [[ $rc == 2 && ! -e $tmp/x ]] && grep -q "drive.start_angle" "$tmp/err"; } || { echo "FAIL export-lammps of an inclined plane with a start angle: exit $rc, $(cat "$tmp/err")"; exit 1; }
mkdir "$tmp/empty"
"$nlgran" import-lammps "$tmp/empty" --scene "$scene" -o "$tmp/r.h5" -q 2>"$tmp/err"; rc=$?
{ [[ $rc == 2 && ! -e $tmp/r.h5 ]] && [[ $(wc -l < "$tmp/err") == 1 ]]; } || { echo "FAIL import-lammps of an empty folder: exit $rc, $(cat "$tmp/err")"; exit 1; }
echo "ok   refused: $(cat "$tmp/err")"
rm -rf "$tmp"
command -v lmp >/dev/null && command -v mpirun >/dev/null || { echo "skipped: needs lmp and mpirun (apt-get install lammps openmpi-bin)"; exit 77; }
root=(--oversubscribe); [[ $(id -u) == 0 ]] && root+=(--allow-run-as-root)  # oversubscribe: a 1-core machine runs -np 2 too
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [[ -z $reference ]]; then
  reference=$work/nlgran.h5
  "$nlgran" run "$scene" -o "$reference" --threads 2 -q 2>/dev/null || { echo "FAIL nlgran run"; exit 1; }
fi
start=$(date +%s)
"$nlgran" export-lammps "$scene" -o "$work/case" --threads 2 -q || { echo "FAIL export-lammps"; exit 1; }
(cd "$work/case" && mpirun "${root[@]}" -np 2 lmp -in in.lammps -log log.lammps > lammps.out 2>&1) ||
  { echo "FAIL LAMMPS:"; tail -20 "$work/case/lammps.out"; exit 1; }
lammps_done=$(date +%s)
dumps=$(du -sm "$work/case" | cut -f1)
"$nlgran" import-lammps "$work/case" -o "$work/lammps.h5" -q || { echo "FAIL import-lammps"; exit 1; }
echo "     export + LAMMPS (mpirun -np 2): $((lammps_done - start)) s, dumps $dumps MB; import: $(($(date +%s) - lammps_done)) s"
/usr/bin/python3 - "$reference" "$work/lammps.h5" "$strict" <<'PY'
import sys, h5py, numpy as np
a, b, strict = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r"), sys.argv[3] == "--strict"
bad = []
if b["run"].attrs["engine"] != "lammps" or a["run"].attrs["engine"] != "nlgran":
    bad.append("engine attributes")
geometry = a.attrs["geometry"]
if b.attrs["geometry"] != geometry: bad.append("geometry")
y = a["profiles/y"][:]
if geometry == "plane_shear":
    keep = np.ones(len(y), bool)
    def bulk(f, q): return f["bulk/" + q][()], f["bulk/" + q + "_err"][()]
    for q, tol in (("mu", 0.03 if strict else 0.05), ("inertial_number", 0.05 if strict else 0.08), ("sigma_yy", 0.01),
                   ("phi", 0.005)):
        (x, ex), (v, ev) = bulk(a, q), bulk(b, q)
        rel, z = v / x - 1, abs(v - x) / np.hypot(ex, ev)
        ok = abs(rel) <= tol
        print(f"{'ok  ' if ok else 'FAIL'} bulk {q}: nlgran {x:.4f} +- {ex:.4f}, LAMMPS {v:.4f} +- {ev:.4f} "
              f"({rel * 100:+.1f}%, tolerance {tol * 100:.1f}%; {z:.2f} combined errors)")
        if not ok: bad.append(q)
    (x, ex), (v, ev) = bulk(a, "diffusivity"), bulk(b, "diffusivity")
    z = abs(v - x) / np.hypot(ex, ev)
    print(f"{'ok  ' if z <= 2 else 'FAIL'} bulk D: nlgran {x:.5f} +- {ex:.5f}, LAMMPS {v:.5f} +- {ev:.5f} ({z:.2f} combined errors, tolerance 2)")
    if z > 2: bad.append("D")
    (x, ex), (v, ev) = bulk(a, "dv"), bulk(b, "dv")
    print(f"     bulk dv: nlgran {x:.4f} +- {ex:.4f}, LAMMPS {v:.4f} +- {ev:.4f}")
else:
    # walled flows: the strips more than 2 d from either wall (the scores' margin)
    if len(b["profiles/y"]) != len(y): bad.append("strip count")
    y = y[: len(b["profiles/y"])]
    top = y[-1] + 0.5 * (y[1] - y[0])
    keep = (y > 2) & (y < top - 2)
    def z_of(q):
        x, v = a["profiles/" + q][:][keep], b["profiles/" + q][:][keep]
        e = np.hypot(a["profiles/" + q + "_err"][:][keep], b["profiles/" + q + "_err"][:][keep])
        ok = np.isfinite(x) & np.isfinite(v) & (e > 0)
        return x[ok], v[ok], (v[ok] - x[ok]) / e[ok]
    for q in ("mu", "sigma_yy", "phi", "vx_transport"):
        x, v, z = z_of(q)
        print(f"     {q:13s}(y): RMS (LAMMPS - nlgran) / combined error {np.sqrt(np.mean(z ** 2)):.2f}, mean {np.mean(z):+.2f} over {len(z)} strips")
    x, v, z = z_of("diffusivity")
    rms = float(np.sqrt(np.mean(z ** 2)))
    ok = rms <= 2
    print(f"{'ok  ' if ok else 'FAIL'} D(y): RMS (LAMMPS - nlgran) / combined error {rms:.2f} over {len(z)} strips (tolerance 2); "
          f"strip mean nlgran {np.mean(x):.5f}, LAMMPS {np.mean(v):.5f}")
    if not ok: bad.append("D(y)")
    for s in ("separation", "top_wall_normal_stress", "top_wall_stress_ratio", "mean_vx"):
        if s in a["series"] and s in b["series"]:
            print(f"     series {s}: nlgran {np.mean(a['series/' + s][:]):.4f}, LAMMPS {np.mean(b['series/' + s][:]):.4f}")
I1, I2 = a["profiles/inertial_number"][:][: len(keep)][keep], b["profiles/inertial_number"][:][: len(keep)][keep]
ok = (I1 > 0) & (I2 > 0)
rms = float(np.sqrt(np.mean(np.log10(I2[ok] / I1[ok]) ** 2)))
print(f"{'ok  ' if rms <= 0.1 else 'FAIL'} I(y): RMS of log10(LAMMPS / nlgran) {rms:.3f} over {ok.sum()} strips (tolerance 0.1)")
if rms > 0.1: bad.append("I(y)")
sys.exit(1 if bad else 0)
PY
rc=$?
[[ $strict == --strict ]] && exit $rc
# the walled route (PSG, 100 + 100 t_i): its stresses through both engines. sigma_yy(y) (the top
# wall's load plus the weight above) and mu(y) agree within RMS 2 combined block errors over the
# strips more than 2 d from the walls. (The flow itself does not: one run of the quick PSG does not
# resolve its creep, and LAMMPS's creeps faster at this dt; tests/lammps_ensemble.sh compares it.)
psg=$here/../scenes/quick/psg-H20.toml
short=(--set run.warmup=100 --set run.duration=100)
"$nlgran" run "$psg" "${short[@]}" -o "$work/psg-nlgran.h5" --threads 2 -q 2>/dev/null || { echo "FAIL nlgran PSG run"; exit 1; }
"$nlgran" export-lammps "$psg" "${short[@]}" -o "$work/psg" --threads 2 -q || { echo "FAIL export-lammps PSG"; exit 1; }
(cd "$work/psg" && mpirun "${root[@]}" -np 2 lmp -in in.lammps -log log.lammps > lammps.out 2>&1) ||
  { echo "FAIL LAMMPS PSG:"; tail -20 "$work/psg/lammps.out"; exit 1; }
"$nlgran" import-lammps "$work/psg" -o "$work/psg-lammps.h5" -q || { echo "FAIL import-lammps PSG"; exit 1; }
/usr/bin/python3 - "$work/psg-nlgran.h5" "$work/psg-lammps.h5" <<'PY' || rc=1
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
bad = b["run"].attrs["engine"] != "lammps" or b.attrs["geometry"] != "plane_shear_gravity"
y = a["profiles/y"][:]
n = min(len(y), len(b["profiles/y"]))
top = y[n - 1] + 0.5 * (y[1] - y[0])
keep = (y[:n] > 2) & (y[:n] < top - 2)
for q in ("sigma_yy", "mu"):
    x, v = a["profiles/" + q][:n][keep], b["profiles/" + q][:n][keep]
    e = np.hypot(a["profiles/" + q + "_err"][:n][keep], b["profiles/" + q + "_err"][:n][keep])
    z = (v - x) / e
    rms = float(np.sqrt(np.mean(z ** 2)))
    ok = rms <= 2
    bad |= not ok
    print(f"{'ok  ' if ok else 'FAIL'} PSG {q}(y): RMS (LAMMPS - nlgran) / combined error {rms:.2f}, mean relative "
          f"difference {np.mean(v / x - 1) * 100:+.2f}% over {keep.sum()} strips (tolerance 2)")
sys.exit(1 if bad else 0)
PY
exit $rc
