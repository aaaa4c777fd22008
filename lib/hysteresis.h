/*
 * Hysteretic damper models with an internal state: the Bouc-Wen model (Wen
 * 1976) and Spencer's modified Bouc-Wen model (Spencer, Dyke, Sain and
 * Carlson 1997, J. Eng. Mech. 123(3):230), with parameters that depend on
 * the (lagged) control u, the coil current, command voltage or field.
 * Plain functions on numbers, SI units (N, m, s); no I/O but the model
 * file (hysfile.c).  Used by erident (fits), erpredict (prediction along
 * records) and ercontrol (dampers inside a structure).
 *
 * Bouc-Wen:
 *	f  = c0 v + k0 x + alpha z + f0
 *	z' = -gamma |v| z |z|^(n-1) - beta v |z|^n + A v
 * Spencer (y the internal displacement of the model's dashpot c1):
 *	y' = (alpha z + c0 v + k0 (x - y)) / (c0 + c1)
 *	z' = -gamma |v - y'| z |z|^(n-1) - beta (v - y') |z|^n + A (v - y')
 *	f  = c1 y' + k1 x + f0
 * where x, v are the device's displacement and velocity.  The papers write
 * k0 (x - x0) and k1 (x - x0): f0 = -k0 x0 or -k1 x0 here, so that a
 * fitted force offset is one parameter whatever k.  Every parameter is
 * p(u) = p[0] + p[1] u + p[2] u^2 of the lagged control u_f,
 *	u_f' = -eta (u_f - u)	(lag.h; eta = INFINITY: no lag).
 * z has the units of x unless the model is normalised (gamma + beta = A,
 * so that |z| <= 1 and alpha is a force).
 */
#ifndef ERKIT_HYSTERESIS_H
#define ERKIT_HYSTERESIS_H

#include <stddef.h>

#include "lag.h"

enum hys_kind { HYS_BOUC_WEN, HYS_SPENCER };

/* the parameters, in the order of the model file */
enum {
	HP_ALPHA, HP_C0, HP_C1, HP_K0, HP_K1, HP_F0,
	HP_GAMMA, HP_BETA, HP_A, HP_N,
	HYS_NP
};

struct hys_model {
	int kind;			/* HYS_BOUC_WEN or HYS_SPENCER */
	double p[HYS_NP][3];		/* p(u) = p[0] + p[1] u + p[2] u^2 */
	double eta;			/* control lag rate, 1/s; INFINITY */
	double hmax;			/* longest RK4 sub-step, s (0: from
					   the stiffness alone) */
};

/* the parameters at one value of the lagged control */
struct hys_par {
	double alpha, c0, c1, k0, k1, f0, gamma, beta, A, n;
};

#define HYS_NSTATE 2		/* z, and y for Spencer */

extern const char *const hys_param_names[HYS_NP];	/* "alpha", ... */
extern const char *const hys_kind_names[2];	/* "bouc-wen", "spencer" */

void	hys_at(const struct hys_model *, double u, struct hys_par *);
/* the state at the start of a test: z = 0, y = x */
void	hys_start(double s[HYS_NSTATE], double x);
/*
 * The rates ds of the state s at displacement x and velocity v, and the
 * force, returned.  For Bouc-Wen ds[1] = 0.
 */
double	hys_rates(int kind, const struct hys_par *, const double s[HYS_NSTATE],
	    double x, double v, double ds[HYS_NSTATE]);
/* the force alone (no rates) */
double	hys_force(int kind, const struct hys_par *, const double s[HYS_NSTATE],
	    double x, double v);
/*
 * A bound on the magnitude of the state's fastest rate (1/s) at the state s
 * and a velocity of magnitude up to |v|: RK4 is stable and accurate for
 * steps h with h * rate <= 1.
 */
double	hys_max_rate(int kind, const struct hys_par *,
	    const double s[HYS_NSTATE], double v);
/*
 * One step of length h from (x0, v0, u_f0) to x1, v1 (linear inside the
 * step) with the control going linearly from u0 to u1 through the lag, by
 * classical RK4 in sub-steps (as many as the model's hmax and its
 * stiffness ask, at least one).  Returns the number of sub-steps taken, or
 * -1 when the state left every sensible bound (not finite).  *uf is
 * updated to its exact value at the end of the step.
 */
int	hys_step(const struct hys_model *, double s[HYS_NSTATE], double *uf,
	    double h, double x0, double x1, double v0, double v1, double u0,
	    double u1);

/* the number of sub-steps hys_step takes (-1: too many, the state is
 * out of bounds) */
long	hys_substeps(const struct hys_model *, const double s[HYS_NSTATE],
	    double uf, double h, double v0, double v1);

/* The Spencer parameters of Dyke et al. (1996), in SI, with f0 = 0 (the
 * paper's forces leave out k1 x0); the voltage in [0, 2.25] V. */
void	hys_dyke1996(struct hys_model *);

/*
 * A model along a stream of records in time order: the state starts at
 * the first record and again wherever t does not increase.
 */
struct hys_run {
	const struct hys_model *m;
	double s[HYS_NSTATE], uf;
	double t, x, v, u;		/* the previous record */
	int started;
	long nsub;			/* sub-steps taken, in all */
};

void	hys_run_init(struct hys_run *, const struct hys_model *);
/* the force at this record; NAN when the state blew up (the run stays
 * failed until the next restart) */
double	hys_run_next(struct hys_run *, double t, double x, double v, double u);

#endif
