# Figure 6.30: the error of the curve-fit at the test records (table
# fit-E3.2 of fig-6.32.sh)
# caption: Error of the curve-fit at the records of the 3.2 kV/mm test, in the x-v plane (erpredict residuals).
d = data.'/fit-E3.2.csv'
set title "Figure 6.30: error of the curve-fit (measured − fitted force) at the records of the 3.2 kV/mm sinusoidal test (data/)\nlargest near the origin of the x–v plane, where the force changes sign" font ',10'
set xlabel 'displacement x (m)'
set ylabel 'velocity v (m/s)'
set cblabel 'error f − f̂ (N)'
set palette defined (0 '#0060ad', 1 '#f0f0f0', 2 '#dd181f')
set cbrange [-800:800]
set key off
set size ratio 0.75
plot d using 'x':'v':'f_res' with points pt 7 ps 0.6 lc palette
