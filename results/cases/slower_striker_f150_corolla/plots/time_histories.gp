# time_histories.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'time_histories.png'" time_histories.gp
set terminal pngcairo size 900,560 enhanced font 'Sans,10'
set multiplot layout 2,1
set grid
set key right top
set ylabel 'contact force [kN]'
plot 'time_histories.dat' u 1:2 w l lw 2 t 'normal (on the target)', '' u 1:3 w l lw 2 t 'tangential'
set xlabel 'time from first contact [s]'
set ylabel 'target acceleration [g]'
plot 'time_histories.dat' u 1:4 w l lw 2 t 'a_x (unfiltered)', '' u 1:5 w l lw 2 t 'a_y (unfiltered)'
unset multiplot
