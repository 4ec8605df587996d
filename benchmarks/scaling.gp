# Plot of benchmarks/scaling.sh's TSV: time (left) and peak memory (right) against faces, log-log.
#   gnuplot -e "tsv='OUT/scaling.tsv'; png='benchmarks/scaling.png'" benchmarks/scaling.gp
set terminal pngcairo size 1200,500 font "DejaVu Sans,11"
set output png
set datafile separator "\t"
set key top left
set logscale xy
set grid
set multiplot layout 1,2
set title "Time against faces (2-core AMD EPYC, 1 BLAS thread)"
set xlabel "faces"
set ylabel "seconds"
plot tsv using 2:3 skip 1 with linespoints title "bare CHOLMOD factorization", \
     tsv using 2:4 skip 1 with linespoints title "s/iteration, exact Gauss-Newton", \
     tsv using 2:5 skip 1 with linespoints title "s/iteration, default (factor reuse)", \
     tsv using 2:7 skip 1 with linespoints title "total, to the stopping test"
set title "Peak memory against faces"
set ylabel "peak RSS, MB"
plot tsv using 2:($6/1024) skip 1 with linespoints title "10 iterations", \
     tsv using 2:($10/1024) skip 1 with linespoints title "full run", \
     tsv using 2:($2*5/1024) skip 1 with lines dashtype 2 title "5 KB per face (target)"
unset multiplot
