# fig4b_y0_I: redraw with `gnuplot fig4b_y0_I.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 noenhanced font 'Sans,11'; set output 'fig4b_y0_I.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in noenhanced font 'Sans,9'; set output 'fig4b_y0_I.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale xy
  set xlabel '|y - y_0| / d'
  set ylabel 'I'
  set key outside right
  plot 'fig4b_y0_I.dat' index 0 using 1:2 with points pt 7 ps 0.9 lc rgb '#1f77b4' title 'ip-H20-22deg', \
    'fig4b_y0_I.dat' index 1 using 1:2 with points pt 6 ps 0.9 lc rgb '#1f77b4' notitle, \
    'fig4b_y0_I.dat' index 2 using 1:2 with points pt 5 ps 0.9 lc rgb '#d62728' title 'pf-H40-G0.036', \
    'fig4b_y0_I.dat' index 3 using 1:2 with points pt 4 ps 0.9 lc rgb '#d62728' notitle, \
    'fig4b_y0_I.dat' index 4 using 1:2 with points pt 9 ps 0.9 lc rgb '#2ca02c' title 'pf-H80-G0.01', \
    'fig4b_y0_I.dat' index 5 using 1:2 with points pt 8 ps 0.9 lc rgb '#2ca02c' notitle, \
    'fig4b_y0_I.dat' index 6 using 1:2 with points pt 11 ps 0.9 lc rgb '#ff7f0e' title 'pf-H80-G0.0125', \
    'fig4b_y0_I.dat' index 7 using 1:2 with points pt 10 ps 0.9 lc rgb '#ff7f0e' notitle, \
    'fig4b_y0_I.dat' index 8 using 1:2 with points pt 13 ps 0.9 lc rgb '#9467bd' title 'psg-H30-v0.316', \
    'fig4b_y0_I.dat' index 9 using 1:2 with points pt 12 ps 0.9 lc rgb '#9467bd' notitle, \
    'fig4b_y0_I.dat' index 10 using 1:2 with points pt 15 ps 0.9 lc rgb '#8c564b' title 'psg-H30-v0.791', \
    'fig4b_y0_I.dat' index 11 using 1:2 with points pt 14 ps 0.9 lc rgb '#8c564b' notitle, \
    'fig4b_y0_I.dat' index 12 using 1:2 with points pt 7 ps 0.9 lc rgb '#e377c2' title 'psg-H60-v0.316', \
    'fig4b_y0_I.dat' index 13 using 1:2 with points pt 6 ps 0.9 lc rgb '#e377c2' notitle, \
    'fig4b_y0_I.dat' index 14 using 1:2 with points pt 5 ps 0.9 lc rgb '#17becf' title 'psg-H60-v0.791', \
    'fig4b_y0_I.dat' index 15 using 1:2 with points pt 4 ps 0.9 lc rgb '#17becf' notitle
  set output
}
