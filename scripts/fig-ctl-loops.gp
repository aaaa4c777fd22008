# The MR damper's force against its velocity in the structure (table
# ctl-dyke of fig-ctl-dyke.sh), passive-off, passive-on, clipped-optimal.
# caption: Force against velocity of the MR damper (Spencer model, Dyke et al. 1996) on the first story, in the structure under El Centro: passive-off, passive-on and clipped-optimal.
a = data.'/ctl-dyke.csv'
set xlabel 'drift velocity of story 1, v1 (cm/s)'
set ylabel 'damper force f1 (N)'
set key top left
set title "ercontrol --preset dyke1996 --time-scale 0.2" font ',10'
plot a using (when('law', 'clipped-optimal', column('v1') * 100)):'f1' with lines lt 2 title 'clipped-optimal', \
     a using (when('law', 'on', column('v1') * 100)):'f1' with lines lt 3 title 'passive-on (2.25 V)', \
     a using (when('law', 'off', column('v1') * 100)):'f1' with lines lt 1 title 'passive-off (0 V)'
