#!/usr/bin/env bash
# The contact laws (linear and Hertz-Mindlin), one engine against the other: three grains between the rough walls of a PSG
# (no gravity): an oblique, frictional grain-grain impact and a grain striking the fixed bottom
# wall at an angle. The same configuration (run.initial) runs in nlgran and, through export-lammps
# / lmp / import-lammps, in LAMMPS; the velocities and spins of the three grains after the impacts
# (the trajectory frames of both run files) agree within 0.01 (d/t_i and 1/t_i, against impact
# speeds of 0.5-1): the engines integrate the same law. What remains (not separated here): LAMMPS's
# dashpot acts on half-step velocities, and its torque arm is the distance to the contact point.
# Measured: largest differences 0.0028 (vx), 0.0003 (vy), 0.0021 (spin). With sphere inertia
# (2/5 m a^2, LAMMPS's nve/sphere without `disc`) instead of the disks' 1/2 m a^2 they are 0.053,
# 0.036 and 0.10: the walled decks had that until this test found it.
# Skipped (exit 77) without LAMMPS.
set -u
nlgran=$(realpath "$1")
command -v lmp >/dev/null || { echo "skipped: needs lmp (apt-get install lammps)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
{
  echo "three grains and two rough walls"; echo; echo "23 atoms"; echo "3 atom types"; echo
  echo "0 20 xlo xhi"; echo "-2 22 ylo yhi"; echo "-0.5 0.5 zlo zhi"; echo; echo "Atoms # sphere"; echo
  echo "1 1 1.0 1 9.4 10.0 0"; echo "2 1 1.0 1 10.6 10.3 0"; echo "3 1 0.9 1 5.3 2.2 0"
  for k in $(seq 0 9); do echo "$((4 + k)) 2 2.0 1 $((1 + 2 * k)) 0 0"; done
  for k in $(seq 0 9); do echo "$((14 + k)) 3 2.0 1 $((1 + 2 * k)) 20 0"; done
  echo; echo "Velocities"; echo
  echo "1 0.5 0 0 0 0 0"; echo "2 -0.5 0 0 0 0 0"; echo "3 0.3 -0.6 0 0 0 0.4"
  for k in $(seq 4 23); do echo "$k 0 0 0 0 0 0"; done
} > three.data
cat > three.toml <<'EOF'
geometry = "plane_shear_gravity"
name = "collisions"
seed = 1
[grains]
stiffness = 1000.0
[box]
height = 20.0
length = 20.0
[drive]
wall_velocity = 1e-6
gravity = 0.0
[run]
warmup = 0.0
duration = 3.0
initial = "three.data"
[measure]
trajectory_every = 0.5
msd_origins = 2
msd_lags = 4
EOF
fail=0
for law in linear hertz; do
"$nlgran" run three.toml --set grains.contact=\"$law\" -o nlgran-$law.h5 --threads 1 -q 2>/dev/null || { echo "FAIL nlgran run ($law)"; exit 1; }
"$nlgran" export-lammps three.toml --set grains.contact=\"$law\" -o case-$law -q || { echo "FAIL export-lammps ($law)"; exit 1; }
(cd case-$law && lmp -in in.lammps -log log.lammps > lammps.out 2>&1) || { echo "FAIL LAMMPS ($law):"; tail -5 case-$law/lammps.out; exit 1; }
"$nlgran" import-lammps case-$law -o lammps-$law.h5 -q || { echo "FAIL import-lammps ($law)"; exit 1; }
/usr/bin/python3 - nlgran-$law.h5 lammps-$law.h5 $law <<'PY' || fail=1
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r")["trajectory"], h5py.File(sys.argv[2], "r")["trajectory"]
law = sys.argv[3]
bad = not np.allclose(a["t"][:], b["t"][:])
for q in ("vx", "vy", "omega"):
    x, y = a[q][-1][:3], b[q][-1][:3]
    d = float(np.max(np.abs(x - y)))
    ok = d <= 0.01 and np.all(np.abs(x) > 0.05)  # every grain was hit (nothing still at rest)
    bad |= not ok
    print(f"{'ok  ' if ok else 'FAIL'} {law:6s} {q:5s} after the impacts: nlgran {np.round(x, 4)}, LAMMPS {np.round(y, 4)}, "
          f"largest difference {d:.4f} (tolerance 0.01)")
sys.exit(1 if bad else 0)
PY
done
exit $fail
