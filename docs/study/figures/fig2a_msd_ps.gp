# fig2a_msd_ps: redraw with `gnuplot fig2a_msd_ps.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 noenhanced font 'Sans,11'; set output 'fig2a_msd_ps.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in noenhanced font 'Sans,9'; set output 'fig2a_msd_ps.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale xy
  set logscale cb
  set xlabel 't / t_i'
  set ylabel 'MSD of y / d^2'
  set cblabel 'I of the run'
  set palette defined (0 '#2ca02c', 1 '#1f3fb4')
  set key top left
  plot for [k=0:7] 'fig2a_msd_ps.dat' index k using 1:2:3 with lines lw 2 lc palette notitle, 1e-3 * x**2 dt 2 lc rgb 'gray40' title 't^2', 1e-2 * x dt 3 lc rgb 'gray40' title 't'
  set output
}
