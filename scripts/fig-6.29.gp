# Figure 6.29: the test data the model was fitted to, over the fitted
# surface (tables fit-E3.2 and grid-E3.2)
# caption: The 3.2 kV/mm sinusoidal test record over its curve-fit surface.
g = data.'/grid-E3.2.csv'
d = data.'/fit-E3.2.csv'
set title "Figure 6.29: large damper at E = 3.2 kV/mm, the sinusoidal test record (data/) and its Chebyshev curve-fit" font ',10'
set xlabel 'displacement x (m)' offset 0,-1
set ylabel 'velocity v (m/s)' offset 0,-1
set zlabel 'force f (N)' rotate by 90
set xtics 0.04 offset 0,-0.5
set ytics 0.05 offset 0,-0.5
set view 60, 30
set ticslevel 0
set key top left
splot g using 'x':'v':'f_hat' every 2:2 with lines lc rgb '#a0a0a0' lw 0.6 title 'curve-fit f̂(x, v)', \
      d using 'x':'v':'f' with points pt 7 ps 0.3 lc rgb '#dd181f' title 'test record f'
