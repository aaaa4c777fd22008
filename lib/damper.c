/*
 * The mixed-mode parallel-plate damper (PHYSICS.md section 3).  Frames and
 * signs are set out in damper.h; here every solve is done for v > 0 and
 * mirrored, since the problem is odd in v.
 *
 * The exact split.  With p' the same in every gap, the flows Qi(p') (both
 * walls still) and Qo(p') (case sliding at v) are the closed-form slit
 * profiles of slit_state_at(), each increasing in p' (strictly for the
 * outer gap, which always has a sheared layer when v != 0), so
 *     g(p') = (N - 1) Qi(p') + 2 Qo(p') - b W v
 * has exactly one root.  A yield stress only lowers each gap's flow at a
 * given p', so the Newtonian root is a lower bound; for the upper bound,
 * the cubic and the quintic give P < 1 + 3T (- V), i.e. a Bingham gap
 * needs less than 3 tau_y/h more than the Newtonian p' for the same flow.
 * Both ends are evaluated, not trusted: the bracket is widened if the
 * bound should ever fail.  Brent then converges in about ten evaluations.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "damper.h"
#include "roots.h"
#include "slit.h"

/* the random motion must be the same on every machine: no fused
 * multiply-adds (gcc in ISO C mode never contracts; clang needs telling) */
#ifdef __clang__
#pragma STDC FP_CONTRACT OFF
#endif

#define PI	3.14159265358979323846

/* accept a split whose continuity residual is below this */
#define TOL_SPLIT	1e-9

struct split_arg {
	struct slit in, out;	/* an inner and an outer gap */
	double nin;		/* N - 1 */
	double Qtot;		/* b W v, m^3/s */
	int neval;
};

static int	bad_damper(const struct damper *);
static void	static_state(const struct damper *, struct damper_state *);
static void	mirror(struct damper_state *);
static double	newtonian_dpdx(const struct damper *, double);
static double	split_g(double, void *);
static int	split_root(const struct damper *, double, struct damper_state *);
static double	rd(double);
static double	knot(const struct damper_motion *, long);
static uint64_t	mix64(uint64_t);
static double	unit_random(uint64_t, long, int);
static void	motion_sine(const struct damper_motion *, double, double *,
		    double *, double *);
static void	motion_triangle(const struct damper_motion *, double, double *,
		    double *, double *);
static void	motion_random(const struct damper_motion *, double, double *,
		    double *);

static int
bad_damper(const struct damper *d)
{
	if (d->plates < 1 || d->plates % 2 == 0)
		return 1;
	if (d->plates > 1 && !(d->hi > 0 && isfinite(d->hi)))
		return 1;
	return !(d->thick > 0 && isfinite(d->thick) && d->l > 0 &&
	    isfinite(d->l) && d->b > 0 && isfinite(d->b) && d->ho > 0 &&
	    isfinite(d->ho) && d->eta > 0 && isfinite(d->eta) &&
	    d->tau_y >= 0 && isfinite(d->tau_y));
}

int
damper_check(const struct damper *d)
{
	return bad_damper(d) ? DAMPER_EDOMAIN : DAMPER_OK;
}

const char *
damper_strerror(int e)
{
	switch (e) {
	case DAMPER_OK:
		return "ok";
	case DAMPER_STATIC:
		return "at rest: the force is not determined by the motion";
	case DAMPER_EDOMAIN:
		return "parameter out of range";
	case DAMPER_ENOCONV:
		return "the gap-flow split did not converge (numerical failure)";
	}
	return "unknown error";
}

double
damper_width(const struct damper *d)
{
	double nin = d->plates > 1 ? d->plates - 1 : 0;

	return d->plates * d->thick + (nin > 0 ? nin * d->hi : 0) +
	    2 * d->ho;
}

double
damper_Q_equal(const struct damper *d, double v)
{
	return d->b * damper_width(d) * v / (d->plates + 1);
}

