set terminal pngcairo size 900,650 noenhanced font 'Sans,11'
set output 'profiles_I.png'
set logscale x
set xlabel 'inertial number I'
set ylabel 'y / d (from the bottom wall line)'
set key outside right
plot 'dem.dat' using 4:1:($4-$5):($4+$5) with xerrorbars pt 7 title 'DEM', 'model_local.dat' using 3:1 with lines lw 2 title 'local', 'model_local@scene.dat' using 3:1 with lines lw 2 title 'local@scene', 'model_ngf.dat' using 3:1 with lines lw 2 title 'ngf', 'model_ngf@scene.dat' using 3:1 with lines lw 2 title 'ngf@scene', 'model_ngf-dynamic.dat' using 3:1 with lines lw 2 title 'ngf-dynamic', 'model_ngf-dynamic@scene.dat' using 3:1 with lines lw 2 title 'ngf-dynamic@scene', 'model_scaling.dat' using 3:1 with lines lw 2 title 'scaling', 'model_scaling@scene.dat' using 3:1 with lines lw 2 title 'scaling@scene', 'model_gradient.dat' using 3:1 with lines lw 2 title 'gradient', 'model_gradient@scene.dat' using 3:1 with lines lw 2 title 'gradient@scene', 'model_ngf@fitted.dat' using 3:1 with lines lw 2 title 'ngf@fitted', 'model_gradient@fitted.dat' using 3:1 with lines lw 2 title 'gradient@fitted', 'model_scaling@fitted.dat' using 3:1 with lines lw 2 title 'scaling@fitted'
