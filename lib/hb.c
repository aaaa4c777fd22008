/*
 * Herschel-Bulkley flow in a slit (hb.h; PHYSICS.md section 7).
 *
 * The general engine.  For a pressure gradient p' > 0 (p' < 0 is the
 * mirror image x -> -x) and a stress t0 = tau(0) the stress is
 * tau(y) = t0 - p'y, so |tau| = tau_y at y1 = (t0 - tau_y)/p' and
 * y2 = (t0 + tau_y)/p', and with c = 1/n the shear rate is
 *   (p'(y1 - y)/K)^c below y1,  0 between,  -(p'(y - y2)/K)^c above y2.
 * Over [0, h] each layer integrates in closed form: with G the shear rate
 * at the wall of a layer of thickness z ending on a real edge,
 *   integral of gamma        G z/(c + 1)
 *   integral of (h-y) gamma  (lower layer) G (h - y1) y1/(c+1) + G y1^2/(c+2)
 *                            (upper layer) G z^2/((c+1)(c+2))
 * and an edge outside [0, h] (no plug in the gap: the wall drags the
 * fluid harder than the pressure) gives the same integrals cut off at
 * the far wall, written with hb_e1(), hb_e2(), hb_tb() so that nothing
 * cancels when the edge is far away.  The two conditions are
 *   F1 = integral of gamma - U = 0            (u(h) = U, u(0) = 0)
 *   F2 = b * integral of (h - y) gamma - Q = 0 (the flow rate)
 * and since d tau/dy = -p' is constant their Jacobian follows by parts
 * from the same integrals and the wall shear rates g0, gh:
 *   dA0/dt0 = (g0 - gh)/p'      dA0/dp' = (h gh - A0)/p'
 *   dA1/dt0 = (h g0 - A0)/p'    dA1/dp' = (h A0 - 2 A1)/p'.
 * So one evaluation costs two powers, and Newton on (p', t0) (flow2.h)
 * from the Bingham slit at the nominal shear rate takes a few of them.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>

#include "flow2.h"
#include "hb.h"
#include "roots.h"
#include "slit.h"

#define TOL_OK		1e-12
#define TOL_MATCH	1e-12
/* the match of a flow that no yield stress changes (no plug forms at
 * any): the forward solve of such a flow at a yield stress of thousands
 * of pascals, a fraction of a pascal below the stress, is fixed only to
 * about 1e-10 of it */
#define TOL_NOPLUG	1e-8

/* Gauss-Legendre, 12 points on [0, 1]: half the nodes and their weights
 * (the rule is symmetric about 1/2) */
static const double gl12[6][2] = {
	{ 0.009219682876640347, 0.023587668193255786 },
	{ 0.047941371814762601, 0.053469662997659213 },
	{ 0.11504866290284765, 0.080039164271673152 },
	{ 0.20634102285669129, 0.10158371336153299 },
	{ 0.31608425050090988, 0.11674626826917742 },
	{ 0.43738329574426554, 0.12457352290670136 },
};

/* the pieces of one canonical evaluation (p' >= 0) */
struct pieces {
	double A0, A1;		/* integrals of gamma and (h - y) gamma */
	double sA0, sA1;	/* sums of the magnitudes of their terms */
	double g0, gh;		/* gamma at y = 0 and y = h */
	double y1, y2;		/* edges, unclipped (+-inf for p' = 0) */
	double dA0[2], dA1[2];	/* d/dp', d/dt0 */
};

struct ctx {
	const struct hb_slit *s;
	double c;		/* 1/n */
	double Q;
};

struct pctx {
	struct hb_slit s;
	double dpdx, Q;
	double th;		/* warm start of the inner solve */
	int bad;
	int lnK;		/* the unknown: ln K, else tau_y */
};

static int	bad_hb(const struct hb_slit *);
static void	pieces(const struct hb_slit *, double, double, double,
		    struct pieces *);
static int	fn(double, double, struct flow2_eval *, void *);
static void	mkstate(const struct hb_slit *, double, double,
		    struct hb_state *);
static void	no_flow(const struct hb_slit *, double, struct hb_state *);
static int	at_p(const struct hb_slit *, double, double, struct hb_state *,
		    double *, double *);
static double	q_of(double, void *);
static int	inverse_start(const struct hb_slit *, double, double, int,
		    int *, double *, struct pctx *);

double
hb_e1(double m, double x)
{
	if (x >= 1)
		return 1;
	return -expm1(m * log1p(-x));
}

