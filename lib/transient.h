/*
 * Unsteady flow in a slit with fixed walls (PHYSICS.md section 4): the
 * field-off series solution of the Bingham-to-Newtonian transient (3.26)-
 * (3.41) with its time scales, and an implicit finite-difference solver for
 * what has no series solution (the field switched on, tau_y varying in
 * time, the flow rate prescribed instead of the pressure gradient).  Plain
 * functions on numbers: no I/O, no global state.  SI units.
 *
 * Series coordinates: s = 2y/h - 1 in [-1, 1] across the gap (y from one
 * wall), time tau = t / t_hat with t_hat = rho h^2 / eta, velocities in
 * units of U0, the mean velocity of the final Newtonian flow under the
 * constant pressure gradient p' = 12 eta U0 / h^2.  Then
 *
 *	u(s, tau) = 1.5 (1 - s^2) + sum_k D_k exp(-(2k-1)^2 pi^2 tau) cos(m_k s),
 *	m_k = (2k - 1) pi / 2,   D_k = integral_{-1}^{1} (u0 - up) cos(m_k s) ds
 *
 * which is (3.36)-(3.41) rewritten in s and tau.
 */
#ifndef ERKIT_TRANSIENT_H
#define ERKIT_TRANSIENT_H

#include "slit.h"

/* return codes: 0 or a positive TR_E* */
enum tr_err {
	TR_OK = 0,
	TR_EDOMAIN,	/* an input is not finite or out of its range */
	TR_ETERMS,	/* the series needs more than TR_MAXTERMS terms (a time
			   too close to 0 for the accuracy asked) */
	TR_ENOCONV,	/* an iteration did not converge (the finite-
			   difference step, or a crossing-time bracket) */
	TR_ESTEP,	/* Newton's method failed even at the smallest time
			   step (an input history the solver cannot follow) */
	TR_ESTEPS	/* more than TR_MAXSTEPS time steps from one record
			   to the next */
};

#define TR_MAXTERMS	1000000L
#define TR_MAXSTEPS	1000000L

/* start profiles u0(s) / U0, even in s, zero at the walls */
enum tr_start_kind {
	TR_POWER,	/* (n + 1)/n (1 - |s|^n), mean 1 (3.28) */
	TR_PLUG		/* a Bingham profile: plug |s| <= a moving at c,
			   parabolic shear layers c (1 - ((|s| - a)/L)^2),
			   L = 1 - a, to the walls */
};

struct tr_start {
	enum tr_start_kind kind;
	long n;		/* TR_POWER: exponent, 1 <= n <= 1e6 */
	double a, L;	/* TR_PLUG: plug width / h and 1 - a (kept apart:
			   a thin shear layer) */
	double c;	/* TR_PLUG: plug velocity / U0 */
	double q, r;	/* TR_PLUG: D_k = (q sin m_k - r sin(a m_k)) / m_k^3,
			   q = 4c/L^2 - 6 and r = 4c/L^2 without cancellation */
	double mean;	/* mean of u0 / U0 (1 unless a Bingham start under
			   the final pressure gradient) */
};

/* a start profile and its series coefficients computed so far */
struct tr_series {
	struct tr_start st;
	double *D;	/* D[k - 1] = D_k */
	long nD, cap;
};

/* a short message for a TR_E* code */
const char	*tr_strerror(int);

/* t_hat = rho h^2 / eta, s; NAN unless all three are finite and > 0 */
double	tr_t_hat(double rho, double h, double eta);

/* The power start profile (3.28), exponent n: TR_OK or TR_EDOMAIN. */
int	tr_start_power(long n, struct tr_start *);

/*
 * A Bingham start profile from the plug width a = (plug width)/h, 0 <= a
 * <= 1, and the shear layer L = 1 - a (both given, so that a thin layer
 * keeps its digits), either under the final pressure gradient (same_flow
 * = 0: the fluid of yield stress tau_y in steady flow under p' = 12 eta
 * U0/h^2, so c = 1.5 L^2 and the mean is below 1; a = 1 is a fluid at
 * rest) or with the same mean flow U0 (same_flow = 1, the normalisation
 * of (3.28); a < 1).  TR_OK or TR_EDOMAIN.
 */
