# Figure 3.5: P against h (table of fig-3.5.sh; h in mm, one block per Q)
# caption: Dynamic range P against gap h for three flow rates (tau_y = 1 kPa, eta = 0.1 Pa s, b = 0.1 m); erflow on data/gap-sweep.csv.
f = data.'/fig-3.5.csv'
set title 'Figure 3.5: dynamic range against gap; τ_y = 1 kPa, η = 0.1 Pa s, b = 0.1 m'
set logscale y
set format y '10^{%T}'
set xlabel 'gap h (mm)'
set ylabel 'dynamic range P'
set key top left
plot for [q in '1e-6 1e-5 1e-4'] f using 'h':(strcol('Q') eq q ? column('P') : NaN) \
     with lines title sprintf('Q = 10^{%d} m^3/s', int(substr(q, 3, 4)))
