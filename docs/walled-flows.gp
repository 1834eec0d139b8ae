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