int	tr_start_plug(double a, double L, int same_flow, struct tr_start *);

/*
 * The Bingham start of a fluid with yield stress tau_y (Pa) and plastic
 * viscosity eta (Pa s) in a gap h (m) whose final Newtonian mean velocity
 * is U0 (m/s, > 0), the plug taken from the exact steady slit solution of
 * slit.h: slit_state_at() at p' = 12 eta U0/h^2 (same_flow = 0: the flow
 * before the field is switched off at constant pressure), or slit_dpdx()
 * at the flow U0 h per unit width (same_flow = 1).  TR_OK, TR_EDOMAIN, or
 * TR_ENOCONV if the slit solver fails.
 */
int	tr_start_bingham(double tau_y, double eta, double h, double U0,
	    int same_flow, struct tr_start *);

/* u0(s) / U0 of a start profile, 0 outside [-1, 1] */
double	tr_start_u(const struct tr_start *, double s);

/*
 * D_k (3.41) in units of U0, k >= 1, in closed form: for the power profile
 * from the exact recurrences of the moments integral_0^1 s^j e^{i m s} ds
 * (forward from j = 0 when n <= m, backward from far above n otherwise:
 * each the stable direction, so D_k has an absolute error of a few ulps of
 * 1/m_k); for a Bingham profile from the piecewise quadratic.  NAN for
 * k < 1.
 */
double	tr_coef(const struct tr_start *, long k);

/* |D_k| <= TR_COEF_BOUND for every start profile here (u0 >= 0, mean
 * <= 1: |D_k| <= integral |u0| + integral up <= 4) */
#define TR_COEF_BOUND	4.0

/*
 * The number of terms K that makes the tail sum_{k>K} |D_k| e^(-(2k-1)^2
 * pi^2 tau) <= eps (bound TR_COEF_BOUND on |D_k|, the exponentials summed
 * as a geometric series).  -1 when tau <= 0 or eps <= 0 (no finite K), or
 * when K would exceed TR_MAXTERMS.
 */
long	tr_terms(double tau, double eps);

/* the series of a start profile; free with tr_series_free() */
void	tr_series_init(struct tr_series *, const struct tr_start *);
void	tr_series_free(struct tr_series *);

/* D_k, computed once and kept */
double	tr_series_coef(struct tr_series *, long k);

/*
 * u(s, tau) / U0 to an absolute error <= eps (the series tail; the
 * coefficients are exact to rounding).  tau = 0 is the start profile
 * itself (*nterms = 0).  Returns TR_OK, TR_EDOMAIN (tau < 0, |s| > 1, eps
 * <= 0, not finite) or TR_ETERMS; *nterms (may be NULL) is the number of
 * terms summed.
 */
int	tr_series_u(struct tr_series *, double s, double tau, double eps,
	    double *u, long *nterms);

/*
 * The first time tau_F (in units of t_hat) at which the centre velocity
 * reaches F (0 < F < 1) of its final value 1.5 U0: 0 when the start
 * profile is already there; otherwise the first sign change of u(0, tau)
 * - 1.5 F on a geometric scan (60 points per decade, from the time the
 * centre needs at its initial acceleration 12 U0/t_hat), refined by
 * Brent's method to |d tau| <= 1e-14 tau.  The centre velocity is summed
 * to eps (the time error is about eps / (du/dtau)).  *nterms (may be
 * NULL) is the largest number of terms used.  Returns TR_OK, TR_EDOMAIN,
 * TR_ETERMS or TR_ENOCONV.
 */
int	tr_crossing(struct tr_series *, double F, double eps, double *tau,
	    long *nterms);

