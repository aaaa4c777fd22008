# Figure 6.1: the wall-stress term V/(6A) of (6.7) (table of fig-B.3.sh)
# caption: The term V/(6A) of the sliding-wall stress (6.7): negligible for T > 10 or V < 0.1; erflow --dimensionless.
f = data.'/fig-B.3.csv'
set title 'Figure 6.1: the term V/(6A) of the sliding-wall stress T_w = P (1/2 − V/(6A))'
set logscale y
set format y '10^{%T}'
set xlabel 'dimensionless wall velocity V = Q_s/Q'
set ylabel 'V/(6A), A = P − 2T'
set xrange [0:0.5]
set yrange [1e-6:1]
set key bottom right
Ts = '0.01 0.1 1 10 100 1000'
plot for [i=1:6] f using 'V':(column('V') > 0 ? when('T', word(Ts, i), column('V_6A')) : NaN) \
     with lines lt i title 'T = '.word(Ts, i)
