/*
 * One-dimensional root finding on a bracket.  Plain functions on numbers:
 * no I/O, no global state.
 */
#ifndef ERKIT_ROOTS_H
#define ERKIT_ROOTS_H

/* return codes of root_brent*() */
#define ROOT_OK		0	/* converged; *x is the root */
#define ROOT_NOBRACKET	(-1)	/* f(a), f(b) of the same sign (or NaN) */
#define ROOT_MAXITER	(-2)	/* maxiter evaluations without converging;
				   *x is the best estimate so far */
#define ROOT_NAN	(-3)	/* f returned NaN inside the bracket */

/*
 * Brent's method (zeroin: bisection, secant and inverse quadratic
 * interpolation, R. P. Brent 1973) for f(x, arg) = 0 on [a, b], where f(a)
 * and f(b) have opposite signs or one of them is zero.  Converges to
 * |x - root| <= 4 DBL_EPSILON |x| + xtol (xtol >= 0, in the units of x;
 * xtol = 0 asks for full double precision) in at most maxiter evaluations
 * of f beyond the two at the ends.  Returns ROOT_OK and the root in *x, or
 * a negative ROOT_* code.  a > b is allowed.
 */
int	root_brent(double (*f)(double, void *), void *arg, double a, double b,
	    double xtol, int maxiter, double *x);

/* root_brent() when f(a) = fa and f(b) = fb are already known */
int	root_brent_fab(double (*f)(double, void *), void *arg, double a,
	    double fa, double b, double fb, double xtol, int maxiter,
	    double *x);

/*
 * The widening of a bracket before root_brent_fab(): from the point *b,
 * where f = *fb is of one strict sign, steps x -> mul x + add (add -> grow
 * add after each step) for as long as f keeps that sign, at most maxn
 * steps; *a and *fa get the point before the last.  So [*a, *b] brackets
 * a root, unless f kept its sign (ROOT_NOBRACKET) or the start had none (f
 * zero or NaN: nothing is done, ROOT_OK).  mul = 1 is an additive march,
 * add = 0 a geometric one.
 */
int	root_widen(double (*f)(double, void *), void *arg, double *a,
	    double *fa, double *b, double *fb, double mul, double add,
	    double grow, int maxn);

#endif