/* m(m-1) times the integral over [0, x] of (x - s)(1 - s)^(m-2) */
double
hb_e2(double m, double x)
{
	double s, t, sum = 0;
	int i, k;

	if (x > 0.5)
		return m * x - hb_e1(m, x);
	for (i = 0; i < 6; i++)
		for (k = 0; k < 2; k++) {
			t = k ? 1 - gl12[i][0] : gl12[i][0];
			s = x * t;
			sum += gl12[i][1] * (x - s) * exp((m - 2) * log1p(-s));
		}
	return m * (m - 1) * x * sum;
}

double
hb_tb(double c, double x)
{
	double s, t, sum = 0, u;
	int i, k;

	if (x > 0.5) {
		u = 1 - x;
		return 1 / ((c + 1) * (c + 2)) - pow(u, c + 1) *
		    (1 / (c + 1) - u / (c + 2));
	}
	for (i = 0; i < 6; i++)
		for (k = 0; k < 2; k++) {
			t = k ? 1 - gl12[i][0] : gl12[i][0];
			s = x * t;
			sum += gl12[i][1] * s * exp(c * log1p(-s));
		}
	return x * sum;
}

double
hb_eta_equiv(double K, double n, double gamma)
{
	if (n == 1)
		return K;
	if (gamma == 0 || !isfinite(gamma))
		return NAN;
	return K * pow(fabs(gamma), n - 1);
}

void
hb_bingham_slit(const struct hb_slit *s, double eta, struct slit *b)
{
	b->U = s->U;
	b->tau_y = s->tau_y;
	b->eta = eta;
	b->h = s->h;
	b->b = s->b;
}

static int
bad_hb(const struct hb_slit *s)
{
	return !(isfinite(s->U) && s->tau_y >= 0 && isfinite(s->tau_y) &&
	    s->K > 0 && isfinite(s->K) && s->n > 0 && isfinite(s->n) &&
	    s->n <= 1e3 && s->n >= 1e-3 &&
	    s->h > 0 && isfinite(s->h) && s->b > 0 && isfinite(s->b));
}

int
hb_check(const struct hb_slit *s)
{
	return bad_hb(s) ? SLIT_EDOMAIN : SLIT_OK;
}

/* the layers at p' = p >= 0, tau(0) = t0 */
static void
pieces(const struct hb_slit *s, double c, double p, double t0,
    struct pieces *o)
{
	double h = s->h, K = s->K, ty = s->tau_y, G, z, x, v, Fp, c1, c2;
	int uni;

	c1 = c + 1;
	c2 = c + 2;
	o->A0 = o->A1 = o->sA0 = o->sA1 = o->g0 = o->gh = 0;
	uni = p == 0 || p * h <= 1e-9 * (fabs(t0) - ty);
	if (uni) {
		/* uniform stress (or so nearly, against the stress's excess
		 * over the yield, that the layers are the uniform shear to
		 * 1e-9): the Jacobian of p' = 0 */
		if (t0 > ty)
			o->y1 = o->y2 = INFINITY;
		else if (t0 < -ty)
			o->y1 = o->y2 = -INFINITY;
		else {
			o->y1 = -INFINITY;
			o->y2 = INFINITY;
		}
		Fp = G = 0;
		if (fabs(t0) > ty) {
			v = (fabs(t0) - ty) / K;
			G = pow(v, c);
			Fp = c * G / (v * K);
		}
		if (p == 0) {
			G = t0 > 0 ? G : -G;
			o->g0 = o->gh = fabs(t0) > ty ? G : 0;
			o->A0 = h * o->g0;
			o->A1 = 0.5 * h * h * o->g0;
			o->sA0 = fabs(o->A0);
			o->sA1 = fabs(o->A1);
		}
		o->dA0[0] = -0.5 * h * h * Fp;
		o->dA0[1] = h * Fp;
		o->dA1[0] = -h * h * h * Fp / 6;
		o->dA1[1] = 0.5 * h * h * Fp;
		if (p == 0)
			return;
	}
	o->y1 = (t0 - ty) / p;
	o->y2 = (t0 + ty) / p;
	if (o->y1 > 0) {
		/* the lower layer, gamma > 0 */
		G = pow((t0 - ty) / K, c);
		o->g0 = G;
		if (o->y1 <= h) {
			v = G * o->y1 / c1;
			o->A0 += v;
			o->sA0 += v;
			v = G * ((h - o->y1) * o->y1 / c1 + o->y1 * o->y1 / c2);
			o->A1 += v;
			o->sA1 += v;
		} else {
			x = h / o->y1;
			v = G * o->y1 * hb_e1(c1, x) / c1;
			o->A0 += v;
			o->sA0 += v;
			v = G * o->y1 * o->y1 * hb_e2(c2, x) / (c1 * c2);
			o->A1 += v;
			o->sA1 += v;
			o->gh = pow((t0 - ty - p * h) / K, c);
		}
	}
	if (o->y2 < h) {
		/* the upper layer, gamma < 0 */
		v = p * h - t0 - ty;	/* -tau(h) - tau_y */
		G = pow(v / K, c);
		z = v / p;
		o->gh = -G;
		if (o->y2 >= 0) {
			v = G * z / c1;
			o->A0 -= v;
			o->sA0 += v;
			v = G * z * z / (c1 * c2);
			o->A1 -= v;
			o->sA1 += v;
		} else {
			x = h / z;
			v = G * z * hb_e1(c1, x) / c1;
			o->A0 -= v;
			o->sA0 += v;
			v = G * z * z * hb_tb(c, x);
			o->A1 -= v;
			o->sA1 += v;
			o->g0 = -pow((-t0 - ty) / K, c);
		}
	}
	if (!uni) {
		o->dA0[0] = (h * o->gh - o->A0) / p;
		o->dA0[1] = (o->g0 - o->gh) / p;
		o->dA1[0] = (h * o->A0 - 2 * o->A1) / p;
		o->dA1[1] = (h * o->g0 - o->A0) / p;
	}
}

