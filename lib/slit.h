/*
 * Steady flow of a Bingham material through a slit (PHYSICS.md section 2):
 * gap h between a fixed wall y = 0 and a wall y = h sliding at U along +x,
 * width b, flow rate Q along +x, pressure gradient p' = -dp/dx.  Every
 * function is exact (to near machine precision) for any signs of Q, U and
 * p', any yield stress tau_y >= 0 and any profile type.  Plain functions on
 * numbers: no I/O, no global state.  SI units throughout.
 *
 * Conventions (decisions recorded here once):
 *  - The stress profile in the fluid is tau(y) = tau(0) - p' y.  The
 *    shear stresses reported for the walls are the forces per area the
 *    fluid exerts on each wall along +x: tau_w0 = tau(0) on the fixed wall
 *    and tau_wh = -tau(h) on the sliding wall.  Both are positive in
 *    pressure-driven flow (the fluid drags both walls downstream), and
 *    tau_wh is the T_w of (6.7) times 12 Q eta/(b h^2); it is the tau_w of
 *    the damper force (6.8).  Swapping the walls swaps the two values.
 *  - y1 <= y2 are the lower and upper plug edges measured from the fixed
 *    wall, clipped to [0, h] (y1 = 0: plug on the fixed wall; y2 = h: plug
 *    on the sliding wall).  For p' > 0 they are PHYSICS.md's
 *    (tau_w -+ tau_y)/p'; for p' < 0 the same points in the other order.
 *  - tau_y = 0 (Newtonian) always has type SLIT_NO_PLUG (the zero-width
 *    "plug" where tau = 0 is not reported).
 *  - No-slip at both walls: a rigid plug touching both walls would have to
 *    move at 0 and at U at once, so it exists only when U = 0, and then
 *    Q = 0 (type SLIT_NO_FLOW).  With U != 0 there is always a sheared
 *    layer; with Q = 0 and U != 0 the plug is always detached (the wall
 *    drags fluid one way, a pressure must push it back: V = infinity maps
 *    onto V = 1/2 of the equivalent flow).
 */
#ifndef ERKIT_SLIT_H
#define ERKIT_SLIT_H

/* profile types (Figure 3.2) */
enum slit_type {
	SLIT_NO_FLOW,			/* Q = U = 0, all at rest */
	SLIT_PLUG_DETACHED,		/* 0 < y1 < y2 < h (IV), the quintic */
	SLIT_PLUG_AT_MOVING_WALL,	/* 0 < y1 < y2 = h (V), (3.17) */
	SLIT_PLUG_AT_FIXED_WALL,	/* 0 = y1 < y2 < h, (3.18) */
	SLIT_NO_PLUG			/* no plug (VI), (3.19) */
};

/* return codes: 0 or a positive SLIT_E* */
enum slit_err {
	SLIT_OK = 0,
	SLIT_EDOMAIN,	/* an input is not finite, or h, b, eta <= 0, or
			   tau_y < 0 */
	SLIT_ELOW,	/* nothing fits: |p'| is too weak for the given flow
			   (below what any value of the unknown needs; e.g. a
			   pressure too low to drive any flow of that
			   material, or a yield stress that blocks the flow) */
	SLIT_EHIGH,	/* nothing fits: |p'| is too strong for the given
			   flow (more than any value of the unknown needs) */
	SLIT_ENOTUNIQUE, /* a whole range of values fits: the data do not
			   determine the unknown (its lower bound is
			   returned) */
	SLIT_ENOCONV	/* a root could not be found or failed its check
			   (a bug: never returned as a silent number) */
};

/* the slit and the material; Q and p' are passed separately */
struct slit {
	double U;	/* speed of the wall y = h along +x, m/s */
	double tau_y;	/* yield stress, Pa, >= 0 */
	double eta;	/* plastic viscosity, Pa s, > 0 */
	double h;	/* gap, m, > 0 */
	double b;	/* width, m, > 0 */
};

/* a solved flow: enough to evaluate the whole profile */
struct slit_state {
	enum slit_type type;
	double dpdx;	/* p' = -dp/dx, Pa/m; NAN when not determined (no
			   flow with tau_y > 0: any |p'| <= 2 tau_y/h) */
	double dpdx_excess; /* p' - 2 tau_y/h, Pa/m, computed without the
			   cancellation of the subtraction (large T); gives
			   A = dpdx_excess b h^3/(12 Q eta) */
	double tau_w0;	/* shear stress of the fluid on the fixed wall, +x,
			   Pa (NAN when not determined) */
	double tau_wh;	/* shear stress of the fluid on the sliding wall,
			   +x, Pa (NAN when not determined) */
	double y1, y2;	/* plug edges from the fixed wall, m, 0 <= y1 <=
			   y2 <= h; NAN for SLIT_NO_PLUG; 0 and h for
			   SLIT_NO_FLOW */
	double h_minus_y2; /* h - y2, m: the sheared layer at the sliding
			   wall (y1 is the one at the fixed wall), without
			   the cancellation of h - y2 when it is thin */
};

