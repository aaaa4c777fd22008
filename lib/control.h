/*
 * Control laws for dampers in a structure (CONTROL.md section 3): the
 * command of each damper at a sampling instant from the measured state
 * of an st_sim.  Every command is then limited to [0, vmax] by the
 * simulation.  Plain functions on numbers, no I/O.
 *
 *  off, on, constant	v = 0, vmax, V
 *  clipped-optimal	v = vmax H((fc - f) f), fc = -G z the LQR force on
 *			the state z = [x, x'] (Dyke et al. 1996)
 *  lyapunov		v = vmax H(-z^T P B_j f_j), A^T P + P A = -Q
 *			(Leitmann 1994; Jansen and Dyke 2000)
 *  bang-bang		v = vmax H(-x'a^T L_j f_j), x'a the absolute floor
 *			velocities: on when the force lowers the total
 *			vibratory energy 1/2 x^T K x + 1/2 x'a^T M x'a
 *			(McClamroch and Gavin 1995)
 *  max-energy		v = vmax H(f_j d'_j): on when it raises the
 *			damper's own dissipation (McClamroch and Gavin 1995)
 *  mhf			v = vmax H(g |P[d]| - |f|), P[d] the drift at its
 *			last local extremum (Inaudi 1997)
 *  skyhook		fc = c_sky x'a of the floor above the damper,
 *			clipped as clipped-optimal
 *  inverse		the LQR's wanted force fc turned into a field by an
 *			erfit inverse model E(x, v, |f|) at the drift and
 *			drift velocity (dissertation 5.3): 0 where fc d' <= 0
 *			(a damper cannot push), 0 where the damper's own
 *			model gives |fc| or more at 0, vmax where it gives
 *			less than |fc| at vmax, else the model's E within
 *			[0, vmax]
 */
#ifndef ERKIT_CONTROL_H
#define ERKIT_CONTROL_H

#include "structure.h"

enum ctl_law {
	CTL_NONE, CTL_OFF, CTL_ON, CTL_CONSTANT, CTL_SWEEP, CTL_CLIPPED,
	CTL_LYAPUNOV, CTL_BANGBANG, CTL_MAXENERGY, CTL_MHF, CTL_SKYHOOK,
	CTL_INVERSE, CTL_NLAWS
};

extern const char *const ctl_law_names[CTL_NLAWS];

struct ctl {
	int law;
	int n, m;
	double v;			/* CTL_CONSTANT */
	double g[ST_MAXD * 2 * ST_MAXN];	/* LQR gain, m x 2n */
	double pb[2 * ST_MAXN * ST_MAXD];	/* P B, 2n x m (lyapunov) */
	double gain[ST_MAXD];		/* mhf: g, N/m */
	double csky;			/* skyhook: N s/m */
	const struct cheb_model *inv;	/* inverse: E(x, v, |f|) */
	int ix, iv, iff;		/* its variables (-1: none) */
	long nclamp[3];			/* inverse: commands 0 because the
					   force was the wrong way, at the
					   forward model's limits */
	double resid;			/* CARE or Lyapunov residual */
	/* state */
	double ext[ST_MAXD], pdd[ST_MAXD];	/* mhf: extremum, d' before */
	double fc[ST_MAXD];		/* wanted forces at the last sample */
	long nviol;			/* clipped: on where (fc - f) f <= 0
					   (never, a check) */
	/* the observer (ctl_kalman): z from the absolute accelerations of
	   every floor and the damper forces */
	int observer;
	double lk[2 * ST_MAXN * ST_MAXN];	/* Kalman gain, 2n x n */
	double ao[4 * ST_MAXN * ST_MAXN];	/* A - L Ca */
	double bo[2 * ST_MAXN * (ST_MAXD + ST_MAXN)];	/* [B - L Da, L] */
	double phi[4 * ST_MAXN * ST_MAXN];	/* over one interval T */
	double gam[2 * ST_MAXN * (ST_MAXD + ST_MAXN)];
	double T, tprev;
	double zh[2 * ST_MAXN];		/* the estimate at this instant */
	double uy[ST_MAXD + ST_MAXN];	/* f and a measured at the last */
	double kresid;			/* the filter's Riccati residual */
};

/* a law by name, or -1 */
int	ctl_law_byname(const char *);
void	ctl_init(struct ctl *, int law, const struct st_sim *);
/*
 * The LQR gain for clipped-optimal: minimise the integral of
 * qa a_k^2 (the absolute acceleration of floor k, 1..n; 0 for none)
 * + qx z^T z_story (qd on every story drift squared, qv on every drift
 * velocity squared) + r f^T f.  Returns 0 or -1 (no stabilising
 * solution); c->resid the CARE's relative residual.
 */
int	ctl_lqr(struct ctl *, const struct st_sim *, int k, double qa,
	    double qd, double qv, double r);
/*
 * A steady-state Kalman filter for clipped-optimal (and inverse): the
 * ground acceleration as process noise of intensity ratio gamma to the
 * noise of each measured absolute acceleration,
 *	A P + P A^T - P Ca^T Rv^-1 Ca P + E gamma E^T = 0, L = P Ca^T Rv^-1
 * (Rv = I), z estimated by z^' = A z^ + B f + L (a - Ca z^ - Da f), exact
 * over each sampling interval with f and a held.  Returns 0 or -1.
 */
int	ctl_kalman(struct ctl *, const struct st_sim *, double gamma);
/* P of A^T P + P A = -Q, Q = blockdiag(qx I, qv I); returns 0 or -1 */
int	ctl_lyapunov(struct ctl *, const struct st_sim *, double qx,
	    double qv);
/*
 * The inverse law's model: its variables must be x, v and the |f| one;
 * returns 0, or -1 naming the first other variable in *bad.
 */
int	ctl_inverse_model(struct ctl *, const struct cheb_model *,
	    const char **bad);
/* the command of each damper (an st_law) */
void	ctl_command(void *ctx, const struct st_sim *, double *cmd);

#endif