/* the two conditions at (p', tau(0)), mirrored to p' >= 0 */
static int
fn(double p, double t0, struct flow2_eval *ev, void *v)
{
	struct ctx *cx = v;
	const struct hb_slit *s = cx->s;
	struct pieces pc;
	double m = p < 0 ? -1 : 1;

	if (!isfinite(p) || !isfinite(t0))
		return -1;
	pieces(s, cx->c, m * p, m * t0, &pc);
	ev->F1 = m * pc.A0 - s->U;
	ev->s1 = pc.sA0 + fabs(s->U);
	ev->F2 = s->b * m * pc.A1 - cx->Q;
	ev->s2 = s->b * pc.sA1 + fabs(cx->Q);
	if (!(ev->s1 > 0))
		ev->s1 = DBL_MIN;
	if (!(ev->s2 > 0))
		ev->s2 = DBL_MIN;
	ev->J[0][0] = pc.dA0[0];
	ev->J[0][1] = pc.dA0[1];
	ev->J[1][0] = s->b * pc.dA1[0];
	ev->J[1][1] = s->b * pc.dA1[1];
	/* the rounding of p' and t0 themselves (t0 near +-tau_y with a thin
	 * layer: the excess t0 - tau_y is a small difference) */
	ev->r1 = fabs(ev->J[0][0] * p) + fabs(ev->J[0][1]) * (fabs(t0) +
	    s->tau_y);
	ev->r2 = fabs(ev->J[1][0] * p) + fabs(ev->J[1][1]) * (fabs(t0) +
	    s->tau_y);
	/* a scale that overflowed would make any residual 0 */
	return isfinite(ev->s1) && isfinite(ev->s2) && isfinite(ev->r1) &&
	    isfinite(ev->r2) ? 0 : -1;
}

static void
no_flow(const struct hb_slit *s, double dpdx, struct hb_state *st)
{
	st->type = SLIT_NO_FLOW;
	if (s->tau_y == 0) {
		st->dpdx = isnan(dpdx) ? 0 : dpdx;
		st->tau_w0 = st->tau_wh = 0;
	} else {
		st->dpdx = dpdx;
		st->tau_w0 = st->tau_wh = NAN;
	}
	st->y1 = 0;
	st->y2 = s->h;
	st->h_minus_y2 = 0;
	st->gamma_w0 = st->gamma_wh = 0;
}

