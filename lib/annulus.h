/*
 * Steady axial flow of a Herschel-Bulkley material (Bingham: n = 1,
 * K = eta; Newtonian: tau_y = 0 as well) through a concentric annulus
 * ri < r < ro (PHYSICS.md section 7; the dissertation's 7.3.1): the outer
 * wall is fixed, the inner wall (a piston, or the core of an annular
 * valve) slides at U along +x, flow rate Q along +x, p' = -dp/dx.  Every
 * function is exact to near machine precision for any signs of Q, U and
 * p', any tau_y >= 0, K > 0, n > 0, and every profile type, sliding wall
 * included.  Plain functions on numbers: no I/O, no global state (the
 * quadrature rules for the material's n live in the struct).  SI units.
 *
 * Conventions (as slit.h, with the outer wall as the fixed wall y = 0 and
 * the inner wall as the sliding wall y = h):
 *  - The momentum balance gives tau(r) = -p' r/2 + C/r for the stress
 *    tau = tau_rx, with du/dr = gamma; the state keeps C (Pa m).
 *  - tau_wi = tau(ri) and tau_wo = -tau(ro) are the stresses of the fluid
 *    on the inner and the outer wall along +x: both positive in pressure
 *    driven flow.
 *  - r1 <= r2 are the plug edges (radii), clipped to [ri, ro]; r2 = ro is
 *    a plug on the fixed (outer) wall, r1 = ri a plug on the moving
 *    (inner) wall.  Types and their names are those of slit.h.  With
 *    C < 0 the stress keeps one sign and the plug sits around the radius
 *    where |tau| is least; the types are the same.
 *  - Return codes are slit.h's SLIT_*.
 *
 * The method.  For given (p', C) the shear rate is known everywhere, and
 * each sheared layer is integrated in the stress magnitude s = |tau| from
 * its plug edge, where the integrand is (s - tau_y)^(1/n) times a smooth
 * function of s: Gauss-Jacobi rules with that weight (quad.h), graded
 * panels where the smooth factor has a near singularity, Gauss-Legendre in
 * r where there is no edge; the Bingham fluid's layers (n = 1) in closed
 * form.  Newton on (p', C) (flow2.h) from the slit approximation,
 * corrected to first order in the gap over the mean radius, gives the
 * state; the result is verified.
 */
#ifndef ERKIT_ANNULUS_H
#define ERKIT_ANNULUS_H

#include "hb.h"
#include "slit.h"

#define ANN_NRULES	5	/* Gauss-Legendre rules: 4 to 16 nodes */
#define ANN_NGJ		7	/* Gauss-Jacobi rules: 2 to 16 nodes */
/* the least flow index of an annulus: below it the shear rate, a power
 * 1/n of the stress, is a spike that the quadrature chases through
 * thousands of evaluations, and the solver is tested down to here */
#define ANN_NMIN	0.05

/* quadrature rules for one n (filled on first use) */
struct ann_rules {
	double c;		/* 1/n of the rules; 0 before the first use */
	unsigned ready;		/* which of gj[] are made */
	double gj[ANN_NGJ][16][2];	/* Gauss-Jacobi x^c on [0, 1] */
	double pole[ANN_NRULES];	/* the least rho of each Gauss-Legendre
					   rule for a pole of order c, */
	double zero[ANN_NRULES];	/* and for a zero of order c */
	double gjm[2][2];	/* 2-node Gauss-Jacobi x^(c-1): the start */
};

struct annulus {
	double U;	/* speed of the inner wall along +x, m/s */
	double tau_y;	/* yield stress, Pa, >= 0 */
	double K;	/* consistency, Pa s^n (eta for Bingham), > 0 */
	double n;	/* flow index, > 0 (1: Bingham) */
	double ri, ro;	/* inner and outer radius, m, 0 < ri < ro */
	struct ann_rules rules;	/* zero-initialise; the library fills it */
};

struct annulus_state {
	enum slit_type type;
	double dpdx;	/* p', Pa/m (NAN: not determined, no flow) */
	double C;	/* tau(r) = -p' r/2 + C/r, Pa m (NAN: no flow) */
	double tau_wi, tau_wo;	/* wall stresses along +x, Pa */
	double r1, r2;	/* plug edges, m (NAN: no plug; ri, ro: no flow) */
	double gamma_wi, gamma_wo;	/* du/dr at the walls, 1/s */
};

/* SLIT_OK if physical: finite, 0 < ri < ro, K > 0, 1e-3 <= n <= 1e3,
 * tau_y >= 0 */
int	annulus_check(const struct annulus *);

/*
 * Forward: p' and the state for flow rate Q, m^3/s.  The _slit form also
 * gives the slit approximation's p' (hb_dpdx(), or slit_dpdx() for
 * n = 1, on annulus_slit()), from which the solve starts (annulus_start()
 * below); NULL: not wanted.
 */
int	annulus_dpdx(struct annulus *, double Q, struct annulus_state *);
int	annulus_dpdx_slit(struct annulus *, double Q, struct annulus_state *,
	    double *dpdx_slit);
/*
 * That start: the slit approximation's solution (its p' in *dpdx_slit,
 * verified; NULL: not wanted) corrected to first order in
 * (ro - ri)/(ri + ro), so that its errors in p' and C are of second order
 * in the gap.  NAN where the slit has no solution; SLIT_EDOMAIN for a bad
 * annulus or Q.
 */
int	annulus_start(struct annulus *, double Q, double *p0, double *C0,
	    double *dpdx_slit);

/* the inverses, as hb.h (there is no ENOTUNIQUE for tau_y in the annulus
 * except no flow: the curvature makes every sheared layer feel tau_y) */
int	annulus_solve_Q(struct annulus *, double dpdx, double *Q,
	    struct annulus_state *);
int	annulus_solve_tau_y(struct annulus *, double Q, double dpdx,
	    double *tau_y, struct annulus_state *);
int	annulus_solve_K(struct annulus *, double Q, double dpdx, double *K,
	    struct annulus_state *);

/* velocity, stress tau(r) and du/dr at ri <= r <= ro; NAN outside */
void	annulus_profile_at(struct annulus *, const struct annulus_state *,
	    double r, double *u, double *tau, double *gamma);

/* largest relative residual of u(ro) = 0 and of Q (and the type) */
double	annulus_residual(struct annulus *, double Q,
	    const struct annulus_state *);

/* the slit approximation of the annulus: h = ro - ri, b = pi (ri + ro),
 * the inner wall as the sliding wall */
void	annulus_slit(const struct annulus *, struct hb_slit *);

#endif
