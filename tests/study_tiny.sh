#!/usr/bin/env bash
# nlgran study on the tiny set (tests/study-tiny, ~20 s on 2 cores): the whole output checked by
# study_check.py; a second invocation runs nothing; a deleted run file is run again, alone; an
# interrupted study resumes its runs from their checkpoints; two seeds of a flow are merged; a set
# with a bad scene is refused
# (exit 2) before anything is written.
set -u
nlgran=$1
here=$(cd "$(dirname "$0")" && pwd)
set_dir=$here/study-tiny
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if "$@"; then :; else echo "FAIL: $*"; fail=1; fi; }

# a bad scene: refused, nothing written
mkdir "$work/bad-set"
cp "$set_dir"/*.toml "$work/bad-set/"
sed -i 's/^inertial_number = .*/inertial_number = -1/' "$work/bad-set/ps-H20-I0.05.toml"
"$nlgran" study "$work/bad-set" -o "$work/bad-out" >"$work/bad.txt" 2>&1
rc=$?
if [[ $rc -ne 2 ]] || [[ -e "$work/bad-out" ]] || ! grep -q "ps-H20-I0.05.toml" "$work/bad.txt"; then
  echo "FAIL bad scene: exit $rc, output $(ls "$work/bad-out" 2>&1 | head -1): $(cat "$work/bad.txt")"; fail=1
else echo "ok   bad scene refused: $(tail -1 "$work/bad.txt")"; fi

# the whole study
"$nlgran" study "$set_dir" -o "$work/out" --jobs 2 >"$work/first.txt" 2>&1 || { echo "FAIL study: $(tail -5 "$work/first.txt")"; fail=1; }
tail -2 "$work/first.txt"
/usr/bin/python3 "$here/study_check.py" "$work/out" "$set_dir" || fail=1

# nothing to run the second time; then one deleted run, alone
"$nlgran" study "$set_dir" -o "$work/out" --jobs 2 >"$work/second.txt" 2>&1
grep -q ", 0 to run" "$work/second.txt" || { echo "FAIL second study ran again: $(head -1 "$work/second.txt")"; fail=1; }
rm "$work/out/runs/psg-H20.h5"
"$nlgran" study "$set_dir" -o "$work/out" --jobs 2 >"$work/third.txt" 2>&1
if grep -q ", 1 to run" "$work/third.txt" && [[ -s "$work/out/runs/psg-H20.h5" ]]; then echo "ok   only the deleted run was run again"
else echo "FAIL after deleting a run: $(head -1 "$work/third.txt")"; fail=1; fi

# a second seed of one flow: run alone (the other runs reused), studied as one flow with the first
mkdir "$work/seeds"
cp "$set_dir"/*.toml "$work/seeds/"
sed 's/^seed = 1/seed = 2/' "$set_dir/psg-H20.toml" > "$work/seeds/psg-H20-s2.toml"
mkdir "$work/seeds-out" && cp -r "$work/out/runs" "$work/seeds-out/"
"$nlgran" study "$work/seeds" -o "$work/seeds-out" --jobs 2 >"$work/seeds.txt" 2>&1
if grep -q ", 1 to run" "$work/seeds.txt" && grep -q "2 seeds of one flow" "$work/seeds.txt" &&
   [[ -s "$work/seeds-out/reports/psg-H20-s2+1seeds/report.md" ]]; then echo "ok   two seeds studied as one flow"
else echo "FAIL seeds: $(grep -v '^  ' "$work/seeds.txt" | head -5)"; fail=1; fi

# an interrupted study resumes from the checkpoint: stopped once its run has written a checkpoint
# (every second here; none exists before the compaction ends, however slow the build)
mkdir "$work/one"
cp "$set_dir/psg-H20.toml" "$work/one/"
every="--set run.checkpoint_every=1"
"$nlgran" study "$work/one" -o "$work/int" --jobs 1 --threads 1 $every >"$work/int1.txt" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [[ -s "$work/int/runs/psg-H20.h5.checkpoint" ]] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.2
done
kill -INT $pid
wait $pid
rc=$?
if [[ $rc -ne 130 ]] || [[ ! -s "$work/int/runs/psg-H20.h5.checkpoint" ]]; then
  echo "FAIL interrupt: exit $rc, runs: $(ls "$work/int/runs")"; fail=1
else
  "$nlgran" study "$work/one" -o "$work/int" --jobs 1 $every >"$work/int2.txt" 2>&1
  rc=$?
  if [[ $rc -eq 0 ]] && grep -q "resuming its checkpoint" "$work/int2.txt" && [[ -s "$work/int/study.json" ]]; then
    echo "ok   interrupted study resumed from its checkpoint"
  else echo "FAIL resume: exit $rc: $(cat "$work/int2.txt" | head -5)"; fail=1; fi
fi
exit $fail