/* the state of a solved (p', tau(0)) */
static void
mkstate(const struct hb_slit *s, double p, double t0, struct hb_state *st)
{
	struct pieces pc;
	double m = p < 0 ? -1 : 1, h = s->h, y1, y2;

	pieces(s, 1 / s->n, m * p, m * t0, &pc);
	st->dpdx = p;
	st->tau_w0 = t0;
	st->tau_wh = p * h - t0;
	st->gamma_w0 = m * pc.g0;
	st->gamma_wh = m * pc.gh;
	y1 = pc.y1;
	y2 = pc.y2;
	if (s->tau_y == 0 || y1 >= h || y2 <= 0) {
		st->type = SLIT_NO_PLUG;
		st->y1 = st->y2 = st->h_minus_y2 = NAN;
		return;
	}
	if (y1 > 0 && y2 < h)
		st->type = SLIT_PLUG_DETACHED;
	else if (y1 > 0)
		st->type = SLIT_PLUG_AT_MOVING_WALL;
	else if (y2 < h)
		st->type = SLIT_PLUG_AT_FIXED_WALL;
	else {
		no_flow(s, p, st);
		return;
	}
	st->y1 = y1 > 0 ? y1 : 0;
	st->y2 = y2 < h ? y2 : h;
	st->h_minus_y2 = y2 < h ? (m * p * h - m * t0 - s->tau_y) /
	    (m * p) : 0;
}

/*
 * Fixed walls (U = 0): the stress is p'(h/2 - y) and Q(p') the closed
 * form of PHYSICS.md section 7 (for Q > 0; Q < 0 is its mirror): with
 * H = h/2, p'_y = tau_y/H, e = p' - p'_y, s0 = tau_y/p' and the sheared
 * layer y1 = H - s0 = H e/p',
 *   |Q| = (2b/(c + 1)) (p'/K)^c y1^(c+1) (s0 + k y1),   k = (c+1)/(c+2).
 * ln Q is nearly linear in x = ln e, its slope
 *   d ln Q/dx = c + s0/H - (1 - k) s0 y1/(H (s0 + k y1))
 * between c (the power law, s0 = 0) and c + 1 (at the yield), so Newton
 * in x converges from the power law's e, until ln Q is right to its
 * rounding.  *p, or -1 if it does not converge.
 */
static int
fixed_walls(const struct hb_slit *s, double Q, double *p)
{
	double c = 1 / s->n, k = (c + 1) / (c + 2), H = 0.5 * s->h, q = fabs(Q),
	    py = s->tau_y / H, lq, e, pp, s0, y1, a, l1, l2, x;
	int it;

	lq = log(q * (c + 1) / (2 * s->b));
	/* the power law: |Q| = (2b/(c + 2)) (e/K)^c H^(c+2) */
	e = s->K * pow(q * (c + 2) / (2 * s->b * H * H), s->n) / H;
	for (it = 0; it < 60 && e > 0 && isfinite(e); it++) {
		pp = py + e;
		s0 = s->tau_y / pp;
		y1 = H * e / pp;
		a = s0 + k * y1;
		l1 = c * log(pp * y1 / s->K);
		l2 = log(y1 * a);
		x = (l1 + l2 - lq) / (c + s0 / H - (1 - k) * s0 * y1 / (H *
		    a));
		e *= exp(-x);
		if (fabs(l1 + l2 - lq) <= 8 * DBL_EPSILON * (fabs(l1) +
		    fabs(l2) + fabs(lq)) || fabs(x) <= 1e-15) {
			*p = Q < 0 ? -(py + e) : py + e;
			return isfinite(*p) ? 0 : -1;
		}
	}
	return -1;
}

/*
 * A plug on a wall moves with that wall, so the one sheared layer, a
 * thick from the other wall, spans the speed |U| whatever tau_y:
 * k a^(c+1)/(c+1) = |U|, k = (p'/K)^c.  In the frame p' > 0 the plug is
 * on the fixed wall only with U < 0, and the flow is then b U a/(c+2); on
 * the sliding wall only with U > 0, the flow b U (h - a/(c+2)).  So the
 * flow gives a, a gives p' and the stress tau(0), all in closed form, and
 * the type whose plug holds (0 < a < h, the stress within the yield across
 * the plug: p'(h - a) <= 2 tau_y) is the solution (the two need
 * Q/(b h U) <= 1/(c+2) and >= (c+1)/(c+2): at most one can).  0 and
 * (*p, *t0), or -1.
 */
static int
wall_plug(const struct hb_slit *s, double Q, double *p, double *t0)
{
	double c = 1 / s->n, q = Q / (s->b * s->h * s->U), a, P, m;
	int fixed;

	if (s->U == 0 || !(s->tau_y > 0) || !isfinite(q))
		return -1;
	for (fixed = 0; fixed < 2; fixed++) {
		a = (c + 2) * s->h * (fixed ? q : 1 - q);
		if (!(a > 0 && a < s->h))
			continue;
		P = s->K * exp(s->n * (log((c + 1) * fabs(s->U)) - (c + 1) *
		    log(a)));
		if (!(P * (s->h - a) <= 2 * s->tau_y) || !isfinite(P))
			continue;
		m = (fixed ? -1 : 1) * (s->U > 0 ? 1 : -1);
		*p = m * P;
		*t0 = m * (fixed ? P * (s->h - a) - s->tau_y : s->tau_y + P *
		    a);
		return 0;
	}
	return -1;
}

