set terminal pngcairo size 900,650 noenhanced font 'Sans,11'
set output 'error_vs_runtime.png'
set logscale xy
set xlabel 'run time / s'
set ylabel 'RMS of log10(model / DEM)'
set key top left
plot 'error_vs_runtime.dat' using 2:3:1 with labels offset 0,1 notitle, '' using 2:3 pt 7 title 'I', '' using 2:4 pt 5 title 'D'
