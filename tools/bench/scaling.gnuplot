# Time of one cut against triangle count, log-log, with the slope fitted to
# the wall clock (the cut shares its work with a helper thread, so the
# process's CPU time, drawn too, is more than the cut's latency).
#   build/tools/slicebench --sweep build/scaling.csv
#   gnuplot -e "csv='build/scaling.csv'; png='docs/scaling.png'" tools/bench/scaling.gnuplot
# gnuplot is optional (Debian: gnuplot-nox); nothing else needs it.
if (!exists("csv")) csv = 'build/scaling.csv'
if (!exists("png")) png = 'docs/scaling.png'
set datafile separator ','
set terminal pngcairo size 900,600 noenhanced
set output png
set logscale xy
set xrange [500:2e6]
set grid
set key top left
set xlabel 'triangles (UV sphere, sphere-hi freeform stroke)'
set ylabel 'milliseconds (median)'
f(x) = slope * x + intercept
slope = 1.0
intercept = -3.0
set fit quiet logfile '/dev/null'
fit [*:*] f(x) csv every ::1 using (log10($1)):(log10($6)) via slope, intercept
set title sprintf('freecut cut time, caps included: wall clock ~ n^%.2f (log-log fit)', slope)
plot csv every ::1 using 1:11 with linespoints pt 7 title 'CPU time (both threads)', \
     csv every ::1 using 1:6 with linespoints pt 6 title 'total (wall clock)', \
     csv every ::1 using 1:3 with linespoints pt 5 title 'split (wall clock)', \
     csv every ::1 using 1:4 with linespoints pt 9 title 'caps (wall clock)', \
     10**intercept * x**slope with lines dt 2 title sprintf('fit: slope %.2f', slope)
print sprintf('slope %.3f', slope)
