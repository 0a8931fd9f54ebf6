# closing_speed_histogram.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'closing_speed_histogram.png'" closing_speed_histogram.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Posterior of the closing speed of lane-change-f150-corolla (effective sample size 7)'
set xlabel 'closing speed [km/h]'
set ylabel 'posterior share'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 0.232565
set arrow from 7.10851, graph 0 to 7.10851, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 7.11' at 7.10851, graph 0.95 offset 0.5,0 font ',9'
set arrow from 7.53611, graph 0 to 7.53611, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 7.54' at 7.53611, graph 0.95 offset 0.5,0 font ',9'
set arrow from 8.5474, graph 0 to 8.5474, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 8.55' at 8.5474, graph 0.95 offset 0.5,0 font ',9'
plot 'closing_speed_histogram.dat' using 1:2 with boxes lc rgb '#6baed6' title 'weighted samples'
