# Figure 6.22: force-velocity loops of the large damper, the last cycle of
# each sinusoidal record (table of fig-6.22.sh)
# caption: Force-velocity loops of the large damper at six fields, sample test records against the Bingham model (erdamp).
f = data.'/fig-6.22.csv'
set title "Figure 6.22: force against velocity, large damper, last cycle (period 4.1 s, amplitude 80 mm)\ncoloured: sample test record (data/), black dashed: Bingham model (6.8) by erdamp" font ',10'
set xlabel 'velocity v (m/s)'
set ylabel 'force f (N)'
set key outside right top title 'field E'
Es = '0 0.6 1.3 1.9 2.5 3.2'
last(y) = column('t') >= 36.9 ? y : NaN
plot for [i=6:1:-1] f using 'v':(last(when('E', word(Es, i), column('f')))) with lines lt i \
         title word(Es, i).' kV/mm', \
     for [i=6:1:-1] f using 'v':(last(when('E', word(Es, i), column('f_model')))) \
         with lines lc rgb 'black' lw 1 dt 2 title (i == 1 ? 'model' : '')
