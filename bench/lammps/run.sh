#!/usr/bin/env bash
# Cross-check of the PS physics and speed against LAMMPS (Debian's `lammps`, GRANULAR package):
# the same contact law (hooke, limit_damping, linear_history k_t = 500, mu_g = 0.5, no tangential
# damping), 1600 disks uniform in [0.8, 1.2] d, density/disc 1, dt = 0.02 t_c, Lees-Edwards by
# fix deform (remap v), sigma_yy = 1 by fix nph/sphere. One difference: LAMMPS' damping
# `mass_velocity` is eta = eta0 m_eff, set to our value for the mean pair (zeta = 0.2553, the
# clamped dashpot's ratio for e = 0.5); nlgran keeps e = 0.5 for every pair (eta ~ sqrt(m_eff)).
# Usage: bash bench/lammps/run.sh I WARMUP_STEPS MEASURE_STEPS   (dt = 0.001288 t_i)
# Prints mu = |sigma_xy| / sigma_yy (virial + kinetic about the deforming frame), I and the
# particle-steps/s of the measurement loop. Every speed and memory target with its ratio: bench/targets.sh.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
I=${1:-0.05}; warm=${2:-31056}; meas=${3:-155280}
command -v lmp >/dev/null || { echo "needs LAMMPS: apt-get install lammps" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && lmp -in "$here/plane_shear.in" -var I "$I" -var seed 4711 -var warm "$warm" -var meas "$meas" \
  -log log.lammps > out.txt)
/usr/bin/python3 - "$work/out.txt" "$I" "$meas" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
r = dict(zip(*[iter(re.search(r"RESULT (.*)", text).group(1).split())] * 2))
I_target, meas = float(sys.argv[2]), float(sys.argv[3])
syy = float(r["syy"]) + float(r["kyy"]); sxy = float(r["sxy"]) + float(r["kxy"])
rate = I_target * float(r["L0"]) / float(r["Ly"])  # fix deform erate is relative to the initial height
loops = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for ([0-9]+) steps with ([0-9]+) atoms", text)
t, steps, atoms = loops[-1]
print(f"LAMMPS PS: I = {rate / syy ** 0.5:.5f}  sigma_yy = {syy:.4f}  mu = {abs(sxy) / syy:.4f}  "
      f"{int(steps) * int(atoms) / float(t):.3g} particle-steps/s (1 process)")
PY
