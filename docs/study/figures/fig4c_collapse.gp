# fig4c_collapse: redraw with `gnuplot fig4c_collapse.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 noenhanced font 'Sans,11'; set output 'fig4c_collapse.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in noenhanced font 'Sans,9'; set output 'fig4c_collapse.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale xy
  set xlabel 'x = |mu - mu_0| |y - y_0| / d'
  set ylabel 'I / |mu - mu_0|'
  set key inside bottom left
  set samples 400
  F(x, A, B) = A / (x**2 + B * sqrt(x))
  plot 'fig4c_collapse.dat' index 0 using 1:2:3 with yerrorbars pt 7 ps 0.9 lc rgb '#1f77b4' title 'ip-H20-22deg', \
    'fig4c_collapse.dat' index 1 using 1:2:3 with yerrorbars pt 6 ps 0.9 lc rgb '#1f77b4' notitle, \
    'fig4c_collapse.dat' index 2 using 1:2:3 with yerrorbars pt 5 ps 0.9 lc rgb '#d62728' title 'pf-H40-G0.036', \
    'fig4c_collapse.dat' index 3 using 1:2:3 with yerrorbars pt 4 ps 0.9 lc rgb '#d62728' notitle, \
    'fig4c_collapse.dat' index 4 using 1:2:3 with yerrorbars pt 9 ps 0.9 lc rgb '#2ca02c' title 'pf-H80-G0.01', \
    'fig4c_collapse.dat' index 5 using 1:2:3 with yerrorbars pt 8 ps 0.9 lc rgb '#2ca02c' notitle, \
    'fig4c_collapse.dat' index 6 using 1:2:3 with yerrorbars pt 11 ps 0.9 lc rgb '#ff7f0e' title 'pf-H80-G0.0125', \
    'fig4c_collapse.dat' index 7 using 1:2:3 with yerrorbars pt 10 ps 0.9 lc rgb '#ff7f0e' notitle, \
    'fig4c_collapse.dat' index 8 using 1:2:3 with yerrorbars pt 13 ps 0.9 lc rgb '#9467bd' title 'psg-H30-v0.316', \
    'fig4c_collapse.dat' index 9 using 1:2:3 with yerrorbars pt 12 ps 0.9 lc rgb '#9467bd' notitle, \
    'fig4c_collapse.dat' index 10 using 1:2:3 with yerrorbars pt 15 ps 0.9 lc rgb '#8c564b' title 'psg-H30-v0.791', \
    'fig4c_collapse.dat' index 11 using 1:2:3 with yerrorbars pt 14 ps 0.9 lc rgb '#8c564b' notitle, \
    'fig4c_collapse.dat' index 12 using 1:2:3 with yerrorbars pt 7 ps 0.9 lc rgb '#e377c2' title 'psg-H60-v0.316', \
    'fig4c_collapse.dat' index 13 using 1:2:3 with yerrorbars pt 6 ps 0.9 lc rgb '#e377c2' notitle, \
    'fig4c_collapse.dat' index 14 using 1:2:3 with yerrorbars pt 5 ps 0.9 lc rgb '#17becf' title 'psg-H60-v0.791', \
    'fig4c_collapse.dat' index 15 using 1:2:3 with yerrorbars pt 4 ps 0.9 lc rgb '#17becf' notitle, \
    [1e-3:10] F(x, 0.0031868598, 0.03194137) lw 2 lc rgb 'black' title 'F_- fitted on all flows: A_s = 0.00319, B_s = 0.0319', \
    [1e-3:10] F(x, 0.002, 0.03) lw 2 dt 2 lc rgb 'gray40' title 'the study: A_s = 0.002, B_s = 0.03'
  set output
}
