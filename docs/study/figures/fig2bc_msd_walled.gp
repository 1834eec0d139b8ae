# fig2bc_msd_walled: redraw with `gnuplot fig2bc_msd_walled.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1500,1200 noenhanced font 'Sans,11'; set output 'fig2bc_msd_walled.png' }
  if (format eq "pdf") { set terminal pdfcairo size 15in,12in noenhanced font 'Sans,9'; set output 'fig2bc_msd_walled.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 3,3 title 'MSD per strip (trusted lags), coloured by mu of the strip'
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'ip-H20-22deg'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_ip-H20-22deg.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'pf-H40-G0.036'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_pf-H40-G0.036.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'pf-H80-G0.01'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_pf-H80-G0.01.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'pf-H80-G0.0125'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_pf-H80-G0.0125.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'psg-H30-v0.316'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_psg-H30-v0.316.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'psg-H30-v0.791'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_psg-H30-v0.791.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'psg-H60-v0.316'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_psg-H60-v0.316.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  set logscale xy
  set xlabel 't / t_i'
  set ylabel 'MSD / d^2'
  set title 'psg-H60-v0.791'
  set cbrange [0:0.6]
  set palette defined (0 '#404040', 0.2644751 '#d9d9d9', 0.2645751 '#2ca02c', 0.6 '#1f3fb4')
  set cblabel 'mu (grey: < mu_s = 0.264)' noenhanced
  plot 'fig2bc_msd_walled_psg-H60-v0.791.dat' using 1:2:3 with lines lw 1.2 lc palette notitle
  unset multiplot
  set output
}
