# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 398.4375
-170 429.6875
-160 484.375
-150 554.6875
-140 1492.1875
-130 1351.5625
-120 1343.75
-110 1320.3125
-100 1140.625
-90 1257.8125
-80 1148.4375
-70 1070.3125
-60 1046.875
-50 1031.25
-40 1031.25
-30 1007.8125
-20 1070.3125
-10 1062.5
0 1125
10 1156.25
20 1210.9375
30 1375
40 1492.1875
50 1640.625
60 1164.0625
70 921.875
80 750
90 554.6875
100 570.3125
110 507.8125
120 531.25
130 398.4375
140 460.9375
150 546.875
160 421.875
170 445.3125
-180 398.4375
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 945.3125
-170 1164.0625
-160 1468.75
-150 1304.6875
-140 1257.8125
-130 1289.0625
-120 929.6875
-110 921.875
-100 890.625
-90 921.875
-80 851.5625
-70 789.0625
-60 1007.8125
-50 1031.25
-40 992.1875
-30 1101.5625
-20 1187.5
-10 1296.875
0 1390.625
10 1429.6875
20 1562.5
30 1750
40 2242.1875
50 1429.6875
60 1234.375
70 1164.0625
80 1101.5625
90 968.75
100 796.875
110 843.75
120 773.4375
130 726.5625
140 765.625
150 750
160 703.125
170 789.0625
-180 945.3125
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1148.4375
-170 1359.375
-160 1656.25
-150 1476.5625
-140 1437.5
-130 1132.8125
-120 929.6875
-110 843.75
-100 1062.5
-90 867.1875
-80 820.3125
-70 945.3125
-60 796.875
-50 828.125
-40 867.1875
-30 992.1875
-20 1046.875
-10 960.9375
0 1242.1875
10 1359.375
20 1367.1875
30 1742.1875
40 2125
50 1757.8125
60 1328.125
70 1046.875
80 906.25
90 835.9375
100 742.1875
110 804.6875
120 828.125
130 843.75
140 882.8125
150 929.6875
160 984.375
170 960.9375
-180 1148.4375
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1117.1875
-170 1343.75
-160 1718.75
-150 1617.1875
-140 1476.5625
-130 1523.4375
-120 1156.25
-110 1062.5
-100 992.1875
-90 1062.5
-80 921.875
-70 976.5625
-60 1046.875
-50 1062.5
-40 1054.6875
-30 1117.1875
-20 1179.6875
-10 1164.0625
0 976.5625
10 1406.25
20 1531.25
30 1789.0625
40 1953.125
50 1289.0625
60 1015.625
70 875
80 843.75
90 695.3125
100 679.6875
110 757.8125
120 765.625
130 828.125
140 835.9375
150 859.375
160 906.25
170 976.5625
-180 1117.1875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s20/reg_b8k/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s20/std16_b8k, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s20/std16_b8k, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s20/std16_b8k, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s20/std16_b8k, push at 5.324 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s20/reg_b8k/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s20/std16_b8k, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s20/std16_b8k, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s20/std16_b8k, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s20/std16_b8k, push at 5.324 s' noenhanced
unset output
