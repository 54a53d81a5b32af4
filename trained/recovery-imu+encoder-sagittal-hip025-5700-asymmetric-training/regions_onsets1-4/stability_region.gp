# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1015.625
-170 1085.9375
-160 1437.5
-150 679.6875
-140 1640.625
-130 1476.5625
-120 1398.4375
-110 1328.125
-100 1242.1875
-90 1328.125
-80 1195.3125
-70 1132.8125
-60 1070.3125
-50 1070.3125
-40 1046.875
-30 1039.0625
-20 1062.5
-10 1062.5
0 1039.0625
10 1125
20 1179.6875
30 1296.875
40 1515.625
50 1585.9375
60 1367.1875
70 1125
80 625
90 609.375
100 539.0625
110 531.25
120 562.5
130 617.1875
140 734.375
150 804.6875
160 835.9375
170 937.5
-180 1015.625
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1085.9375
-170 1304.6875
-160 1523.4375
-150 1500
-140 1242.1875
-130 1343.75
-120 1046.875
-110 1000
-100 867.1875
-90 867.1875
-80 914.0625
-70 789.0625
-60 1093.75
-50 1085.9375
-40 1117.1875
-30 1148.4375
-20 1203.125
-10 1304.6875
0 1289.0625
10 1382.8125
20 1562.5
30 1796.875
40 1851.5625
50 1742.1875
60 1453.125
70 1265.625
80 992.1875
90 976.5625
100 937.5
110 1000
120 992.1875
130 882.8125
140 882.8125
150 882.8125
160 921.875
170 945.3125
-180 1085.9375
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1234.375
-170 1476.5625
-160 1710.9375
-150 1687.5
-140 1242.1875
-130 1117.1875
-120 1250
-110 953.125
-100 1000
-90 867.1875
-80 742.1875
-70 1015.625
-60 921.875
-50 968.75
-40 1000
-30 1062.5
-20 1085.9375
-10 1187.5
0 1257.8125
10 1375
20 1531.25
30 1703.125
40 2117.1875
50 1789.0625
60 1367.1875
70 1250
80 1062.5
90 835.9375
100 742.1875
110 875
120 906.25
130 953.125
140 984.375
150 1007.8125
160 1023.4375
170 1078.125
-180 1234.375
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1117.1875
-170 1414.0625
-160 1648.4375
-150 1726.5625
-140 1492.1875
-130 1320.3125
-120 1164.0625
-110 1109.375
-100 1179.6875
-90 1125
-80 1101.5625
-70 1164.0625
-60 1109.375
-50 1125
-40 1117.1875
-30 1125
-20 1187.5
-10 1210.9375
0 1312.5
10 1414.0625
20 1609.375
30 1820.3125
40 2390.625
50 1453.125
60 1171.875
70 1015.625
80 843.75
90 765.625
100 703.125
110 789.0625
120 859.375
130 906.25
140 906.25
150 937.5
160 968.75
170 1039.0625
-180 1117.1875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s21/asym300_regions_onsets1-4/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s21/asym300, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s21/asym300, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s21/asym300, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s21/asym300, push at 5.324 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s21/asym300_regions_onsets1-4/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s21/asym300, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s21/asym300, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s21/asym300, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s21/asym300, push at 5.324 s' noenhanced
unset output
