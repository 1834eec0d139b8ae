# fig2d_msd_strain: redraw with `gnuplot fig2d_msd_strain.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 noenhanced font 'Sans,11'; set output 'fig2d_msd_strain.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in noenhanced font 'Sans,9'; set output 'fig2d_msd_strain.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale xy
  set xlabel 't |shear rate| (strain)'
  set ylabel 'MSD / d^2'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  set arrow from 0.1, graph 0 to 0.1, graph 1 nohead dt 2 lc rgb 'black'
  set arrow from graph 0, first 0.01 to graph 1, first 0.01 nohead dt 3 lc rgb 'black'
  set label 'the study: onset at t shear rate ~ 0.1, MSD ~ 0.01 d^2' at graph 0.02, graph 0.95
  plot 'fig2d_msd_strain.dat' using 1:2:3 with lines lw 1 lc palette notitle
  set output
}
