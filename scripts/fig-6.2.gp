# Figure 6.2: flow curves and the yield stress power law (table of
# fig-6.2.sh)
# caption: Sample flow curves of the small device's fluid and the power law tau_y = alpha E^beta identified by erident rheometer.
f = data.'/fig-6.2.csv'
set multiplot layout 1,2 title "Figure 6.2: the small device's ER fluid (rheometer sample data, data/flowcurves.csv)" font ',11'
set title '(a) flow curves' font ',10'
set logscale xy
set format x '10^{%T}'
set format y '10^{%T}'
set xlabel 'shear rate dγ/dt (1/s)'
set ylabel 'shear stress τ (Pa)'
set key bottom right font ',9' title 'E, kV/mm' width 1
set object 1 rect from 0.0048, graph 0 to 0.48, graph 1 fc rgb '#eeeeee' fs solid noborder behind
Es = '0 0.5 1 1.5 2 2.5 3 3.5 4'
kind(k, y) = strcol('kind') eq k ? y : NaN
plot for [i=1:9] f using 'rate':(kind('curve', when('E', word(Es, i), column('stress')))) \
     with linespoints lt i ps 0.5 title word(Es, i)
unset object 1
unset logscale
set format x '%g'
set format y '%g'
set title '(b) yield stress: mean τ over 0.0048–0.48 /s (shaded in a)' font ',10'
set xlabel 'electric field E (kV/mm)'
set ylabel 'yield stress τ_y (Pa)'
set key top left title ''
set yrange [0:*]
alpha = 0; beta = 0
stats f using (kind('yield', column('alpha'))):(kind('yield', column('beta'))) nooutput
alpha = STATS_min_x; beta = STATS_min_y
plot f using 'E':(kind('yield', column('tau_y'))) with points lt 2 pt 7 ps 1.2 title 'erident rheometer --yield mean', \
     f using 'E':(kind('yield', column('tau_law'))) with lines lt 1 \
     title sprintf('τ_y = %.1f E^{%.3f} (--power-law)', alpha, beta)
unset multiplot