double
damper_V(const struct damper *d)
{
	return (d->plates + 1) * d->ho / (2 * damper_width(d));
}

double
damper_tau_y_power(double alpha, double beta, double E)
{
	E = fabs(E);
	if (E == 0 && beta > 0)
		return 0;
	return alpha * pow(E, beta);
}

/* v = 0: at rest; with a yield stress the plug holds, p' undetermined */
static void
static_state(const struct damper *d, struct damper_state *st)
{
	double z = d->tau_y > 0 ? NAN : 0;

	st->Qi = d->plates > 1 ? 0 : NAN;
	st->Qo = 0;
	st->dpdx = z;
	st->tau_w = z;
	st->f = 0;
	st->type_i = st->type_o = SLIT_NO_FLOW;
	st->resid = 0;
	st->neval = 0;
}

/* the state of -v from that of v */
static void
mirror(struct damper_state *st)
{
	st->Qi = -st->Qi;
	st->Qo = -st->Qo;
	st->dpdx = -st->dpdx;
	st->tau_w = -st->tau_w;
	st->f = -st->f;
}

/* the root of (6.3) with (6.4), (6.5): p', Pa/m */
static double
newtonian_dpdx(const struct damper *d, double v)
{
	double hi3 = d->hi * d->hi * d->hi, ho3 = d->ho * d->ho * d->ho;
	double c = 2 * ho3 + (d->plates > 1 ? (d->plates - 1) * hi3 : 0);

	return 12 * d->eta * v * (damper_width(d) - d->ho) / c;
}

int
damper_newtonian(const struct damper *d, double v, struct damper_state *st)
{
	struct damper_state s;
	double p, W;

	if (bad_damper(d) || !isfinite(v))
		return DAMPER_EDOMAIN;
	if (v == 0) {
		struct damper n = *d;

		n.tau_y = 0;
		static_state(&n, st);
		return DAMPER_STATIC;
	}
	W = damper_width(d);
	p = newtonian_dpdx(d, v);
	s.Qi = d->plates > 1 ? p * d->b * d->hi * d->hi * d->hi /
	    (12 * d->eta) : NAN;
	s.Qo = p * d->b * d->ho * d->ho * d->ho / (12 * d->eta) +
	    d->b * d->ho * v / 2;
	s.dpdx = p;
	s.tau_w = p * d->ho / 2 - d->eta * v / d->ho;
	s.f = p * d->l * W * d->b - 2 * s.tau_w * d->l * d->b;
	s.type_i = d->plates > 1 ? SLIT_NO_PLUG : SLIT_NO_FLOW;
	s.type_o = SLIT_NO_PLUG;
	s.resid = 0;
	s.neval = 0;
	*st = s;
	return DAMPER_OK;
}

/* continuity residual at p' (m^3/s) */
static double
split_g(double p, void *arg)
{
	struct split_arg *a = arg;
	struct slit_state s;
	double qi = 0, qo;

	a->neval++;
	if (a->nin > 0)
		slit_state_at(&a->in, p, &s, &qi);
	slit_state_at(&a->out, p, &s, &qo);
	return a->nin * qi + 2 * qo - a->Qtot;
}

