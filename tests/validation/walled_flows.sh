#!/usr/bin/env bash
# Validation (ctest -L validation) of the walled engine: the study's PSG H = 30 and
# PF H = 40 flows (scenes/validation/psg-H30-v0.316.toml, pf-H40-G0.036.toml; about 11 and 9
# minutes on one core). Checks that the sub-yield layers creep and that the shear rate is
# resolved there: no strip shears against the stress, I falls from strip to strip away from the
# driving wall(s) within errors, and at least one decade of significant (I/err >= 3) creep below
# yield. Prints per strip I, D, caging, D/(d^2 shear rate) and the
# wall times, and draws I(y) and D(y) of both flows into OUT/walled-flows.png (gnuplot).
set -eu
nlgran=$1
scenes=$2
out=$3
mkdir -p "$out"
fail=0
for name in psg-H30-v0.316 pf-H40-G0.036; do
  [[ -s "$out/$name.h5" && "${REUSE:-0}" == 1 ]] || "$nlgran" run "$scenes/$name.toml" -o "$out/$name.h5" --quiet
  /usr/bin/python3 - "$out/$name.h5" "$out/$name.dat" <<'PY' || fail=1
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
p = f["profiles"]
y, mu, I, Ie = p["y"][:], p["mu"][:], p["inertial_number"][:], p["inertial_number_err"][:]
D, De, g, caged, amin = p["diffusivity"][:], p["diffusivity_err"][:], p["shear_rate"][:], p["caged"][:], p["alpha_min"][:]
run = f["run"].attrs
print(f"{sys.argv[1]}: {run['grains']} grains, {run['simulated_time']:.0f} t_i in {run['wall_seconds']:.0f} s "
      f"on {run['threads']} thread(s), {run['particle_steps_per_second']:.3g} particle-steps/s")
print(f"{'y':>5} {'mu':>7} {'I':>9} {'I_err':>8} {'D':>9} {'D_err':>8} {'D/(d2 g)':>9} {'caged':>5} {'a_min':>6}")
with open(sys.argv[2], "w") as out:
    out.write("# y mu I I_err D D_err\n")
    for k in range(len(y)):
        ratio = D[k] / abs(g[k]) if g[k] != 0 and np.isfinite(D[k]) else float("nan")
        print(f"{y[k]:5.1f} {mu[k]:7.4f} {I[k]:9.3g} {Ie[k]:8.2g} {D[k]:9.3g} {De[k]:8.2g} {ratio:9.3f} {int(caged[k]):5d} {amin[k]:6.2f}")
        out.write(f"{y[k]} {mu[k]} {I[k]} {Ie[k]} {D[k]} {De[k]}\n")
# The creep checks (strips within 2 d of a wall left out; yield mu_s from the scene's [model]):
# - every strip whose shear rate exceeds twice its error shears with the stress: the sign of the
#   shear rate opposite to that of sigma_xy (compression positive);
# - I falls away from the driving wall (PSG: towards the bottom, from 3 d below the moving wall;
#   PF: from each wall towards the centre, where sigma_xy changes sign) from strip to strip within
#   errors: no rise beyond twice the error of the difference;
# - the creep below yield in decades: from I where mu crosses mu_s down to the smallest I with
#   I / err >= 3 (at least 1 decade).
import re
scene = f.attrs["scene"].decode() if isinstance(f.attrs["scene"], bytes) else f.attrs["scene"]
m = re.search(r"^mu_s\s*=\s*([0-9.eE+-]+)", scene, re.M)
mu_s = float(m.group(1)) if m else 0.26
sxy = p["sigma_xy"][:]
H = y[-1] + 0.5 * (y[1] - y[0])
inner = [k for k in range(len(y)) if 2.0 < y[k] < H - 2.0]
ge = p["shear_rate_err"][:]
against = [k for k in inner if abs(g[k]) > 2 * ge[k] and np.sign(g[k]) == np.sign(sxy[k])]
print(f"strips shearing against the stress (|rate| > 2 err, same sign as sigma_xy): {len(against)}"
      + (" at y = " + ", ".join(f"{y[k]:.1f}" for k in against) if against else ""))
poiseuille = f.attrs["geometry"] in (b"poiseuille", "poiseuille")
centre = min(inner, key=lambda k: abs(sxy[k])) if poiseuille else inner[0]
# walks away from the driving wall(s): each a list of strips in order
# PSG: from 3 d below the moving wall (within 3 d of the rough moving wall I falls towards it while
# mu rises: the wall layer, seen with the grain-weighted estimator as well; not the creep)
walks = ([[k for k in inner if y[k] < H - 3.0][::-1]] if not poiseuille
         else [[k for k in inner if k <= centre], [k for k in inner if k >= centre][::-1]])
rises = []
for walk in walks:
    for a, b in zip(walk, walk[1:]):
        if I[b] - I[a] > 2 * np.hypot(Ie[a], Ie[b]):
            rises.append((y[a], y[b], I[a], I[b]))
print(f"rises of I away from the driving wall(s) beyond 2 errors: {len(rises)}"
      + "".join(f"\n  y {ya:.1f} -> {yb:.1f}: {Ia:.3g} -> {Ib:.3g}" for ya, yb, Ia, Ib in rises))
sub = [k for k in inner if mu[k] < mu_s]
signif = [k for k in sub if Ie[k] > 0 and I[k] / Ie[k] >= 3]
decades = 0.0
if sub and signif:
    # I where mu crosses mu_s: log-interpolated between the strips on either side of the crossing
    walk = walks[0]
    cross = None
    for a, b in zip(walk, walk[1:]):
        if mu[a] >= mu_s > mu[b] and I[a] > 0 and I[b] > 0:
            w = (mu[a] - mu_s) / (mu[a] - mu[b])
            cross = float(np.exp((1 - w) * np.log(I[a]) + w * np.log(I[b])))
            break
    floor = min(I[k] for k in signif)
    if cross:
        decades = float(np.log10(cross / floor))
    print(f"below yield (mu < {mu_s}): {len(sub)} strips, {len(signif)} with I/err >= 3; I at yield {cross:.3g}, "
          f"smallest significant I {floor:.3g}: {decades:.2f} decades of creep")
else:
    print(f"below yield (mu < {mu_s}): no strip with a significant I")
ok = not against and not rises and decades >= 1
print("ok" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
done
cat > "$out/walled-flows.gp" <<'GP'
set terminal pngcairo size 1200,550 noenhanced font 'Sans,11'
set output 'walled-flows.png'
set multiplot layout 1,2
set logscale x
set format x '%.0e'
set ylabel 'y / d (from the bottom wall line)'
set key bottom right
set xlabel 'inertial number I'
set title 'I(y): creep below yield'
plot 'psg-H30-v0.316.dat' using 3:1:($3-$4):($3+$4) with xerrorbars pt 7 title 'PSG H = 30', \
     'pf-H40-G0.036.dat' using 3:1:($3-$4):($3+$4) with xerrorbars pt 5 title 'PF H = 40'
set xlabel 'diffusivity D / (d^2 / t_i)'
set title 'D(y)'
plot 'psg-H30-v0.316.dat' using 5:1:($5-$6):($5+$6) with xerrorbars pt 7 title 'PSG H = 30', \
     'pf-H40-G0.036.dat' using 5:1:($5-$6):($5+$6) with xerrorbars pt 5 title 'PF H = 40'
unset multiplot
GP
(cd "$out" && gnuplot walled-flows.gp) || { echo "gnuplot failed"; fail=1; }
exit $fail
