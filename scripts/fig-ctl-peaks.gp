# Peak responses per law (table ctl-peaks of fig-ctl-peaks.sh): bars are
# erkit's, points the published values of Dyke et al. (1996), Table 2.
# caption: Peak floor displacements and absolute accelerations of the Dyke et al. (1996) model per law: bars ercontrol, points the paper's Table 2.
a = data.'/ctl-peaks.csv'
set multiplot layout 1,2 title "Dyke et al. (1996), Table 2: bars ercontrol, points published" font ',10'
set style fill solid 0.6 border -1
set boxwidth 0.18
set xrange [0.5:3.5]
set xtics ('floor 1' 1, 'floor 2' 2, 'floor 3' 3)
set key top left
set ylabel 'peak displacement x (cm)'
off(k) = (k - 2.5) * 0.2
plot for [l in 'none off on clipped-optimal'] a using (column('floor') + off(column('k'))):(when('law', l, column('x'))) with boxes title l, \
     a using (column('floor') + off(column('k'))):'x_pub' with points lt 6 pt 7 ps 0.9 title 'published'
set ylabel 'peak absolute acceleration a (cm/s^2)'
set key top left
plot for [l in 'none off on clipped-optimal'] a using (column('floor') + off(column('k'))):(when('law', l, column('a'))) with boxes title l, \
     a using (column('floor') + off(column('k'))):'a_pub' with points lt 6 pt 7 ps 0.9 title 'published'
unset multiplot