int
hb_dpdx(const struct hb_slit *s, double Q, struct hb_state *st)
{
	struct slit bs;
	struct slit_state bst;
	struct flow2_eval ev;
	struct ctx cx;
	double g, p0, t0, p, t, S, ps, ts, v, e1;

	if (bad_hb(s) || !isfinite(Q))
		return SLIT_EDOMAIN;
	if (Q == 0 && s->U == 0) {
		no_flow(s, NAN, st);
		return SLIT_OK;
	}
	cx.s = s;
	cx.c = 1 / s->n;
	cx.Q = Q;
	/* (n = 1 is the Bingham slit: the start below, exact) */
	if (s->U == 0 && s->n != 1 && fixed_walls(s, Q, &p) == 0) {
		/* ln Q is right to its rounding; if the general evaluation
		 * agrees, one Newton step on F2 along tau(0) = p'h/2 (as
		 * flow2_solve() takes its last), which F2's own rounding
		 * leaves closer to the root than that of ln Q for c << 1.
		 * (A flow too small for it, p' the yield's to every digit,
		 * stands on the closed form.) */
		if (fn(p, 0.5 * p * s->h, &ev, &cx) == 0 &&
		    flow2_resid(&ev) <= TOL_OK) {
			t = -ev.F2 / (ev.J[1][0] + 0.5 * s->h * ev.J[1][1]);
			if (fabs(t) <= 1e-9 * (fabs(p) - 2 * s->tau_y / s->h))
				p += t;
		}
		mkstate(s, p, 0.5 * p * s->h, st);
		return SLIT_OK;
	}
	/* the start: a plug on a wall in closed form, or the Bingham slit
	 * at the nominal shear rate */
	S = 0.5 * s->b * s->h * s->U;
	g = 6 * fabs(Q - S) / (s->b * s->h * s->h) + fabs(s->U) / s->h;
	hb_bingham_slit(s, hb_eta_equiv(s->K, s->n, g), &bs);
	/* the stress scale tau_y + K g^n */
	ts = s->tau_y + (isfinite(bs.eta) ? g * bs.eta : s->K * pow(g, s->n));
	p0 = t0 = NAN;
	if ((s->n == 1 || wall_plug(s, Q, &p0, &t0) != 0) &&
	    slit_dpdx_start(&bs, Q, &bst) == SLIT_OK) {
		p0 = bst.dpdx;
		t0 = bst.tau_w0;
		/* once more at that flow's own wall shear rate (the
		 * Bingham slit costs little beside a Newton step) */
		v = 0;
		if (bst.type != SLIT_NO_FLOW && isfinite(bst.tau_w0) &&
		    isfinite(bst.tau_wh))
			v = (fabs(bst.tau_w0) > fabs(bst.tau_wh) ?
			    fabs(bst.tau_w0) : fabs(bst.tau_wh)) - s->tau_y;
		if (v > 0 && s->n != 1) {
			/* (not beyond a factor 1e3: at n >> 1 a stress excess
			 * of a few roundings makes viscosities of 1e175) */
			e1 = bs.eta;
			bs.eta = hb_eta_equiv(s->K, s->n, v / bs.eta);
			if (bs.eta > 1e-3 * e1 && bs.eta < 1e3 * e1 &&
			    slit_dpdx_start(&bs, Q, &bst) == SLIT_OK &&
			    isfinite(bst.dpdx) && isfinite(bst.tau_w0)) {
				p0 = bst.dpdx;
				t0 = bst.tau_w0;
			} else
				bs.eta = e1;
		}
	}
	if (!isfinite(p0))
		p0 = 12 * bs.eta * (Q - S) / (s->b * s->h * s->h * s->h);
	if (!isfinite(t0))
		t0 = 0.5 * p0 * s->h;
	if (!isfinite(p0) || !isfinite(t0))
		p0 = t0 = 0;
	ps = flow2_pscale(p0, 2 * ts / s->h);
	if (!(ts > 0))
		ts = ps = 1;
	/* the residual is that of the last evaluation, at the solution */
	if (flow2_solve(fn, &cx, p0, t0, ps, ts, &p, &t, &ev) != FLOW2_OK ||
	    !(flow2_resid(&ev) <= TOL_OK)) {
		if (flow2_solve_nested(fn, &cx, p0, t0, ps, ts, &p, &t, &ev) !=
		    FLOW2_OK || !(flow2_resid(&ev) <= TOL_OK))
			return SLIT_ENOCONV;
	}
	mkstate(s, p, t, st);
	return SLIT_OK;
}

