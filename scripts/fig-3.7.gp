# Figure 3.7: transient velocity profiles (table of fig-3.7.sh)
# caption: Velocity profiles after the field is switched off, from the blunt start (n = 50) to the Newtonian parabola; ertransient --profile.
f = data.'/fig-3.7.csv'
set title 'Figure 3.7: flow transient from Bingham to Newtonian, start profile (3.28) with n = 50'
set xlabel 'dimensionless velocity u b h/Q = u/U_0'
set ylabel 'position across the gap y/h'
set xrange [0:1.6]
set yrange [0:1]
set key outside right top title 't/t̂ (t̂ = ρh^2/η)'
times = '0 0.001 0.003 0.01 0.03 0.1 0.3 1'
plot for [i=1:8] f using 'u_U0':(when('t_rel', word(times, i), column('y_h'))) with lines lt i title word(times, i)
