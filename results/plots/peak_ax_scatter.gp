# peak_ax_scatter.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'peak_ax_scatter.png'" peak_ax_scatter.gp
set terminal pngcairo size 700,650 enhanced font 'Sans,10'
set xrange [0:0.437]
set yrange [0:0.437]
set title 'Target peak a_x: model at tuned k against Table 3'
set xlabel 'measured [g]'
set ylabel 'model [g]'
set grid
set key top left
set size square
plot x with lines lc rgb 'black' title 'equal', 1.1*x with lines dt 2 lc rgb '#777777' title '+/- 10 %', 0.9*x with lines dt 2 lc rgb '#777777' notitle, 'peak_ax_scatter.dat' using 1:2 with points pt 7 ps 1.5 lc rgb '#08519c' title 'tests', '' using 1:2:3 with labels offset 1.2,0.6 notitle
