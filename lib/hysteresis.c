/* Hysteretic damper models: see hysteresis.h. */
#include <math.h>
#include <string.h>

#include "hysteresis.h"
#include "lag.h"

#define MAXSUB	1000000L	/* sub-steps in one record step, at most */

const char *const hys_param_names[HYS_NP] = {
	"alpha", "c0", "c1", "k0", "k1", "f0", "gamma", "beta", "A", "n"
};
const char *const hys_kind_names[2] = { "bouc-wen", "spencer" };

static double	poly(const double *, double);
static void	rk4_sub(const struct hys_model *, struct hys_par *, int,
		    double *, double, double, double, double, double, double,
		    double, double, double, double);

static double
poly(const double *c, double u)
{
	return c[0] + u * (c[1] + u * c[2]);
}

void
hys_at(const struct hys_model *m, double u, struct hys_par *q)
{
	q->alpha = poly(m->p[HP_ALPHA], u);
	q->c0 = poly(m->p[HP_C0], u);
	q->c1 = poly(m->p[HP_C1], u);
	q->k0 = poly(m->p[HP_K0], u);
	q->k1 = poly(m->p[HP_K1], u);
	q->f0 = poly(m->p[HP_F0], u);
	q->gamma = poly(m->p[HP_GAMMA], u);
	q->beta = poly(m->p[HP_BETA], u);
	q->A = poly(m->p[HP_A], u);
	q->n = poly(m->p[HP_N], u);
}

void
hys_start(double s[HYS_NSTATE], double x)
{
	s[0] = 0;
	s[1] = x;
}

/* z' for a relative velocity w: one pow, since z |z|^(n-1) = sgn(z) |z|^n */
static double
zrate(const struct hys_par *q, double z, double w)
{
	double zn = z == 0 ? 0 : pow(fabs(z), q->n);
	double sz = z < 0 ? -zn : zn;

	return -q->gamma * fabs(w) * sz - q->beta * w * zn + q->A * w;
}

double
hys_rates(int kind, const struct hys_par *q, const double s[HYS_NSTATE],
    double x, double v, double ds[HYS_NSTATE])
{
	double yd;

	if (kind == HYS_BOUC_WEN) {
		ds[0] = zrate(q, s[0], v);
		ds[1] = 0;
		return q->c0 * v + q->k0 * x + q->alpha * s[0] + q->f0;
	}
	yd = (q->alpha * s[0] + q->c0 * v + q->k0 * (x - s[1])) /
	    (q->c0 + q->c1);
	ds[0] = zrate(q, s[0], v - yd);
	ds[1] = yd;
	return q->c1 * yd + q->k1 * x + q->f0;
}

double
hys_force(int kind, const struct hys_par *q, const double s[HYS_NSTATE],
    double x, double v)
{
	double ds[HYS_NSTATE];

	return hys_rates(kind, q, s, x, v, ds);
}

double
hys_max_rate(int kind, const struct hys_par *q, const double s[HYS_NSTATE],
    double v)
{
	double gb = fabs(q->gamma) + fabs(q->beta), az = fabs(s[0]);
	double zn1, rate, c, yd, w;

	/* |z| up to its bound (A / (gamma + beta))^(1/n) on a long stroke */
	if (q->gamma + q->beta > 0 && q->A > 0)
		az = fmax(az, pow(q->A / (q->gamma + q->beta), 1 / q->n));
	zn1 = q->n * pow(az, q->n - 1);
	if (kind == HYS_BOUC_WEN)
		return fabs(v) * gb * zn1;
	c = q->c0 + q->c1;
	yd = (q->alpha * s[0] + q->c0 * v) / c;
	w = fabs(v) + fabs(yd);
	rate = w * gb * zn1;
	rate += (fabs(q->A) + gb * az * zn1 / q->n) * fabs(q->alpha / c);
	rate += fabs(q->k0 / c);
	return rate;
}

/* one RK4 sub-step from tau to tau + hs inside a record step of length h */
static void
rk4_sub(const struct hys_model *m, struct hys_par *q, int varying, double *s,
    double tau, double hs, double h, double x0, double x1, double v0,
    double v1, double uf0, double u0, double u1)
{
	double k[4][HYS_NSTATE], st[HYS_NSTATE], c[4] = { 0, 0.5, 0.5, 1 };
	int i, j;

	for (i = 0; i < 4; i++) {
		double ti = tau + c[i] * hs, r = ti / h;
		double x = x0 + (x1 - x0) * r, v = v0 + (v1 - v0) * r;

		for (j = 0; j < HYS_NSTATE; j++)
			st[j] = i == 0 ? s[j] : s[j] + c[i] * hs * k[i - 1][j];
		if (varying)
			hys_at(m, lag_step(uf0, u0, u0 + (u1 - u0) * r, m->eta,
			    ti), q);
		(void)hys_rates(m->kind, q, st, x, v, k[i]);
	}
	for (j = 0; j < HYS_NSTATE; j++)
		s[j] += hs / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] +
		    k[3][j]);
}