/* the state at a given p' and its flow rate; 0 or -1 */
static int
at_p(const struct hb_slit *s, double p, double th0, struct hb_state *st,
    double *Q, double *th)
{
	struct flow2_eval ev;
	struct ctx cx;
	double ts, t;

	cx.s = s;
	cx.c = 1 / s->n;
	cx.Q = 0;
	if (p == 0 && s->U == 0) {
		no_flow(s, 0, st);
		*Q = 0;
		return 0;
	}
	ts = fabs(p) * s->h / 2 + s->tau_y + s->K * pow(fabs(s->U) / s->h,
	    s->n);
	if (!(ts > 0) || !isfinite(ts))
		ts = 1;
	if (isnan(th0))
		th0 = 0.5 * p * s->h;
	if (flow2_solve_th(fn, &cx, p, th0, ts, &t, &ev) != FLOW2_OK)
		return -1;
	if (th != NULL)
		*th = t;
	*Q = ev.F2;	/* F2 = b A1 - 0 */
	mkstate(s, p, t, st);
	if (s->U == 0 && s->tau_y > 0 && fabs(p) * s->h <= 2 * s->tau_y) {
		no_flow(s, p, st);
		*Q = 0;
	}
	return 0;
}

int
hb_solve_Q(const struct hb_slit *s, double dpdx, double *Q,
    struct hb_state *st)
{
	*Q = NAN;
	if (bad_hb(s) || !isfinite(dpdx))
		return SLIT_EDOMAIN;
	if (at_p(s, dpdx, NAN, st, Q, NULL) != 0)
		return SLIT_ENOCONV;
	return SLIT_OK;
}

/*
 * What both inverses do first: the domain of w (the slit with the unknown
 * set to a harmless value), slit_wrong_sign(), and the problem in the
 * frame mirrored to p' >= 0 in *pc (p' = |dpdx|, its U), *q the flow rate
 * in that frame.  SLIT_OK, SLIT_EDOMAIN or SLIT_ELOW.
 */
static int
inverse_start(const struct hb_slit *w, double Q, double dpdx, int lnK,
    int *d0, double *q, struct pctx *pc)
{
	int e;

	if (bad_hb(w) || !isfinite(Q) || !isfinite(dpdx))
		return SLIT_EDOMAIN;
	if ((e = slit_wrong_sign(Q, 0.5 * w->b * w->h * w->U, dpdx, d0)) !=
	    SLIT_OK)
		return e;
	pc->s = *w;
	pc->s.U = dpdx < 0 ? -w->U : w->U;
	pc->dpdx = fabs(dpdx);
	pc->Q = 0;
	pc->th = NAN;
	pc->bad = 0;
	pc->lnK = lnK;
	*q = dpdx < 0 ? -Q : Q;
	return SLIT_OK;
}

/* Q(x) - Q at the measured p', x = ln K or tau_y */
static double
q_of(double x, void *v)
{
	struct pctx *pc = v;
	struct hb_state st;
	double Q, th;

	if (pc->lnK)
		pc->s.K = exp(x);
	else
		pc->s.tau_y = x;
	if (at_p(&pc->s, pc->dpdx, pc->th, &st, &Q, &th) != 0) {
		pc->bad = 1;
		return NAN;
	}
	pc->th = th;
	return Q - pc->Q;
}

/*
 * At fixed p' > 0 (mirrored) Q falls with tau_y from the power-law flow
 * Q0 to the flow with the plug on a wall, reached at tau_y* = p'(h - a)/2
 * with the wall layer a = ((c + 1)|U|/k)^(1/(c+1)), k = (p'/K)^c, and
 * constant beyond; with |U| >= k h^(c+1)/(c+1) there is no plug for any
 * tau_y and Q = Q0 (cf. slit_solve_tau_y()), matched to TOL_NOPLUG.
 */
