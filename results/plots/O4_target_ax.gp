# O4_target_ax.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'O4_target_ax.png'" O4_target_ax.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'O4: target a_x, model at tuned k = 100 lbf/in (cf. paper Figs. 9-10)'
set xlabel 'time from first contact [s]'
set ylabel 'a_x [g]'
set grid
set key top right
set offsets 0, 0, graph 0.2, 0
set arrow from 1.07, graph 0 to 1.07, graph 1 nohead dt 3 lc rgb '#555555'
set label 'measured dt' at 1.07, graph 0.05 offset 0.5,0
plot 'O4_history.dat' using 1:2 with lines lc rgb '#9ecae1' title 'model, raw', 'O4_history.dat' using 1:3 with lines lw 2 lc rgb '#08519c' title 'model, 40 Hz filtered', 0.18 with lines dt 2 lw 2 lc rgb 'black' title 'measured peak (Table 3)'
