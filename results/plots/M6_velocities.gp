# M6_velocities.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'M6_velocities.png'" M6_velocities.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'M6: velocities in the target''s initial frame (cf. paper Fig. 11)'
set xlabel 'time from first contact [s]'
set ylabel 'velocity [km/h]'
set grid
set key right center
set arrow from 0.702392, graph 0 to 0.702392, graph 1 nohead dt 3 lc rgb '#555555'
plot 'M6_history.dat' using 1:4 with lines lw 2 lc rgb '#a63603' title 'bullet v_x', 'M6_history.dat' using 1:5 with lines dt 2 lc rgb '#a63603' title 'bullet v_y', 'M6_history.dat' using 1:6 with lines lw 2 lc rgb '#08519c' title 'target v_x', 'M6_history.dat' using 1:7 with lines dt 2 lc rgb '#08519c' title 'target v_y'
