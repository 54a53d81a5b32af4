# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 804.6875
-170 929.6875
-160 1132.8125
-150 1523.4375
-140 1250
-130 1351.5625
-120 835.9375
-110 835.9375
-100 929.6875
-90 1335.9375
-80 1250
-70 1218.75
-60 1140.625
-50 1148.4375
-40 1171.875
-30 1164.0625
-20 1171.875
-10 1234.375
0 1359.375
10 1273.4375
20 1406.25
30 812.5
40 750
50 367.1875
60 429.6875
70 468.75
80 468.75
90 398.4375
100 421.875
110 468.75
120 492.1875
130 554.6875
140 507.8125
150 585.9375
160 632.8125
170 687.5
-180 804.6875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output 'trained/walk-finetune-exo-hipflex0125-training/snapshots/7250/stability_region.tmp/stability_region.png'
set title 'Stability region' noenhanced
set key outside right top
set grid
set style line 1 lw 2 pt 7 ps 0.6 lc rgb '#1f4e9c'
set style line 2 lw 2 pt 5 ps 0.6 lc rgb '#c0392b'
set style line 3 lw 2 pt 9 ps 0.6 lc rgb '#e67e22'
set style line 4 lw 2 pt 11 ps 0.6 lc rgb '#27ae60'
set style line 5 lw 2 pt 13 ps 0.6 lc rgb '#8e44ad'
set style line 6 lw 2 pt 3 ps 0.6 lc rgb '#7f8c8d'
set polar
set angles degrees
set theta top counterclockwise
set border 0 polar
unset xtics
unset ytics
set size square
unset grid
set grid polar 30 lt 1 lc rgb '#cccccc'
set rrange [0:2000]
set rtics 0,500,2000 format '%g'
set rlabel 'N'
set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, '-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output 'trained/walk-finetune-exo-hipflex0125-training/snapshots/7250/stability_region.tmp/stability_region.svg'
set title 'Stability region' noenhanced
set key outside right top
set grid
set style line 1 lw 2 pt 7 ps 0.6 lc rgb '#1f4e9c'
set style line 2 lw 2 pt 5 ps 0.6 lc rgb '#c0392b'
set style line 3 lw 2 pt 9 ps 0.6 lc rgb '#e67e22'
set style line 4 lw 2 pt 11 ps 0.6 lc rgb '#27ae60'
set style line 5 lw 2 pt 13 ps 0.6 lc rgb '#8e44ad'
set style line 6 lw 2 pt 3 ps 0.6 lc rgb '#7f8c8d'
set polar
set angles degrees
set theta top counterclockwise
set border 0 polar
unset xtics
unset ytics
set size square
unset grid
set grid polar 30 lt 1 lc rgb '#cccccc'
set rrange [0:2000]
set rtics 0,500,2000 format '%g'
set rlabel 'N'
set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, '-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device' noenhanced
unset output
