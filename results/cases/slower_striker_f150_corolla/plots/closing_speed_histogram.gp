# closing_speed_histogram.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'closing_speed_histogram.png'" closing_speed_histogram.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Posterior of the closing speed of slower-striker-f150-corolla (effective sample size 246)'
set xlabel 'closing speed [km/h]'
set ylabel 'posterior share'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 0.13243
set arrow from 10.4424, graph 0 to 10.4424, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 10.44' at 10.4424, graph 0.95 offset 0.5,0 font ',9'
set arrow from 11.569, graph 0 to 11.569, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 11.57' at 11.569, graph 0.95 offset 0.5,0 font ',9'
set arrow from 14.1654, graph 0 to 14.1654, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 14.17' at 14.1654, graph 0.95 offset 0.5,0 font ',9'
plot 'closing_speed_histogram.dat' using 1:2 with boxes lc rgb '#6baed6' title 'weighted samples'
