# fig5_predictions: redraw with `gnuplot fig5_predictions.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1300,650 noenhanced font 'Sans,11'; set output 'fig5_predictions.png' }
  if (format eq "pdf") { set terminal pdfcairo size 13in,6.5in noenhanced font 'Sans,9'; set output 'fig5_predictions.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 1,2 title 'sub-yield strips of every flow: prediction against DEM (parameters fitted on the other flows)'
  set logscale xy
  set size ratio -1
  set xlabel 'I, DEM'
  set ylabel 'I, model'
  set key bottom right font ',8'
  plot 'fig5_predictions.dat' index 0 using 1:2 pt 7 ps 0.8 lc rgb '#1f77b4' title 'local', \
    'fig5_predictions.dat' index 1 using 1:2 pt 5 ps 0.8 lc rgb '#d62728' title 'ngf@others', \
    'fig5_predictions.dat' index 2 using 1:2 pt 9 ps 0.8 lc rgb '#2ca02c' title 'ngf-dynamic@others', \
    'fig5_predictions.dat' index 3 using 1:2 pt 11 ps 0.8 lc rgb '#ff7f0e' title 'scaling@others', \
    'fig5_predictions.dat' index 4 using 1:2 pt 13 ps 0.8 lc rgb '#9467bd' title 'gradient@others', \
    'fig5_predictions.dat' index 5 using 1:2 pt 15 ps 0.8 lc rgb '#8c564b' title 'scaling@paper', \
    x lc rgb 'black' title 'equal', 2 * x dt 2 lc rgb 'gray50' title 'x 2', 0.5 * x dt 2 lc rgb 'gray50' notitle
  set logscale xy
  set size ratio -1
  set xlabel 'D, DEM (d^2 / t_i)'
  set ylabel 'D, model (d^2 / t_i)'
  set key bottom right font ',8'
  plot 'fig5_predictions.dat' index 0 using 3:4 pt 7 ps 0.8 lc rgb '#1f77b4' title 'local', \
    'fig5_predictions.dat' index 1 using 3:4 pt 5 ps 0.8 lc rgb '#d62728' title 'ngf@others', \
    'fig5_predictions.dat' index 2 using 3:4 pt 9 ps 0.8 lc rgb '#2ca02c' title 'ngf-dynamic@others', \
    'fig5_predictions.dat' index 3 using 3:4 pt 11 ps 0.8 lc rgb '#ff7f0e' title 'scaling@others', \
    'fig5_predictions.dat' index 4 using 3:4 pt 13 ps 0.8 lc rgb '#9467bd' title 'gradient@others', \
    'fig5_predictions.dat' index 5 using 3:4 pt 15 ps 0.8 lc rgb '#8c564b' title 'scaling@paper', \
    x lc rgb 'black' title 'equal', 2 * x dt 2 lc rgb 'gray50' title 'x 2', 0.5 * x dt 2 lc rgb 'gray50' notitle
  unset multiplot
  set output
}
