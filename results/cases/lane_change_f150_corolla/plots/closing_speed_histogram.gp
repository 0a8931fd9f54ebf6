# closing_speed_histogram.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'closing_speed_histogram.png'" closing_speed_histogram.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Posterior of the closing speed of lane-change-f150-corolla (effective sample size 52)'
set xlabel 'closing speed [km/h]'
set ylabel 'posterior share'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 0.240114
set arrow from 7.47957, graph 0 to 7.47957, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 7.48' at 7.47957, graph 0.95 offset 0.5,0 font ',9'
set arrow from 8.39123, graph 0 to 8.39123, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 8.39' at 8.39123, graph 0.95 offset 0.5,0 font ',9'
set arrow from 9.74234, graph 0 to 9.74234, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 9.74' at 9.74234, graph 0.95 offset 0.5,0 font ',9'
plot 'closing_speed_histogram.dat' using 1:2 with boxes lc rgb '#6baed6' title 'weighted samples'
