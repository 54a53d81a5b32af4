# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 960.9375
-170 671.875
-160 820.3125
-150 671.875
-140 1554.6875
-130 1398.4375
-120 1250
-110 1343.75
-100 1203.125
-90 1039.0625
-80 1148.4375
-70 1070.3125
-60 976.5625
-50 968.75
-40 960.9375
-30 992.1875
-20 1015.625
-10 1039.0625
0 1078.125
10 1117.1875
20 1179.6875
30 1296.875
40 1460.9375
50 1500
60 1125
70 851.5625
80 648.4375
90 570.3125
100 562.5
110 476.5625
120 515.625
130 429.6875
140 476.5625
150 554.6875
160 695.3125
170 523.4375
-180 960.9375
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 929.6875
-170 1257.8125
-160 1468.75
-150 1406.25
-140 1109.375
-130 1000
-120 882.8125
-110 796.875
-100 843.75
-90 734.375
-80 812.5
-70 789.0625
-60 859.375
-50 890.625
-40 1039.0625
-30 1078.125
-20 1132.8125
-10 1289.0625
0 1328.125
10 1398.4375
20 1562.5
30 1750
40 1742.1875
50 1820.3125
60 1507.8125
70 1250
80 992.1875
90 945.3125
100 796.875
110 820.3125
120 781.25
130 585.9375
140 734.375
150 820.3125
160 742.1875
170 890.625
-180 929.6875
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1179.6875
-170 1398.4375
-160 1625
-150 1523.4375
-140 1265.625
-130 992.1875
-120 867.1875
-110 773.4375
-100 750
-90 859.375
-80 851.5625
-70 828.125
-60 882.8125
-50 898.4375
-40 882.8125
-30 945.3125
-20 1031.25
-10 1164.0625
0 1250
10 1335.9375
20 1507.8125
30 1648.4375
40 2015.625
50 1726.5625
60 1242.1875
70 992.1875
80 867.1875
90 875
100 742.1875
110 875
120 890.625
130 835.9375
140 937.5
150 960.9375
160 976.5625
170 1031.25
-180 1179.6875
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1070.3125
-170 1335.9375
-160 1703.125
-150 1671.875
-140 1554.6875
-130 1234.375
-120 1046.875
-110 984.375
-100 937.5
-90 1109.375
-80 976.5625
-70 1007.8125
-60 1015.625
-50 1023.4375
-40 1046.875
-30 1070.3125
-20 1132.8125
-10 1234.375
0 1343.75
10 1421.875
20 1492.1875
30 1757.8125
40 1773.4375
50 1210.9375
60 984.375
70 898.4375
80 843.75
90 695.3125
100 679.6875
110 757.8125
120 765.625
130 781.25
140 835.9375
150 867.1875
160 906.25
170 992.1875
-180 1070.3125
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s20/reg_alone/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 5.324 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s20/reg_alone/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 5.324 s' noenhanced
unset output
