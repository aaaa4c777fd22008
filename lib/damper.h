/*
 * The mixed-mode parallel-plate damper (PHYSICS.md section 3; Gavin 1994,
 * section 6.1 and appendix B.2): gap flows, pressure gradient and force
 * for a velocity and a yield stress; loop metrics of force-displacement
 * records; the dissertation's test motions.  Plain functions on numbers:
 * no I/O, no global state.  SI units throughout.
 *
 * Geometry.  N plates (N odd, >= 1) of thickness t, length l along the
 * motion and width b move together inside a case: N - 1 inner gaps hi
 * between plates and 2 outer gaps ho between the outermost plates and
 * the case.  W = N t + (N - 1) hi + 2 ho is the inside width of the case
 * (the cross-section is W b).
 *
 * Frame and signs (decisions recorded here once).
 *  - v is the velocity of the plates relative to the case, along the lab
 *    axis x.  The gap flows are computed in the plates' frame, where the
 *    plates are still, the case slides at -v and the fluid that the
 *    plates sweep out of the chamber ahead of them (W b v per second, all
 *    of it: the plates' frame moves the whole cross-section) goes back
 *    through the gaps.
 *  - Every slit is then a slit of slit.h with its axis along -x (from the
 *    chamber ahead of the plates to the one behind them): in an inner
 *    gap both walls are still (U = 0); in an outer gap the plate is the
 *    fixed wall y = 0 and the case is the wall y = ho sliding at U = +v
 *    along that axis.  Continuity (6.3) is then
 *        (N - 1) Qi + 2 Qo = b W v,
 *    with Qi, Qo, p' = -dp/dx' and the wall stress tau_w of slit.h all
 *    measured along -x.  So Qi, Qo, p' (dpdx), dp = p' l and the force
 *    all have the sign of v, exactly as (6.3)-(6.8) are written for v > 0.
 *  - dp is the pressure in the chamber the plates move towards minus the
 *    one they leave, Pa.
 *  - f, the force of (6.8), is the force the actuator applies to the
 *    plates along +x (what a load cell in the rod measures): it has the
 *    sign of v, so f v >= 0 and the damper dissipates.  tau_w is slit.h's
 *    tau_wh of the outer gap: the stress of the fluid on the case along
 *    -x, positive when the pressure-driven flow drags the case along.
 *  - The problem is odd in v: (-v) gives the mirror image of every signed
 *    result.  v = 0 is the static case (DAMPER_STATIC below).
 */
#ifndef ERKIT_DAMPER_H
#define ERKIT_DAMPER_H

#include <stddef.h>
#include <stdint.h>

#include "slit.h"

/* return codes: 0 or a positive DAMPER_E* */
enum damper_err {
	DAMPER_OK = 0,
	DAMPER_STATIC,		/* v = 0: nothing moves, the force is 0 and
				   p' is not determined when tau_y > 0 (the
				   plug holds any |p'| up to its yield) */
	DAMPER_EDOMAIN,		/* not finite, N even or < 1, a length or
				   eta <= 0, tau_y < 0 */
	DAMPER_ENOCONV		/* the split did not converge or failed its
				   check (a bug: never a silent number) */
};

struct damper {
	int plates;	/* N, odd, >= 1 */
	double thick;	/* plate thickness t, m */
	double l;	/* plate length along the motion, m */
	double b;	/* plate width, m */
	double hi;	/* inner gap, m (not used when N = 1) */
	double ho;	/* outer gap (plate to case), m */
	double eta;	/* plastic viscosity, Pa s */
	double tau_y;	/* yield stress, Pa, >= 0 (the same in every gap) */
};

/* one solved state of the damper; signs as above */
struct damper_state {
	double Qi;	/* flow through one inner gap, m^3/s (NAN if N = 1) */
	double Qo;	/* flow through one outer gap, m^3/s */
	double dpdx;	/* p', the same in every gap, Pa/m (NAN: static) */
	double tau_w;	/* stress of the fluid on the case, Pa */
	double f;	/* force (6.8), N */
	enum slit_type type_i, type_o;	/* profile types of the two gaps */
	double resid;	/* |continuity residual| / (b W |v|) */
	int neval;	/* evaluations of the gap flows in the root */
};

/* DAMPER_OK if the damper is physical (see DAMPER_EDOMAIN) */
int	damper_check(const struct damper *);

/* a short message for a DAMPER_* code */
const char	*damper_strerror(int);

/* W = N t + (N - 1) hi + 2 ho, m */
double	damper_width(const struct damper *);

/*
 * The mean gap flow of (6.1)/(B.31), b W v/(N + 1), m^3/s: what each of
 * the N + 1 gaps carries if the flow is shared equally.
 */
double	damper_Q_equal(const struct damper *, double v);

/*
 * The damper's dimensionless wall velocity V of the outer gaps under
 * equal flows (B.28) with (B.31): b ho v/(2 Q) = (N + 1) ho/(2 W), which
 * is (B.32) 1/(2 (1 + N t/((N + 1) h))) when hi = ho = h.  A property
 * of the geometry: 0 < V < 1/2.
 */
double	damper_V(const struct damper *);

/*
 * tau_y = alpha |E|^beta (6.9), (6.10): Pa from E in kV/mm (the field's
 * sign does not matter).  0 at E = 0 for beta > 0.
 */
double	damper_tau_y_power(double alpha, double beta, double E);

