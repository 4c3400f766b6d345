set datafile separator ','
set terminal pngcairo size 1400,1000 noenhanced
set output 'frequency.png'
set logscale xy
set grid
set key bottom left
set multiplot layout 2,2 title 'Full car: benchmark and full-car optima (docs/MODEL.md 5.8)'
set title '|F_FR / z_rFR| (N/m)'
set xlabel 'f (Hz)'
plot 'frequency.csv' every ::1 using 1:2 with lines lw 2 title 'benchmark, cross-axle', \
     'frequency.csv' every ::1 using 1:6 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), cross-axle', \
     'frequency.csv' every ::1 using 1:10 with lines lw 2 title 'benchmark, per-axle', \
     'frequency.csv' every ::1 using 1:14 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), per-axle'
set title '|zdd_s / z_rFR| (1/s^2)'
set xlabel 'f (Hz)'
plot 'frequency.csv' every ::1 using 1:3 with lines lw 2 title 'benchmark, cross-axle', \
     'frequency.csv' every ::1 using 1:7 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), cross-axle', \
     'frequency.csv' every ::1 using 1:11 with lines lw 2 title 'benchmark, per-axle', \
     'frequency.csv' every ::1 using 1:15 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), per-axle'
set title '|theta / M_x| (rad/(N m))'
set xlabel 'f (Hz)'
plot 'frequency.csv' every ::1 using 1:4 with lines lw 2 title 'benchmark, cross-axle', \
     'frequency.csv' every ::1 using 1:8 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), cross-axle', \
     'frequency.csv' every ::1 using 1:12 with lines lw 2 title 'benchmark, per-axle', \
     'frequency.csv' every ::1 using 1:16 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), per-axle'
set title '|phi / M_y| (rad/(N m))'
set xlabel 'f (Hz)'
plot 'frequency.csv' every ::1 using 1:5 with lines lw 2 title 'benchmark, cross-axle', \
     'frequency.csv' every ::1 using 1:9 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), cross-axle', \
     'frequency.csv' every ::1 using 1:13 with lines lw 2 title 'benchmark, per-axle', \
     'frequency.csv' every ::1 using 1:17 with lines lw 2 title 'N15 R | (I + C) (full-car optimum), per-axle'
unset multiplot
