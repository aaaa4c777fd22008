/*
 * The first-order lag of a control signal, du_f/dt = -eta (u_f - u): the
 * coil's and driver's lag behind the command of an MR damper (Spencer et
 * al. 1997), the field's build-up in an ER device.  Shared by the
 * hysteretic models, the lagged variables of the Chebyshev models and the
 * structure simulations, so that all of them lag the same way.
 */
#ifndef ERKIT_LAG_H
#define ERKIT_LAG_H

/*
 * u_f at the end of a step of length h >= 0 in which u goes linearly from
 * u0 to u1 (first-order hold; u0 = u1 for a zero-order hold), starting
 * from uf.  Exact: u_f(h) = u1 + (uf - u0) e^(-eta h)
 *	- (u1 - u0) (1 - e^(-eta h)) / (eta h),
 * with expm1 so that small eta h loses nothing.  eta = INFINITY: no lag
 * (u1).  eta must be > 0.
 */
double	lag_step(double uf, double u0, double u1, double eta, double h);
/*
 * lag_step and its derivatives: *d_uf = d/d(uf) (the decay e^(-eta h)) and
 * *d_eta = d/d(eta) at fixed uf (for fits of the rate).  eta finite.
 */
double	lag_step_deriv(double uf, double u0, double u1, double eta, double h,
	    double *d_uf, double *d_eta);

/*
 * The lag along a stream of records (t, u) in time order: u_f starts at
 * the first record's u and starts again wherever t does not increase (tests
 * joined end to end stay apart).
 */
struct lag {
	double eta;		/* rate, 1/s */
	double t, u, uf;	/* the previous record */
	int started;
};

void	lag_init(struct lag *, double eta);
double	lag_next(struct lag *, double t, double u);

#endif
