# reconstruction_O4.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'reconstruction_O4.png'" reconstruction_O4.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Closing speeds that reproduce the damage of O4 (2000 samples)'
set xlabel 'closing speed [km/h]'
set ylabel 'samples'
set grid
set style fill solid 0.6 border lc rgb '#08519c'
set boxwidth 0.13664
set arrow from 5.42029, graph 0 to 5.42029, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '5 % 5.42' at 5.42029, graph 0.95 offset 0.5,0 font ',9'
set arrow from 7.02271, graph 0 to 7.02271, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '50 % 7.02' at 7.02271, graph 0.95 offset 0.5,0 font ',9'
set arrow from 8.83494, graph 0 to 8.83494, graph 1 nohead lw 2 dt 2 lc rgb '#a63603'
set label '95 % 8.83' at 8.83494, graph 0.95 offset 0.5,0 font ',9'
plot 'reconstruction_O4.dat' using 1:2 with boxes lc rgb '#6baed6' title 'solved samples'
