#!/usr/bin/env bash
# Stop a real run with SIGINT, resume it, and compare with a run never stopped (same thread
# count): profiles, MSD and series must be identical; the stopped run leaves its checkpoint and
# no run file.
set -u
nlgran=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
for scene in psg_resume ps_resume; do
  "$nlgran" run "$data/$scene.toml" -o "$work/$scene-full.h5" --quiet --threads 1 2>/dev/null || { echo "FAIL $scene: full run"; fail=1; continue; }
  # each run its own progress file: with one shared file the wait below could read the previous
  # scene's lines before this run's redirection emptied it, and stop the run before its SIGINT
  # handler was set (SIGINT is ignored in a background job of a script): the run then finished
  progress="$work/$scene.progress"
  "$nlgran" run "$data/$scene.toml" -o "$work/$scene.h5" --quiet --threads 1 --progress-fd 3 2>"$work/err" 3>"$progress" &
  pid=$!
  # stop it once it reports the measurement (a fixed 2 s sleep raced a run that took 2 s)
  for _ in $(seq 600); do grep -q " measurement$" "$progress" 2>/dev/null && break; sleep 0.1; done
  kill -INT $pid
  wait $pid
  rc=$?
  if [[ $rc -ne 130 ]]; then echo "FAIL $scene: stopped run exit $rc (expected 130): $(cat "$work/err")"; fail=1; continue; fi
  [[ -s "$work/$scene.h5.checkpoint" ]] || { echo "FAIL $scene: no checkpoint"; fail=1; continue; }
  [[ -e "$work/$scene.h5" ]] && { echo "FAIL $scene: a run file after the stop"; fail=1; }
  echo "ok   $scene stopped: $(cat "$work/err")"
  "$nlgran" run "$data/$scene.toml" -o "$work/$scene.h5" --quiet --resume 2>/dev/null || { echo "FAIL $scene: resume"; fail=1; continue; }
  [[ -e "$work/$scene.h5.checkpoint" ]] && { echo "FAIL $scene: checkpoint left after completion"; fail=1; }
  /usr/bin/python3 - "$work/$scene-full.h5" "$work/$scene.h5" <<'PY' || fail=1
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
bad = []
for group in ("profiles", "msd", "series", "bulk"):
    if group not in a: continue
    for k in a[group]:
        if not np.array_equal(a[group][k][()], b[group][k][()], equal_nan=True): bad.append(f"/{group}/{k}")
if a["run"].attrs["steps"] != b["run"].attrs["steps"]: bad.append("/run steps")
print(("FAIL " + " ".join(bad[:5])) if bad else f"ok   {sys.argv[2]}: resumed run identical to the unbroken one")
sys.exit(1 if bad else 0)
PY
done
exit $fail
