# ngf_fluidity_residual: redraw with `gnuplot ngf_fluidity_residual.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 noenhanced font 'Sans,11'; set output 'ngf_fluidity_residual.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in noenhanced font 'Sans,9'; set output 'ngf_fluidity_residual.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set xlabel '|mu - mu_s| (1 - g_loc / g)'
  set ylabel 'd^2 g″ / g (measured g = |shear rate| / mu)'
  set yrange [-2.7516277:4.8939745]
  set title '6 of 382 points lie beyond the y range'
  set key inside top left
  set xzeroaxis
  set yzeroaxis
  plot 'ngf_fluidity_residual.dat' index 0 using 1:2 with points pt 7 ps 0.9 lc rgb '#1f77b4' title 'ip-H20-22deg', \
    'ngf_fluidity_residual.dat' index 1 using 1:2 with points pt 6 ps 0.9 lc rgb '#1f77b4' notitle, \
    'ngf_fluidity_residual.dat' index 2 using 1:2 with points pt 5 ps 0.9 lc rgb '#d62728' title 'pf-H40-G0.036', \
    'ngf_fluidity_residual.dat' index 3 using 1:2 with points pt 4 ps 0.9 lc rgb '#d62728' notitle, \
    'ngf_fluidity_residual.dat' index 4 using 1:2 with points pt 9 ps 0.9 lc rgb '#2ca02c' title 'pf-H80-G0.01', \
    'ngf_fluidity_residual.dat' index 5 using 1:2 with points pt 8 ps 0.9 lc rgb '#2ca02c' notitle, \
    'ngf_fluidity_residual.dat' index 6 using 1:2 with points pt 11 ps 0.9 lc rgb '#ff7f0e' title 'pf-H80-G0.0125', \
    'ngf_fluidity_residual.dat' index 7 using 1:2 with points pt 10 ps 0.9 lc rgb '#ff7f0e' notitle, \
    'ngf_fluidity_residual.dat' index 8 using 1:2 with points pt 13 ps 0.9 lc rgb '#9467bd' title 'psg-H30-v0.316', \
    'ngf_fluidity_residual.dat' index 9 using 1:2 with points pt 12 ps 0.9 lc rgb '#9467bd' notitle, \
    'ngf_fluidity_residual.dat' index 10 using 1:2 with points pt 15 ps 0.9 lc rgb '#8c564b' title 'psg-H30-v0.791', \
    'ngf_fluidity_residual.dat' index 11 using 1:2 with points pt 14 ps 0.9 lc rgb '#8c564b' notitle, \
    'ngf_fluidity_residual.dat' index 12 using 1:2 with points pt 7 ps 0.9 lc rgb '#e377c2' title 'psg-H60-v0.316', \
    'ngf_fluidity_residual.dat' index 13 using 1:2 with points pt 6 ps 0.9 lc rgb '#e377c2' notitle, \
    'ngf_fluidity_residual.dat' index 14 using 1:2 with points pt 5 ps 0.9 lc rgb '#17becf' title 'psg-H60-v0.791', \
    'ngf_fluidity_residual.dat' index 15 using 1:2 with points pt 4 ps 0.9 lc rgb '#17becf' notitle, \
    x / 0.48254872 lw 2 lc rgb 'black' title 'ngf with A = 0.695 (fitted on I over all flows)', \
    x / 0.092440967 lw 2 dt 2 lc rgb 'gray40' title 'slope of these points: A = 0.304'
  set output
}
