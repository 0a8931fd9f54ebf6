# speed_angle_families.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'speed_angle_families.png'" speed_angle_families.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set title 'Approach speed that reproduces the measured sliding distance (cf. paper Fig. 13)'
set xlabel 'approach angle [deg]'
set ylabel 'approach speed [km/h]'
set grid
set key left top
plot 'speed_angle_families.dat' index 0 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'M2 (k 108 lbf/in)', 'speed_angle_families.dat' index 1 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'M4 (k 114 lbf/in)', 'speed_angle_families.dat' index 2 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'M6 (k 120 lbf/in)', 'speed_angle_families.dat' index 3 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'O2 (k 106 lbf/in)', 'speed_angle_families.dat' index 4 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'O3 (k 155 lbf/in)', 'speed_angle_families.dat' index 5 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'O4 (k 100 lbf/in)', 'speed_angle_families.dat' index 6 using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title 'O6 (k 103 lbf/in)', 'speed_angle_families_tests.dat' using 1:2 with points pt 12 ps 2.5 lw 2 lc rgb 'black' title 'test (own angle, speed)'
