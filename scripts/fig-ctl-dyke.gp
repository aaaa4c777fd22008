# Floor displacement histories of the Dyke et al. (1996) model (table
# ctl-dyke of fig-ctl-dyke.sh): top floor for each law, first 3 s.
# caption: Dyke et al. (1996) 3-story model under El Centro NS played 5 times faster: the top floor's displacement, uncontrolled, passive-off, passive-on and clipped-optimal (ercontrol).
a = data.'/ctl-dyke.csv'
set xlabel 'time t (s)'
set ylabel 'top floor displacement x3 (cm)'
set xrange [0:3]
set key top right
set title "ercontrol --preset dyke1996 --time-scale 0.2 (elcentro-1940-ns-0.01s)" font ',10'
plot a using 't':(when('law', 'none', column('x3') * 100)) with lines lt 6 title 'uncontrolled', \
     a using 't':(when('law', 'off', column('x3') * 100)) with lines lt 1 title 'passive-off (0 V)', \
     a using 't':(when('law', 'on', column('x3') * 100)) with lines lt 3 title 'passive-on (2.25 V)', \
     a using 't':(when('law', 'clipped-optimal', column('x3') * 100)) with lines lt 2 title 'clipped-optimal (LQR)'
