/*
 * Herschel-Bulkley fits of rheometer flow curves (PHYSICS.md section 7):
 * |stress| = tau_y + K |rate|^n on the records of one curve, beside the
 * Bingham line of ident.h.  Plain functions on numbers: no I/O, no global
 * state.  SI units: Pa, 1/s, K in Pa s^n.
 */
#ifndef ERKIT_IDENT_HB_H
#define ERKIT_IDENT_HB_H

#include <stddef.h>

/* the points of one curve (a fit is nonlinear in n: they are kept) */
struct hb_acc {
	double rate_min, rate_max;	/* |rate| range used, 1/s */
	double *g, *s;			/* |rate| and sgn(rate) stress */
	size_t n, cap;
};

struct hb_fit {
	double tau_y, K, n;		/* Pa, Pa s^n, 1 */
	double se_tau_y, se_K, se_n;	/* standard errors */
	double r2;
	long count;			/* records used */
	int n_at_bound;			/* the best n is an end of the
					   search range [0.02, 5]: not
					   identified by these records */
};

/* records with rate_min <= |rate| <= rate_max and rate != 0 are used */
void	hb_acc_init(struct hb_acc *, double rate_min, double rate_max);
void	hb_acc_add(struct hb_acc *, double rate, double stress);
void	hb_acc_free(struct hb_acc *);

/*
 * Least squares in the stress (not its logarithm): for each n the line in
 * (1, |rate|^n) is linear, so the residual is profiled over ln n (a grid,
 * then Brent's parabolic search), and Gauss-Newton on (tau_y, K, n) with
 * the exact Jacobian polishes the minimum; standard errors s^2 (J^T J)^-1,
 * s^2 = SSR/(m - 3).  tau_y is not constrained: a negative value says the
 * curve bends the other way over the range.  IDENT_OK (ident.h),
 * IDENT_ETOOFEW with fewer than 4 records or fewer than 3 distinct rates,
 * IDENT_ESINGULAR, IDENT_ENOCONV.
 */
int	hb_fit(const struct hb_acc *, struct hb_fit *);

#endif
