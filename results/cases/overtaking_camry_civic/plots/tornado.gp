# tornado.png, written by sideswipe; re-run in this folder with
#   gnuplot -e "set output 'tornado.png'" tornado.gp
set terminal pngcairo size 1200,850 enhanced font 'Sans,10'
set ytics ('stiffness k [lbf/in]' 9, 'mu\_slide' 8, 'mu\_tire' 7, 'bullet mass [kg]' 6, 'target mass [kg]' 5, 'bullet yaw inertia [kg m\^2]' 4, 'target yaw inertia [kg m\^2]' 3, 'initial contact point x [m]' 2, 'patch width [m]' 1)
set style fill transparent solid 0.6 noborder
set grid x
set xzeroaxis lt -1
set yrange [0.3:9.7]
set xlabel 'change from tuned baseline [%]'
bar(c) = column(c)
lo(c) = (column(c) < 0 ? column(c) : 0)
hi(c) = (column(c) > 0 ? column(c) : 0)
set tmargin 4
set multiplot layout 2,2 title 'Sensitivity of overtaking-camry-civic (tuned k 126 lbf/in)'
set title 'target peak a\_x'
set autoscale x
set key at screen 0.5, 0.955 center top horizontal font ',9'
plot 'tornado.dat' using (bar(2)/2):1:(lo(2)):(hi(2)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#9ecae1' title 'direct, low end', 'tornado.dat' using (bar(3)/2):1:(lo(3)):(hi(3)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#08519c' title 'direct, high end', 'tornado.dat' using (bar(4)/2):1:(lo(4)):(hi(4)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#fdae6b' title 're-tuned, low end', 'tornado.dat' using (bar(5)/2):1:(lo(5)):(hi(5)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#a63603' title 're-tuned, high end'
set title 'target delta-V'
set autoscale x
unset key
plot 'tornado.dat' using (bar(6)/2):1:(lo(6)):(hi(6)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#9ecae1' title 'direct, low end', 'tornado.dat' using (bar(7)/2):1:(lo(7)):(hi(7)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#08519c' title 'direct, high end', 'tornado.dat' using (bar(8)/2):1:(lo(8)):(hi(8)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#fdae6b' title 're-tuned, low end', 'tornado.dat' using (bar(9)/2):1:(lo(9)):(hi(9)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#a63603' title 're-tuned, high end'
set title 'sliding distance'
set autoscale x
unset key
plot 'tornado.dat' using (bar(10)/2):1:(lo(10)):(hi(10)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#9ecae1' title 'direct, low end', 'tornado.dat' using (bar(11)/2):1:(lo(11)):(hi(11)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#08519c' title 'direct, high end', 'tornado.dat' using (bar(12)/2):1:(lo(12)):(hi(12)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#fdae6b' title 're-tuned, low end', 'tornado.dat' using (bar(13)/2):1:(lo(13)):(hi(13)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#a63603' title 're-tuned, high end'
set title 'time to common velocity'
set autoscale x
unset key
plot 'tornado.dat' using (bar(14)/2):1:(lo(14)):(hi(14)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#9ecae1' title 'direct, low end', 'tornado.dat' using (bar(15)/2):1:(lo(15)):(hi(15)):($1-0.40):($1-0.02) with boxxyerror lc rgb '#08519c' title 'direct, high end', 'tornado.dat' using (bar(16)/2):1:(lo(16)):(hi(16)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#fdae6b' title 're-tuned, low end', 'tornado.dat' using (bar(17)/2):1:(lo(17)):(hi(17)):($1+0.02):($1+0.40) with boxxyerror lc rgb '#a63603' title 're-tuned, high end'
unset multiplot
