# Figure 3.4: the relative error of (3.21) (table of fig-3.3.sh)
# caption: Relative error of the design approximation (3.21) against the exact P(T).
f = data.'/fig-3.3.csv'
set title 'Figure 3.4: error of the approximation (3.21) to the exact P(T), V = 0'
set logscale x
set format x '10^{%T}'
set format y '%+.1f%%'
set xlabel 'dimensionless yield stress T'
set ylabel 'relative error P_{approx}/P − 1'
set key bottom left
set yrange [-3:3]
plot f using 'T':(100 * column('approx_err')) with lines lt 2 title 'error of (3.21)', \
     0 with lines lt 6 lw 0.8 dt 2 notitle
