/*
 * Brent's zero finder, after the netlib zeroin.f (Brent, Algorithms for
 * Minimization without Derivatives, 1973, ch. 4): it keeps a bracket [b, c]
 * with b the best point, tries inverse quadratic (or secant) interpolation
 * and falls back to bisection whenever the interpolated step is not
 * clearly shrinking the bracket, so it never does worse than bisection
 * and is superlinear on smooth functions.
 */
#include <float.h>
#include <math.h>

#include "roots.h"

static int	samesign(double, double);

/* strictly the same sign; a zero has neither */
static int
samesign(double u, double v)
{
	return (u > 0 && v > 0) || (u < 0 && v < 0);
}

int
root_widen(double (*f)(double, void *), void *arg, double *a, double *fa,
    double *b, double *fb, double mul, double add, double grow, int maxn)
{
	int n, pos = *fb > 0;

	if (!(*fb > 0 || *fb < 0))
		return ROOT_OK;
	for (n = 0; n < maxn && (pos ? *fb > 0 : *fb < 0); n++) {
		*a = *b;
		*fa = *fb;
		*b = mul * *b + add;
		*fb = f(*b, arg);
		add *= grow;
	}
	return (pos ? *fb > 0 : *fb < 0) ? ROOT_NOBRACKET : ROOT_OK;
}

int
root_brent(double (*f)(double, void *), void *arg, double a, double b,
    double xtol, int maxiter, double *x)
{
	return root_brent_fab(f, arg, a, f(a, arg), b, f(b, arg), xtol,
	    maxiter, x);
}

int
root_brent_fab(double (*f)(double, void *), void *arg, double a, double fa,
    double b, double fb, double xtol, int maxiter, double *x)
{
	double c, fc, d, e, tol, m, p, q, r, s;
	int n;

	if (isnan(fa) || isnan(fb) || samesign(fa, fb))
		return ROOT_NOBRACKET;
	if (fa == 0) {
		*x = a;
		return ROOT_OK;
	}
	c = a;
	fc = fa;
	d = e = b - a;
	for (n = 0;; n++) {
		/* b is the best estimate, the root lies between b and c */
		if (fabs(fc) < fabs(fb)) {
			a = b;
			b = c;
			c = a;
			fa = fb;
			fb = fc;
			fc = fa;
		}
		tol = 2 * DBL_EPSILON * fabs(b) + 0.5 * xtol;
		m = 0.5 * (c - b);
		if (fabs(m) <= tol || fb == 0) {
			*x = b;
			return ROOT_OK;
		}
		if (n >= maxiter) {
			*x = b;
			return ROOT_MAXITER;
		}
		if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
			s = fb / fa;
			if (a == c) {		/* secant */
				p = 2 * m * s;
				q = 1 - s;
			} else {		/* inverse quadratic */
				q = fa / fc;
				r = fb / fc;
				p = s * (2 * m * q * (q - r) - (b - a) * (r - 1));
				q = (q - 1) * (r - 1) * (s - 1);
			}
			if (p > 0)
				q = -q;
			else
				p = -p;
			/* accept only a step well inside the bracket that
			 * is shrinking faster than bisection would */
			if (2 * p < 3 * m * q - fabs(tol * q) &&
			    p < fabs(0.5 * e * q)) {
				e = d;
				d = p / q;
			} else
				d = e = m;
		} else
			d = e = m;
		a = b;
		fa = fb;
		b += fabs(d) > tol ? d : (m > 0 ? tol : -tol);
		fb = f(b, arg);
		if (isnan(fb)) {
			*x = b;
			return ROOT_NAN;
		}
		if (samesign(fb, fc)) {
			c = a;
			fc = fa;
			d = e = b - a;
		}
	}
}
