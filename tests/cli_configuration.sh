#!/usr/bin/env bash
# Configurations in and out: a run's trajectory frames are complete configurations; export-config
# writes them as a LAMMPS data file and as extended XYZ with every value of the frame; run.initial
# starts a scene from either (no packing, no compaction) and the flow goes on from that state;
# bad configurations are refused in one line with exit 2 and no output.
#   cli_configuration.sh NLGRAN SCENES
set -u
nlgran=$1 scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
psg=$scenes/quick/psg-H20.toml ps=$scenes/quick/ps-H20-I0.05.toml
short=(--set run.warmup=5 --set run.duration=10 --threads 1 -q)
"$nlgran" run "$psg" "${short[@]}" --set measure.trajectory_every=5 -o "$work/psg.h5" 2>/dev/null || { echo "FAIL run psg"; exit 1; }
"$nlgran" run "$ps" "${short[@]}" --set measure.trajectory_every=5 -o "$work/ps.h5" 2>/dev/null || { echo "FAIL run ps"; exit 1; }
for g in psg ps; do
  "$nlgran" export-config "$work/$g.h5" -o "$work/$g.data" -q || { echo "FAIL export-config $g lammps-data"; fail=1; }
  "$nlgran" export-config "$work/$g.h5" --format xyz --frame 0 -o "$work/$g.xyz" -q || { echo "FAIL export-config $g xyz"; fail=1; }
done
# the files hold the frames exactly (17 digits in the data file, 10 in XYZ)
/usr/bin/python3 - "$work" <<'PY' || fail=1
import sys, h5py, numpy as np
w = sys.argv[1]
bad = False
for g in ("psg", "ps"):
    t = h5py.File(f"{w}/{g}.h5", "r")["trajectory"]
    n = len(t["kind"])
    lines = open(f"{w}/{g}.data").read().split("\n")
    a = lines.index("Atoms # sphere") + 2
    atoms = np.array([l.split() for l in lines[a:a + n]], float)
    v = lines.index("Velocities") + 2
    vel = np.array([l.split() for l in lines[v:v + n]], float)
    y_shift = 0.0
    checks = {"type": (atoms[:, 1] - 1, t["kind"][:]), "diameter": (atoms[:, 2], t["diameter"][:]),
              "x": (atoms[:, 4], t["x"][-1]), "y": (atoms[:, 5], t["y"][-1]),
              "vx": (vel[:, 1], t["vx"][-1]), "vy": (vel[:, 2], t["vy"][-1]), "omega": (vel[:, 6], t["omega"][-1])}
    for name, (got, want) in checks.items():
        err = np.max(np.abs(got - want))
        ok = err <= 1e-12 * max(1.0, np.max(np.abs(want)))
        bad |= not ok
        if not ok: print(f"FAIL {g} data file {name}: largest difference {err:.3g}")
    xyz = open(f"{w}/{g}.xyz").read().split("\n")
    rows = np.array([l.split() for l in xyz[2:2 + n]], float)
    head_ok = int(xyz[0]) == n and ("pbc=\"T T F\"" if g == "ps" else "pbc=\"T F F\"") in xyz[1]
    err = max(np.max(np.abs(rows[:, 3] - t["x"][0])), np.max(np.abs(rows[:, 4] - t["y"][0])), np.max(np.abs(rows[:, 6] - t["vx"][0])))
    ok = head_ok and err <= 1e-8 * 30 and np.array_equal(rows[:, 1], t["kind"][:])
    bad |= not ok
    kinds = np.bincount(t["kind"][:].astype(int), minlength=3)
    print(f"{'ok  ' if ok else 'FAIL'} {g}: {n} grains (kinds {kinds.tolist()}), data file and XYZ hold the frames (XYZ largest difference {err:.2g})")
