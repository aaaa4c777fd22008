#include <math.h>

#include "deriv.h"

double
deriv_slope(const double *t, const double *x, size_t n)
{
	double tm = 0, xm = 0, stt = 0, stx = 0, dt;
	size_t i;

	if (n < 2)
		return NAN;
	/* centred sums: no cancellation when t is large (long records) */
	for (i = 0; i < n; i++) {
		tm += t[i];
		xm += x[i];
	}
	tm /= (double)n;
	xm /= (double)n;
	for (i = 0; i < n; i++) {
		dt = t[i] - tm;
		stt += dt * dt;
		stx += dt * (x[i] - xm);
	}
	return stt > 0 ? stx / stt : NAN;
}
