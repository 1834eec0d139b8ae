#!/usr/bin/env bash
# nlgran against LAMMPS on the same scene, through export-lammps / mpirun -np 2 lmp / import-lammps:
# both engines start from nlgran's compacted packing and are measured by nlgran's code.
#   lammps_cross_check.sh NLGRAN SCENE [REFERENCE.h5] [--strict]
# REFERENCE: nlgran's run of SCENE (made here on 2 threads when not given). Always: bulk I within 5%,
# sigma_yy within 1%, phi within 0.5%, D within twice the combined error, I(y) within an RMS of log10
# ratio 0.1. Bulk mu: within 3% with --strict (the validation case, PS H = L = 40: errors 0.3%),
# within 5% in the small case of the default suite: one 402-grain run resolves no better (measured:
# mu of nine runs of the quick PS, six nlgran and three LAMMPS from different packings, spans
# 0.3194-0.3357, and its block error understates that scatter by about 1.3x).
# Skipped (exit 77) without LAMMPS and mpirun.
set -u
nlgran=$1 scene=$2 reference=${3:-} strict=${4:-}
[[ $reference == --strict ]] && { strict=--strict; reference=""; }
# refusals need no LAMMPS: a geometry not bridged yet, a folder without a case (exit 2, one line)
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
"$nlgran" export-lammps "$here/../scenes/quick/psg-H20.toml" -o "$tmp/x" -q 2>"$tmp/err"; rc=$?
{ [[ $rc == 2 && ! -e $tmp/x ]] && grep -q "plane_shear scenes so far" "$tmp/err"; } || { echo "FAIL export-lammps of a PSG scene: exit $rc, $(cat "$tmp/err")"; exit 1; }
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
def bulk(f, q): return f["bulk/" + q][()], f["bulk/" + q + "_err"][()]
for q, tol in (("mu", 0.03 if strict else 0.05), ("inertial_number", 0.05), ("sigma_yy", 0.01), ("phi", 0.005)):
    (x, ex), (y, ey) = bulk(a, q), bulk(b, q)
    rel, z = y / x - 1, abs(y - x) / np.hypot(ex, ey)
    ok = abs(rel) <= tol
    print(f"{'ok  ' if ok else 'FAIL'} bulk {q}: nlgran {x:.4f} +- {ex:.4f}, LAMMPS {y:.4f} +- {ey:.4f} "
          f"({rel * 100:+.1f}%, tolerance {tol * 100:.1f}%; {z:.2f} combined errors)")
    if not ok: bad.append(q)
(x, ex), (y, ey) = bulk(a, "diffusivity"), bulk(b, "diffusivity")
z = abs(y - x) / np.hypot(ex, ey)
print(f"{'ok  ' if z <= 2 else 'FAIL'} bulk D: nlgran {x:.5f} +- {ex:.5f}, LAMMPS {y:.5f} +- {ey:.5f} ({z:.2f} combined errors, tolerance 2)")
if z > 2: bad.append("D")
I1, I2 = a["profiles/inertial_number"][:], b["profiles/inertial_number"][:]
ok = (I1 > 0) & (I2 > 0)
rms = float(np.sqrt(np.mean(np.log10(I2[ok] / I1[ok]) ** 2)))
print(f"{'ok  ' if rms <= 0.1 else 'FAIL'} I(y): RMS of log10(LAMMPS / nlgran) {rms:.3f} over {ok.sum()} strips (tolerance 0.1)")
if rms > 0.1: bad.append("I(y)")
for q in ("dv",):
    (x, ex), (y, ey) = bulk(a, q), bulk(b, q)
    print(f"     bulk {q}: nlgran {x:.4f} +- {ex:.4f}, LAMMPS {y:.4f} +- {ey:.4f}")
sys.exit(1 if bad else 0)
PY