sys.exit(1 if bad else 0)
PY
# run.initial from the data file and from the run file: no compaction (the steps are the warm-up
# and the measurement), and the flow continues from the frame: the first sampled mean vx and the
# wall separation are those of the frame's state
for src in psg.data psg.h5; do
  "$nlgran" run "$psg" --set "run.initial=\"$work/$src\"" --set run.warmup=0 --set run.duration=2 --threads 1 -q \
    -o "$work/from-$src.h5" 2>/dev/null || { echo "FAIL run from $src"; fail=1; continue; }
  /usr/bin/python3 - "$work/psg.h5" "$work/from-$src.h5" "$src" <<'PY' || fail=1
import sys, h5py, numpy as np
a, b, src = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r"), sys.argv[3]
t = a["trajectory"]
kind = t["kind"][:]
frame_vx = float(np.mean(t["vx"][-1][kind == 0]))
top = float(np.mean(t["y"][-1][kind == 2])) - float(np.mean(t["y"][-1][kind == 1]))
r = b["run"].attrs
steps_ok = abs(r["steps"] - round(2.0 / r["dt"])) <= 1
vx0, sep0 = float(b["series/mean_vx"][0]), float(b["series/separation"][0])
ok = steps_ok and abs(vx0 - frame_vx) <= 0.05 * abs(frame_vx) and abs(sep0 - top) <= 0.05
print(f"{'ok  ' if ok else 'FAIL'} run.initial = {src}: {r['steps']} steps (no compaction: {steps_ok}); first mean vx "
      f"{vx0:.4f} against the frame's {frame_vx:.4f}; separation {sep0:.3f} against {top:.3f}")
sys.exit(0 if ok else 1)
PY
done
# refusals: exit 2, one line, no output file
refuse() {  # refuse WHAT EXPECTED-TEXT COMMAND...
  local what=$1 expect=$2; shift 2
  "$@" 2>"$work/err" >/dev/null; local rc=$?
  if [[ $rc == 2 && $(wc -l < "$work/err") == 1 ]] && grep -q -- "$expect" "$work/err" && [[ ! -e $work/out.h5 && ! -e $work/out.data ]]; then
    echo "ok   refused $what: $(cat "$work/err")"
  else
    echo "FAIL $what: exit $rc, $(cat "$work/err")"; fail=1
  fi
}
"$nlgran" run "$psg" "${short[@]}" -o "$work/plain.h5" 2>/dev/null
refuse "a run file without trajectory" "no complete trajectory frames" "$nlgran" run "$psg" --set "run.initial=\"$work/plain.h5\"" -o "$work/out.h5" -q
refuse "a missing configuration" "cannot open" "$nlgran" run "$psg" --set "run.initial=\"$work/none.data\"" -o "$work/out.h5" -q
refuse "a plane-shear configuration for a walled flow" "walled flow needs" "$nlgran" run "$psg" --set "run.initial=\"$work/ps.data\"" -o "$work/out.h5" -q
refuse "a box length that is not the scene's" "box.length" "$nlgran" run "$psg" --set box.length=30 --set "run.initial=\"$work/psg.data\"" -o "$work/out.h5" -q
refuse "walls in a plane-shear scene" "has wall grains" "$nlgran" run "$ps" --set "run.initial=\"$work/psg.data\"" -o "$work/out.h5" -q
sed 's/^5 1 /5 7 /' "$work/psg.data" > "$work/bad.data"
refuse "an atom type outside 1-3" "atom type 7" "$nlgran" run "$psg" --set "run.initial=\"$work/bad.data\"" -o "$work/out.h5" -q
head -n 60 "$work/psg.data" > "$work/cut.data"  # a file cut after a whole line
refuse "a cut data file" "missing from the Atoms section" "$nlgran" run "$psg" --set "run.initial=\"$work/cut.data\"" -o "$work/out.h5" -q
refuse "export-config without trajectory" "no complete trajectory frames" "$nlgran" export-config "$work/plain.h5" -o "$work/out.data"
refuse "a frame out of range" "out of range" "$nlgran" export-config "$work/psg.h5" --frame 99 -o "$work/out.data"
exit $fail