/* the split for v > 0, tau_y > 0, N > 1 */
static int
split_root(const struct damper *d, double v, struct damper_state *st)
{
	struct split_arg a;
	struct slit_state si, so;
	double lo, hi, glo, ghi, p, qi, qo, hmin, step;

	a.in.U = 0;
	a.out.U = v;
	a.in.tau_y = a.out.tau_y = d->tau_y;
	a.in.eta = a.out.eta = d->eta;
	a.in.b = a.out.b = d->b;
	a.in.h = d->hi;
	a.out.h = d->ho;
	a.nin = d->plates - 1;
	a.Qtot = d->b * damper_width(d) * v;
	a.neval = 0;

	lo = newtonian_dpdx(d, v);
	glo = split_g(lo, &a);
	hmin = d->hi < d->ho ? d->hi : d->ho;
	/* the bound above the Newtonian p', or, for a yield stress far
	 * below p''s rounding, a step that lo + step still tells apart */
	step = fmax(3 * d->tau_y / hmin, 4 * DBL_EPSILON * lo);
	if (glo > 0) {	/* rounding at a tiny tau_y: the root is below */
		hi = lo;
		ghi = glo;
		lo = 0;
		glo = split_g(lo, &a);
	} else {
		hi = lo + step;
		ghi = split_g(hi, &a);
		if (ghi < 0)	/* steps doubling from 2 step */
			root_widen(split_g, &a, &lo, &glo, &hi, &ghi, 1,
			    2 * step, 2, 60);
	}
	if (root_brent_fab(split_g, &a, lo, glo, hi, ghi, 0, 200, &p) !=
	    ROOT_OK)
		return DAMPER_ENOCONV;
	slit_state_at(&a.in, p, &si, &qi);
	slit_state_at(&a.out, p, &so, &qo);
	st->Qi = qi;
	st->Qo = qo;
	st->dpdx = p;
	st->tau_w = so.tau_wh;
	st->type_i = si.type;
	st->type_o = so.type;
	st->resid = fabs(a.nin * qi + 2 * qo - a.Qtot) / a.Qtot;
	st->neval = a.neval;
	return st->resid <= TOL_SPLIT ? DAMPER_OK : DAMPER_ENOCONV;
}

int
damper_split(const struct damper *d, double v, struct damper_state *st)
{
	struct slit o;
	struct slit_state so;
	double U, Qo;
	int r;

	if (bad_damper(d) || !isfinite(v))
		return DAMPER_EDOMAIN;
	if (d->tau_y == 0)
		return damper_newtonian(d, v, st);
	if (v == 0) {
		static_state(d, st);
		return DAMPER_STATIC;
	}
	U = fabs(v);
	if (d->plates == 1) {
		/* outer gaps only: continuity alone gives Qo */
		o.U = U;
		o.tau_y = d->tau_y;
		o.eta = d->eta;
		o.h = d->ho;
		o.b = d->b;
		Qo = d->b * damper_width(d) * U / 2;
		if (slit_dpdx(&o, Qo, &so) != SLIT_OK)
			return DAMPER_ENOCONV;
		st->Qi = NAN;
		st->Qo = Qo;
		st->dpdx = so.dpdx;
		st->tau_w = so.tau_wh;
		st->type_i = SLIT_NO_FLOW;
		st->type_o = so.type;
		st->resid = 0;
		st->neval = 0;
	} else if ((r = split_root(d, U, st)) != DAMPER_OK)
		return r;
	st->f = st->dpdx * d->l * damper_width(d) * d->b -
	    2 * st->tau_w * d->l * d->b;
	if (v < 0)
		mirror(st);
	return DAMPER_OK;
}

int
damper_force_equal(const struct damper *d, double v, double *f, double *dpdx)
{
	struct slit s;
	struct slit_state st;
	double h, p;

	if (bad_damper(d) || !isfinite(v))
		return DAMPER_EDOMAIN;
	if (v == 0) {
		*f = 0;
		if (dpdx)
			*dpdx = d->tau_y > 0 ? NAN : 0;
		return DAMPER_STATIC;
	}
	h = d->plates > 1 ? d->hi : d->ho;
	s.U = 0;
	s.tau_y = d->tau_y;
	s.eta = d->eta;
	s.h = h;
	s.b = d->b;
	if (slit_dpdx(&s, damper_Q_equal(d, v), &st) != SLIT_OK)
		return DAMPER_ENOCONV;
	p = st.dpdx;
	*f = d->plates * p * d->l * (d->thick + h) * d->b;
	if (dpdx)
		*dpdx = p;
	return DAMPER_OK;
}

double
damper_c_eq(double wd, double period, double amp)
{
	return wd * period / (2 * PI * PI * amp * amp);
}