/* dimensionless variables (3.12)-(3.15) */
struct slit_dimless {
	double P;	/* p' b h^3/(12 Q eta) */
	double T;	/* tau_y b h^2/(12 Q eta) */
	double V;	/* b h U/(2 Q) */
	double A;	/* P - 2T (without cancellation) */
};

/* "plug-detached", ..., "no-flow"; "?" for anything else */
const char	*slit_type_name(enum slit_type);

/* a short message for a SLIT_E* code */
const char	*slit_strerror(int);

/* SLIT_OK if the slit is physical (finite, h, b, eta > 0, tau_y >= 0) */
int	slit_check(const struct slit *);

/*
 * Forward: p' and the profile for flow rate Q (m^3/s), any signs of Q and
 * U.  Reduced by symmetry to 0 <= V <= 1; closed forms for no plug
 * (3.19), the plug on a wall (3.17)/(3.18) and U = 0 (3.20); otherwise a
 * safeguarded second-order Newton iteration on the quintic (3.16) written
 * in A = P - 2T.  Each result is verified against its profile
 * (slit_residual() <= 1e-12; typically 1e-16), with slit_dpdx_brent() as
 * the fallback.  About 120-180 ns.  Returns SLIT_OK, SLIT_EDOMAIN or
 * (never expected) SLIT_ENOCONV.  Q = U = 0 gives SLIT_NO_FLOW with
 * p' NAN (0 when tau_y = 0).
 */
int	slit_dpdx(const struct slit *, double Q, struct slit_state *);

/*
 * The same by the fast path alone, not verified (about half the time):
 * a start for an iteration that verifies its own result (the
 * Herschel-Bulkley slit, the Bingham annulus).  SLIT_OK or SLIT_EDOMAIN.
 */
int	slit_dpdx_start(const struct slit *, double Q, struct slit_state *);

/*
 * The same by the general, slower route only: Brent on p' for Q(p') = Q,
 * Q(p') from slit_state_at() (monotone increasing).  The fallback of
 * slit_dpdx(), public for cross-checks.  SLIT_ENOCONV if no bracket.
 */
int	slit_dpdx_brent(const struct slit *, double Q, struct slit_state *);

/*
 * The general engine, and the inverse for Q: the profile and flow rate
 * *Q (m^3/s) for a given p' = dpdx (Pa/m).  Closed form by profile type
 * (wall shear layers from u(h) = U, then Q = b * integral of u).  A plug
 * spanning the gap (U = 0, |p'| <= 2 tau_y/h) gives SLIT_NO_FLOW, Q = 0
 * and wall stresses NAN (not determined).  Returns SLIT_OK or
 * SLIT_EDOMAIN.
 */
int	slit_state_at(const struct slit *, double dpdx, struct slit_state *,
	    double *Q);

/*
 * The inverses' first test, shared with hb.h and annulus.h: a pressure
 * gradient pushing against the flow it must drive, D = Q - S with S =
 * b h U/2 (p' always has the sign of D), is too low whatever the unknown:
 * SLIT_ELOW, else SLIT_OK.  *d0 says whether D = 0 to within 1e-12, which
 * is left to the callers; there the orientation is +x (a negative p' is
 * too low): slit_too_high() is the "too strong" code of that convention,
 * SLIT_EHIGH, or SLIT_ELOW for p' < 0 when D = 0.
 */
int	slit_wrong_sign(double Q, double S, double dpdx, int *d0);
int	slit_too_high(int d0, double dpdx);

/*
 * The inverses below judge a measured p' against the flow it must drive,
 * D = Q - b h U/2 (p' always has the sign of D; with D = 0, within 1e-12,
 * the direction is +x), and report:
 *   SLIT_ELOW		p' too low to drive this flow for any value of the
 *			unknown (including a p' of the wrong sign)
 *   SLIT_EHIGH		p' higher than any value of the unknown gives
 *   SLIT_ENOTUNIQUE	p' does not depend on the unknown here, and matches
 *			(to 1e-12): a whole range fits
 * *st is the flow at the measured p' on SLIT_OK and SLIT_ENOTUNIQUE.
 *
 * The yield stress *tau_y (Pa) from flow rate Q and measured p' = dpdx;
 * the slit's tau_y is ignored.  U = 0: the closed form (B.22); otherwise
 * Brent on tau_y over the detached-plug range (at fixed p', Q falls with
 * tau_y until the plug reaches a wall, then stays).  SLIT_ELOW: p' below
 * the Newtonian one (a yield stress only adds pressure); SLIT_EHIGH: above
 * what any yield stress gives at this wall speed (a plug on a wall caps
 * p', (3.17)/(3.18)); SLIT_ENOTUNIQUE: no plug for any tau_y (3.19), a
 * plug on a wall, or no flow; *tau_y is then the least yield stress that
 * fits.
 */
