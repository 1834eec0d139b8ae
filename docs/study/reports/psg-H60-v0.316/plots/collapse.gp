set terminal pngcairo size 900,650 noenhanced font 'Sans,11'
set output 'collapse.png'
set logscale xy
set xlabel 'x = |mu - mu_0| |y - y_0| / d'
set ylabel 'I / |mu - mu_0|'
F(x, A, B) = A / (x**2 + B * sqrt(x))
set samples 400
plot [1e-4:10] 'collapse.dat' using 1:2 pt 7 title 'DEM, below yield', F(x, 0.00561016, 0.0533506) lw 2 title 'F_- fitted (A_s = 0.00561, B_s = 0.05335)', F(x, 0.002, 0.03) dt 2 lw 2 title 'F_- of the scene'
