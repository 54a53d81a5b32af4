# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1062.5
-170 1085.9375
-160 1414.0625
-150 718.75
-140 1656.25
-130 1507.8125
-120 1507.8125
-110 1359.375
-100 1195.3125
-90 1328.125
-80 1156.25
-70 1093.75
-60 1046.875
-50 1039.0625
-40 1031.25
-30 1007.8125
-20 1070.3125
-10 1093.75
0 1140.625
10 1187.5
20 1250
30 1304.6875
40 1398.4375
50 1468.75
60 1343.75
70 960.9375
80 632.8125
90 578.125
100 539.0625
110 492.1875
120 570.3125
130 632.8125
140 742.1875
150 789.0625
160 851.5625
170 937.5
-180 1062.5
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1085.9375
-170 1281.25
-160 1515.625
-150 1492.1875
-140 1140.625
-130 1406.25
-120 984.375
-110 867.1875
-100 960.9375
-90 945.3125
-80 960.9375
-70 945.3125
-60 1093.75
-50 1062.5
-40 1054.6875
-30 1101.5625
-20 1195.3125
-10 1296.875
0 1375
10 1390.625
20 1562.5
30 1820.3125
40 2085.9375
50 1882.8125
60 1500
70 1257.8125
80 984.375
90 976.5625
100 890.625
110 914.0625
120 968.75
130 898.4375
140 867.1875
150 906.25
160 945.3125
170 1000
-180 1085.9375
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1210.9375
-170 1445.3125
-160 1687.5
-150 1671.875
-140 1132.8125
-130 1000
-120 890.625
-110 812.5
-100 976.5625
-90 890.625
-80 742.1875
-70 1000
-60 796.875
-50 953.125
-40 992.1875
-30 992.1875
-20 1054.6875
-10 1148.4375
0 1226.5625
10 1304.6875
20 1507.8125
30 1703.125
40 2132.8125
50 1796.875
60 1476.5625
70 1148.4375
80 1101.5625
90 843.75
100 828.125
110 875
120 929.6875
130 953.125
140 968.75
150 1031.25
160 1046.875
170 1093.75
-180 1210.9375
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1140.625
-170 1382.8125
-160 1773.4375
-150 1742.1875
-140 1617.1875
-130 1117.1875
-120 1085.9375
-110 929.6875
-100 1148.4375
-90 1054.6875
-80 1203.125
-70 1125
-60 1078.125
-50 1078.125
-40 1070.3125
-30 1125
-20 1179.6875
-10 1210.9375
0 1367.1875
10 1421.875
20 1578.125
30 1804.6875
40 2101.5625
50 1523.4375
60 1203.125
70 1015.625
80 843.75
90 765.625
100 703.125
110 859.375
120 859.375
130 914.0625
140 898.4375
150 937.5
160 976.5625
170 1046.875
-180 1140.625
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s21/asym150_regions_onsets1-4/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s21/asym150, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s21/asym150, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s21/asym150, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s21/asym150, push at 5.324 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s21/asym150_regions_onsets1-4/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s21/asym150, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s21/asym150, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s21/asym150, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s21/asym150, push at 5.324 s' noenhanced
unset output
