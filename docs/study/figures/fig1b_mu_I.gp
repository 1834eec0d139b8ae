# fig1b_mu_I: redraw with `gnuplot fig1b_mu_I.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1150,650 enhanced font 'Sans,11'; set output 'fig1b_mu_I.png' }
  if (format eq "pdf") { set terminal pdfcairo size 11.5in,6.5in enhanced font 'Sans,9'; set output 'fig1b_mu_I.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set logscale x; set format x '10^{%L}'
  set xrange [0.00048722438:0.39401784]
  set xlabel 'inertial number I'
  set ylabel 'stress ratio {/Symbol m}'
  set key top left
  set samples 300
  lin(x) = 0.26866281 + 1.0351868 * x
  jop(x) = 0.2644751 + (0.98395322 - 0.2644751) / (1 + 0.52266374 / x)
  paper(x) = 0.26 + 1.1 * x
  plot 'fig1b_mu_I.dat' using 1:3:2:4 with xyerrorbars pt 7 lc rgb '#1f77b4' title 'DEM, PS runs', lin(x) lw 2 lc rgb '#d62728' title 'mu_s + b I: mu_s = 0.2687 +- 0.0025, b = 1.035 +- 0.042 (chi2/dof 13)' noenhanced, jop(x) lw 2 lc rgb '#2ca02c' title 'Jop et al.: mu_s = 0.2645, mu_2 = 0.984, I_0 = 0.523 (chi2/dof 1.6)' noenhanced, paper(x) dt 2 lw 2 lc rgb 'gray40' title 'the study: 0.26 + 1.1 I' noenhanced
  set output
}
