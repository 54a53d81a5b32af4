# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1164.0625
-170 1406.25
-160 1734.375
-150 1937.5
-140 1750
-130 1226.5625
-120 1117.1875
-110 992.1875
-100 976.5625
-90 1156.25
-80 1148.4375
-70 1078.125
-60 1046.875
-50 1039.0625
-40 1046.875
-30 1070.3125
-20 1109.375
-10 1187.5
0 1218.75
10 1367.1875
20 1515.625
30 1742.1875
40 2187.5
50 1960.9375
60 1500
70 929.6875
80 859.375
90 828.125
100 679.6875
110 812.5
120 890.625
130 882.8125
140 992.1875
150 960.9375
160 1031.25
170 1093.75
-180 1164.0625
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1265.625
-170 1554.6875
-160 1789.0625
-150 1710.9375
-140 1148.4375
-130 1125
-120 960.9375
-110 859.375
-100 835.9375
-90 1023.4375
-80 984.375
-70 968.75
-60 867.1875
-50 1031.25
-40 1039.0625
-30 1093.75
-20 1140.625
-10 1250
0 1328.125
10 1468.75
20 1710.9375
30 2062.5
40 2320.3125
50 1695.3125
60 1406.25
70 1179.6875
80 992.1875
90 929.6875
100 906.25
110 898.4375
120 960.9375
130 976.5625
140 992.1875
150 1031.25
160 1054.6875
170 1140.625
-180 1265.625
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1187.5
-170 1382.8125
-160 1742.1875
-150 1812.5
-140 1585.9375
-130 1226.5625
-120 1023.4375
-110 984.375
-100 1390.625
-90 1242.1875
-80 1156.25
-70 1070.3125
-60 1039.0625
-50 1007.8125
-40 1023.4375
-30 1054.6875
-20 1078.125
-10 1117.1875
0 1257.8125
10 1304.6875
20 1476.5625
30 1664.0625
40 1984.375
50 1750
60 1250
70 1093.75
80 726.5625
90 695.3125
100 640.625
110 687.5
120 828.125
130 835.9375
140 1000
150 984.375
160 1007.8125
170 1070.3125
-180 1187.5
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1273.4375
-170 1500
-160 1773.4375
-150 1781.25
-140 1234.375
-130 1046.875
-120 921.875
-110 851.5625
-100 859.375
-90 1156.25
-80 929.6875
-70 1023.4375
-60 835.9375
-50 1000
-40 968.75
-30 1046.875
-20 1070.3125
-10 1156.25
0 1218.75
10 1312.5
20 1445.3125
30 1710.9375
40 2101.5625
50 1914.0625
60 1460.9375
70 1250
80 1195.3125
90 898.4375
100 796.875
110 968.75
120 992.1875
130 1062.5
140 1070.3125
150 1070.3125
160 1109.375
170 1164.0625
-180 1273.4375
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s21/asym150_regions_onsets5-8/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s21/asym150, push at 6.584 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s21/asym150, push at 7.854 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s21/asym150, push at 9.118 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s21/asym150, push at 10.398 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s21/asym150_regions_onsets5-8/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s21/asym150, push at 6.584 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s21/asym150, push at 7.854 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s21/asym150, push at 9.118 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s21/asym150, push at 10.398 s' noenhanced
unset output
