# diffusivity_scaling: redraw with `gnuplot diffusivity_scaling.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1500,560 enhanced font 'Sans,11'; set output 'diffusivity_scaling.png' }
  if (format eq "pdf") { set terminal pdfcairo size 15in,5.6in enhanced font 'Sans,9'; set output 'diffusivity_scaling.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 1,3
  set key top left
  set logscale x; set format x '10^{%L}'
  set logscale y; set format y '10^{%L}'
  set ylabel 'D / (d^2/t_i)'
  set xlabel 'd^2 |shear rate| / (d^2/t_i)'
  plot 'dem.dat' using ($23==1?$10:NaN):6:11:7 with xyerrorbars pt 7 ps 0.8 lc rgb '#1f77b4' title 'above yield', '' using ($23==0?$10:NaN):6:11:7 with xyerrorbars pt 6 ps 0.8 lc rgb '#1f77b4' title 'below yield', x * 0.1 lw 1.5 lc rgb '#000000' title 'D = 0.1 d^2 |shear rate|' noenhanced
  set xlabel 'dv d / (d^2/t_i)'
  plot 'dem.dat' using ($23==1?$8:NaN):6:9:7 with xyerrorbars pt 7 ps 0.8 lc rgb '#d62728' title 'above yield', '' using ($23==0?$8:NaN):6:9:7 with xyerrorbars pt 6 ps 0.8 lc rgb '#d62728' title 'below yield', x * 0.1 lw 1.5 lc rgb '#000000' title 'D = 0.1 dv d' noenhanced
  set xlabel 'inertial number I'
  set ylabel 'dv t_i / d'
  plot 'dem.dat' using ($23==1?$4:NaN):8:5:9 with xyerrorbars pt 7 ps 0.8 lc rgb '#2ca02c' title 'above yield', '' using ($23==0?$4:NaN):8:5:9 with xyerrorbars pt 6 ps 0.8 lc rgb '#2ca02c' title 'below yield'
  unset multiplot
  set output
}
