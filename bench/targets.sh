#!/usr/bin/env bash
# Every speed and memory target of the DEM and the continuum side, measured in one command, each
# with the number reached and whether it is met (docs/performance.md has the last results):
#   bash bench/targets.sh [BUILD_DIR] [REPEATS]      (21 minutes on this 2-core VM, idle; LAMMPS needed)
#  0. the bench on one thread pinned to each CPU (a VM's CPUs can differ by 25% for minutes), and
#     the round trip of a cache line between the first two (bench_core_latency), and what an empty
#     step's synchronisation costs two threads (bench_team_sync)
#  1. nlgran per core against LAMMPS at 3.6k and 57.8k grains (bench/lammps/speed_ratio.sh): >= 4x
#  2. the cost per grain-step at 1.04e6 grains (17 x 17 tiles of a compacted 3.6k cell) within 20% of 3.6k
#     (two 1.04e6 runs between three 3.6k runs: the larger ratio)
#  3. engine memory <= 400 B per grain (peak resident memory of the bench at 1.04e6 grains)
#  4. MSD recording <= 400 B per grain at 100 origins (bench_msd at 57.8k grains)
#  5. two threads on whole runs (the command's wall time, medians of REPEATS): PS of 3.6k grains over
#     200 t_i >= 1.85x; PSG and PF of about 1200 grains over 400 t_i >= 1.7x
#  6. packing + compaction of 57.8k grains under 10% of a 100 t_i run (one thread)
#  7. `nlgran predict`, steady ngf on 1000 cells in a fresh process: runtime_seconds <= 30 us, and the
#     first call's time beside it (bench/predict_first_solve.sh)
# Run it on an otherwise idle machine: a second job on the cores halves the two-thread numbers.
set -eu
build=$(realpath "${1:-build}") repeats=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cpus.sh"
bench=$build/bench/bench_plane_shear nlgran=$build/nlgran
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
verdict() { /usr/bin/python3 -c "import sys; v, t, ge = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3] == 'ge'; print('met' if (v >= t if ge else v <= t) else 'NOT met')" "$@"; }

echo "== 0. the cores: bench PS 3.6k on one thread pinned to each CPU (unequal CPUs bound the two-thread gains)"
for cpu in $(usable_cpus); do
  echo "   CPU $cpu: $(taskset -c "$cpu" "$bench" --height 60 --threads 1 --steps 3000 --repeats 3 | tail -1 | sed -E 's/.*median ([0-9.e+]+) particle-steps.*/\1/') particle-steps/s"
done
# how long a cache line takes from one core to the other and back: the threads pay it at every
# wait between phases and for every grain across their row split (a VM's moves from minute to minute)
latency=$build/bench/bench_core_latency
echo "   $("$latency" 2>&1)"
echo "   $("$build/bench/bench_team_sync" 2>&1)"

echo "== 1. per core against LAMMPS (target >= 4)"
bash "$here/lammps/speed_ratio.sh" "$bench" 5000 | tee "$work/ratio.txt"
while read -r line; do
  r=$(echo "$line" | sed -E 's/.*ratio ([0-9.]+).*/\1/')
  echo "   $(echo "$line" | awk '{print $2}') grains: ratio $r -> $(verdict "$r" 4 ge)"
done < <(grep "ratio" "$work/ratio.txt")

