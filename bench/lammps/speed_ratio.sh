#!/usr/bin/env bash
# nlgran against LAMMPS per core on the same PS system: one process / one thread each,
# LAMMPS `pair granular hooke` + linear_history + mass_velocity damping, skin 0.3 d, neighbour check
# every step (bench/lammps/plane_shear.in), nlgran bench_plane_shear (median of 5 blocks), at about
# 3.6k and 57.6k grains. Prints particle-steps/s of both and their ratio.
#   bash bench/lammps/speed_ratio.sh build/bench/bench_plane_shear [STEPS]
# Measured (2-core VM, idle, 5000 steps at I = 0.01, 12 min in all): 3596 grains nlgran 2.94e7,
# LAMMPS 5.57e6 (ratio 5.28); 57845 grains nlgran 1.33e7, LAMMPS 4.01e6 (ratio 3.32). LAMMPS with
# skin 0.2 instead of 0.3 at 3600 atoms: 4.58e6 (slower), so 0.3 is kept as the faster reference.
# Both run pinned to one CPU (the last this process may use; NLGRAN_BENCH_CPU=K to choose): on
# the 2-core VM one CPU ran nlgran's bench 25% slower than the other for minutes at a time.
set -eu
bench=${1:-build/bench/bench_plane_shear} steps=${2:-5000}
here=$(cd "$(dirname "$0")" && pwd)
command -v lmp >/dev/null || { echo "needs LAMMPS: apt-get install lammps" >&2; exit 2; }
. "$here/../cpus.sh"
cpu=${NLGRAN_BENCH_CPU:-$(usable_cpus | awk '{print $NF}')}
pin() { taskset -c "$cpu" "$@"; }
echo "(both pinned to CPU $cpu)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for pair in "75 60" "300 240"; do
  set -- $pair
  side=$1 h=$2
  # LAMMPS: compaction (20000 steps), then the shear; its speed is the last loop (the measurement)
  (cd "$work" && pin lmp -in "$here/plane_shear.in" -var I 0.01 -var seed 4711 -var side "$side" -var comp 20000 \
     -var warm 2000 -var meas "$steps" -log log.lammps > out.txt)
  lammps=$(grep -E "Loop time of .* on 1 procs for $steps steps" "$work/out.txt" | tail -1 |
           awk '{print $12 * $9 / $4}')
  atoms=$(grep -E "Loop time of .* on 1 procs for $steps steps" "$work/out.txt" | tail -1 | awk '{print $12}')
  ours=$(pin "$bench" --height "$h" --threads 1 --steps "$steps" --repeats 5 | tail -1)
  rate=$(echo "$ours" | sed -E 's/.*median ([0-9.e+]+) particle-steps.*/\1/')
  grains=$(echo "$ours" | awk '{print $2}')
  /usr/bin/python3 -c "print(f'PS {int($grains):6d} grains: nlgran {$rate:.3g}, LAMMPS ({int($atoms)} atoms) {$lammps:.3g} particle-steps/s per core: ratio {$rate / $lammps:.2f}')"
done
