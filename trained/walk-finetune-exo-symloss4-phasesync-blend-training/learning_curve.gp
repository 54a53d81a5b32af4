set terminal pngcairo size 1000,600
set output 'trained/walk-finetune-exo-symloss4-phasesync-blend-training/learning_curve.png'
set datafile separator ','
set datafile missing 'nan'
set key autotitle columnhead
set title "exoguard train walk" noenhanced
set xlabel 'samples (env steps)'
set ylabel 'mean return'
set y2label 'mean episode length (steps)'
set y2tics
set ytics nomirror
set grid
set key bottom right
plot 'trained/walk-finetune-exo-symloss4-phasesync-blend-training/log.csv' using 2:3 with lines lw 2 title 'mean return', '' using 2:4 axes x1y2 with lines dt 2 title 'episode length'
set terminal svg size 1000,600 dynamic
set output 'trained/walk-finetune-exo-symloss4-phasesync-blend-training/learning_curve.svg'
replot
unset output
