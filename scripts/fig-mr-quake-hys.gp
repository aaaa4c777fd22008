# The measured MR damper under the earthquake-like motion against the
# static Chebyshev model and the hysteretic models (Spencer, Bouc-Wen)
# fitted to the sinusoidal tests (table fig-mr-quake-hys of
# fig-mr-quake-hys.sh: 12 to 16 s of the records at 0.2 and 1.0 A, every
# 2nd sample; the errors (6.12) of the -e table, over all records)
# caption: Measured MR damper under an earthquake-like motion at 0.2 and 1.0 A (../shared/data/mr-quake), against the static least-squares model and the hysteretic models (Spencer, Bouc-Wen; erident hysteresis) fitted to the 30 sinusoidal tests of mr-sine; e (6.12) at the panel's current and over all five quake records, from erpredict.
a = data.'/fig-mr-quake-hys.csv'
ef = data.'/fig-mr-quake-hys-e.csv'
models = 'static spencer bouc-wen'
# e of a model (word i of models) at a current (I = all: every record)
isrow(i, c) = strcol('model') eq word(models, i) && strcol('I') eq c
array E[9]
do for [i=1:3] {
	do for [j=1:3] {
		c = word('all 0.2 1.0', j)
		stats ef using (isrow(i, c) ? column('e') : NaN) nooutput
		E[3 * (i - 1) + j] = STATS_max
	}
}
# the key of model i in the panel of current j (2: 0.2 A, 3: 1.0 A)
name(i) = i == 1 ? 'static least squares' : i == 2 ? 'Spencer' : 'Bouc-Wen'
label(i, j) = sprintf('%s, e = %.3f (all records %.3f)', name(i), E[3 * (i - 1) + j], E[3 * (i - 1) + 1])
set multiplot layout 2,1 title "Measured MR damper (../shared/data/mr-quake) against models fitted to the 30 sinusoidal tests of mr-sine:\nChebyshev f(x, v, I) (degree 7, 11, 4, least squares; erfit) and the hysteretic models (erident hysteresis); 0.2 and 1.0 A are not in mr-sine" font ',10'
set ylabel 'force f (N)'
set key top center horizontal maxrows 2 width -6 samplen 1.5 font ',9'
set offsets 0, 0, graph 0.3, 0
set xrange [12:16]
do for [j=2:3] {
	c = word('all 0.2 1.0', j)
	set title 'coil current '.c.' A' font ',10'
	if (j == 3) { set xlabel 'time t (s)' }
	plot a using 't':(when('I', c, column('f'))) with lines lt 6 lw 1.2 title 'measured', \
	     a using 't':(when('I', c, column('f_static'))) with lines lt 2 lw 1 title label(1, j), \
	     a using 't':(when('I', c, column('f_spencer'))) with lines lt 1 lw 1.2 title label(2, j), \
	     a using 't':(when('I', c, column('f_bouc_wen'))) with lines lc rgb '#90c090' lw 0.8 title label(3, j)
}
unset multiplot
