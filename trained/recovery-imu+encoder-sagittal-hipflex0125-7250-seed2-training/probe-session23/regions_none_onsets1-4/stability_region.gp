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
$region_1 << EOD
# direction_deg max_survived_N
-180 1148.4375
-170 1226.5625
-160 1218.75
-150 1023.4375
-140 929.6875
-130 867.1875
-120 851.5625
-110 937.5
-100 851.5625
-90 828.125
-80 804.6875
-70 765.625
-60 773.4375
-50 757.8125
-40 757.8125
-30 757.8125
-20 820.3125
-10 851.5625
0 875
10 976.5625
20 1250
30 1468.75
40 1492.1875
50 1726.5625
60 1664.0625
70 1750
80 1328.125
90 1265.625
100 1171.875
110 1078.125
120 1101.5625
130 1062.5
140 1023.4375
150 1062.5
160 1031.25
170 1046.875
-180 1148.4375
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1148.4375
-170 1335.9375
-160 1382.8125
-150 1375
-140 1265.625
-130 929.6875
-120 835.9375
-110 1054.6875
-100 1000
-90 968.75
-80 898.4375
-70 875
-60 851.5625
-50 882.8125
-40 929.6875
-30 968.75
-20 1046.875
-10 1031.25
0 1101.5625
10 1281.25
20 1453.125
30 1703.125
40 1898.4375
50 1492.1875
60 1281.25
70 1148.4375
80 1125
90 1062.5
100 992.1875
110 929.6875
120 945.3125
130 921.875
140 914.0625
150 882.8125
160 929.6875
170 1062.5
-180 1148.4375
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1171.875
-170 1101.5625
-160 1234.375
-150 1273.4375
-140 1242.1875
-130 968.75
-120 898.4375
-110 1140.625
-100 1023.4375
-90 867.1875
-80 992.1875
-70 945.3125
-60 976.5625
-50 976.5625
-40 1031.25
-30 1062.5
-20 1140.625
-10 1234.375
0 1273.4375
10 1429.6875
20 1632.8125
30 1937.5
40 1960.9375
50 1867.1875
60 1484.375
70 1421.875
80 1343.75
90 1179.6875
100 1320.3125
110 1250
120 929.6875
130 1000
140 898.4375
150 1000
160 1031.25
170 1070.3125
-180 1171.875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_none_onsets1-4/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 1.488 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 2.760 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 4.028 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 5.296 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_none_onsets1-4/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 1.488 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 2.760 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 4.028 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 5.296 s' noenhanced
unset output