/*
 * One pass for the mean, one for the crossings and the cycles between
 * them.  Crossing k lies between samples ik and ik + 1 at fraction fr of
 * that interval; x there is the mean exactly.
 */
size_t
damper_cycles(const double *t, const double *x, const double *f, size_t n,
    double hyst, struct damper_cycle *cyc, size_t ncap,
    struct damper_cycles_info *info)
{
	struct damper_cycle c;
	double mean = 0, xa, xb, fr, tc, fc, tprev = NAN;
	double wd = 0, xmax = 0, xmin = 0, fmax = 0, fmin = 0, xlast = 0;
	double flast = 0;
	size_t i, count = 0, ncross = 0;
	int armed = 0;

	for (i = 0; i < n; i++)
		mean += x[i];
	mean = n > 0 ? mean / (double)n : NAN;
	if (info) {
		info->mean = mean;
		info->t_first = info->t_last = NAN;
		info->head = info->tail = 0;
	}
	for (i = 0; i + 1 < n; i++) {
		xa = x[i] - mean;
		xb = x[i + 1] - mean;
		if (xa < -hyst)
			armed = 1;
		if (ncross > 0) {	/* inside a cycle: sample i is in it */
			wd += (flast + f[i]) / 2 * (x[i] - xlast);
			xlast = x[i];
			flast = f[i];
			if (x[i] > xmax)
				xmax = x[i];
			if (x[i] < xmin)
				xmin = x[i];
			if (f[i] > fmax)
				fmax = f[i];
			if (f[i] < fmin)
				fmin = f[i];
		}
		if (!(armed && xa < 0 && xb >= 0))
			continue;
		armed = 0;
		fr = -xa / (xb - xa);
		tc = t[i] + fr * (t[i + 1] - t[i]);
		fc = f[i] + fr * (f[i + 1] - f[i]);
		if (ncross > 0) {
			wd += (flast + fc) / 2 * (mean - xlast);
			c.t_start = tprev;
			c.period = tc - tprev;
			c.amp = (xmax - xmin) / 2;
			c.wd = wd;
			c.c_eq = damper_c_eq(wd, c.period, c.amp);
			c.f_max = fmax > fc ? fmax : fc;
			c.f_min = fmin < fc ? fmin : fc;
			if (count < ncap)
				cyc[count] = c;
			count++;
		} else if (info) {
			info->t_first = tc;
			info->head = 1;		/* sample 0 precedes it */
		}
		ncross++;
		tprev = tc;
		/* the next cycle starts at the crossing */
		wd = 0;
		xlast = mean;
		flast = fc;
		xmax = xmin = mean;
		fmax = fmin = fc;
	}
	if (info) {
		info->ncross = ncross;
		if (ncross > 0) {
			info->t_last = tprev;
			info->tail = 1;		/* sample n - 1 follows it */
		}
	}
	return count;
}

/* Test motions. */

long
damper_motion_count(const struct damper_motion *m)
{
	double k = m->duration * m->rate;

	if (!(k >= 0 && k < 1e15))
		return -1;
	/* duration 1 s at 1 kHz is 1001 samples, not 1000 by rounding */
	return (long)floor(k + 1e-9 * (k > 1 ? k : 1)) + 1;
}

int
damper_motion_at(const struct damper_motion *m, long i, double *t, double *x,
    double *v, double *E)
{
	double tt;

	if (!(m->rate > 0 && isfinite(m->rate) && m->duration > 0 &&
	    isfinite(m->duration) && m->amp >= 0 && isfinite(m->amp) &&
	    isfinite(m->field)) || i < 0)
		return -1;
	if (m->kind != MOTION_RANDOM && !(m->period > 0 &&
	    isfinite(m->period)))
		return -1;
	if (m->kind == MOTION_RANDOM && !(m->fmax > 0 && isfinite(m->fmax)))
		return -1;
	tt = (double)i / m->rate;
	*t = tt;
	*E = m->field;
	switch (m->kind) {
	case MOTION_SINE:
		motion_sine(m, tt, x, v, E);
		break;
	case MOTION_TRIANGLE:
		motion_triangle(m, tt, x, v, E);
		break;
	case MOTION_RANDOM:
		motion_random(m, tt, x, v);
		break;
	default:
		return -1;
	}
	return 0;
}

