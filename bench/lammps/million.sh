#!/usr/bin/env bash
# The LAMMPS bridge at scale: a PS of about 10^6 grains exported, run for 1000 steps under
# mpirun -np 2, imported; and nlgran's own run of the same 1000 steps. Prints the wall time and
# peak memory (maximum resident set, GNU time) of each step.
#   bench/lammps/million.sh NLGRAN [TILES]      (TILES x TILES copies of a compacted 3.6k-grain cell; 17: 1.04e6 grains)
# The big packing is the compacted PS cell of H = L = 60 (nlgran's packing and compaction, through
# export-lammps) tiled TILES x TILES times: a periodic packing tiles into a periodic packing. The
# grains keep their velocity fluctuations and get the affine profile of the big cell. It starts
# the big scene through run.initial (no packing or compaction at 10^6 grains). The 1000 steps are
# the warm-up (no dumps); a measurement of 20 steps follows (a dump every step: the smallest
# measurement samples 200 times or every step), with 2 MSD origins and 4 lags.
set -euo pipefail
nlgran=$(realpath "$1") tiles=${2:-17}
root=(); [[ $(id -u) == 0 ]] && root+=(--allow-run-as-root)
work=${WORK:-$(mktemp -d)}
cd "$work"
measure() {  # measure LABEL COMMAND...: wall seconds and peak RSS of one command (and its children)
  local label=$1; shift
  /usr/bin/time -f "%e %M" -o time.txt "$@" > "$label.out" 2>&1 || { echo "FAIL $label:"; tail -5 "$label.out"; exit 1; }
  read -r secs kb < time.txt
  printf "%-28s %8.1f s  %8.0f MB peak (largest process)\n" "$label" "$secs" "$((kb / 1024))"
}
cat > cell.toml <<'EOF'
geometry = "plane_shear"
name = "ps-cell-60"
seed = 1
[grains]
stiffness = 1000.0
[box]
height = 60.0
length = 60.0
[drive]
inertial_number = 0.01
[run]
warmup = 0.0
duration = 1.0
EOF
"$nlgran" export-lammps cell.toml -o cell -q
/usr/bin/python3 - cell/data.lammps "$tiles" big.data <<'PY'
import sys, numpy as np
src, tiles, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
lines = open(src).read().split("\n")
n = int(lines[2].split()[0])
L = float(lines[5].split()[1]); H = float(lines[6].split()[1])
a = lines.index("Atoms # sphere") + 2
atoms = np.array([l.split() for l in lines[a:a + n]], float)
v = lines.index("Velocities") + 2
vel = np.array([l.split() for l in lines[v:v + n]], float)
rate = 0.01
fluct = vel[:, 1] - rate * (atoms[:, 5] - 0.5 * H)
N = n * tiles * tiles
with open(out, "w") as f:
    f.write(f"LAMMPS data file: {tiles}x{tiles} tiles of the compacted cell {src}\n\n{N} atoms\n1 atom types\n\n"
            f"0 {L * tiles!r} xlo xhi\n0 {H * tiles!r} ylo yhi\n-0.5 0.5 zlo zhi\n0 0 0 xy xz yz\n\nAtoms # sphere\n\n")
    k = 0
    rows = []
    for i in range(tiles):
        for j in range(tiles):
            x, y = atoms[:, 4] + i * L, atoms[:, 5] + j * H
            ids = np.arange(k, k + n) + 1
            rows.append((ids, x, y, atoms[:, 2], fluct + rate * (y - 0.5 * H * tiles), vel[:, 2], vel[:, 6]))
            k += n
    for ids, x, y, d, *_ in rows:
        f.write("".join(f"{p} 1 {dd!r} 1 {xx!r} {yy!r} 0\n" for p, xx, yy, dd in zip(ids, x, y, d)))
    f.write("\nVelocities\n\n")
    for ids, x, y, d, vx, vy, w in rows:
        f.write("".join(f"{p} {a!r} {b!r} 0 0 0 {c!r}\n" for p, a, b, c in zip(ids, vx, vy, w)))
print(f"{N} grains in a {L * tiles:.1f} x {H * tiles:.1f} cell")
PY
L=$(awk '/xlo xhi/ {print $2; exit}' big.data) H=$(awk '/ylo yhi/ {print $2; exit}' big.data)
dt=$(awk '/^timestep/ {print $2}' cell/in.lammps)
cat > big.toml <<EOF
geometry = "plane_shear"
name = "ps-million"
seed = 1
[grains]
stiffness = 1000.0
[box]
height = $H
length = $L
[drive]
inertial_number = 0.01
[run]
warmup = $(/usr/bin/python3 -c "print(1000 * $dt)")
duration = $(/usr/bin/python3 -c "print(20 * $dt)")
initial = "big.data"
[measure]
msd_origins = 2
msd_lags = 4
EOF
measure "export-lammps" "$nlgran" export-lammps big.toml -o big --threads 2 -q
echo "  dumps at $(($(wc -l < big/steps.txt) - 1)) measurement steps (+ step 0)"
measure "LAMMPS 1000 + 20 steps (-np 2)" bash -c "cd big && mpirun ${root[*]} -np 2 lmp -in in.lammps -log log.lammps"
grep "Loop time" big/log.lammps
echo "  case on disk: $(du -sh big | cut -f1)"
measure "import-lammps" "$nlgran" import-lammps big -o big-lammps.h5 -q
measure "nlgran run 1000 + 20 steps (2 threads)" "$nlgran" run big.toml -o big-nlgran.h5 --threads 2 -q
/usr/bin/python3 - big-nlgran.h5 big-lammps.h5 <<'PY'
import sys, h5py
for f in sys.argv[1:]:
    r = h5py.File(f, "r")["run"].attrs
    print(f"  {f}: {r['engine']} {r['grains']} grains, {r['steps']} steps, {r['wall_seconds']:.1f} s, "
          f"{r['particle_steps_per_second']:.3g} particle-steps/s on {r['threads']} {'procs' if r['engine'] == 'lammps' else 'threads'}")
PY
