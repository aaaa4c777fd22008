# Figure 6.25: c_eq against amplitude (table of fig-6.25.sh)
# caption: Equivalent damping c_eq against amplitude per field, from the test records and the Bingham model (erdamp --loops).
f = data.'/fig-6.25.csv'
set title "Figure 6.25: equivalent damping against amplitude, large damper, sinusoid of period 4.1 s\npoints: sample test record (data/), lines: Bingham model (6.8); both by erdamp --loops" font ',10'
set xlabel 'amplitude A (m)'
set ylabel 'equivalent damping c_{eq} = W_D T/(2π^2 A^2) (N s/m)'
set logscale y
set format y '10^{%T}'
set key outside right top title 'field E'
Es = '0 0.6 1.3 1.9 2.5 3.2'
is(src, y) = strcol('source') eq src ? y : NaN
plot for [i=6:1:-1] f using 'amp':(is('data', when('E', word(Es, i), column('c_eq')))) \
         with points lt i ps 1.4 title word(Es, i).' kV/mm', \
     for [i=6:1:-1] f using 'amp':(is('model', when('E', word(Es, i), column('c_eq')))) \
         with lines lt i notitle
