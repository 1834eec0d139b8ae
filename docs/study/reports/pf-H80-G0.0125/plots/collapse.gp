# collapse: redraw with `gnuplot collapse.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 900,650 enhanced font 'Sans,11'; set output 'collapse.png' }
  if (format eq "pdf") { set terminal pdfcairo size 9in,6.5in enhanced font 'Sans,9'; set output 'collapse.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale x; set format x '10^{%L}'
  set logscale y; set format y '10^{%L}'
  set xlabel 'x = |mu - mu_s| |y - y_0| / d' noenhanced
  set ylabel 'I / |mu - mu_s|' noenhanced
  F(x, A, B) = A / (x**2 + B * sqrt(x))
  set samples 400
  set key bottom left
  plot [1e-4:10] 'collapse.dat' using 1:2:3 with yerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM, below yield', F(x, 0.0020334806, 0.016341201) lw 2 lc rgb '#d62728' title 'F fitted here: A_s = 0.00203, B_s = 0.0163' noenhanced, F(x, 0.002, 0.03) dt 2 lw 2 lc rgb '#1f77b4' title 'F of the scene: A_s = 0.002, B_s = 0.03' noenhanced
  set output
}