echo "== 2./3. cost per grain-step at 1.04e6 grains against 3.6k, engine memory (one thread)"
# 3.6k, 1.04e6, 3.6k, 1.04e6, 3.6k: each 1.04e6 run against the mean of the 3.6k runs either side
# (a VM's speed drifts by 10-30% over minutes; run 8 of docs/performance-log.md measured 1.29x once
# and 1.12-1.14x in such an alternation an hour later)
rate() { echo "$1" | sed -E 's/.*median ([0-9.e+]+) particle-steps.*/\1/'; }
bytes() { echo "$1" | sed -E 's/.*MB \(([0-9]+) bytes\/grain.*/\1/'; }
small_run() { "$bench" --height 60 --threads 1 --steps 5000 --repeats 5 | tail -1; }
# warm-up past the second list build (~900 steps), which sorts the grains by cell: before it the
# 289 tiles are copies of one cell, in memory order, and their pairs repeat one pattern
big_run() { "$bench" --height 60 --tiles 17 --threads 1 --steps 300 --repeats 3 --warmup-steps 1200 | tail -1; }
s1=$(small_run); b1=$(big_run); s2=$(small_run); b2=$(big_run); s3=$(small_run)
for line in "$s1" "$b1" "$s2" "$b2" "$s3"; do echo "   $line"; done
big=$b2
cost=$(/usr/bin/python3 -c "
s1, b1, s2, b2, s3 = $(rate "$s1"), $(rate "$b1"), $(rate "$s2"), $(rate "$b2"), $(rate "$s3")
c = [(s1 + s2) / 2 / b1, (s2 + s3) / 2 / b2]
print(f'{max(c):.2f} (the two: {c[0]:.2f}, {c[1]:.2f})')")
echo "   cost per grain-step at 1.04e6 / at 3.6k, the larger of the two: $cost (target <= 1.2) -> $(verdict "${cost%% *}" 1.2 le)"
echo "   engine memory at 1.04e6 grains: $(bytes "$big") B per grain (target <= 400) -> $(verdict "$(bytes "$big")" 400 le)"

echo "== 4. MSD recording at 100 origins (57.8k grains, a 100 t_i measurement)"
msd=$("$build/bench/bench_msd" --grains 57845 --steps 77640 --origins 100)
echo "   $msd"
m=$(echo "$msd" | sed -E 's/.*MB \(([0-9]+) bytes\/grain.*/\1/')
echo "   $m B per grain (target <= 400) -> $(verdict "$m" 400 le)"

echo "== 5. two threads on whole runs (wall time of nlgran run, median of $repeats)"
"$nlgran" scene --template PS > "$work/ps.toml"  # its defaults: stiffness 1000, seed 1
whole_run() {  # whole_run LABEL TARGET SCENE [--set ...]
  /usr/bin/python3 - "$nlgran" "$work/w.h5" "$repeats" "$latency" "$@" <<'PY'
import re, statistics, subprocess, sys, time, h5py
nlgran, out, repeats, latency = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
label, target, args = sys.argv[5], float(sys.argv[6]), sys.argv[7:]
t = {1: [], 2: []}
trips = []
def trip():
    m = re.search(r"median ([0-9]+) ns", subprocess.run([latency, "--repeats", "3"], capture_output=True, text=True).stdout)
    return m.group(1) if m else "?"
for _ in range(repeats):
    for th in (1, 2):
        # the round trip between the cores just before and after the two-thread run (what the
        # second thread pays; the VM's moves within minutes)
        if th == 2: before = trip()
        t0 = time.monotonic()
        subprocess.run([nlgran, "run", *args, "-o", out, "--threads", str(th), "-q"], check=True, stderr=subprocess.DEVNULL)
        t[th].append(time.monotonic() - t0)
        if th == 2: trips.append(f"{before}/{trip()}")
a, b = statistics.median(t[1]), statistics.median(t[2])
grains = h5py.File(out, "r")["run"].attrs["grains"]
print(f"   {label:34s} {grains:5d} grains: 1 thread {a:6.1f} s, 2 threads {b:6.1f} s: {a / b:.2f}x "
      f"(target >= {target:g}) -> {'met' if a / b >= target else 'NOT met'}")
print(f"   {'':34s} each pair: " + ", ".join(f"{x:.2f}x" for x in (p / q for p, q in zip(t[1], t[2]))) +
      "; round trip between the cores before/after each two-thread run: " + ", ".join(trips) + " ns")
PY
}
whole_run "PS H = L = 60, I = 0.01, 200 t_i" 1.85 "$work/ps.toml" --set box.height=60 --set box.length=60 \
  --set drive.inertial_number=0.01 --set run.warmup=20 --set run.duration=180
# about 1200 grains, as the target says: H = 30, L = 40 (1194 grains; runs 4-14 used L = 30, 899
# grains, where two threads have less work each to share the same waits)
whole_run "PSG H = 30, L = 40, 400 t_i" 1.7 "$here/../scenes/study-quick/psg-H30-v0.316.toml" \
  --set box.length=40 --set run.warmup=50 --set run.duration=350
whole_run "PF H = 30, L = 40, 400 t_i" 1.7 "$here/../scenes/study-quick/pf-H30-G0.048.toml" \
  --set box.length=40 --set run.warmup=50 --set run.duration=350

echo "== 6. packing + compaction of 57.8k grains against a 100 t_i run (one thread)"
out=$("$bench" --height 240 --threads 1 --steps 2000 --repeats 3 --warmup-steps 1000)
echo "$out" | grep -E "set-up|median" | sed 's/^/   /'
/usr/bin/python3 - "$out" <<'PY'
import re, sys
t = sys.argv[1]
setup = float(re.search(r"packing \+ compaction ([0-9.]+) s", t).group(1))
m = re.search(r"grains ([0-9]+) .*median ([0-9.e+]+) particle-steps.*dt ([0-9.e+-]+) t_i", t)
n, rate, dt = float(m.group(1)), float(m.group(2)), float(m.group(3))
run = 100 / dt * n / rate
share = setup / (setup + run)
print(f"   set-up {setup:.1f} s, 100 t_i of shear {run:.1f} s: {100 * share:.1f}% of the run (target < 10%) -> "
      f"{'met' if share < 0.1 else 'NOT met'}")
PY

echo "== 7. predict in a fresh process: the file's runtime_seconds (target <= 30 us), and the first call"
bash "$here/predict_first_solve.sh" "$nlgran" 15 | tee "$work/predict.txt" | sed 's/^/   /'
ngf=$(grep "predict ngf" "$work/predict.txt" | sed -E 's/.*\(warm repeats\) median +([0-9.]+) us.*/\1/')
first=$(grep "predict ngf" "$work/predict.txt" | sed -E 's/.*fresh process +([0-9.]+) us.*/\1/')
echo "   ngf runtime_seconds $ngf us -> $(verdict "$ngf" 30 le); the first call $first us -> $(verdict "$first" 30 le)"
