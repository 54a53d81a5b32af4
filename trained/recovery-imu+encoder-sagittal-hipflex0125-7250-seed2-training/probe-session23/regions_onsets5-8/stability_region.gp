# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1007.8125
-170 1156.25
-160 1265.625
-150 1539.0625
-140 1210.9375
-130 1070.3125
-120 1000
-110 929.6875
-100 960.9375
-90 1132.8125
-80 1085.9375
-70 1062.5
-60 1062.5
-50 1023.4375
-40 1054.6875
-30 1117.1875
-20 1226.5625
-10 1117.1875
0 1562.5
10 1734.375
20 1734.375
30 2015.625
40 1812.5
50 953.125
60 828.125
70 773.4375
80 750
90 718.75
100 664.0625
110 718.75
120 703.125
130 679.6875
140 710.9375
150 750
160 750
170 898.4375
-180 1007.8125
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1031.25
-170 1257.8125
-160 1296.875
-150 1562.5
-140 1531.25
-130 1500
-120 1109.375
-110 1148.4375
-100 1296.875
-90 1187.5
-80 1117.1875
-70 1101.5625
-60 1046.875
-50 1070.3125
-40 1078.125
-30 1164.0625
-20 1250
-10 1234.375
0 1367.1875
10 1617.1875
20 1835.9375
30 2023.4375
40 1804.6875
50 1101.5625
60 1000
70 781.25
80 710.9375
90 734.375
100 703.125
110 679.6875
120 687.5
130 679.6875
140 679.6875
150 750
160 828.125
170 867.1875
-180 1031.25
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 984.375
-170 1078.125
-160 1140.625
-150 1500
-140 1187.5
-130 1062.5
-120 976.5625
-110 734.375
-100 976.5625
-90 1203.125
-80 1226.5625
-70 1218.75
-60 1203.125
-50 1210.9375
-40 1234.375
-30 1296.875
-20 1242.1875
-10 1359.375
0 1625
10 1812.5
20 2023.4375
30 2226.5625
40 1984.375
50 1750
60 1437.5
70 1250
80 1015.625
90 937.5
100 914.0625
110 828.125
120 835.9375
130 828.125
140 773.4375
150 773.4375
160 820.3125
170 906.25
-180 984.375
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1164.0625
-170 1265.625
-160 1242.1875
-150 1242.1875
-140 1265.625
-130 1156.25
-120 1250
-110 1164.0625
-100 1101.5625
-90 1039.0625
-80 976.5625
-70 929.6875
-60 914.0625
-50 968.75
-40 953.125
-30 1000
-20 1078.125
-10 1117.1875
0 1179.6875
10 1484.375
20 1468.75
30 1687.5
40 1937.5
50 1679.6875
60 1609.375
70 1476.5625
80 1312.5
90 1234.375
100 1195.3125
110 1140.625
120 1000
130 1062.5
140 1062.5
150 1078.125
160 1054.6875
170 1125
-180 1164.0625
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_onsets5-8/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device trained/recovery-imu+encoder-sagittal, push at 6.550 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device trained/recovery-imu+encoder-sagittal, push at 7.822 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device trained/recovery-imu+encoder-sagittal, push at 9.096 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device trained/recovery-imu+encoder-sagittal, push at 10.360 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_onsets5-8/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device trained/recovery-imu+encoder-sagittal, push at 6.550 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device trained/recovery-imu+encoder-sagittal, push at 7.822 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device trained/recovery-imu+encoder-sagittal, push at 9.096 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device trained/recovery-imu+encoder-sagittal, push at 10.360 s' noenhanced
unset output