int	slit_solve_tau_y(const struct slit *, double Q, double dpdx,
	    double *tau_y, struct slit_state *);

/*
 * The plastic viscosity *eta (Pa s) from Q and measured p' = dpdx; the
 * slit's eta is ignored.  U = 0: closed form; otherwise Brent on eta (Q
 * falls with eta at fixed p').  SLIT_ELOW: p' too low for this flow at any
 * viscosity, for example a yield stress that blocks it (|p'| <= 2 tau_y/h
 * with U = 0); SLIT_ENOTUNIQUE: Q does not depend on eta (the plug spans
 * the gap and Q = 0, or p' = 0 and Q = b h U/2).
 */
int	slit_solve_eta(const struct slit *, double Q, double dpdx,
	    double *eta, struct slit_state *);

/*
 * The profile of a solved flow at 0 <= y <= h (m): velocity *u (m/s),
 * shear stress in the fluid *tau = tau(y) (Pa; so tau(h) = -tau_wh) and
 * shear rate *gamma = du/dy (1/s).  NAN outside [0, h], and *tau NAN where
 * the stress is not determined (no flow).  Any of the pointers may be
 * NULL.
 */
void	slit_profile_at(const struct slit *, const struct slit_state *,
	    double y, double *u, double *tau, double *gamma);

/*
 * How well a state solves the flow with rate Q: the largest relative
 * residual of u(h) = U, of Q = b * integral of u (both recomputed from the
 * profile pieces, relative to the sum of the magnitudes of the pieces), of
 * the plug width |p'| (y2 - y1) = 2 tau_y, of the yield conditions of the
 * type and of the wall stresses.  0 to about 1e-15 for an exact solution,
 * INFINITY for an inconsistent one, NAN when an input is NaN.
 */
double	slit_residual(const struct slit *, double Q, const struct slit_state *);

/*
 * P, T, V, A of a solved flow with rate Q; A from dpdx_excess.  Returns
 * SLIT_OK, or SLIT_EDOMAIN with all four NAN when Q = 0 (not defined).
 */
int	slit_dimless(const struct slit *, double Q, const struct slit_state *,
	    struct slit_dimless *);

/*
 * Dimensionless mode: the exact P and A (and T, V copied) and the profile
 * type for dimensionless yield stress T and wall speed V (any finite
 * values; T < 0 is a flow with Q < 0, P(T, V) = P(-T, V)).  Returns
 * SLIT_OK, SLIT_EDOMAIN (not finite) or (never expected) SLIT_ENOCONV.
 */
int	slit_P_of_TV(double T, double V, struct slit_dimless *,
	    enum slit_type *);

/*
 * The physical root of the cubic P^3 - (1 + 3T) P^2 + 4T^3 = 0 (B.1),
 * i.e. (3.20)/(B.12) for U = 0, T >= 0, rewritten so that neither P nor
 * A = P - 2T cancels at small or large T.  NAN for T < 0.
 */
double	slit_P_cubic(double T);
double	slit_A_cubic(double T);

/*
 * The yield stress T for a measured P >= 1 at U = 0 (B.22), the root
 * 0 <= T <= P/2 of the cubic, without cancellation near P = 1 and
 * P = infinity; NAN for P < 1.
 */
double	slit_T_of_P(double P);

/* the design approximations (3.21)/(B.15) and (3.22)/(B.34), as formulas */
double	slit_P_approx(double T);
double	slit_P_approx_V(double T, double V);

/*
 * The approximation the dissertation offers for (T, V): (3.21) when V = 0,
 * (3.22) when 0 < V <= 1/2, evaluated at |T| (the mirror-image flow, for
 * Q < 0).  Returns 0 and *P_approx, or -1 and NAN where none applies.
 */
int	slit_approx(double T, double V, double *P_approx);

/*
 * The left side of the quintic (3.16)
 *   P^3 - (1 + 3T) P^2 + 4T^3 + P^2 V + T V^2 P^2/(3 (P - 2T)^2),
 * evaluated as (P-2T)^2 (P+T) - P^2 (1-V) + T V^2 P^2/(3 (P-2T)^2) (the
 * same polynomial, less cancellation).  Zero at the detached-plug P for
 * Q > 0, p' > 0.
 */
double	slit_quintic(double P, double T, double V);

#endif
