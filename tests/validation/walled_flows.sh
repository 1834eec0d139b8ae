#!/usr/bin/env bash
# Validation (ctest -L validation) of the walled engine, issue 3: the study's PSG H = 30 and
# PF H = 40 flows (scenes/validation/psg-H30-v0.316.toml, pf-H40-G0.036.toml; about 11 and 9
# minutes on one core). Checks that the sub-yield layers creep: I > 0 in every strip where
# mu < 0.26 (the study's yield, where the local law predicts no flow), falling with depth by at
# least a factor 10 across that layer. Prints per strip I, D, caging, D/(d^2 shear rate) and the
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
# the sub-yield layer: strips with mu < 0.26, away from the strips touching the walls (1 d)
H = y[-1] + 0.5 * (y[1] - y[0])
sub = [k for k in range(len(y)) if mu[k] < 0.26 and 1.0 < y[k] < H - 1.5]
ok = bool(sub) and all(I[k] > 0 for k in sub)
span = max(I[k] for k in sub) / min(I[k] for k in sub) if ok else 0
print(f"sub-yield strips (mu < 0.26): {len(sub)}, I from {max(I[k] for k in sub):.3g} to {min(I[k] for k in sub):.3g}: "
      f"a factor {span:.1f} ({np.log10(span):.2f} decades)" if ok else "no creep in the sub-yield layer")
ok = ok and span >= 10
print("ok" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
done
cat > "$out/walled-flows.gp" <<'GP'
set terminal pngcairo size 1200,550 noenhanced font 'Sans,11'
set output 'walled-flows.png'
set multiplot layout 1,2
set logscale x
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
