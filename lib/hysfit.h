/*
 * Fitting the hysteretic models of hysteresis.h to force records:
 * Levenberg-Marquardt on the sum of squared force residuals, with bounds
 * (a projected step), the Jacobian exact for the discretised model (the
 * forward sensitivity equations integrated by the same RK4 sub-steps as
 * the state: internal differentiation), the records' tests (restarting
 * where time restarts) shared among threads.  No I/O.
 */
#ifndef ERKIT_HYSFIT_H
#define ERKIT_HYSFIT_H

#include <stddef.h>

#include "hysteresis.h"

/* records in time order; t not increasing starts a new test */
struct hys_data {
	size_t n;
	const double *t, *x, *v, *u, *f;
};

struct hys_fit {
	/* in */
	struct hys_model m;		/* kind, starting and fixed values,
					   hmax, eta; out: the fitted model */
	unsigned char free[HYS_NP][3];	/* coefficients fitted */
	unsigned char given[HYS_NP][3];	/* starting values given: kept at
					   the start (A given: no grid) */
	int fit_eta;			/* fit the lag rate too */
	int normalise;			/* gamma = A - beta: |z| <= 1 */
	double lo[HYS_NP][3], hi[HYS_NP][3];	/* bounds of the free ones */
	double eta_lo, eta_hi;
	int maxiter;			/* LM iterations, at most */
	int starts;			/* starts tried (1 to 3) */
	double tol;			/* converged: the sum of squares falls
					   by less than tol of itself over 5
					   iterations */
	int threads;			/* 1 to 16 */
	/* out */
	double se[HYS_NP][3], se_eta;	/* standard errors, NAN where not
					   determined (at a bound, or the
					   Jacobian does not see it) */
	double ssr, sff;		/* sums of (f_hat - f)^2 and f^2 */
	double e, rms;			/* (6.12) and the RMS residual */
	size_t n, ntests;
	long nsub;			/* sub-steps of one simulation */
	int iter, converged, nparam;
	double rcond;			/* of J^T J at the solution */
};

/*
 * Fit f->m to the records.  Returns 0, or -1 with a reason in err (no
 * records, the model blows up at the start, a singular problem).
 */
int	hys_fit_run(const struct hys_data *, struct hys_fit *, char *err,
	    size_t esz);

/*
 * A fit's defaults for the records d: the parameters that Spencer et al.
 * let depend on the control (alpha, c0, and c1 for Spencer) polynomials of
 * degree order (0 when the control has one value), the rest constants;
 * z normalised; c0, alpha(0), k0 (Spencer), A >= 0, n in [1, 4]; the lag
 * rate fitted when the control changes inside a test (else no lag).
 * hys_fit_run finds its own starting values (a grid of A, the force's
 * linear coefficients by least squares) but for those marked given.
 */
int	hys_fit_defaults(struct hys_fit *, int kind, int order,
	    const struct hys_data *, char *err, size_t esz);

/*
 * A coefficient by name: "alpha" is p0 of alpha, "alpha_1" its
 * coefficient of u, "alpha_2" of u^2; "eta" the lag rate (*j = -1).
 * Returns 0, or -1 for a name that is none of these.
 */
int	hys_coef_lookup(const char *name, int *j, int *k);

/*
 * The model's force along the records (fhat may be NULL), the sums of
 * squares (either may be NULL) and the sub-steps taken; returns the number
 * of records where the state blew up (their fhat NAN).
 */
size_t	hys_simulate(const struct hys_model *, const struct hys_data *,
	    double *fhat, double *ssr, double *sff, long *nsub);

#endif
