# Figure 6.32: prediction of an irregular test at 0 kV/mm from the model
# of the sinusoidal test at 0 kV/mm (table pred-E0 of fig-6.32.sh)
# caption: Irregular test at 0 kV/mm predicted by the curve-fit of the sinusoidal test at 0 kV/mm (erpredict).
d = data.'/pred-E0.csv'
set title "Figure 6.32: force of the large damper in an irregular test at E = 0 (data/), predicted by\nthe Chebyshev curve-fit of the sinusoidal test at 0 kV/mm (degree 11, 50 points, erfit --method shepard)" font ',10'
set xlabel 'time t (s)'
set ylabel 'force f (N)'
set key top left
plot d using 't':'f' with lines lt 1 title 'test record', \
     d using 't':'f_hat' with lines lt 2 dt 2 title 'predicted by erpredict'
