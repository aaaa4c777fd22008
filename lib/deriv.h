/*
 * Velocity from sampled displacement, shared by every program that must
 * derive v from t and x (many lab records have no velocity column).
 */
#ifndef ERKIT_DERIV_H
#define ERKIT_DERIV_H

#include <stddef.h>

/*
 * The slope dx/dt of the least-squares straight line through the n >= 2
 * points (t[i], x[i]), for any spacing of t.  With three equally spaced
 * points it is the central difference (x[2] - x[0]) / (t[2] - t[0]); with
 * a wider window it smooths (a first-derivative Savitzky-Golay filter of
 * degree 1).  The caller centres the window on the sample where it can
 * and truncates it at the ends of the record.  NAN when n < 2 or all t
 * are equal.
 */
double	deriv_slope(const double *t, const double *x, size_t n);

#endif
