#!/usr/bin/env bash
# --set table.key=value: overrides a scene key on run, predict and compare; the run file keeps the
# effective scene (compare re-reads it); a bad override is refused naming --set (exit 2, no output).
set -u
nlgran=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
ps=$scenes/quick/ps-H20-I0.05.toml
"$nlgran" run "$ps" -o "$work/r.h5" -q --threads 1 --set drive.inertial_number=0.1 --set run.duration=20 --set run.warmup=20 ||
  { echo "FAIL run with --set"; exit 1; }
/usr/bin/python3 - "$work/r.h5" <<'PY' || fail=1
import sys, h5py
f = h5py.File(sys.argv[1], "r")
scene = f.attrs["scene"]
T, I = f["run"].attrs["measured_time"], f["bulk/inertial_number"][()]
ok = abs(T - 20) < 0.5 and abs(I - 0.1) < 0.02 and "--set drive.inertial_number=0.1" in scene
print(("ok  " if ok else "FAIL"), "run --set: measured %.2f t_i, I = %.4f, scene records the overrides: %s" % (T, I, "--set" in scene))
sys.exit(0 if ok else 1)
PY
"$nlgran" compare "$work/r.h5" -o "$work/report" -q 2>"$work/err" && echo "ok   compare re-reads the effective scene" || { echo "FAIL compare: $(cat "$work/err")"; fail=1; }
pf=$scenes/quick/pf-H20.toml
"$nlgran" predict "$pf" --models ngf -o "$work/p1.h5" -q --set model.A=0.3 && "$nlgran" predict "$pf" --models ngf -o "$work/p2.h5" -q || { echo "FAIL predict --set"; fail=1; }
/usr/bin/python3 - "$work/p1.h5" "$work/p2.h5" <<'PY' || fail=1
import sys, h5py
a, b = (h5py.File(p, "r")["models/ngf"] for p in sys.argv[1:3])
A1, A2 = a.attrs["A"] if "A" in a.attrs else None, b.attrs["A"] if "A" in b.attrs else None
diff = abs(a["inertial_number"][:] - b["inertial_number"][:]).max()
ok = diff > 0 and (A1 is None or abs(A1 - 0.3) < 1e-12)
print(("ok  " if ok else "FAIL"), "predict --set model.A=0.3: A = %s, profiles differ by %.3g" % (A1, diff))
sys.exit(0 if ok else 1)
PY
for bad in "drive.inertial_number=-1" "drive.nope=1" "oops" "a.b.c=1" "box=3"; do
  "$nlgran" run "$ps" -o "$work/bad.h5" -q --set "$bad" 2>"$work/err"
  rc=$?
  if [[ $rc -ne 2 ]] || [[ -e "$work/bad.h5" ]] || ! grep -q -- "--set" "$work/err" || [[ $(wc -l < "$work/err") -ne 1 ]]; then
    echo "FAIL --set $bad: exit $rc: $(cat "$work/err")"; fail=1
  else echo "ok   $(cat "$work/err")"; fi
done
exit $fail
