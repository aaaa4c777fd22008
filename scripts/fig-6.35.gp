# Figure 6.35: prediction at a field the model was not fitted at (table
# pred-E1.3 of fig-6.32.sh)
# caption: Irregular test at 1.3 kV/mm predicted by a curve-fit f(x, v, E) of the other five fields.
d = data.'/pred-E1.3.csv'
set title "Figure 6.35: force in the irregular test at E = 1.3 kV/mm (data/), predicted by a curve-fit f̂(x, v, E)\nof the sinusoidal tests at 0, 0.6, 1.9, 2.5 and 3.2 kV/mm (degree 11, 11, 4, erfit least squares)" font ',10'
set xlabel 'time t (s)'
set ylabel 'force f (N)'
set key top left
plot d using 't':'f' with lines lt 1 title 'test record', \
     d using 't':'f_hat' with lines lt 2 dt 2 title 'predicted by erpredict'
