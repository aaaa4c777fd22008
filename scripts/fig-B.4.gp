# Figure B.4: the relative error of (B.34) (table of fig-B.3.sh)
# caption: Relative error of (B.34) against the exact P(T, V), largest towards V = 1/2.
f = data.'/fig-B.3.csv'
set title 'Figure B.4: error of the approximation (B.34) to the exact P(T, V)'
set xlabel 'dimensionless wall velocity V = Q_s/Q'
set ylabel 'relative error P_{approx}/P − 1'
set format y '%+.0f%%'
set xrange [0:0.5]
set key top left
Ts = '0.01 0.1 1 10 100 1000'
plot for [i=1:6] f using 'V':(when('T', word(Ts, i), 100 * column('approx_err'))) with lines lt i \
     title 'T = '.word(Ts, i), 0 with lines lt 6 lw 0.8 dt 2 notitle
