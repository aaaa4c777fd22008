/*
 * The solver shared by the Herschel-Bulkley slit (hb.h) and the annulus
 * (annulus.h): a steady one-dimensional flow is fixed by two numbers, the
 * pressure gradient p = -dp/dx (Pa/m) and a stress constant th (Pa) that
 * places the stress profile, and two conditions, no slip at the second
 * wall (F1 = 0) and the given flow rate (F2 = 0).  The problem supplies
 * both residuals, their scales and their Jacobian at any (p, th); F1 must
 * increase with th (the stress grows with th everywhere) and, along
 * F1 = 0, F2 must increase with p.  Plain functions on numbers: no I/O,
 * no global state.
 */
#ifndef ERKIT_FLOW2_H
#define ERKIT_FLOW2_H

struct flow2_eval {
	double F1, F2;		/* the residuals */
	double s1, s2;		/* their scales (> 0): sums of the magnitudes
				   of the terms they are made of */
	double r1, r2;		/* the errors, over eps, that the rounding of
				   the stress itself makes in them (>= 0) */
	double J[2][2];		/* dF1/dp, dF1/dth; dF2/dp, dF2/dth */
};

/* evaluate at (p, th); 0, or -1 when the point cannot be evaluated */
typedef int (*flow2_fn)(double p, double th, struct flow2_eval *, void *);

/*
 * The residuals are verified to 1e-12 of s + FLOW2_ROUND r: within 1e-12
 * of the terms they are made of, or within 64 roundings of the stress
 * (the rounding of a stress that exceeds the yield by 1e-12 of itself
 * can make an error far beyond the flow's own terms: r, not 1e-12 r).
 */
#define FLOW2_ROUND	(64 * 2.220446049250313e-16 / 1e-12)

/* return codes */
#define FLOW2_OK	0
#define FLOW2_FAIL	(-1)

/*
 * F1(p, th) = 0 for th at a fixed p: Newton inside a bracket found by
 * doubling steps of thscale from th0 (F1 is monotone in th).  *ev is the
 * evaluation at the root.  Where F1 is zero over a whole range of th (a
 * rigid plug across the gap), some th of that range.
 */
int	flow2_solve_th(flow2_fn, void *, double p, double th0, double thscale,
	    double *th, struct flow2_eval *ev);

/*
 * Both conditions: damped Newton on (p, th) from (p0, th0), then, if that
 * fails, the nested route (Brent on p, with F1 = 0 solved for th at each
 * p).  pscale and thscale are the magnitudes of a step (> 0).  *ev is the
 * evaluation whose residuals the caller judges: at the solution, or, when
 * its residual was already below 1e-12, at the point the last Newton step
 * (then not evaluated again) started from.
 */
int	flow2_solve(flow2_fn, void *, double p0, double th0, double pscale,
	    double thscale, double *p, double *th, struct flow2_eval *ev);

/*
 * The pscale for a start p0: |p0| itself where p0 != 0, else py, the
 * gradient that the flow's stress scale makes across the gap (2 (tau_y +
 * K gamma^n)/h, the old pscale beside |p0|).  The nested route's steps
 * double, so a root far from p0 costs a few more of them; a first step
 * of py can land, for a nearly plastic fluid (n < 0.1) dragged by a
 * sliding wall, 1e6 times beyond the root, where the velocity condition
 * is too steep to solve in double precision.
 */
double	flow2_pscale(double p0, double py);

/* the nested route alone (for cross-checks) */
int	flow2_solve_nested(flow2_fn, void *, double p0, double th0,
	    double pscale, double thscale, double *p, double *th,
	    struct flow2_eval *ev);

/* max(|F1|/(s1 + FLOW2_ROUND r1), |F2|/(s2 + FLOW2_ROUND r2)) */
double	flow2_resid(const struct flow2_eval *);

#endif
