# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1070.3125
-170 1375
-160 1718.75
-150 1757.8125
-140 1617.1875
-130 1304.6875
-120 1156.25
-110 1031.25
-100 984.375
-90 1125
-80 1007.8125
-70 1031.25
-60 960.9375
-50 976.5625
-40 992.1875
-30 1031.25
-20 976.5625
-10 1148.4375
0 1218.75
10 1320.3125
20 1429.6875
30 1656.25
40 1914.0625
50 1273.4375
60 992.1875
70 843.75
80 710.9375
90 828.125
100 687.5
110 679.6875
120 617.1875
130 812.5
140 843.75
150 742.1875
160 953.125
170 1000
-180 1070.3125
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1164.0625
-170 1492.1875
-160 1578.125
-150 1578.125
-140 1273.4375
-130 1046.875
-120 921.875
-110 835.9375
-100 804.6875
-90 789.0625
-80 937.5
-70 937.5
-60 859.375
-50 804.6875
-40 859.375
-30 1000
-20 1039.0625
-10 1218.75
0 992.1875
10 1468.75
20 1664.0625
30 2039.0625
40 1992.1875
50 1367.1875
60 1234.375
70 1000
80 1007.8125
90 859.375
100 835.9375
110 875
120 906.25
130 929.6875
140 921.875
150 960.9375
160 992.1875
170 1070.3125
-180 1164.0625
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1125
-170 1343.75
-160 1703.125
-150 1679.6875
-140 1593.75
-130 1257.8125
-120 1125
-110 1015.625
-100 1062.5
-90 1101.5625
-80 1085.9375
-70 1031.25
-60 960.9375
-50 945.3125
-40 960.9375
-30 1007.8125
-20 1070.3125
-10 1109.375
0 1218.75
10 1281.25
20 1460.9375
30 1554.6875
40 2000
50 1343.75
60 992.1875
70 804.6875
80 726.5625
90 695.3125
100 625
110 585.9375
120 640.625
130 718.75
140 875
150 906.25
160 945.3125
170 992.1875
-180 1125
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1250
-170 1437.5
-160 1718.75
-150 1593.75
-140 1515.625
-130 1125
-120 968.75
-110 859.375
-100 804.6875
-90 1046.875
-80 992.1875
-70 859.375
-60 921.875
-50 937.5
-40 890.625
-30 1007.8125
-20 1039.0625
-10 1085.9375
0 1195.3125
10 1312.5
20 1453.125
30 1632.8125
40 2140.625
50 1617.1875
60 1359.375
70 1250
80 1007.8125
90 875
100 789.0625
110 812.5
120 890.625
130 937.5
140 992.1875
150 992.1875
160 742.1875
170 1070.3125
-180 1250
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s20/reg_alone58/stability_region.png'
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
set rrange [0:2500]
set rtics 0,500,2500 format '%g'
set rlabel 'N'
set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, '-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 6.584 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 7.854 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 9.118 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 10.398 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s20/reg_alone58/stability_region.svg'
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
set rrange [0:2500]
set rtics 0,500,2500 format '%g'
set rlabel 'N'
set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, '-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 6.584 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 7.854 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 9.118 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 10.398 s' noenhanced
unset output
