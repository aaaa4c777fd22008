# Figure 3.3: P(T), exact and approximate (table of fig-3.3.sh)
# caption: Exact dynamic range P(T) of a slit with fixed walls and the design approximation (3.21); erflow --dimensionless.
f = data.'/fig-3.3.csv'
set title 'Figure 3.3: dynamic range of a slit with fixed walls (V = 0)'
set logscale xy
set format xy '10^{%T}'
set xlabel 'dimensionless yield stress T = τ_y b h^2/(12 Q η)'
set ylabel 'dimensionless pressure gradient P = p′ b h^3/(12 Q η)'
set key top left
plot f using 'T':'P' with lines lt 1 title 'exact root of the cubic (3.20)', \
     f using 'T':'P_approx' every 4 with points lt 2 title 'approximation (3.21): 1 + 2.07T + T/(1 + 0.4T)'
