# Figure 6.26: force-displacement loops of the large damper at low and
# high field, (a) the Bingham model (6.8), (b) the test record (table of
# fig-6.22.sh: the whole record, amplitude growing to 80 mm)
# caption: Force-displacement loops at 0 and 3.2 kV/mm, (a) Bingham model, (b) sample test record.
f = data.'/fig-6.22.csv'
set multiplot layout 1,2 title "Figure 6.26: force against displacement, large damper, sinusoid of period 4.1 s with growing amplitude" font ',11'
set xlabel 'displacement x (m)'
set ylabel 'force f (N)'
set key top left
set yrange [-2500:2500]
set xrange [-0.09:0.09]
set xtics 0.04
set title '(a) Bingham model (6.8), erdamp'
plot f using 'x':(when('E', '3.2', column('f_model'))) with lines lt 2 title 'E = 3.2 kV/mm', \
     f using 'x':(when('E', '0', column('f_model'))) with lines lt 1 title 'E = 0'
set title '(b) sample test record (data/)'
plot f using 'x':(when('E', '3.2', column('f'))) with lines lt 2 title 'E = 3.2 kV/mm', \
     f using 'x':(when('E', '0', column('f'))) with lines lt 1 title 'E = 0'
unset multiplot
