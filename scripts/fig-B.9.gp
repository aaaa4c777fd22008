# Figure B.9: identified yield stress against record (table of fig-B.9.sh)
# caption: Yield stress identified from duct-flow records, 20 at a time, exact and Gavin's methods, 0% and 1% noise (erident duct).
f = data.'/fig-B.9.csv'
set title "Figure B.9: yield stress identified from duct-flow records, 20 records per estimate (erident duct)\nthe appendix B.3 experiment, data/duct-ramp*.csv: τ_y ramped from 1 kPa to 0, η = 0.5 Pa s" font ',10'
set xlabel 'record number'
set ylabel 'yield stress τ_y (Pa)'
set yrange [0:1400]
set key top right
is(n, m, y) = (strcol('noise') eq n && strcol('method') eq m) ? y : NaN
plot f using 'i_mid':(is('0%', 'exact', column('tau_true'))) with lines lt 6 lw 2 title 'simulated', \
     f using 'i_mid':(is('0%', 'exact', column('tau_y'))) with points lt 1 pt 7 title 'exact method, 0% noise', \
     f using 'i_mid':(is('1%', 'exact', column('tau_y'))) with points lt 1 pt 6 title 'exact method, 1% noise', \
     f using 'i_mid':(is('0%', 'gavin', column('tau_y'))) with points lt 2 pt 5 title 'Gavin (B.36), 0% noise', \
     f using 'i_mid':(is('1%', 'gavin', column('tau_y'))) with points lt 2 pt 4 title 'Gavin (B.36), 1% noise'
