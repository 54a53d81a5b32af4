# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 890.625
-170 992.1875
-160 1468.75
-150 1500
-140 804.6875
-130 679.6875
-120 687.5
-110 617.1875
-100 609.375
-90 671.875
-80 726.5625
-70 664.0625
-60 742.1875
-50 1148.4375
-40 992.1875
-30 1218.75
-20 1250
-10 1265.625
0 1242.1875
10 1437.5
20 1500
30 882.8125
40 484.375
50 515.625
60 500
70 492.1875
80 406.25
90 500
100 500
110 539.0625
120 515.625
130 492.1875
140 523.4375
150 585.9375
160 617.1875
170 734.375
-180 890.625
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 1203.125
-170 1250
-160 1226.5625
-150 1125
-140 1062.5
-130 992.1875
-120 1023.4375
-110 1023.4375
-100 929.6875
-90 843.75
-80 835.9375
-70 812.5
-60 773.4375
-50 765.625
-40 710.9375
-30 781.25
-20 796.875
-10 1000
0 1039.0625
10 1164.0625
20 1406.25
30 1695.3125
40 1695.3125
50 2062.5
60 1695.3125
70 1515.625
80 1390.625
90 1289.0625
100 1203.125
110 1125
120 1039.0625
130 1125
140 1101.5625
150 1125
160 1085.9375
170 1125
-180 1203.125
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1234.375
-170 1406.25
-160 1375
-150 1406.25
-140 1375
-130 976.5625
-120 1312.5
-110 1140.625
-100 1054.6875
-90 1000
-80 726.5625
-70 914.0625
-60 906.25
-50 898.4375
-40 937.5
-30 1007.8125
-20 1070.3125
-10 1156.25
0 1242.1875
10 1304.6875
20 1578.125
30 1812.5
40 2023.4375
50 1718.75
60 1445.3125
70 1257.8125
80 1117.1875
90 1085.9375
100 992.1875
110 992.1875
120 976.5625
130 937.5
140 929.6875
150 882.8125
160 1000
170 1054.6875
-180 1234.375
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1187.5
-170 1273.4375
-160 1382.8125
-150 1398.4375
-140 1328.125
-130 1273.4375
-120 937.5
-110 984.375
-100 1140.625
-90 1132.8125
-80 1070.3125
-70 992.1875
-60 1023.4375
-50 1046.875
-40 1054.6875
-30 1117.1875
-20 1210.9375
-10 1304.6875
0 1242.1875
10 1468.75
20 1687.5
30 2000
40 1984.375
50 1937.5
60 1484.375
70 1390.625
80 1296.875
90 1210.9375
100 1265.625
110 1039.0625
120 1023.4375
130 937.5
140 1000
150 1031.25
160 992.1875
170 1054.6875
-180 1187.5
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_onsets1-4/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device trained/recovery-imu+encoder-sagittal, push at 1.488 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device trained/recovery-imu+encoder-sagittal, push at 2.760 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device trained/recovery-imu+encoder-sagittal, push at 4.028 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device trained/recovery-imu+encoder-sagittal, push at 5.296 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_onsets1-4/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device trained/recovery-imu+encoder-sagittal, push at 1.488 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device trained/recovery-imu+encoder-sagittal, push at 2.760 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device trained/recovery-imu+encoder-sagittal, push at 4.028 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device trained/recovery-imu+encoder-sagittal, push at 5.296 s' noenhanced
unset output
