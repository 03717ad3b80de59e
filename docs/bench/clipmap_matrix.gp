set terminal pngcairo size 1100,480 noenhanced
set output 'docs/bench/clipmap_matrix.png'
set datafile separator ','
set multiplot layout 1,2
set title 'range RMS against the reference renderer (320 x 240)'
set logscale xy
set xlabel 'frame time (ms, median)'
set ylabel 'range RMS (m)'
set key bottom left
set yrange [1e-4:1000]
plot for [p in 'demo large'] for [a in 'low cruise high nadir'] 'docs/bench/clipmap_error.csv' using (strcol(1) eq p && strcol(2) eq a && strcol(3) eq 'clipmap' ? $8 : NaN):($10 > 1e-4 ? $10 : 1e-4) with points title p.' '.a, \
  'docs/bench/clipmap_error.csv' using (strcol(3) eq 'reference' ? $8 : NaN):(1e-4) with points pt 5 ps 1.5 lc 'black' title 'reference frame times'
set title 'flights, n = 255: p99 frame time over the static camera'
set xlabel 'speed (m/s)'
set ylabel 'p99 frame / static p99'
set key top left
set yrange [0.5:50]
set xrange [5:500]
plot for [m in 'toroidal streaming full'] 'docs/bench/clipmap_flight.csv' using (strcol(6) eq m && $4 == 255 ? $3 : NaN):15 with points title m
unset multiplot
