# Figure 6.27: error of the Chebyshev fit against degree and interpolation
# points (table of fig-6.27.sh)
# caption: Error of the Chebyshev curve-fit against degree and interpolation points, by 5-fold cross-validation (erfit --cv).
f = data.'/fig-6.27.csv'
set title "Figure 6.27: error of the Chebyshev curve-fit (6.12) against degree and interpolation points\nlarge damper at 3.2 kV/mm (data/), erfit --method shepard; lines: 5-fold cross-validation, points: training" font ',10'
set xlabel 'interpolation points P = Q per variable'
set ylabel 'relative RMS error e'
set key outside right top title 'degree I = J'
Ds = '5 7 9 11 15'
plot for [i=1:5] f using 'nodes':(when('deg_x', word(Ds, i), column('e_cv'))) \
         with linespoints lt i title word(Ds, i), \
     for [i=1:5] f using 'nodes':(when('deg_x', word(Ds, i), column('e_train'))) \
         with points lt i pt 6 notitle
