set terminal pngcairo size 900,650 noenhanced font 'Sans,11'
set output 'profiles_mu.png'
set xlabel 'stress ratio mu'
set ylabel 'y / d (from the bottom wall line)'
set arrow from 0.266202, graph 0 to 0.266202, graph 1 nohead dt 2
plot 'dem.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 title 'DEM'