int
hys_step(const struct hys_model *m, double s[HYS_NSTATE], double *uf,
    double h, double x0, double x1, double v0, double v1, double u0,
    double u1)
{
	struct hys_par q;
	double hs;
	int varying = !(*uf == u0 && u0 == u1);
	long i, n;

	if (!(h > 0))
		return 0;
	if ((n = hys_substeps(m, s, *uf, h, v0, v1)) < 0)
		return -1;
	hys_at(m, *uf, &q);
	hs = h / (double)n;
	for (i = 0; i < n; i++)
		rk4_sub(m, &q, varying, s, (double)i * hs, hs, h, x0, x1, v0,
		    v1, *uf, u0, u1);
	*uf = lag_step(*uf, u0, u1, m->eta, h);
	if (!isfinite(s[0]) || !isfinite(s[1]))
		return -1;
	return (int)(n > 2147483647L ? 2147483647L : n);
}

/*
 * The state's local rate over a step of length h: |dz'/dz| with |z| taken
 * as large as the step can make it (|z| + |A| |w| h, at most the bound
 * (A / (gamma + beta))^(1/n)), plus the coupling through y' for Spencer.
 * Cheaper than hys_max_rate by far on the unloading branches, where
 * gamma - beta can be large while |z| is still small.
 */
static double
local_rate(int kind, const struct hys_par *q, const double s[HYS_NSTATE],
    double v0, double v1, double h)
{
	double gb = fabs(q->gamma) + fabs(q->beta), az, zb, w0 = v0, w1 = v1;
	double c = q->c0 + q->c1, yd, w, cg, rate;

	if (kind == HYS_SPENCER) {
		/* y' without its k0 (x - y) term, which is slow beside the
		 * others (its own rate k0 / c is added below) */
		yd = (q->alpha * s[0] + q->c0 * v0) / c;
		w0 -= yd;
		w1 -= yd;
	}
	w = fmax(fabs(w0), fabs(w1));
	/* loading (z and w of one sign all through): dz'/dz has gamma +
	 * beta; unloading gamma - beta, which may be far larger */
	cg = s[0] * w0 > 0 && s[0] * w1 > 0 ? fabs(q->gamma + q->beta) : gb;
	az = fabs(s[0]) + fabs(q->A) * w * h;
	if (q->gamma + q->beta > 0 && q->A > 0) {
		zb = pow(q->A / (q->gamma + q->beta), 1 / q->n);
		az = fmin(az, fmax(zb, fabs(s[0])));
	}
	rate = w * cg * q->n * pow(az, q->n - 1);
	if (kind == HYS_SPENCER)
		rate += (fabs(q->A) + gb * pow(az, q->n)) * fabs(q->alpha / c) +
		    fabs(q->k0 / c);
	return rate;
}

long
hys_substeps(const struct hys_model *m, const double s[HYS_NSTATE], double uf,
    double h, double v0, double v1)
{
	struct hys_par q;
	double nsub;

	hys_at(m, uf, &q);
	nsub = m->hmax > 0 ? ceil(h / m->hmax) : 1;
	nsub = fmax(nsub, ceil(h * local_rate(m->kind, &q, s, v0, v1, h)));
	if (!(nsub <= MAXSUB))
		return -1;
	return nsub < 1 ? 1 : (long)nsub;
}

void
hys_dyke1996(struct hys_model *m)
{
	memset(m, 0, sizeof *m);
	m->kind = HYS_SPENCER;
	m->p[HP_ALPHA][0] = 14000;	/* 140 N/cm */
	m->p[HP_ALPHA][1] = 69500;	/* 695 N/(cm V) */
	m->p[HP_C0][0] = 2100;		/* 21.0 N s/cm */
	m->p[HP_C0][1] = 350;		/* 3.50 N s/(cm V) */
	m->p[HP_C1][0] = 28300;		/* 283 N s/cm */
	m->p[HP_C1][1] = 295;		/* 2.95 N s/(cm V) */
	m->p[HP_K0][0] = 4690;		/* 46.9 N/cm */
	m->p[HP_K1][0] = 500;		/* 5.00 N/cm */
	m->p[HP_GAMMA][0] = 3.63e6;	/* 363 cm^-2 */
	m->p[HP_BETA][0] = 3.63e6;
	m->p[HP_A][0] = 301;
	m->p[HP_N][0] = 2;
	m->eta = 190;
	m->hmax = 0;
}

void
hys_run_init(struct hys_run *r, const struct hys_model *m)
{
	memset(r, 0, sizeof *r);
	r->m = m;
}

double
hys_run_next(struct hys_run *r, double t, double x, double v, double u)
{
	struct hys_par q;
	int k;

	if (!r->started || !(t > r->t)) {
		hys_start(r->s, x);
		r->uf = u;
		r->started = 1;
	} else if (isfinite(r->s[0])) {
		k = hys_step(r->m, r->s, &r->uf, t - r->t, r->x, x, r->v, v,
		    r->u, u);
		if (k < 0)
			r->s[0] = r->s[1] = NAN;
		else
			r->nsub += k;
	}
	r->t = t;
	r->x = x;
	r->v = v;
	r->u = u;
	if (!isfinite(r->s[0]))
		return NAN;
	hys_at(r->m, r->uf, &q);
	return hys_force(r->m->kind, &q, r->s, x, v);
}
