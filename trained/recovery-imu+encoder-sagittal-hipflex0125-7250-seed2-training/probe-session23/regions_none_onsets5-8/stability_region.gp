# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 1015.625
-170 1164.0625
-160 1250
-150 1523.4375
-140 1179.6875
-130 1054.6875
-120 1000
-110 945.3125
-100 1085.9375
-90 1078.125
-80 992.1875
-70 1007.8125
-60 1007.8125
-50 1000
-40 1007.8125
-30 1085.9375
-20 1148.4375
-10 1140.625
0 1273.4375
10 1648.4375
20 1695.3125
30 1914.0625
40 1742.1875
50 1148.4375
60 828.125
70 710.9375
80 750
90 695.3125
100 664.0625
110 648.4375
120 617.1875
130 617.1875
140 671.875
150 710.9375
160 742.1875
170 843.75
-180 1015.625
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 929.6875
-170 1203.125
-160 1296.875
-150 1429.6875
-140 1437.5
-130 1351.5625
-120 1398.4375
-110 1031.25
-100 929.6875
-90 1125
-80 1078.125
-70 1015.625
-60 1031.25
-50 1031.25
-40 1062.5
-30 1085.9375
-20 1187.5
-10 1195.3125
0 1265.625
10 1500
20 1742.1875
30 2000
40 1750
50 929.6875
60 843.75
70 742.1875
80 718.75
90 703.125
100 679.6875
110 656.25
120 687.5
130 687.5
140 679.6875
150 710.9375
160 765.625
170 828.125
-180 929.6875
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 929.6875
-170 968.75
-160 1054.6875
-150 1406.25
-140 1179.6875
-130 1023.4375
-120 945.3125
-110 898.4375
-100 929.6875
-90 937.5
-80 1132.8125
-70 1125
-60 1140.625
-50 1156.25
-40 1187.5
-30 1250
-20 1343.75
-10 1335.9375
0 1507.8125
10 1703.125
20 1968.75
30 2218.75
40 1976.5625
50 1742.1875
60 1468.75
70 1210.9375
80 1281.25
90 1187.5
100 1039.0625
110 742.1875
120 859.375
130 820.3125
140 796.875
150 781.25
160 773.4375
170 835.9375
-180 929.6875
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1171.875
-170 1109.375
-160 1296.875
-150 1296.875
-140 1195.3125
-130 1070.3125
-120 1125
-110 1085.9375
-100 984.375
-90 960.9375
-80 945.3125
-70 882.8125
-60 906.25
-50 898.4375
-40 945.3125
-30 960.9375
-20 1062.5
-10 1132.8125
0 1156.25
10 1273.4375
20 1476.5625
30 1632.8125
40 1945.3125
50 1882.8125
60 1984.375
70 1367.1875
80 1312.5
90 1210.9375
100 1109.375
110 1171.875
120 984.375
130 1000
140 984.375
150 1023.4375
160 1039.0625
170 1070.3125
-180 1171.875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_none_onsets5-8/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 6.550 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 7.822 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 9.096 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 10.360 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output 'trained/recovery-imu+encoder-sagittal-hipflex0125-7250-seed2-training/probe-session23/regions_none_onsets5-8/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'walking policy, no device, push at 6.550 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'walking policy, no device, push at 7.822 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'walking policy, no device, push at 9.096 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'walking policy, no device, push at 10.360 s' noenhanced
unset output
