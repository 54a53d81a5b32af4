# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1117.1875
-170 1375
-160 929.6875
-150 1726.5625
-140 1578.125
-130 1367.1875
-120 1179.6875
-110 1125
-100 1164.0625
-90 1125
-80 1023.4375
-70 1054.6875
-60 1007.8125
-50 1023.4375
-40 1046.875
-30 992.1875
-20 1101.5625
-10 1148.4375
0 1179.6875
10 1320.3125
20 1515.625
30 1750
40 1968.75
50 1539.0625
60 992.1875
70 828.125
80 710.9375
90 765.625
100 648.4375
110 679.6875
120 617.1875
130 750
140 828.125
150 875
160 898.4375
170 1031.25
-180 1117.1875
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1195.3125
-170 1523.4375
-160 1593.75
-150 1562.5
-140 1273.4375
-130 1101.5625
-120 960.9375
-110 867.1875
-100 859.375
-90 945.3125
-80 914.0625
-70 1000
-60 1000
-50 1000
-40 1015.625
-30 1062.5
-20 992.1875
-10 867.1875
0 1125
10 1531.25
20 1656.25
30 2070.3125
40 2125
50 1453.125
60 1226.5625
70 1046.875
80 929.6875
90 859.375
100 835.9375
110 875
120 859.375
130 906.25
140 960.9375
150 960.9375
160 1031.25
170 1039.0625
-180 1195.3125
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1125
-170 1343.75
-160 1679.6875
-150 742.1875
-140 1515.625
-130 1335.9375
-120 1179.6875
-110 1140.625
-100 1179.6875
-90 1203.125
-80 992.1875
-70 992.1875
-60 1062.5
-50 1000
-40 1015.625
-30 1046.875
-20 1109.375
-10 1109.375
0 1257.8125
10 1304.6875
20 1468.75
30 1648.4375
40 1804.6875
50 1343.75
60 992.1875
70 804.6875
80 726.5625
90 695.3125
100 609.375
110 609.375
120 679.6875
130 734.375
140 617.1875
150 890.625
160 898.4375
170 1007.8125
-180 1125
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1117.1875
-170 960.9375
-160 1734.375
-150 1562.5
-140 1484.375
-130 1218.75
-120 1031.25
-110 1015.625
-100 992.1875
-90 1007.8125
-80 1039.0625
-70 1000
-60 976.5625
-50 835.9375
-40 968.75
-30 1007.8125
-20 1070.3125
-10 1156.25
0 1203.125
10 1343.75
20 1453.125
30 1687.5
40 2140.625
50 1875
60 1453.125
70 1164.0625
80 1015.625
90 890.625
100 796.875
110 875
120 890.625
130 921.875
140 929.6875
150 976.5625
160 992.1875
170 1078.125
-180 1117.1875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s20/reg_b8k58/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s20/std16_b8k, push at 6.584 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s20/std16_b8k, push at 7.854 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s20/std16_b8k, push at 9.118 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s20/std16_b8k, push at 10.398 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s20/reg_b8k58/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s20/std16_b8k, push at 6.584 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s20/std16_b8k, push at 7.854 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s20/std16_b8k, push at 9.118 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s20/std16_b8k, push at 10.398 s' noenhanced
unset output