int
hb_solve_tau_y(const struct hb_slit *s, double Q, double dpdx,
    double *tau_y, struct hb_state *st)
{
	struct pctx pc;
	struct hb_slit w = *s;
	double p, U, q, c, k, a, Uc, ts, Q0, Qinf, sc, S, ty, f0, f1;
	int e, d0, noplug;

	*tau_y = NAN;
	w.tau_y = 0;
	if ((e = inverse_start(&w, Q, dpdx, 0, &d0, &q, &pc)) != SLIT_OK)
		return e;
	p = pc.dpdx;
	U = pc.s.U;
	c = 1 / s->n;
	S = 0.5 * s->b * s->h * U;
	Q0 = q_of(0, &pc);
	if (pc.bad)
		return SLIT_ENOCONV;
	k = pow(p / s->K, c);
	Uc = p == 0 ? 0 : k * pow(s->h, c + 1) / (c + 1);
	noplug = p == 0 || fabs(U) >= Uc;
	sc = (noplug ? TOL_NOPLUG : TOL_MATCH) * (fabs(S) + fabs(Q0 - S) +
	    fabs(q));
	if (q > Q0 + sc)
		return SLIT_ELOW;
	if (noplug) {
		if (q < Q0 - sc)
			return slit_too_high(d0, dpdx);
		*tau_y = 0;
		hb_solve_Q(&w, dpdx, &Q0, st);
		return SLIT_ENOTUNIQUE;
	}
	/* the plug on a wall (wall_plug()): on the sliding wall for U > 0,
	 * the fixed one for U < 0, the layer a spanning |U| */
	a = pow((c + 1) * fabs(U) / k, 1 / (c + 1));
	ts = p * (s->h - a) / 2;
	Qinf = s->b * U * (U > 0 ? s->h - a / (c + 2) : a / (c + 2));
	if (q >= Q0 - sc) {
		*tau_y = 0;
		hb_solve_Q(&w, dpdx, &Q0, st);
		/* (every tau_y fits where the plug's flow matches too: the
		 * yield stress moves the flow by less than the tolerance) */
		return q <= Qinf + sc ? SLIT_ENOTUNIQUE : SLIT_OK;
	}
	if (q < Qinf - sc)
		return slit_too_high(d0, dpdx);
	if (q <= Qinf + sc) {
		*tau_y = w.tau_y = ts;
		hb_solve_Q(&w, dpdx, &Q0, st);
		return SLIT_ENOTUNIQUE;
	}
	pc.Q = q;
	pc.th = NAN;
	f0 = Q0 - q;
	f1 = Qinf - q;
	if (root_brent_fab(q_of, &pc, 0, f0, ts, f1, 0, 200, &ty) !=
	    ROOT_OK || pc.bad)
		return SLIT_ENOCONV;
	*tau_y = w.tau_y = ty;
	if (hb_solve_Q(&w, dpdx, &Q0, st) != SLIT_OK)
		return SLIT_ENOCONV;
	return SLIT_OK;
}

/*
 * At fixed p' > 0 (mirrored), tau_y and U, Q falls with K from infinity
 * (or b h U for U > 0, 0 for U <= 0, when the plug would fill the gap
 * with no shear: h <= 2 tau_y/p') to the Couette flow S = b h U/2 as
 * K -> infinity.  With U = 0, Q is proportional to K^(-1/n).
 */
int
hb_solve_K(const struct hb_slit *s, double Q, double dpdx, double *K,
    struct hb_state *st)
{
	struct pctx pc;
	struct hb_slit w = *s;
	double p, U, q, S, sig, Q0, sc, Q1, lo, hi, flo, fhi, x;
	int e, d0;

