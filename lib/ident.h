/*
 * Identification of material and device parameters (PHYSICS.md section 6):
 * the yield stress and plastic viscosity from duct-flow records (Appendix
 * B.3, two methods), Bingham fits of rheometer flow curves and the power
 * law tau_y = alpha E^beta, and Stanway's Coulomb + viscous device model.
 * Plain functions on numbers: no I/O, no global state.  SI units; E in
 * whatever unit the caller uses (kV/mm, or A for MR devices).
 */
#ifndef ERKIT_IDENT_H
#define ERKIT_IDENT_H

#include <stddef.h>

/* return codes of the fits below */
enum ident_err {
	IDENT_OK = 0,
	IDENT_ETOOFEW,		/* fewer records than unknowns (+1 where a
				   spread is needed) */
	IDENT_ESINGULAR,	/* the unknowns are not determined by these
				   records (collinear columns) */
	IDENT_ENOCONV		/* an iteration failed (never a silent
				   number) */
};

const char	*ident_strerror(int);

/*
 * Least squares by streamed normal equations, for fits with a few
 * unknowns (p <= IDENT_LSQ_MAXP) over records of any number: the sums
 * are additive, so partial sums of pieces of the data merge exactly
 * (up to rounding).  Solved by Cholesky (linalg.h) on the equilibrated
 * normal matrix, with its condition checked.
 */
#define IDENT_LSQ_MAXP	4

struct ident_lsq {
	size_t p;		/* unknowns */
	long n;			/* rows added */
	double G[IDENT_LSQ_MAXP * IDENT_LSQ_MAXP];	/* sum of x x^T */
	double g[IDENT_LSQ_MAXP];			/* sum of x y */
	double yy, ys;		/* sums of y^2 and y */
};

void	ident_lsq_init(struct ident_lsq *, size_t p);
void	ident_lsq_add(struct ident_lsq *, const double *x, double y);
void	ident_lsq_merge(struct ident_lsq *, const struct ident_lsq *);
/*
 * The coefficients c[0..p), the residual sum of squares *ssr and the
 * total sum of squares about the mean *sst (either pointer may be NULL).
 * IDENT_ETOOFEW when n < p, IDENT_ESINGULAR when the normal matrix is
 * singular or its reciprocal condition is below 1e-13.
 */
int	ident_lsq_solve(const struct ident_lsq *, double *c, double *ssr,
	    double *sst);

/* ---- duct flow: tau_y and eta from U, Q, p' (Appendix B.3) ---- */

struct duct_rec {
	double U;	/* wall speed, m/s */
	double Q;	/* flow rate, m^3/s */
	double dpdx;	/* measured p' = -dp/dx, Pa/m */
	double h, b;	/* gap and width, m */
};

enum duct_method {
	DUCT_EXACT,	/* pressure residual against the exact solution */
	DUCT_GAVIN,	/* the dissertation's residual (B.36) by simplex */
	DUCT_DRIFT	/* as DUCT_EXACT, tau_y linear across the window */
};

enum duct_status {
	DUCT_OK,		/* both estimates identified */
	DUCT_NO_FLOW,		/* no record with flow (Q = U = 0 leaves p'
				   undetermined) */
	DUCT_ONE_RATE,		/* one flow state, or flow states too alike
				   to tell eta from tau_y */
	DUCT_YIELD_HIDDEN,	/* eta identified, tau_y not: it is within
				   two standard errors of 0, or changes p'
				   by less than 1e-9 of itself */
	DUCT_NO_FIT,		/* too few usable records, or the
				   minimisation failed */
	DUCT_VISC_HIDDEN	/* tau_y identified, eta not: it is within
				   two standard errors of 0, or the fit ran
				   out of steps with eta creeping to 0 */
};

struct duct_fit {
	int status;		/* DUCT_* */
	double tau_y, eta;	/* Pa, Pa s; NAN where not identified */
	double se_tau_y, se_eta; /* standard errors, NAN where not
				   identified or with 2 records */
	double rms;		/* rms residual of p', Pa/m (for Gavin's
				   method the approximation's p'), NAN when
				   nothing was fitted */
	size_t nused;		/* records in the fit */
	long neval;		/* evaluations of the residual vector */
};

