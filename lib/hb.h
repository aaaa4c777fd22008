/*
 * Steady flow of a Herschel-Bulkley material through a slit (PHYSICS.md
 * section 7): |tau| > tau_y gives tau = sgn(gamma) (tau_y + K |gamma|^n),
 * otherwise gamma = 0 (n = 1, K = eta is Bingham, slit.h; tau_y = 0 the
 * power law).  The slit of slit.h: gap h between a fixed wall y = 0 and a
 * wall y = h sliding at U along +x, width b, flow rate Q along +x,
 * p' = -dp/dx.  Every result is exact (closed forms per sheared layer,
 * to near machine precision) for any signs of Q, U and p', any tau_y >= 0,
 * K > 0, n > 0 and every profile type of Figure 3.2.  Plain functions on
 * numbers: no I/O, no global state.  SI units; K in Pa s^n.
 *
 * Conventions are those of slit.h: the stress is tau(y) = tau(0) - p'y,
 * tau_w0 = tau(0) and tau_wh = -tau(h) are the stresses of the fluid on
 * the fixed and the sliding wall along +x, y1 <= y2 are the plug edges
 * from the fixed wall (clipped to [0, h]), tau_y = 0 is always
 * SLIT_NO_PLUG, and the return codes are slit.h's SLIT_*.
 */
#ifndef ERKIT_HB_H
#define ERKIT_HB_H

#include "slit.h"

struct hb_slit {
	double U;	/* speed of the wall y = h along +x, m/s */
	double tau_y;	/* yield stress, Pa, >= 0 */
	double K;	/* consistency, Pa s^n, > 0 */
	double n;	/* flow index, > 0 */
	double h;	/* gap, m, > 0 */
	double b;	/* width, m, > 0 */
};

struct hb_state {
	enum slit_type type;
	double dpdx;	/* p', Pa/m; NAN when not determined (no flow with
			   tau_y > 0) */
	double tau_w0, tau_wh;	/* wall stresses along +x, Pa (NAN when not
			   determined) */
	double y1, y2;	/* plug edges from the fixed wall, m (NAN for
			   SLIT_NO_PLUG; 0 and h for SLIT_NO_FLOW) */
	double h_minus_y2;	/* h - y2, m */
	double gamma_w0, gamma_wh; /* du/dy at the fixed and the sliding
			   wall, 1/s (0 in a plug on the wall) */
};

/* SLIT_OK if the slit and the material are physical */
int	hb_check(const struct hb_slit *);

/*
 * Forward: p' and the state for flow rate Q (m^3/s).  With fixed walls
 * (U = 0, n != 1) Newton on the closed form in ln(p' - p'_y); otherwise,
 * or if that fails, Newton on (p', tau(0)) from the Bingham slit with the
 * viscosity K gamma^(n-1) at the nominal shear rate, the nested route as
 * the fallback (flow2.h).  The result is verified (hb_residual() <=
 * 1e-12, flow2_resid()) at its last evaluation, from which one small
 * Newton step may follow unevaluated; a fixed-wall flow too small for
 * the general evaluation (p' the yield's to every digit) stands on its
 * closed form.  SLIT_OK, SLIT_EDOMAIN or SLIT_ENOCONV.
 */
int	hb_dpdx(const struct hb_slit *, double Q, struct hb_state *);

/* the state and the flow rate *Q for a given p' (the inverse for Q) */
int	hb_solve_Q(const struct hb_slit *, double dpdx, double *Q,
	    struct hb_state *);

/*
 * The yield stress, or the consistency, from Q and a measured p'; the
 * slit's own value is ignored.  Codes as slit_solve_tau_y() and
 * slit_solve_eta(): SLIT_ELOW, SLIT_EHIGH, SLIT_ENOTUNIQUE (the least
 * tau_y that fits in *tau_y: a plug on a wall, or no plug for any tau_y).
 */
int	hb_solve_tau_y(const struct hb_slit *, double Q, double dpdx,
	    double *tau_y, struct hb_state *);
int	hb_solve_K(const struct hb_slit *, double Q, double dpdx, double *K,
	    struct hb_state *);

/*
 * The profile at 0 <= y <= h: velocity, stress tau(y) and shear rate
 * du/dy (any pointer may be NULL); NAN outside [0, h].
 */
void	hb_profile_at(const struct hb_slit *, const struct hb_state *,
	    double y, double *u, double *tau, double *gamma);

/*
 * The largest relative residual of a state for flow rate Q: u(h) = U and
 * Q = b * integral of u, recomputed from the layers, and the wall
 * stresses against the constitutive law.  About 1e-16 for an exact
 * solution.
 */
double	hb_residual(const struct hb_slit *, double Q, const struct hb_state *);

/*
 * The Bingham idealisation of the material at shear rate gamma: the
 * plastic viscosity K |gamma|^(n-1) of the line through the flow curve
 * at that rate with the same yield stress.  NAN for gamma = 0, n != 1.
 */
double	hb_eta_equiv(double K, double n, double gamma);

/* the Bingham slit of the same gap, width, wall speed and yield stress,
 * with plastic viscosity eta */
void	hb_bingham_slit(const struct hb_slit *, double eta, struct slit *);

/*
 * 1 - (1 - x)^m and m x - (1 - (1 - x)^m) for 0 <= x <= 1, m > 0, without
 * cancellation at small x; and the integral over [0, x] of t (1 - t)^c.
 * Shared with annulus.c and the tests.
 */
double	hb_e1(double m, double x);
double	hb_e2(double m, double x);
double	hb_tb(double c, double x);

#endif
