# fig1df_I_y: redraw with `gnuplot fig1df_I_y.gp` in this directory (PNG and PDF)
do for [format in "png pdf"] {
  if (format eq "png") { set terminal pngcairo size 1260,1080 noenhanced font 'Sans,11'; set output 'fig1df_I_y.png' }
  if (format eq "pdf") { set terminal pdfcairo size 12.6in,10.8in noenhanced font 'Sans,9'; set output 'fig1df_I_y.pdf' }
  reset
  set format x '%g'; set format y '%g'
  set key noautotitle
  set multiplot layout 3,3 title 'I(y): DEM (points) and the local law on the measured mu (line); grey: mu < mu_s'
  unset object
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'ip-H20-22deg'
  plot 'fig1df_I_y_ip-H20-22deg.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#1f77b4' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 13 to graph 1, first 14 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 14 to graph 1, first 15 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 15 to graph 1, first 16 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 16 to graph 1, first 17 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 17 to graph 1, first 18 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 18 to graph 1, first 19 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 19 to graph 1, first 20 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 20 to graph 1, first 21 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 9 rect from graph 0, first 21 to graph 1, first 22 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 10 rect from graph 0, first 22 to graph 1, first 23 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 11 rect from graph 0, first 23 to graph 1, first 24 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 12 rect from graph 0, first 24 to graph 1, first 25 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 13 rect from graph 0, first 25 to graph 1, first 26 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 14 rect from graph 0, first 26 to graph 1, first 27 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 15 rect from graph 0, first 27 to graph 1, first 28 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 16 rect from graph 0, first 28 to graph 1, first 29 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 17 rect from graph 0, first 29 to graph 1, first 30 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'pf-H40-G0.036'
  plot 'fig1df_I_y_pf-H40-G0.036.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#d62728' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 8 to graph 1, first 9 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 9 to graph 1, first 10 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 10 to graph 1, first 11 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 11 to graph 1, first 12 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 12 to graph 1, first 13 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 13 to graph 1, first 14 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 14 to graph 1, first 15 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 15 to graph 1, first 16 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 9 rect from graph 0, first 16 to graph 1, first 17 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 10 rect from graph 0, first 17 to graph 1, first 18 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 11 rect from graph 0, first 18 to graph 1, first 19 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 12 rect from graph 0, first 19 to graph 1, first 20 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 13 rect from graph 0, first 20 to graph 1, first 21 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 14 rect from graph 0, first 21 to graph 1, first 22 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 15 rect from graph 0, first 22 to graph 1, first 23 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 16 rect from graph 0, first 23 to graph 1, first 24 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 17 rect from graph 0, first 24 to graph 1, first 25 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 18 rect from graph 0, first 25 to graph 1, first 26 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 19 rect from graph 0, first 26 to graph 1, first 27 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 20 rect from graph 0, first 27 to graph 1, first 28 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 21 rect from graph 0, first 28 to graph 1, first 29 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 22 rect from graph 0, first 29 to graph 1, first 30 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 23 rect from graph 0, first 30 to graph 1, first 31 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 24 rect from graph 0, first 31 to graph 1, first 32 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 25 rect from graph 0, first 32 to graph 1, first 33 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 26 rect from graph 0, first 33 to graph 1, first 34 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 27 rect from graph 0, first 34 to graph 1, first 35 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 28 rect from graph 0, first 35 to graph 1, first 36 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 29 rect from graph 0, first 36 to graph 1, first 37 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 30 rect from graph 0, first 37 to graph 1, first 38 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 31 rect from graph 0, first 38 to graph 1, first 39 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 32 rect from graph 0, first 39 to graph 1, first 40 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 33 rect from graph 0, first 40 to graph 1, first 41 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 34 rect from graph 0, first 41 to graph 1, first 42 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 35 rect from graph 0, first 42 to graph 1, first 43 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 36 rect from graph 0, first 43 to graph 1, first 44 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 37 rect from graph 0, first 44 to graph 1, first 45 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 38 rect from graph 0, first 45 to graph 1, first 46 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 39 rect from graph 0, first 46 to graph 1, first 47 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 40 rect from graph 0, first 47 to graph 1, first 48 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 41 rect from graph 0, first 48 to graph 1, first 49 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 42 rect from graph 0, first 49 to graph 1, first 50 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 43 rect from graph 0, first 50 to graph 1, first 51 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 44 rect from graph 0, first 51 to graph 1, first 52 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 45 rect from graph 0, first 52 to graph 1, first 53 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 46 rect from graph 0, first 53 to graph 1, first 54 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 47 rect from graph 0, first 54 to graph 1, first 55 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 48 rect from graph 0, first 55 to graph 1, first 56 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 49 rect from graph 0, first 56 to graph 1, first 57 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 50 rect from graph 0, first 57 to graph 1, first 58 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 51 rect from graph 0, first 58 to graph 1, first 59 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 52 rect from graph 0, first 59 to graph 1, first 60 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 53 rect from graph 0, first 60 to graph 1, first 61 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 54 rect from graph 0, first 61 to graph 1, first 62 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 55 rect from graph 0, first 62 to graph 1, first 63 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 56 rect from graph 0, first 63 to graph 1, first 64 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 57 rect from graph 0, first 64 to graph 1, first 65 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 58 rect from graph 0, first 65 to graph 1, first 66 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 59 rect from graph 0, first 66 to graph 1, first 67 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 60 rect from graph 0, first 67 to graph 1, first 68 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 61 rect from graph 0, first 68 to graph 1, first 69 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 62 rect from graph 0, first 69 to graph 1, first 70 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 63 rect from graph 0, first 70 to graph 1, first 71 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 64 rect from graph 0, first 71 to graph 1, first 72 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'pf-H80-G0.01'
  plot 'fig1df_I_y_pf-H80-G0.01.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#2ca02c' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 15 to graph 1, first 16 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 16 to graph 1, first 17 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 17 to graph 1, first 18 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 18 to graph 1, first 19 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 19 to graph 1, first 20 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 20 to graph 1, first 21 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 21 to graph 1, first 22 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 22 to graph 1, first 23 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 9 rect from graph 0, first 23 to graph 1, first 24 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 10 rect from graph 0, first 24 to graph 1, first 25 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 11 rect from graph 0, first 25 to graph 1, first 26 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 12 rect from graph 0, first 26 to graph 1, first 27 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 13 rect from graph 0, first 27 to graph 1, first 28 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 14 rect from graph 0, first 28 to graph 1, first 29 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 15 rect from graph 0, first 29 to graph 1, first 30 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 16 rect from graph 0, first 30 to graph 1, first 31 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 17 rect from graph 0, first 31 to graph 1, first 32 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 18 rect from graph 0, first 32 to graph 1, first 33 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 19 rect from graph 0, first 33 to graph 1, first 34 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 20 rect from graph 0, first 34 to graph 1, first 35 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 21 rect from graph 0, first 35 to graph 1, first 36 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 22 rect from graph 0, first 36 to graph 1, first 37 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 23 rect from graph 0, first 37 to graph 1, first 38 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 24 rect from graph 0, first 38 to graph 1, first 39 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 25 rect from graph 0, first 39 to graph 1, first 40 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 26 rect from graph 0, first 40 to graph 1, first 41 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 27 rect from graph 0, first 41 to graph 1, first 42 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 28 rect from graph 0, first 42 to graph 1, first 43 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 29 rect from graph 0, first 43 to graph 1, first 44 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 30 rect from graph 0, first 44 to graph 1, first 45 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 31 rect from graph 0, first 45 to graph 1, first 46 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 32 rect from graph 0, first 46 to graph 1, first 47 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 33 rect from graph 0, first 47 to graph 1, first 48 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 34 rect from graph 0, first 48 to graph 1, first 49 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 35 rect from graph 0, first 49 to graph 1, first 50 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 36 rect from graph 0, first 50 to graph 1, first 51 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 37 rect from graph 0, first 51 to graph 1, first 52 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 38 rect from graph 0, first 52 to graph 1, first 53 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 39 rect from graph 0, first 53 to graph 1, first 54 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 40 rect from graph 0, first 54 to graph 1, first 55 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 41 rect from graph 0, first 55 to graph 1, first 56 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 42 rect from graph 0, first 56 to graph 1, first 57 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 43 rect from graph 0, first 57 to graph 1, first 58 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 44 rect from graph 0, first 58 to graph 1, first 59 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 45 rect from graph 0, first 59 to graph 1, first 60 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 46 rect from graph 0, first 60 to graph 1, first 61 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 47 rect from graph 0, first 61 to graph 1, first 62 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 48 rect from graph 0, first 62 to graph 1, first 63 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 49 rect from graph 0, first 63 to graph 1, first 64 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 50 rect from graph 0, first 64 to graph 1, first 65 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 51 rect from graph 0, first 65 to graph 1, first 66 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'pf-H80-G0.0125'
  plot 'fig1df_I_y_pf-H80-G0.0125.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#ff7f0e' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 0 to graph 1, first 1 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 1 to graph 1, first 2 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 2 to graph 1, first 3 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 3 to graph 1, first 4 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 4 to graph 1, first 5 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 5 to graph 1, first 6 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 6 to graph 1, first 7 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 7 to graph 1, first 8 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 9 rect from graph 0, first 8 to graph 1, first 9 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 10 rect from graph 0, first 9 to graph 1, first 10 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 11 rect from graph 0, first 10 to graph 1, first 11 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 12 rect from graph 0, first 11 to graph 1, first 12 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 13 rect from graph 0, first 12 to graph 1, first 13 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 14 rect from graph 0, first 13 to graph 1, first 14 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 15 rect from graph 0, first 14 to graph 1, first 15 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 16 rect from graph 0, first 15 to graph 1, first 16 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'psg-H30-v0.316'
  plot 'fig1df_I_y_psg-H30-v0.316.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#9467bd' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 0 to graph 1, first 1 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 1 to graph 1, first 2 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 2 to graph 1, first 3 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 3 to graph 1, first 4 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 4 to graph 1, first 5 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 5 to graph 1, first 6 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 6 to graph 1, first 7 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 7 to graph 1, first 8 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'psg-H30-v0.791'
  plot 'fig1df_I_y_psg-H30-v0.791.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#8c564b' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 0 to graph 1, first 1 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 1 to graph 1, first 2 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 2 to graph 1, first 3 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 3 to graph 1, first 4 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 4 to graph 1, first 5 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 5 to graph 1, first 6 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 6 to graph 1, first 7 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 7 to graph 1, first 8 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 9 rect from graph 0, first 8 to graph 1, first 9 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 10 rect from graph 0, first 9 to graph 1, first 10 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 11 rect from graph 0, first 10 to graph 1, first 11 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 12 rect from graph 0, first 11 to graph 1, first 12 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 13 rect from graph 0, first 12 to graph 1, first 13 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 14 rect from graph 0, first 13 to graph 1, first 14 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 15 rect from graph 0, first 14 to graph 1, first 15 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 16 rect from graph 0, first 15 to graph 1, first 16 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 17 rect from graph 0, first 16 to graph 1, first 17 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 18 rect from graph 0, first 17 to graph 1, first 18 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 19 rect from graph 0, first 18 to graph 1, first 19 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 20 rect from graph 0, first 19 to graph 1, first 20 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 21 rect from graph 0, first 20 to graph 1, first 21 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 22 rect from graph 0, first 21 to graph 1, first 22 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 23 rect from graph 0, first 22 to graph 1, first 23 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 24 rect from graph 0, first 23 to graph 1, first 24 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 25 rect from graph 0, first 24 to graph 1, first 25 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 26 rect from graph 0, first 25 to graph 1, first 26 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 27 rect from graph 0, first 26 to graph 1, first 27 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 28 rect from graph 0, first 27 to graph 1, first 28 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 29 rect from graph 0, first 28 to graph 1, first 29 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 30 rect from graph 0, first 29 to graph 1, first 30 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 31 rect from graph 0, first 30 to graph 1, first 31 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 32 rect from graph 0, first 31 to graph 1, first 32 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 33 rect from graph 0, first 32 to graph 1, first 33 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 34 rect from graph 0, first 33 to graph 1, first 34 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 35 rect from graph 0, first 34 to graph 1, first 35 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 36 rect from graph 0, first 35 to graph 1, first 36 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 37 rect from graph 0, first 36 to graph 1, first 37 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 38 rect from graph 0, first 37 to graph 1, first 38 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 39 rect from graph 0, first 38 to graph 1, first 39 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'psg-H60-v0.316'
  plot 'fig1df_I_y_psg-H60-v0.316.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#e377c2' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset object
  set object 1 rect from graph 0, first 0 to graph 1, first 1 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 2 rect from graph 0, first 1 to graph 1, first 2 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 3 rect from graph 0, first 2 to graph 1, first 3 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 4 rect from graph 0, first 3 to graph 1, first 4 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 5 rect from graph 0, first 4 to graph 1, first 5 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 6 rect from graph 0, first 5 to graph 1, first 6 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 7 rect from graph 0, first 6 to graph 1, first 7 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 8 rect from graph 0, first 7 to graph 1, first 8 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 9 rect from graph 0, first 8 to graph 1, first 9 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 10 rect from graph 0, first 9 to graph 1, first 10 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 11 rect from graph 0, first 10 to graph 1, first 11 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 12 rect from graph 0, first 11 to graph 1, first 12 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 13 rect from graph 0, first 12 to graph 1, first 13 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 14 rect from graph 0, first 13 to graph 1, first 14 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 15 rect from graph 0, first 14 to graph 1, first 15 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 16 rect from graph 0, first 15 to graph 1, first 16 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 17 rect from graph 0, first 16 to graph 1, first 17 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 18 rect from graph 0, first 17 to graph 1, first 18 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 19 rect from graph 0, first 18 to graph 1, first 19 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 20 rect from graph 0, first 19 to graph 1, first 20 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 21 rect from graph 0, first 20 to graph 1, first 21 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 22 rect from graph 0, first 21 to graph 1, first 22 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 23 rect from graph 0, first 22 to graph 1, first 23 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 24 rect from graph 0, first 23 to graph 1, first 24 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 25 rect from graph 0, first 24 to graph 1, first 25 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 26 rect from graph 0, first 25 to graph 1, first 26 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 27 rect from graph 0, first 26 to graph 1, first 27 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 28 rect from graph 0, first 27 to graph 1, first 28 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 29 rect from graph 0, first 28 to graph 1, first 29 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 30 rect from graph 0, first 29 to graph 1, first 30 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 31 rect from graph 0, first 30 to graph 1, first 31 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set object 32 rect from graph 0, first 31 to graph 1, first 32 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
  set logscale x
  set xtics 100
  set format x '%.0e'
  set xlabel 'I'
  set ylabel 'y / d'
  set title 'psg-H60-v0.791'
  plot 'fig1df_I_y_psg-H60-v0.791.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '#17becf' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle
  unset multiplot
  set output
}
