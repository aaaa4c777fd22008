# Figure 3.8: P against t_hat (table of fig-3.8.sh, one data set per Q)
# caption: Dynamic range P against the response time scale t_hat = rho h^2/eta for h = 0.5-5 mm; ertransient and erflow.
f = data.'/fig-3.8.csv'
set title 'Figure 3.8: dynamic range against response time, h = 0.5–5 mm; τ_y = 1 kPa, η = 0.1 Pa s, ρ = 100 kg/m^3, b = 0.1 m' font ',10'
set logscale xy
set format x '10^{%T}'
set format y '10^{%T}'
set xlabel 'characteristic time t̂ = ρ h^2/η (s)'
set ylabel 'dynamic range P'
set key top left
plot for [i=1:3] f using 't_hat':(when('Q', word('1e-6 1e-5 1e-4', i), column('P'))) \
     with linespoints lt i title sprintf('Q = 10^{%d} m^3/s', i - 7)