const char	*duct_status_name(int);

/*
 * Estimate tau_y >= 0 and eta > 0 from m records.  DUCT_EXACT: least
 * squares of p' against slit_dpdx(), started from the linear least
 * squares of p' = eta a_m + tau_y c_m with the Newtonian a_m and the
 * small-yield c_m = 3 sgn/h, refined by Gauss-Newton (p' is homogeneous
 * of degree one in (eta, tau_y), so each step is a linear least squares
 * with the exact Jacobian at the current ratio), Nelder-Mead as the
 * fallback.  DUCT_GAVIN: the residual (B.36) of the approximation (B.34)
 * in the dimensionless variables (a record with Q < 0 as its mirror
 * image; records with V outside [0, 1/2] left out), minimised by
 * simplex_min() from the same start.  Standard errors from the Jacobian
 * of the residual at the estimate, s^2 (J^T J)^-1.  Returns the status.
 */
int	duct_fit(const struct duct_rec *, size_t m, int method,
	    struct duct_fit *);

/* ---- rheometer: Bingham flow curves and the tau_y(E) power law ---- */

struct bingham_acc {
	double rate_min, rate_max;	/* |rate| range used, 1/s */
	struct ident_lsq l;		/* stress = tau_y sgn + eta rate */
	double smean;			/* sum of sgn(rate) stress */
	long nmean;
};

struct bingham_fit {
	double tau_y;	/* Pa */
	double eta;	/* Pa s; NAN for the mean */
	double r2;	/* of the fit; NAN for the mean */
	long n;		/* records used */
};

/* records with rate_min <= |rate| <= rate_max and rate != 0 are used */
void	bingham_init(struct bingham_acc *, double rate_min, double rate_max);
void	bingham_add(struct bingham_acc *, double rate, double stress);
/*
 * mean = 0: the least-squares Bingham line stress = tau_y sgn(rate) +
 * eta rate; mean = 1: the yield stress as the mean of sgn(rate) stress
 * over the range (the dissertation's definition), eta and r2 NAN.
 */
int	bingham_fit(const struct bingham_acc *, int mean,
	    struct bingham_fit *);

struct power_fit {
	double alpha, beta;		/* tau_y = alpha E^beta, Pa, 1 */
	double se_alpha, se_beta;	/* NAN with 2 points */
	double r2;
	size_t n;			/* points used (E > 0) */
};

/*
 * tau_y = alpha E^beta by nonlinear least squares in tau_y (not in its
 * logarithm) over the points with E > 0 (and finite values), started from the log-log line
 * through those with tau_y > 0, refined by Levenberg-Marquardt.
 * IDENT_ETOOFEW with fewer than 2 such points.
 */
int	power_law_fit(const double *E, const double *tau_y, size_t n,
	    struct power_fit *);

/*
 * Whether a power law that power_law_fit() returned IDENT_OK for says
 * anything, in this order:
 *   POWER_TOO_FEW   fewer than 3 fields above zero: 2 points fix alpha and
 *                   beta exactly and leave nothing to check them by (no
 *                   standard errors)
 *   POWER_NO_TREND  |beta| <= 2 se_beta: tau_y does not measurably change
 *                   with E, so the exponent (and with it alpha) is not
 *                   identified
 *   POWER_POOR_FIT  r2 < POWER_R2_MIN: the law explains less than half of
 *                   the spread of tau_y over the fields
 *   POWER_OK        otherwise
 */
#define POWER_R2_MIN	0.5

enum power_status {
	POWER_OK, POWER_TOO_FEW, POWER_NO_TREND, POWER_POOR_FIT
};

int	power_law_judge(const struct power_fit *);
const char	*power_status_name(int);

/* ---- device: f = fy sgn(v) + c v + f_offset (Stanway et al.) ---- */

struct device_fit {
	double fy;		/* Coulomb (yield) force, N */
	double c;		/* viscous damping, N s/m */
	double f_offset;	/* N */
	double r2;
	long n;
};

/* one record into the sums (rows sgn(v), v, 1); the caller leaves out
   the dead band */
void	device_add(struct ident_lsq *, double v, double f);
int	device_fit(const struct ident_lsq *, struct device_fit *);

#endif
