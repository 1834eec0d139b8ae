# series: redraw with `gnuplot series.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1300,700 noenhanced font 'Sans,11'; set output 'series.png' }
  if (format eq "pdf") { set terminal pdfcairo size 13in,7in noenhanced font 'Sans,9'; set output 'series.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 2,3
  set xlabel 't / t_i (from the start of the run)'
  set title 'separation / d (steady)' noenhanced
  plot 'series.dat' using 1:2 with lines lw 1 lc rgb '#1f77b4' notitle
  set title 'top_wall_stress_ratio (steady)' noenhanced
  plot 'series.dat' using 1:3 with lines lw 1 lc rgb '#d62728' notitle
  set title 'top_wall_normal_stress / P' noenhanced
  plot 'series.dat' using 1:4 with lines lw 1 lc rgb '#2ca02c' notitle
  set title 'bottom_wall_normal_stress / P' noenhanced
  plot 'series.dat' using 1:5 with lines lw 1 lc rgb '#ff7f0e' notitle
  set title 'kinetic_energy / P d^2 (steady)' noenhanced
  plot 'series.dat' using 1:6 with lines lw 1 lc rgb '#9467bd' notitle
  set title 'mean_vx / d/t_i (steady)' noenhanced
  plot 'series.dat' using 1:7 with lines lw 1 lc rgb '#8c564b' notitle
  unset multiplot
  set output
}