/*
 * The exact unequal-gap split for plate velocity v (m/s): p' the same in
 * every gap, Qi(p') and Qo(p') the exact slit flows (slit_state_at), and
 * continuity (6.3), solved as one root in p' bracketed between the
 * Newtonian split (a yield stress only lowers the flow at a given p') and
 * that plus 3 tau_y/min(hi, ho) (at least a few roundings of p', for a
 * vanishing tau_y); then the force (6.8)
 *     f = p' l W b - 2 tau_w l b.
 * N = 1 needs no root (Qo = b W v/2).  tau_y = 0 is the closed form of
 * damper_newtonian().  Returns DAMPER_OK, DAMPER_STATIC (v = 0: f = 0,
 * flows 0, p' 0 if tau_y = 0 else NAN, tau_w likewise), DAMPER_EDOMAIN
 * or DAMPER_ENOCONV.
 */
int	damper_split(const struct damper *, double v, struct damper_state *);

/*
 * The Newtonian split (6.4), (6.5) in closed form (tau_y is ignored):
 *     p' = 12 eta v (W - ho) / ((N - 1) hi^3 + 2 ho^3),
 *     Qi = p' b hi^3/(12 eta),  Qo = p' b ho^3/(12 eta) + b ho v/2,
 *     tau_w = p' ho/2 - eta v/ho,
 * and (6.8).  This is f0, the force with the field off.  Returns as
 * damper_split().
 */
int	damper_newtonian(const struct damper *, double v,
	    struct damper_state *);

/*
 * The dissertation's design force under equal flows (6.1), (6.2): each
 * gap carries Q = b W v/(N + 1) and p' is that of a slit with both walls
 * still (as (6.2) takes it from (3.21); here the exact cubic instead), of
 * gap h = hi (ho when N = 1, which has outer gaps only); then
 *     f = N p' l (t + h) b.
 * For a Newtonian fluid and hi = ho this differs from (6.8) by exactly
 * the wall-stress term 2 tau_w l b.  *dpdx may be NULL.  Returns as
 * damper_split() (v = 0: f = 0 and DAMPER_STATIC).
 */
int	damper_force_equal(const struct damper *, double v, double *f,
	    double *dpdx);

/* One complete cycle of a loop (between two upward zero crossings). */
struct damper_cycle {
	double t_start;	/* time of the upward zero crossing, s */
	double period;	/* to the next one, s */
	double amp;	/* (max x - min x)/2 over the cycle, m */
	double wd;	/* energy dissipated, the loop integral of f dx, J */
	double c_eq;	/* wd period/(2 pi^2 amp^2) (6.11), N s/m */
	double f_max, f_min;	/* extreme forces in the cycle, N */
};

/* What damper_cycles() found besides the complete cycles. */
struct damper_cycles_info {
	double mean;	/* mean of x removed before the crossings, m */
	size_t ncross;	/* upward crossings found */
	double t_first;	/* time of the first crossing (NAN if none): the
			   samples before it are a partial cycle */
	double t_last;	/* of the last: the samples after it are one */
	int head, tail;	/* 1 if there is a partial cycle there (some
			   samples before the first / after the last
			   crossing) */
};

/*
 * Split the n samples (t[i], x[i], f[i]) (t increasing) into cycles at
 * upward zero crossings of x - mean(x) and measure each complete cycle.
 * A crossing is where x - mean goes from < 0 to >= 0, at the time found
 * by linear interpolation (f is interpolated there too, so consecutive
 * cycles share their end points and the integrals tile the record); the
 * detector re-arms only once x - mean has fallen below -hyst (m, >= 0),
 * so noise about zero does not start extra cycles.  The loop integral is
 * the trapezoid rule over the samples, which is exact for a force
 * linear in x between samples.  Writes the first min(count, ncap) cycles
 * to cyc (ncap >= n/2 is always enough) and returns the count of
 * complete cycles; info may be NULL.
 */
size_t	damper_cycles(const double *t, const double *x, const double *f,
	    size_t n, double hyst, struct damper_cycle *cyc, size_t ncap,
	    struct damper_cycles_info *info);

/* the equivalent viscous damping (6.11), N s/m, from WD (J), Tp (s), A (m) */
double	damper_c_eq(double wd, double period, double amp);

/* Test motions (section 6.2-6.3 of the dissertation). */
enum damper_motion_kind {
	MOTION_SINE,		/* fixed period, amplitude growing linearly
				   from 0 at t = 0 to amp at t = duration */
	MOTION_TRIANGLE,	/* constant speed 4 amp/period between -amp
				   and amp, starting at 0 going up; field on
				   while x > 0, so it switches at mid-stroke */
	MOTION_RANDOM		/* smooth random motion: a Catmull-Rom
				   spline through seeded random knots every
				   1/(2 fmax) s, within about +-amp */
};

struct damper_motion {
	enum damper_motion_kind kind;
	double rate;		/* samples per second, Hz */
	double period;		/* s (sine, triangle) */
	double amp;		/* m */
	double duration;	/* s */
	double fmax;		/* highest frequency of interest, Hz (random) */
	double field;		/* E when the field is on, kV/mm */
	uint64_t seed;		/* random: same seed, same record anywhere */
};

/*
 * Sample i >= 0 (t = i/rate) of the motion: *t (s), *x (m), *v (m/s, the
 * exact derivative of x) and *E (kV/mm: field while on).  The random
 * motion uses integer arithmetic for its random numbers and only +, -, *
 * and / on them (no libm), so it is the same to the last bit on every
 * IEEE machine.  Returns 0, or -1 when the motion's parameters are bad
 * (rate, period, duration, fmax <= 0, amp < 0, not finite).
 */
int	damper_motion_at(const struct damper_motion *, long i, double *t,
	    double *x, double *v, double *E);

/* number of samples from t = 0 to t = duration inclusive; -1 if that
 * is not a sensible number (more than 1e15) */
long	damper_motion_count(const struct damper_motion *);

#endif
