# fig1b_mu_I: redraw with `gnuplot fig1b_mu_I.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 noenhanced font 'Sans,11'; set output 'fig1b_mu_I.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in noenhanced font 'Sans,9'; set output 'fig1b_mu_I.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale x
  set xrange [0.00049796233:0.39618618]
  set xlabel 'inertial number I'
  set ylabel 'stress ratio mu'
  set key top left
  set samples 300
  lin(x) = 0.27209597 + 0.99738983 * x
  jop(x) = 0.26620161 + (0.8468283 - 0.26620161) / (1 + 0.39465924 / x)
  paper(x) = 0.26 + 1.1 * x
  plot 'fig1b_mu_I.dat' using 1:3:2:4 with xyerrorbars pt 7 lc rgb '#1f77b4' title 'DEM, PS runs', lin(x) lw 2 lc rgb '#d62728' title 'mu_s + b I: mu_s = 0.2721, b = 0.997', jop(x) lw 2 lc rgb '#2ca02c' title 'Jop et al.: mu_s = 0.2662, mu_2 = 0.847, I_0 = 0.395', paper(x) dt 2 lw 2 lc rgb 'gray40' title 'the study: 0.26 + 1.1 I'
  set output
}
