# The annulus and the Herschel-Bulkley fluid for a typical MR valve (tables
# of fig-annulus.sh: fig-annulus.csv over ri/ro, fig-annulus-n.csv over n)
# caption: What the two idealisations cost in an MR valve (gap 1 mm, 1 m/s, tau_y 20 kPa, 0.1 Pa s): the slit approximation's error in dp/dx over ri/ro, and the Bingham idealisation's error over the Herschel-Bulkley index n; erflow --geometry annulus, --fluid herschel-bulkley.
f = data.'/fig-annulus.csv'
g = data.'/fig-annulus-n.csv'
set multiplot layout 1, 2 title 'MR valve: gap 1 mm, mean speed 1 m/s, τ_y = 20 kPa, η = 0.1 Pa s'
set title 'slit approximation (h = r_o - r_i, b = π(r_i + r_o))'
set logscale y
set format y '10^{%T}'
set xlabel 'r_i / r_o'
set ylabel '|dp/dx_{slit} / dp/dx - 1|'
set key bottom left
plot f using 'ratio':(strcol('case') eq 'bingham' ? abs(column('slit_err')) : NaN) with lines lt 1 title 'Bingham, fixed walls', \
     f using 'ratio':(strcol('case') eq 'herschel-bulkley' ? abs(column('slit_err')) : NaN) with lines lt 2 title 'Herschel-Bulkley n = 0.6', \
     f using 'ratio':(strcol('case') eq 'piston-with' ? abs(column('slit_err')) : NaN) with lines lt 3 title 'piston 0.5 m/s with the flow', \
     f using 'ratio':(strcol('case') eq 'piston-against' ? abs(column('slit_err')) : NaN) with lines lt 4 title 'piston 0.5 m/s against it'
set title 'Bingham idealisation at the wall shear rate'
unset logscale y
set format y '%g'
set xlabel 'flow index n (K = 0.1 (6000 s^{-1})^{1-n} Pa s^n)'
set ylabel 'dp/dx_{Bingham} / dp/dx - 1 (%)'
set key top right
plot g using 'n':(strcol('case') eq 'fixed' ? 100 * column('bingham_err') : NaN) with lines lt 1 title 'r_i/r_o = 19/20, fixed walls', \
     g using 'n':(strcol('case') eq 'piston-against' ? 100 * column('bingham_err') : NaN) with lines lt 4 title 'piston 0.5 m/s against the flow'
unset multiplot
