# error_vs_runtime: redraw with `gnuplot error_vs_runtime.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1100,512 enhanced font 'Sans,11'; set output 'error_vs_runtime.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11in,5.12in enhanced font 'Sans,9'; set output 'error_vs_runtime.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 1,2
  set yrange [13.7:-0.7]
  set ytics noenhanced
  set grid ytics lc rgb '#e0e0e0'
  set key outside below
  set bmargin 6
  set logscale x; set format x '10^{%L}'
  set xlabel 'RMS of log10(model / DEM) over the scored strips'
  set lmargin 20
  plot 'error_vs_runtime.dat' using 2:0:ytic(1) with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'I', '' using 3:0 with points pt 5 ps 1.3 lc rgb '#d62728' title 'D'
  set xlabel 'run time / s'
  set format y ''
  set lmargin 4
  plot 'error_vs_runtime.dat' using 4:0 with points pt 9 ps 1.4 lc rgb '#404040' title 'run time'
  unset multiplot
  set output
}
