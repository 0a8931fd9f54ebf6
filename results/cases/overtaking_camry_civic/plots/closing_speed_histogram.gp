# closing_speed_histogram.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'closing_speed_histogram.png'" closing_speed_histogram.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Posterior of the closing speed of overtaking-camry-civic (effective sample size 129)'
set xlabel 'closing speed [km/h]'
set ylabel 'posterior share'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 0.141396
set arrow from 4.77171, graph 0 to 4.77171, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 4.77' at 4.77171, graph 0.95 offset 0.5,0 font ',9'
set arrow from 6.40629, graph 0 to 6.40629, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 6.41' at 6.40629, graph 0.95 offset 0.5,0 font ',9'
set arrow from 8.88331, graph 0 to 8.88331, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 8.88' at 8.88331, graph 0.95 offset 0.5,0 font ',9'
plot 'closing_speed_histogram.dat' using 1:2 with boxes lc rgb '#6baed6' title 'weighted samples'
