# Stability region
# Written by exoguard validate; run `gnuplot stability_region.gp` to redraw.
$region_0 << EOD
# direction_deg max_survived_N
-180 234.375
-170 250
-160 203.125
-150 242.1875
-140 242.1875
-130 351.5625
-120 1054.6875
-110 242.1875
-100 914.0625
-90 773.4375
-80 804.6875
-70 679.6875
-60 648.4375
-50 632.8125
-40 726.5625
-30 734.375
-20 710.9375
-10 492.1875
0 703.125
10 718.75
20 843.75
30 734.375
40 609.375
50 460.9375
60 476.5625
70 414.0625
80 210.9375
90 484.375
100 492.1875
110 164.0625
120 132.8125
130 343.75
140 187.5
150 148.4375
160 156.25
170 250
-180 234.375
EOD
$region_1 << EOD
# direction_deg max_survived_N
-180 882.8125
-170 453.125
-160 992.1875
-150 1148.4375
-140 710.9375
-130 492.1875
-120 492.1875
-110 570.3125
-100 742.1875
-90 765.625
-80 617.1875
-70 750
-60 703.125
-50 773.4375
-40 765.625
-30 789.0625
-20 742.1875
-10 906.25
0 1078.125
10 968.75
20 992.1875
30 1250
40 1125
50 742.1875
60 687.5
70 789.0625
80 875
90 242.1875
100 664.0625
110 570.3125
120 625
130 531.25
140 398.4375
150 296.875
160 390.625
170 500
-180 882.8125
EOD
$region_2 << EOD
# direction_deg max_survived_N
-180 718.75
-170 476.5625
-160 1421.875
-150 976.5625
-140 1187.5
-130 835.9375
-120 953.125
-110 617.1875
-100 617.1875
-90 820.3125
-80 734.375
-70 765.625
-60 718.75
-50 687.5
-40 601.5625
-30 1031.25
-20 906.25
-10 843.75
0 812.5
10 718.75
20 1000
30 1203.125
40 1140.625
50 1265.625
60 992.1875
70 898.4375
80 781.25
90 789.0625
100 742.1875
110 781.25
120 718.75
130 601.5625
140 765.625
150 476.5625
160 812.5
170 734.375
-180 718.75
EOD
$region_3 << EOD
# direction_deg max_survived_N
-180 867.1875
-170 1250
-160 750
-150 726.5625
-140 1359.375
-130 1210.9375
-120 945.3125
-110 1085.9375
-100 976.5625
-90 906.25
-80 906.25
-70 843.75
-60 796.875
-50 882.8125
-40 757.8125
-30 867.1875
-20 757.8125
-10 757.8125
0 796.875
10 1000
20 1140.625
30 1359.375
40 1031.25
50 843.75
60 796.875
70 710.9375
80 726.5625
90 687.5
100 539.0625
110 554.6875
120 570.3125
130 750
140 429.6875
150 765.625
160 781.25
170 710.9375
-180 867.1875
EOD
set terminal pngcairo size 960,600 font 'Sans,11'
set output '/work/s20/reg_base300/stability_region.png'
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
set rrange [0:1500]
set rtics 0,500,1500 format '%g'
set rlabel 'N'
set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, '-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)
plot $region_0 using 1:2 with linespoints ls 1 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 5.324 s' noenhanced
unset output
set terminal svg size 960,600 dynamic font 'Sans,11'
set output '/work/s20/reg_base300/stability_region.svg'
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
set rrange [0:1500]
set rtics 0,500,1500 format '%g'
set rlabel 'N'
set ttics ('0 fwd' 0, '30' 30, '60' 60, '+90 left' 90, '120' 120, '150' 150, '180 back' 180, '-150' 210, '-120' 240, '-90 right' 270, '-60' 300, '-30' 330)
plot $region_0 using 1:2 with linespoints ls 1 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 1.526 s' noenhanced, $region_1 using 1:2 with linespoints ls 2 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 2.806 s' noenhanced, $region_2 using 1:2 with linespoints ls 3 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 4.066 s' noenhanced, $region_3 using 1:2 with linespoints ls 4 title 'with device trained/recovery-imu+encoder-sagittal-hip025-5700-training, push at 5.324 s' noenhanced
unset output
