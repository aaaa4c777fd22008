# Figure B.3: P(T, V), exact and (B.34) (table of fig-B.3.sh)
# caption: P(T, V) of a slit with one sliding wall, exact (quintic 3.16) and by (B.34), over the damper range 0 <= V <= 1/2.
f = data.'/fig-B.3.csv'
set title 'Figure B.3: P against wall velocity V and yield stress T; lines: exact root of the quintic (3.16)'
set logscale y
set format y '10^{%T}'
set xlabel 'dimensionless wall velocity V = b h U/(2Q) = Q_s/Q'
set ylabel 'dimensionless pressure gradient P'
set xrange [0:0.5]
set key outside right top
Ts = '0.01 0.1 1 10 100 1000'
plot for [i=1:6] f using 'V':(when('T', word(Ts, i), column('P'))) with lines lt i title 'T = '.word(Ts, i), \
     for [i=1:6] f using 'V':(when('T', word(Ts, i), column('P_approx'))) every 10 with points lt i \
         title (i == 1 ? 'points: (B.34)' : '')
