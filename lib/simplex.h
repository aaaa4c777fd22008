/*
 * Nelder-Mead simplex minimisation (Nelder and Mead 1965, with the
 * dimension-dependent coefficients of Gao and Han 2012), bounded to a box
 * by projection, and restarted from the best point until a restart no
 * longer improves it.  For small problems (up to SIMPLEX_MAXN unknowns)
 * whose objective is cheap, not smooth, or has no derivatives at hand:
 * the dissertation's duct-flow identification (Appendix B.3).  Plain
 * functions on numbers: no I/O, no allocation, no global state.
 */
#ifndef ERKIT_SIMPLEX_H
#define ERKIT_SIMPLEX_H

#include <stddef.h>

#define SIMPLEX_MAXN	16

/* return codes */
enum simplex_status {
	SIMPLEX_OK = 0,		/* converged (both tolerances met) */
	SIMPLEX_MAXEVAL,	/* the evaluation budget ran out; *x is the
				   best point seen */
	SIMPLEX_EDOMAIN		/* n out of range, a bad option, or no finite
				   value of f at the start */
};

/* the objective: f(x, ctx) for x[0..n); NaN counts as +infinity */
typedef double (*simplex_fn)(const double *x, void *ctx);

struct simplex_opt {
	const double *lo;	/* lower bounds, NULL: none (-INFINITY ok) */
	const double *hi;	/* upper bounds, NULL: none (INFINITY ok) */
	const double *step;	/* initial edge per coordinate, NULL: 5% of
				   |x_j|, or 2.5e-4 where x_j = 0 (as
				   MATLAB's fminsearch) */
	double xtol;		/* converged when every vertex is within
				   xtol (|x_j| + step_j) of the best ... */
	double ftol;		/* ... and, if ftol or fatol > 0, every
				   value within ftol |f_best| + fatol of the
				   best (restarts stop when they gain less
				   than that) */
	double fatol;
	long maxeval;		/* evaluation budget, all restarts included */
	int restarts;		/* at most this many fresh simplices around
				   the best point after the first converges */
};

struct simplex_res {
	double f;		/* f at the returned x */
	long neval;		/* evaluations used */
	int restarts;		/* restarts made */
	int status;		/* as returned */
};

/* xtol 1e-10, ftol 0, fatol 0, maxeval 200 n^2 + 2000, 2 restarts */
void	simplex_defaults(struct simplex_opt *);

/*
 * Minimise f over the box from the start x[0..n) (projected into the box
 * first); x becomes the best point found.  opt may be NULL (defaults).
 * res may be NULL.  Returns a SIMPLEX_* code.
 */
int	simplex_min(simplex_fn f, void *ctx, size_t n, double *x,
	    const struct simplex_opt *opt, struct simplex_res *res);

#endif
