# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 367.1875
-170 500
-160 500
-150 429.6875
-140 492.1875
-130 1304.6875
-120 1304.6875
-110 1242.1875
-100 1164.0625
-90 1312.5
-80 992.1875
-70 1046.875
-60 992.1875
-50 968.75
-40 1000
-30 992.1875
-20 1062.5
-10 1046.875
0 1109.375
10 1085.9375
20 1164.0625
30 1242.1875
40 1515.625
50 1656.25
60 992.1875
70 851.5625
80 765.625
90 718.75
100 578.125
110 507.8125
120 484.375
130 500
140 398.4375
150 445.3125
160 351.5625
170 414.0625
-180 367.1875
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 781.25
-170 492.1875
-160 664.0625
-150 1359.375
-140 1234.375
-130 1265.625
-120 921.875
-110 804.6875
-100 976.5625
-90 929.6875
-80 875
-70 789.0625
-60 820.3125
-50 867.1875
-40 1039.0625
-30 1046.875
-20 1132.8125
-10 1265.625
0 1328.125
10 1382.8125
20 1460.9375
30 1687.5
40 2187.5
50 1898.4375
60 1234.375
70 1101.5625
80 992.1875
90 937.5
100 796.875
110 812.5
120 875
130 750
140 765.625
150 609.375
160 617.1875
170 492.1875
-180 781.25
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 1140.625
-170 679.6875
-160 1625
-150 1453.125
-140 1226.5625
-130 1046.875
-120 914.0625
-110 804.6875
-100 781.25
-90 875
-80 851.5625
-70 796.875
-60 882.8125
-50 828.125
-40 835.9375
-30 945.3125
-20 1031.25
-10 1140.625
0 1148.4375
10 1296.875
20 1429.6875
30 1585.9375
40 2031.25
50 1882.8125
60 1210.9375
70 992.1875
80 921.875
90 820.3125
100 742.1875
110 796.875
120 789.0625
130 812.5
140 804.6875
150 890.625
160 867.1875
170 859.375
-180 1140.625
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 1031.25
-170 1234.375
-160 937.5
-150 1546.875
-140 1460.9375
-130 1531.25
-120 1109.375
-110 1000
-100 1109.375
-90 1023.4375
-80 960.9375
-70 1046.875
-60 1031.25
-50 929.6875
-40 1031.25
-30 1062.5
-20 1132.8125
-10 1148.4375
0 992.1875
10 1367.1875
20 1562.5
30 1781.25
40 2281.25
50 1429.6875
60 992.1875
70 835.9375
80 812.5
90 750
100 648.4375
110 750
120 710.9375
130 781.25
140 789.0625
150 859.375
160 906.25
170 953.125
-180 1031.25
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s20/reg_std5_600/stability_region.png'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s20/snap/std16_600, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s20/snap/std16_600, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s20/snap/std16_600, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s20/snap/std16_600, push at 5.324 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s20/reg_std5_600/stability_region.svg'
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
plot $region_0 using 1:2 with linespoints ls 1 title 'with device /work/s20/snap/std16_600, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device /work/s20/snap/std16_600, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device /work/s20/snap/std16_600, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device /work/s20/snap/std16_600, push at 5.324 s' noenhanced
unset output
