# profiles_D: redraw with `gnuplot profiles_D.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1280,680 enhanced font 'Sans,11'; set output 'profiles_D.png' }
  if (format eq "pdf") { set terminal pdfcairo size 12.8in,6.8in enhanced font 'Sans,9'; set output 'profiles_D.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 1,3
  set bmargin 9; set lmargin 9; set tmargin 3
  unset arrow; unset label; unset object
  set logscale x; set format x '10^{%L}'
  set xlabel 'diffusivity D / (d^2/t_i)'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:32]
  set arrow 10 from graph 0, first 8.3333944 to graph 1, first 8.3333944 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 8.3333944 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 30 to graph 1, first 32 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set title 'on the DEM stress, the scene''s parameters' noenhanced
  set key outside below maxrows 3
  plot 'dem.dat' using 6:1:($6-$7):($6+$7) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM', \
    'model_local.dat' using 4:1 with lines lw 2 lc rgb '#000000' title 'local' noenhanced, \
    'model_ngf.dat' using 4:1 with lines lw 2 lc rgb '#1f77b4' title 'ngf' noenhanced, \
    'model_ngf-dynamic.dat' using 4:1 with lines lw 2 lc rgb '#ff7f0e' dt 2 title 'ngf-dynamic' noenhanced, \
    'model_scaling.dat' using 4:1 with lines lw 2 lc rgb '#d62728' title 'scaling' noenhanced, \
    'model_gradient.dat' using 4:1 with lines lw 2 lc rgb '#2ca02c' title 'gradient' noenhanced
  unset arrow; unset label; unset object
  set logscale x; set format x '10^{%L}'
  set xlabel 'diffusivity D / (d^2/t_i)'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:32]
  set arrow 10 from graph 0, first 8.3333944 to graph 1, first 8.3333944 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 8.3333944 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 30 to graph 1, first 32 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set title 'on the DEM stress, fitted parameters' noenhanced
  set key outside below maxrows 3
  plot 'dem.dat' using 6:1:($6-$7):($6+$7) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM', \
    'model_ngf@fitted.dat' using 4:1 with lines lw 2 lc rgb '#1f77b4' title 'ngf' noenhanced, \
    'model_gradient@fitted.dat' using 4:1 with lines lw 2 lc rgb '#2ca02c' title 'gradient' noenhanced, \
    'model_scaling@fitted.dat' using 4:1 with lines lw 2 lc rgb '#d62728' title 'scaling' noenhanced
  unset arrow; unset label; unset object
  set logscale x; set format x '10^{%L}'
  set xlabel 'diffusivity D / (d^2/t_i)'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:32]
  set arrow 10 from graph 0, first 8.3333944 to graph 1, first 8.3333944 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 8.3333944 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 30 to graph 1, first 32 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set title 'on the scene''s statics' noenhanced
  set key outside below maxrows 3
  plot 'dem.dat' using 6:1:($6-$7):($6+$7) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM', \
    'model_local@scene.dat' using 4:1 with lines lw 2 lc rgb '#000000' title 'local' noenhanced, \
    'model_ngf@scene.dat' using 4:1 with lines lw 2 lc rgb '#1f77b4' title 'ngf' noenhanced, \
    'model_ngf-dynamic@scene.dat' using 4:1 with lines lw 2 lc rgb '#ff7f0e' dt 2 title 'ngf-dynamic' noenhanced, \
    'model_scaling@scene.dat' using 4:1 with lines lw 2 lc rgb '#d62728' title 'scaling' noenhanced, \
    'model_gradient@scene.dat' using 4:1 with lines lw 2 lc rgb '#2ca02c' title 'gradient' noenhanced
  unset multiplot
  set output
}
