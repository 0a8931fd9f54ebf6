# closing_speed_histogram.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'closing_speed_histogram.png'" closing_speed_histogram.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Posterior of the closing speed of light-civic-rav4 (effective sample size 36)'
set xlabel 'closing speed [km/h]'
set ylabel 'posterior share'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 1.38391
set arrow from 6.21451, graph 0 to 6.21451, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 6.21' at 6.21451, graph 0.95 offset 0.5,0 font ',9'
set arrow from 44.7302, graph 0 to 44.7302, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 44.73' at 44.7302, graph 0.95 offset 0.5,0 font ',9'
set arrow from 59.0524, graph 0 to 59.0524, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 59.05' at 59.0524, graph 0.95 offset 0.5,0 font ',9'
plot 'closing_speed_histogram.dat' using 1:2 with boxes lc rgb '#6baed6' title 'weighted samples'
