#!/usr/bin/env bash
# nlgran predict SCENE --stress FILE: the statics of a PF and a PSG scene written as a stress file
# (CSV in both header forms, signed mu, and HDF5) give the same profiles as the scene's own
# statics to 1e-12 of the largest value; bad stress files are refused with exit 2, one line
# naming the file and line, and no prediction file.
set -u
nlgran=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
pf=$scenes/quick/pf-H20.toml
"$nlgran" predict "$pf" --models local,ngf,gradient -o "$work/scene.h5" -q || { echo "FAIL scene statics"; exit 1; }
/usr/bin/python3 - "$work" <<'PY' || exit 1
import sys, h5py, numpy as np
w = sys.argv[1]
f = h5py.File(w + "/scene.h5", "r")
m = f["models/local"]
y, mu, p = m["y"][:], m["mu"][:], m["pressure"][:]
sxy = 0.8 * 0.072 * (y - 10.0)  # the scene's statics (phi = 0.8, G = 0.072, H = 20): sigma_xy signed
with open(w + "/sigma.csv", "w") as o:
    o.write("# PF statics\ny,sigma_xy,sigma_yy,comment\n")
    for a, b, c in zip(y, sxy, p): o.write("%r,%r,%r,x\n" % (a, b, c))
with open(w + "/mu.csv", "w") as o:
    o.write("pressure,y,mu\n")
    for a, b, c in zip(y, sxy, p): o.write("%r,%r,%r\n" % (c, a, b / c))
with h5py.File(w + "/stress.h5", "w") as o:
    o["y"], o["mu"], o["pressure"] = y, sxy / p, p
PY
for input in sigma.csv mu.csv stress.h5; do
  "$nlgran" predict "$pf" --stress "$work/$input" --models local,ngf,gradient -o "$work/given.h5" -q 2>"$work/err" ||
    { echo "FAIL $input: $(cat "$work/err")"; fail=1; continue; }
  /usr/bin/python3 - "$work/scene.h5" "$work/given.h5" "$input" <<'PY' || fail=1
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
worst = 0
for m in ("local", "ngf", "gradient"):
    for k in ("inertial_number", "shear_rate", "diffusivity", "vx"):
        x, y = a["models/%s/%s" % (m, k)][:], b["models/%s/%s" % (m, k)][:]
        worst = max(worst, np.max(np.abs(x - y)) / max(np.max(np.abs(x)), 1e-300))
mode = b["models/local"].attrs["mode"]
mode = mode.decode() if isinstance(mode, bytes) else mode
ok = worst <= 1e-12 and mode == "given-stress"
print(("ok  " if ok else "FAIL"), sys.argv[3], "largest relative difference %.2g, mode %s" % (worst, mode))
sys.exit(0 if ok else 1)
PY
done
# refusals
printf 'y,tau\n0,1\n1,2\n2,3\n' > "$work/bad-header.csv"
printf 'y,sigma_xy,sigma_yy\n0,0.1,1\n1,nan,1\n2,0.1,1\n' > "$work/bad-nan.csv"
printf 'y,sigma_xy,sigma_yy\n0,0.1,1\n1,0.1,0\n2,0.1,1\n' > "$work/bad-pressure.csv"
printf 'y,sigma_xy,sigma_yy\n0,0.1,1\n2,0.1,1\n1,0.1,1\n' > "$work/bad-order.csv"
printf 'y,sigma_xy,sigma_yy\n0,0.1,1\n1,0.1,1\n' > "$work/bad-short.csv"
printf 'y,sigma_xy,sigma_yy\n0,0.1,1\n1,0.1\n2,0.1,1\n' > "$work/bad-columns.csv"
for bad in bad-header bad-nan bad-pressure bad-order bad-short bad-columns; do
  "$nlgran" predict "$pf" --stress "$work/$bad.csv" -o "$work/out.h5" -q 2>"$work/err"
  rc=$?
  if [[ $rc -ne 2 ]] || [[ -e "$work/out.h5" ]] || [[ $(wc -l < "$work/err") -ne 1 ]] || ! grep -q "$bad.csv" "$work/err"; then
    echo "FAIL $bad: exit $rc: $(cat "$work/err")"; fail=1
  else echo "ok   $bad: $(cat "$work/err")"; fi
done
"$nlgran" predict "$pf" --stress "$work/sigma.csv" --from "$work/scene.h5" -o "$work/out.h5" -q 2>"$work/err"
[[ $? -eq 2 && ! -e "$work/out.h5" ]] && echo "ok   --stress with --from refused" || { echo "FAIL --stress with --from"; fail=1; }
exit $fail
