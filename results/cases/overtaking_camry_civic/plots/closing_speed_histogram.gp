# closing_speed_histogram.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'closing_speed_histogram.png'" closing_speed_histogram.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Closing speeds that reproduce the damage of overtaking-camry-civic (318 samples)'
set xlabel 'closing speed [km/h]'
set ylabel 'samples'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 0.151182
set arrow from 7.52832, graph 0 to 7.52832, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 7.53' at 7.52832, graph 0.95 offset 0.5,0 font ',9'
set arrow from 10.0388, graph 0 to 10.0388, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 10.04' at 10.0388, graph 0.95 offset 0.5,0 font ',9'
set arrow from 12.3204, graph 0 to 12.3204, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 12.32' at 12.3204, graph 0.95 offset 0.5,0 font ',9'
plot 'closing_speed_histogram.dat' using 1:2 with boxes lc rgb '#6baed6' title 'solved samples'
