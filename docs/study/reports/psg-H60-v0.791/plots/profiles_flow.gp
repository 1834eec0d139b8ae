# profiles_flow: redraw with `gnuplot profiles_flow.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1500,680 enhanced font 'Sans,11'; set output 'profiles_flow.png' }
  if (format eq "pdf") { set terminal pdfcairo size 15in,6.8in enhanced font 'Sans,9'; set output 'profiles_flow.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 1,4
  set key outside below maxrows 3
  set bmargin 9; set lmargin 9
  unset arrow; unset label; unset object
  set xlabel 'stress ratio mu'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:61]
  set arrow 10 from graph 0, first 31.520353 to graph 1, first 31.520353 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 31.520353 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 59 to graph 1, first 61 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set format x '%.3g'; set xtics rotate by -40 left
  set arrow 1 from 0.2644751, graph 0 to 0.2644751, graph 1 nohead dt 2 lc rgb '#d62728'
  plot 'dem.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM', 'model_local@scene.dat' using 2:1 with lines lw 2 lc rgb '#1f77b4' title 'statics of the scene', NaN with lines dt 2 lc rgb '#d62728' title 'mu_s = 0.264' noenhanced
  unset arrow; unset label; unset object
  set xlabel 'stress / P'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:61]
  set arrow 10 from graph 0, first 31.520353 to graph 1, first 31.520353 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 31.520353 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 59 to graph 1, first 61 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set format x '%.3g'; set xtics rotate by -40 left
  plot 'dem.dat' using 17:1:($17-$18):($17+$18) with xerrorbars pt 7 ps 0.8 lc rgb '#1f77b4' title 'sigma_{yy}', '' using 19:1:($19-$20):($19+$20) with xerrorbars pt 5 ps 0.8 lc rgb '#d62728' title '|sigma_{xy}|', 'model_local@scene.dat' using 6:1 with lines lw 1.5 lc rgb '#1f77b4' title 'statics sigma_{yy}'
  unset arrow; unset label; unset object
  set xlabel 'packing fraction phi'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:61]
  set arrow 10 from graph 0, first 31.520353 to graph 1, first 31.520353 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 31.520353 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 59 to graph 1, first 61 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set format x '%.3g'; set xtics rotate by -40 left
  plot 'dem.dat' using 15:1:($15-$16):($15+$16) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM'
  unset arrow; unset label; unset object
  set xlabel 'v_x / (d/t_i)'
  set ylabel 'y / d (from the bottom wall line)'
  set yrange [0:61]
  set arrow 10 from graph 0, first 31.520353 to graph 1, first 31.520353 nohead dt 3 lw 1.5 lc rgb '#707070' front
  set label 10 'yield' at graph 0.02, first 31.520353 offset 0,0.6 tc rgb '#707070' front
  set object 1 rect from graph 0, first 0 to graph 1, first 2 fc rgb '#ececec' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 59 to graph 1, first 61 fc rgb '#ececec' fs solid 1.0 noborder behind
  set label 20 'not scored (wall)' at graph 0.98, first 1 right tc rgb '#909090' font ',8'
  set format x '%.3g'; set xtics rotate by -40 left
  set key inside top left Left reverse
  plot 'dem.dat' using 13:1:($13-$14):($13+$14) with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM (transport)', \
    'model_local.dat' using 5:1 with lines lw 2 lc rgb '#000000' title 'local' noenhanced, \
    'model_ngf.dat' using 5:1 with lines lw 2 lc rgb '#1f77b4' title 'ngf' noenhanced, \
    'model_ngf-dynamic.dat' using 5:1 with lines lw 2 lc rgb '#ff7f0e' dt 2 title 'ngf-dynamic' noenhanced, \
    'model_scaling.dat' using 5:1 with lines lw 2 lc rgb '#d62728' title 'scaling' noenhanced, \
    'model_gradient.dat' using 5:1 with lines lw 2 lc rgb '#2ca02c' title 'gradient' noenhanced
  unset multiplot
  set output
}
