# Figure B.10: identified viscosity against record (table of fig-B.9.sh)
# caption: Plastic viscosity identified from the same windows as Figure B.9 (erident duct).
f = data.'/fig-B.9.csv'
set title "Figure B.10: plastic viscosity identified from duct-flow records, 20 records per estimate (erident duct)\nthe appendix B.3 experiment, data/duct-ramp*.csv: τ_y ramped from 1 kPa to 0, η = 0.5 Pa s" font ',10'
set xlabel 'record number'
set ylabel 'plastic viscosity η (Pa s)'
set yrange [0:1.2]
set key top left
is(n, m, y) = (strcol('noise') eq n && strcol('method') eq m) ? y : NaN
plot 0.5 with lines lt 6 lw 2 title 'simulated', \
     f using 'i_mid':(is('0%', 'exact', column('eta'))) with points lt 1 pt 7 title 'exact method, 0% noise', \
     f using 'i_mid':(is('1%', 'exact', column('eta'))) with points lt 1 pt 6 title 'exact method, 1% noise', \
     f using 'i_mid':(is('0%', 'gavin', column('eta'))) with points lt 2 pt 5 title 'Gavin (B.36), 0% noise', \
     f using 'i_mid':(is('1%', 'gavin', column('eta'))) with points lt 2 pt 4 title 'Gavin (B.36), 1% noise'
