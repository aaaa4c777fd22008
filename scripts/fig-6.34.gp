# Figure 6.34: the same prediction as 6.33 as a force-displacement loop
# caption: The prediction of Figure 6.33 as a force-displacement loop.
d = data.'/pred-E3.2.csv'
set title "Figure 6.34: force against displacement in the irregular test at E = 3.2 kV/mm (data/),\nrecorded and predicted by the curve-fit of the sinusoidal test at 3.2 kV/mm" font ',10'
set xlabel 'displacement x (m)'
set ylabel 'force f (N)'
set key top left
plot d using 'x':'f' with lines lt 1 title 'test record', \
     d using 'x':'f_hat' with lines lt 2 dt 2 title 'predicted by erpredict'
