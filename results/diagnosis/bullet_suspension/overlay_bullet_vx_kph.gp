# overlay_bullet_vx_kph.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'overlay_bullet_vx_kph.png'" overlay_bullet_vx_kph.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'O4: bullet_vx_kph'
set xlabel 't [s]'
set ylabel 'kph'
set grid
plot 'overlay_bullet_vx_kph.dat' u 1:2 w l lc rgb '#999999' t 'data (offset removed)', '' u 1:3 w l lw 2 lc rgb '#1f77b4' t 'base model', '' u 1:4 w l lw 2 dt 2 lc rgb '#d62728' t 'final: body_roll'