/* x = amp (t/duration) sin(2 pi t/period), v its derivative */
static void
motion_sine(const struct damper_motion *m, double t, double *x, double *v,
    double *E)
{
	double w = 2 * PI / m->period, rate = m->amp / m->duration;
	double s = sin(w * t), c = cos(w * t);

	(void)E;
	*x = rate * t * s;
	*v = rate * s + rate * t * w * c;
}

/* up from 0 to amp, down to -amp, up to 0; the field on while x > 0 */
static void
motion_triangle(const struct damper_motion *m, double t, double *x,
    double *v, double *E)
{
	double p = fmod(t, m->period) / m->period, s = 4 * m->amp / m->period;

	if (p < 0.25) {
		*x = 4 * m->amp * p;
		*v = s;
	} else if (p < 0.75) {
		*x = m->amp * (2 - 4 * p);
		*v = -s;
	} else {
		*x = m->amp * (4 * p - 4);
		*v = s;
	}
	if (!(*x > 0))
		*E = 0;
}

/* splitmix64's finaliser: a bijection that mixes every bit */
static uint64_t
mix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* the j-th uniform number in [0, 1) of knot k: counter-based, so any knot
 * can be computed alone and the record does not depend on the order */
static double
unit_random(uint64_t seed, long k, int j)
{
	uint64_t z = mix64(seed + UINT64_C(0x9e3779b97f4a7c15));

	z = mix64(z ^ ((uint64_t)k * 4 + (uint64_t)j));
	return (double)(z >> 11) * 0x1.0p-53;
}

/*
 * Every operation of the random motion goes through rd(): a rounded
 * double in memory, so that no compiler can fuse a product into a sum
 * (-ffp-contract=fast, FMA hardware) or keep excess precision (x87):
 * the record is the same to the last bit wherever it is made.
 */
static double
rd(double x)
{
	volatile double r = x;

	return r;
}

/* knot k: 0 for k <= 1 (start at rest at 0), else in [-amp, amp] with a
 * bell-shaped distribution (a sum of four uniforms) */
static double
knot(const struct damper_motion *m, long k)
{
	double s = 0;
	int j;

	if (k <= 1)
		return 0;
	for (j = 0; j < 4; j++)
		s = rd(s + unit_random(m->seed, k, j));
	return rd(rd(m->amp * rd(s - 2)) / 2);
}

/* Catmull-Rom spline through knots spaced dt = 1/(2 fmax) */
static void
motion_random(const struct damper_motion *m, double t, double *x, double *v)
{
	double dt = rd(1 / rd(2 * m->fmax)), u = rd(t / dt), s, y0, y1, y2, y3;
	double c1, c2, c3, p;
	long k;

	k = (long)floor(u);
	s = rd(u - (double)k);
	y0 = knot(m, k - 1);
	y1 = knot(m, k);
	y2 = knot(m, k + 1);
	y3 = knot(m, k + 2);
	c1 = rd(y2 - y0);
	c2 = rd(rd(rd(2 * y0) - rd(5 * y1)) + rd(rd(4 * y2) - y3));
	c3 = rd(rd(rd(3 * y1) - y0) + rd(y3 - rd(3 * y2)));
	/* x = y1 + s (c1 + s (c2 + s c3))/2 */
	p = rd(c2 + rd(s * c3));
	p = rd(c1 + rd(s * p));
	*x = rd(rd(2 * y1 + rd(s * p)) / 2);
	/* v = (c1 + s (2 c2 + 3 s c3))/(2 dt) */
	p = rd(rd(2 * c2) + rd(3 * rd(s * c3)));
	p = rd(c1 + rd(s * p));
	*v = rd(p / rd(2 * dt));
}
