# msd: redraw with `gnuplot msd.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1300,600 enhanced font 'Sans,11'; set output 'msd.png' }
  if (format eq "pdf") { set terminal pdfcairo size 13in,6in enhanced font 'Sans,9'; set output 'msd.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 1,2
  set logscale x; set format x '10^{%L}'
  set logscale y; set format y '10^{%L}'
  set xlabel 't / t_i'
  set ylabel 'MSD of y / d^2'
  set cbrange [0:0.45]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.45 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  set key top left
  plot 'msd.dat' using 1:2:3 with lines lw 1.5 lc palette notitle, x * 0 + 1 dt 3 lc rgb '#909090' title 'd^2'
  unset logscale; set format x '%g'; set format y '%g'; unset colorbox
  set xlabel 'smallest local exponent alpha_{min} of the MSD'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:80]
  set arrow 10 from graph 0, first 14.800389 to graph 1, first 14.800389 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 14.800389 offset 0,0.6 tc rgb '#707070' front
  set arrow 11 from graph 0, first 65.517382 to graph 1, first 65.517382 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 11 'yield' at graph 0.02, first 65.517382 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 78 to graph 1, first 80 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set xrange [0:1.6]
  set key outside below
  set arrow 1 from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lc rgb '#d62728'
  plot 'dem.dat' using 21:1:($21-$22):($21+$22) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM', '' using ($12==1?$21:NaN):1 with points pt 6 ps 2 lc rgb '#d62728' title 'caged', NaN with lines dt 2 lc rgb '#d62728' title 'caging threshold 0.5' noenhanced
  unset multiplot
  set output
}
