set terminal pngcairo size 900,650 noenhanced font 'Sans,11'
set output 'msd.png'
set logscale xy
set xlabel 't / t_i'
set ylabel 'MSD of y / d^2'
set cblabel 'mu of the strip'
set palette defined (0 'gray30', 0.2662 'gray80', 0.2672 'green', 0.6 'blue')
plot 'msd.dat' using 1:2:3 with lines lc palette lw 1.5 notitle
