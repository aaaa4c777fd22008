# The dissertation's question (table ctl-er of fig-ctl-er.sh): the large
# ER damper in a 10 t, 1 Hz SDOF under El Centro: peak drift and peak
# absolute acceleration against the constant field (the passive sweep),
# and each semi-active law as a horizontal line.
# caption: Large ER damper (erdamp's device) in a 10 t, 1 Hz SDOF under El Centro: peaks against a constant field (line), and under each semi-active law (dashed), ercontrol.
a = data.'/ctl-er.csv'
set multiplot layout 1,2 title "ER damper in a 10 t, 1 Hz, 2 % SDOF, El Centro NS (0.02 s record, 15 s)" font ',10'
set xlabel 'constant field E (kV/mm)'
set xrange [0:3.2]
set key top right font ',9'
set ylabel 'peak drift d1 (mm)'
plot a using (when('kind', 'sweep', column('cmd'))):(column('d1') * 1000) with linespoints lt 1 title 'constant field', \
     for [l in 'bang-bang lyapunov mhf skyhook clipped-optimal'] a using (0):(when('name', l, column('d1') * 1000)):(3.2):(0) with vectors nohead dt 2 title l
set ylabel 'peak absolute acceleration a1 (m/s^2)'
plot a using (when('kind', 'sweep', column('cmd'))):'a1' with linespoints lt 1 title 'constant field', \
     for [l in 'bang-bang lyapunov mhf skyhook clipped-optimal'] a using (0):(when('name', l, column('a1'))):(3.2):(0) with vectors nohead dt 2 title l
unset multiplot
