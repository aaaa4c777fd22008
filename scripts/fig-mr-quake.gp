# Predicted against measured force of a real MR damper under an
# earthquake-like motion (tables pred-quake-0.2A and pred-quake-1.0A of
# fig-6.32.sh: 20 to 30 s of the record, every 4th sample)
# caption: Measured MR damper under an earthquake-like motion at 0.2 and 1.0 A, against the model fitted to the sinusoidal tests (../shared/data).
a = data.'/pred-quake-0.2A.csv'
b = data.'/pred-quake-1.0A.csv'
set multiplot layout 2,1 title "Measured MR damper (../shared/data/mr-quake) against the Chebyshev model of f(x, v, I) fitted to\nthe 30 sinusoidal tests of mr-sine (degree 7, 11, 4, least squares); currents 0.2 and 1.0 A are not in mr-sine" font ',10'
set ylabel 'force f (N)'
set key top left
set xrange [20:30]
set title 'coil current 0.2 A' font ',10'
plot a using 't':'f' with lines lt 1 title 'measured', a using 't':'f_hat' with lines lt 2 title 'predicted by erpredict'
set title 'coil current 1.0 A' font ',10'
set xlabel 'time t (s)'
plot b using 't':'f' with lines lt 1 title 'measured', b using 't':'f_hat' with lines lt 2 title 'predicted by erpredict'
unset multiplot
