# Figure 6.28: the fitted Chebyshev surface at 3.2 kV/mm (table grid-E3.2
# of fig-6.28.sh)
# caption: Chebyshev curve-fit f(x, v) of the large damper at 3.2 kV/mm (erfit, drawn by erpredict --grid).
g = data.'/grid-E3.2.csv'
set title "Figure 6.28: Chebyshev curve-fit of the large damper's force at E = 3.2 kV/mm\ndegree 11 in x and v, 50 interpolation points each (erfit --method shepard), drawn by erpredict --grid;\nthe map below the surface is the same fit seen from above" font ',10'
set xlabel 'displacement x (m)' offset 0,-1
set ylabel 'velocity v (m/s)' offset 0,-1
set zlabel 'force f̂ (N)' rotate by 90
set xtics 0.04 offset 0,-0.5
set ytics 0.05 offset 0,-0.5
set view 60, 30
set ticslevel 0
set palette defined (0 '#0060ad', 1 '#f0f0f0', 2 '#dd181f')
set pm3d at bs depthorder border lc rgb '#404040' lw 0.4
set cbrange [-2500:2500]
set cblabel 'f̂ (N)'
set key off
set zrange [-2500:2500]
set colorbox user origin 0.91,0.25 size 0.025,0.5
splot g using 'x':'v':'f_hat' every 2:2 with pm3d
