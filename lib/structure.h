/*
 * A linear structure with dampers on moving ground (CONTROL.md sections 1
 * and 2): n floors, displacements x relative to the ground,
 *	M x'' + C x' + K x = -M 1 ag(t) + L f(t),
 * m dampers, each between floor i-1 and floor i (floor 0 the ground),
 * resisting the story drift d_i = x_i - x_(i-1): its column of L is -1 on
 * floor i and +1 on floor i-1.  The state [x, x', damper states, ground
 * velocity, energies] is integrated by classical RK4 at a fixed step, ag
 * linear inside a record step, the command held over each control step
 * (zero-order hold) and lagged exactly by lag.h.  Plain functions on
 * numbers, SI units, no I/O.
 */
#ifndef ERKIT_STRUCTURE_H
#define ERKIT_STRUCTURE_H

#include "cheb.h"
#include "damper.h"
#include "hysteresis.h"

#define ST_MAXN	32	/* floors */
#define ST_MAXD	16	/* dampers */

struct structure {
	int n;
	double M[ST_MAXN * ST_MAXN];	/* row-major, n x n */
	double C[ST_MAXN * ST_MAXN];
	double K[ST_MAXN * ST_MAXN];
};

enum st_err {
	ST_OK, ST_ESIZE, ST_ENONFINITE, ST_EASYM, ST_EMASS, ST_ESTIFF,
	ST_EDAMP, ST_ENOCONV
};
const char	*st_strerror(int);

/*
 * An n-story shear building: floor masses m_i, story stiffnesses k_i and
 * story dampings c_i (c may be NULL for none), from the ground floor up:
 * K_ii = k_i + k_(i+1), K_i,i+1 = -k_(i+1), and C alike.
 */
int	st_shear(struct structure *, int n, const double *m, const double *k,
	    const double *c);
/* M and K symmetric positive definite, C symmetric, all finite */
int	st_check(const struct structure *);
/*
 * The undamped modes, K phi = w^2 M phi: w ascending (rad/s) and phi
 * (n x n, column k the mode k, phi^T M phi = I), by Cholesky of M and
 * cyclic Jacobi.  phi may be NULL.
 */
int	st_modes(const struct structure *, double *w, double *phi);
/*
 * Modal damping: C = M Phi diag(2 zeta_k w_k) Phi^T M, zeta_k the k-th of
 * the nz ratios given (the last one for the modes beyond).
 */
int	st_modal_damping(struct structure *, const double *zeta, int nz);

/* the dampers */
enum st_dkind { SD_VISCOUS, SD_HYS, SD_BINGHAM, SD_CHEB };

struct st_damper {
	int kind;
	int story;		/* 1..n: between floors story-1 and story */
	double c;		/* SD_VISCOUS: N s/m */
	struct hys_model hys;	/* SD_HYS: parameters of the lagged command */
	struct damper dev;	/* SD_BINGHAM: the device, with */
	double alpha, beta;	/* tau_y = alpha |u|^beta, u in kV/mm */
	double v0;		/* below |v| = v0 the force is f(v0) v / v0
				   (the plug's sticking, regularised); 0:
				   1 mm/s */
	const struct cheb_model *cheb;	/* SD_CHEB: f(x, v, E) */
	int cx, cv, ce;		/* its variables that are the drift, drift
				   velocity and the field (-1: none) */
	double vmax;		/* the command is limited to [0, vmax] */
	double eta;		/* lag rate, 1/s (INFINITY: none) */
};

/* one damper's force and state rates at drift x, drift velocity v,
 * command u; *out set when a model's box was left (SD_CHEB) */
double	st_damper_force(const struct st_damper *, const double *s, double x,
	    double v, double u, double *ds, int *out);

#define ST_NDS	2		/* states per damper */

struct st_sim;
/* a control law: the command of each damper at the sampling instant */
typedef void st_law(void *ctx, const struct st_sim *, double *cmd);

struct st_sim {
	const struct structure *s;
	int n, m;
	const struct st_damper *d;
	double minv[ST_MAXN * ST_MAXN];
	double h;		/* longest RK4 step, s */
	int adapt;		/* more sub-steps where a damper is stiff */
	double ts;		/* control sampling interval (0: each record) */
	st_law *law;
	void *lawctx;
	/* the state */
	int started, failed;	/* 1 not finite, 2 too many steps */
	double t, ag;		/* time and ground acceleration */
	double t0;		/* of the first record */
	long ksample;		/* sampling instants passed */
	double *z;		/* x, v, damper states, vg, Ein, Ec, Ed */
	int nz;
	double uf[ST_MAXD];	/* lagged commands */
	double cmd[ST_MAXD];	/* the law's commands (held) */
	/* outputs at t (st_sim_outputs) */
	double x[ST_MAXN], v[ST_MAXN], a[ST_MAXN];	/* a absolute */
	double dr[ST_MAXN], ddr[ST_MAXN];	/* story drifts, velocities */
	double f[ST_MAXD];
	double vg;		/* ground velocity */
	double e_in, e_kin, e_strain, e_damp, e_dev;	/* J */
	/* counts */
	long nsub;		/* RK4 steps taken */
	double hmin, hmax;	/* shortest and longest */
	long nout[ST_MAXD];	/* steps where a model's box was left */
	long nlaw;		/* law evaluations */
};

/*
 * Set up a simulation: h > 0 the RK4 step (or 0: from the structure,
 * st_default_step), adapt as above; the law may be NULL (commands 0).
 */
int	st_sim_init(struct st_sim *, const struct structure *,
	    const struct st_damper *, int m, double h, int adapt, double ts,
	    st_law *, void *);
void	st_sim_free(struct st_sim *);
/* 1 / (8 rate), rate the highest natural frequency or the fastest
 * damping rate of M^-1 (C + viscous dampers), whichever is higher */
double	st_default_step(const struct structure *, const struct st_damper *,
	    int m);
/* at rest at the first record (t, ag) */
void	st_sim_start(struct st_sim *, double t, double ag);
/* on to the next record (t > sim->t); -1 when the state blew up or a
 * record step needed more than 1e6 RK4 steps (failed 1 or 2) */
int	st_sim_advance(struct st_sim *, double t, double ag);
/*
 * The state-space model of the bare structure with the damper forces as
 * inputs: z = [x, x'], z' = A z + B f + E ag, A 2n x 2n, B 2n x m; the
 * absolute accelerations a = Ca z + Da f (Ca n x 2n, Da n x m).  Any
 * pointer may be NULL.
 */
void	st_state_space(const struct st_sim *, double *A, double *B,
	    double *Ca, double *Da);

#endif
