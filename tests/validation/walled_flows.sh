#!/usr/bin/env bash
# Validation (ctest -L validation) of the walled engine: the study's PSG H = 30 and
# PF H = 40 flows (scenes/validation/psg-H30-v0.316.toml, pf-H40-G0.036.toml; PSG about 9-12
# minutes on one core, PF 399 s on two threads with its warm-up of 3000 t_i, measured). Checks (walled_check.py) that the sub-yield layers creep and that the
# shear rate is resolved there: no strip shears against the stress, I falls away from the driving
# wall(s) within errors, and at least one decade of significant (I/err >= 3) creep below yield.
# Prints per strip I, D, caging, D/(d^2 shear rate) and the
# wall times, and draws I(y) and D(y) of both flows into OUT/walled-flows.png (gnuplot).
set -eu
nlgran=$1
scenes=$2
out=$3
mkdir -p "$out"
fail=0
for name in psg-H30-v0.316 pf-H40-G0.036; do
  [[ -s "$out/$name.h5" && "${REUSE:-0}" == 1 ]] || "$nlgran" run "$scenes/$name.toml" -o "$out/$name.h5" --quiet
  /usr/bin/python3 "$(dirname "$0")/walled_check.py" "$out/$name.h5" "$out/$name.dat" || fail=1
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