/*
 * The finite-difference solver.  Half the gap, 0 <= y <= h/2, on n equal
 * intervals: nodes y_i = i h/(2n), u_0 = 0 on the wall, symmetry du/dy =
 * 0 at the centre node n; a finite-volume balance per node (node i holds
 * the fluid between the faces at y_i -+ dy/2, the centre node half of
 * that), the stress at each face from the regularised Bingham law at the
 * face's shear rate.  Flow rate Q = 2 b * (trapezoid integral of u over the
 * half gap), the same sums as the node masses, so that momentum and flow
 * are balanced exactly on the grid.  Each time step is backward Euler
 * solved by Newton's method (a tridiagonal system bordered by the flow
 * constraint when Q is prescribed, p' the extra unknown; an exact line
 * search along each Newton direction on the slope of the convex
 * functional whose gradient is the residual), taken twice at
 * half the step as well: the difference estimates the error, and the
 * Richardson combination 2 u_half - u_full (second order, L-stable) is
 * kept.  The step adapts so the estimated error per step stays below tol
 * (relative to the largest velocity and to |p'| + 2 tau_y/h).
 */
enum tr_law {
	TR_BIVISCOUS,	/* (3.42): eta0 = eta/reg below the yield, eta
			   above, continuous */
	TR_PAPANASTASIOU /* tau = eta g + tau_y (1 - exp(-M |g|)) sgn g, M =
			   (eta0 - eta)/tau_y: the same slope eta0 at rest */
};

struct tr_fd {
	/* set by the caller before tr_fd_init() */
	double h, b;		/* gap, width, m */
	double eta, rho;	/* plastic viscosity Pa s, density kg/m^3 */
	enum tr_law law;
	double reg;		/* eta / eta0, 0 < reg < 1 */
	long n;			/* intervals across the half gap, >= 4 */
	double tol;		/* error per step, relative, > 0 */
	/* state, read by the caller */
	double t;		/* s */
	double dpdx;		/* p' = -dp/dx at t, Pa/m */
	double Q;		/* flow rate at t, m^3/s */
	double tau_y;		/* yield stress at t, Pa */
	double *u;		/* u[0..n], m/s; u[0] = 0 on the wall, u[n]
				   at the centre */
	double dt;		/* the next step to try, s */
	long nsteps, nreject, nforced, nnewton;	/* counters: steps taken,
				   rejected, taken at the floor TR_DTMIN
				   above tol, Newton iterations */
	/* work */
	double *w;
};

/* what drives the flow over [t0, t1]: linear in time between the ends */
struct tr_drive {
	int flow;		/* 1: Q prescribed (p' the unknown); 0: p' */
	double t1;		/* end time, s, > the solver's t */
	double x1;		/* Q (m^3/s) or p' (Pa/m) at t1 */
	double tau_y1;		/* yield stress at t1, Pa, >= 0 */
};

/* the floor of the time step, in units of t_hat */
#define TR_DTMIN	1e-9

/* Check the set-up and allocate; TR_OK or TR_EDOMAIN. */
int	tr_fd_init(struct tr_fd *);
void	tr_fd_free(struct tr_fd *);

/*
 * The steady state of the regularised law at time t: flow rate x (flow =
 * 1) or p' = x (flow = 0), yield stress tau_y; Newton's method from the
 * exact Bingham profile of slit.h.  Sets u, dpdx, Q, tau_y, t.  TR_OK,
 * TR_EDOMAIN or TR_ENOCONV.
 */
int	tr_fd_steady(struct tr_fd *, double t, int flow, double x,
	    double tau_y);

/*
 * Any start profile: u(y) = f(y, arg) (m/s, 0 <= y <= h/2, f(0) = 0 is
 * enforced), at time t under p' = dpdx and yield stress tau_y.
 */
void	tr_fd_set(struct tr_fd *, double t, double (*f)(double, void *),
	    void *arg, double dpdx, double tau_y);

/*
 * Advance to d->t1 with Q or p' and tau_y linear in time from their values
 * at the current t (the state's Q or dpdx, and tau_y) to those at t1.
 * Sets the state at t1: u, and dpdx and Q (the prescribed one exactly).
 * TR_OK, TR_EDOMAIN, TR_ENOCONV, TR_ESTEP or TR_ESTEPS.
 */
int	tr_fd_advance(struct tr_fd *, const struct tr_drive *);

/* the regularised stress (Pa) at shear rate g (1/s) and its slope */
double	tr_law_stress(enum tr_law, double eta, double reg, double tau_y,
	    double g, double *slope);

#endif