	*K = NAN;
	w.K = 1;
	if ((e = inverse_start(&w, Q, dpdx, 1, &d0, &q, &pc)) != SLIT_OK)
		return e;
	p = pc.dpdx;
	U = pc.s.U;
	S = 0.5 * s->b * s->h * U;
	if (p == 0) {
		sc = TOL_MATCH * (fabs(S) + fabs(q));
		if (q > S + sc)
			return SLIT_ELOW;
		if (q < S - sc)
			return slit_too_high(d0, dpdx);
		hb_solve_Q(&w, dpdx, &Q1, st);
		return SLIT_ENOTUNIQUE;
	}
	sig = s->h - 2 * s->tau_y / p;
	Q0 = sig > 0 ? INFINITY : U > 0 ? s->b * s->h * U : 0;
	if (sig <= 0 && U == 0 && q == 0) {
		hb_solve_Q(&w, dpdx, &Q1, st);
		return SLIT_ENOTUNIQUE;
	}
	if (q >= Q0)
		return SLIT_ELOW;
	if (q <= S)
		return slit_too_high(d0, dpdx);
	if (U == 0) {
		Q1 = q_of(0, &pc);
		if (pc.bad || !(Q1 > 0))
			return SLIT_ENOCONV;
		x = pow(Q1 / q, s->n);
	} else {
		pc.Q = q;
		/* q_of() is NaN once pc.bad, which ends a march */
		lo = hi = 0;
		flo = fhi = q_of(0, &pc);
		if (fhi > 0)
			root_widen(q_of, &pc, &lo, &flo, &hi, &fhi, 1, 1.4,
			    1, 400);
		if (flo < 0)
			root_widen(q_of, &pc, &hi, &fhi, &lo, &flo, 1, -1.4,
			    1, 400);
		if (pc.bad || root_brent_fab(q_of, &pc, lo, flo, hi, fhi,
		    0, 200, &x) != ROOT_OK || pc.bad)
			return SLIT_ENOCONV;
		x = exp(x);
	}
	*K = w.K = x;
	if (hb_solve_Q(&w, dpdx, &Q1, st) != SLIT_OK)
		return SLIT_ENOCONV;
	return SLIT_OK;
}

void
hb_profile_at(const struct hb_slit *s, const struct hb_state *st, double y,
    double *u, double *tau, double *gamma)
{
	double p = st->dpdx, t0 = st->tau_w0, m, U, c, K = s->K, ty = s->tau_y;
	double h = s->h, y1, y2, kk, z, uu, tt, gg, v;

	if (!(y >= 0 && y <= h)) {
		uu = tt = gg = NAN;
		goto out;
	}
	if (st->type == SLIT_NO_FLOW) {
		uu = gg = 0;
		tt = isnan(t0) ? NAN : t0 - p * y;
		goto out;
	}
	tt = t0 - p * y;
	c = 1 / s->n;
	v = fabs(tt) - ty;
	gg = v > 0 ? (tt > 0 ? 1 : -1) * pow(v / K, c) : 0;
	if (p == 0) {
		uu = s->U * (y / h);
		goto out;
	}
	m = p < 0 ? -1 : 1;
	p *= m;
	t0 *= m;
	U = m * s->U;
	y1 = (t0 - ty) / p;
	y2 = (t0 + ty) / p;
	kk = pow(p / K, c);
	/* a layer from the wall it is attached to; a layer across the gap
	 * (its edge outside) from the nearer wall */
	if (y1 > 0 && y <= y1) {
		if (y1 > h && y > h / 2)
			uu = U - kk * pow(y1 - y, c + 1) * hb_e1(c + 1, (h -
			    y) / (y1 - y)) / (c + 1);
		else
			uu = kk * pow(y1, c + 1) * hb_e1(c + 1, y / y1) /
			    (c + 1);
	} else if (y2 < h && y >= y2) {
		z = h - y2;
		if (y2 < 0 && y < h / 2)
			uu = -kk * pow(y - y2, c + 1) * hb_e1(c + 1, y / (y -
			    y2)) / (c + 1);
		else
			uu = U + kk * pow(z, c + 1) * hb_e1(c + 1, (h - y) /
			    z) / (c + 1);
	} else if (y1 <= 0)
		uu = 0;		/* the plug on the fixed wall (or across) */
	else if (y2 >= h)
		uu = U;		/* on the moving wall */
	else
		uu = kk * pow(y1, c + 1) / (c + 1);
	uu *= m;
out:
	if (u != NULL)
		*u = uu;
	if (tau != NULL)
		*tau = tt;
	if (gamma != NULL)
		*gamma = gg;
}

double
hb_residual(const struct hb_slit *s, double Q, const struct hb_state *st)
{
	struct flow2_eval ev;
	struct ctx cx;
	struct hb_state chk;

	if (isnan(Q) || isnan(s->U))
		return NAN;
	if (st->type == SLIT_NO_FLOW)
		return Q == 0 && s->U == 0 ? 0 : INFINITY;
	cx.s = s;
	cx.c = 1 / s->n;
	cx.Q = Q;
	if (fn(st->dpdx, st->tau_w0, &ev, &cx) != 0)
		return INFINITY;
	mkstate(s, st->dpdx, st->tau_w0, &chk);
	if (chk.type != st->type)
		return INFINITY;
	return flow2_resid(&ev);
}
