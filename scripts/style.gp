# Shared look of the erkit figures (loaded by scripts/plot.sh before each
# figure's own script): CSV tables, a light grid, a colour order that
# survives grey-scale printing, keys in a box.
set datafile separator ','
set datafile missing ''
set grid lc rgb '#b8b8b8' lw 0.6 dt 3
set key box opaque samplen 2.5 spacing 1.1
set border lw 1
set linetype 1 lc rgb '#0060ad' lw 1.5 pt 7 ps 0.6
set linetype 2 lc rgb '#dd181f' lw 1.5 pt 5 ps 0.6
set linetype 3 lc rgb '#00a000' lw 1.5 pt 9 ps 0.6
set linetype 4 lc rgb '#9400d3' lw 1.5 pt 11 ps 0.6
set linetype 5 lc rgb '#ff8c00' lw 1.5 pt 13 ps 0.6
set linetype 6 lc rgb '#404040' lw 1.5 pt 3 ps 0.6
set linetype 7 lc rgb '#00ced1' lw 1.5 pt 1 ps 0.6
set linetype 8 lc rgb '#8b4513' lw 1.5 pt 2 ps 0.6
set linetype 9 lc rgb '#e6007e' lw 1.5 pt 15 ps 0.6
set linetype cycle 9
# when(key, value, y): y on the rows whose column key reads value, else
# undefined, to draw one group of a table (gnuplot reads column names only
# from the first line of a file, so groups are selected by a key column,
# not by index)
when(key, value, y) = strcol(key) eq value ? y : NaN
