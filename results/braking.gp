# braking.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'braking.png'" braking.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Target braking: approach speed that reproduces the measured damage'
set xlabel 'target brakes'
set ylabel 'approach speed [km/h]'
set y2label 'target delta-V [km/h]'
set y2tics
set ytics nomirror
set grid
set key left top
set xrange [-0.3:3.3]
set xtics ('free' 0, '0.15 g' 1, '0.3 g' 2, 'locked' 3)
plot 'braking.dat' index 0 using 1:2 with linespoints lw 2 title 'O3 speed', '' index 1 using 1:2 with linespoints lw 2 title 'O6 speed', '' index 0 using 1:3 axes x1y2 with linespoints dt 2 title 'O3 delta-V', '' index 1 using 1:3 axes x1y2 with linespoints dt 2 title 'O6 delta-V'
