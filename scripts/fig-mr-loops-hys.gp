# Force-velocity and force-displacement loops of the measured MR damper,
# one cycle at full amplitude of two sinusoidal tests of mr-sine, against the static
# Chebyshev model and Spencer's model fitted to all 30 tests (table
# fig-mr-loops-hys of fig-mr-loops-hys.sh), in the manner of Figures 6.22
# and 6.26
# caption: Force-velocity and force-displacement loops of the measured MR damper (../shared/data/mr-sine, one cycle of 10 mm 1 Hz at 0.5 A (8 to 9 s) and of 2 mm 5 Hz at 1 A (1.6 to 1.8 s)) against the static least-squares model and Spencer's model (erident hysteresis), both fitted to all 30 sinusoidal tests: near v = 0 the measured force loops; the static model, a function of the present x, v and I, draws a loop only through x, Spencer's model through its state z.
f = data.'/fig-mr-loops-hys.csv'
tests = '10mm-1Hz-0.5A 2mm-5Hz-1A'
titles = "'10 mm, 1 Hz, 0.5 A' '2 mm, 5 Hz, 1.0 A'"
set multiplot layout 2,2 title "Measured MR damper (../shared/data/mr-sine), one cycle of two tests, against models fitted to all 30 tests:\nChebyshev f(x, v, I) (degree 7, 11, 4, least squares; erfit) and Spencer's modified Bouc-Wen model (erident hysteresis)" font ',10'
set key top left font ',9' samplen 1.5
do for [i=1:2] {
	c = word(tests, i)
	set title word(titles, i) font ',10'
	set ylabel 'force f (N)'
	set key top left
	set xlabel (i == 2 ? 'velocity v (m/s)' : '')
	plot f using (when('test', c, column('v'))):(when('test', c, column('f'))) with lines lt 6 lw 1.2 title 'measured', \
	     f using (when('test', c, column('v'))):(when('test', c, column('f_static'))) with lines lt 2 lw 1 title 'static least squares', \
	     f using (when('test', c, column('v'))):(when('test', c, column('f_spencer'))) with lines lt 1 lw 1.2 title 'Spencer'
	unset ylabel
	unset key
	set xlabel (i == 2 ? 'displacement x (mm)' : '')
	plot f using (when('test', c, 1e3 * column('x'))):(when('test', c, column('f'))) with lines lt 6 lw 1.2 notitle, \
	     f using (when('test', c, 1e3 * column('x'))):(when('test', c, column('f_static'))) with lines lt 2 lw 1 notitle, \
	     f using (when('test', c, 1e3 * column('x'))):(when('test', c, column('f_spencer'))) with lines lt 1 lw 1.2 notitle
}
unset multiplot
