/*
 * Parameter identification: duct flow (two methods), rheometer curves,
 * power laws, Coulomb + viscous device fits.  See ident.h.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ident.h"
#include "linalg.h"
#include "simplex.h"
#include "slit.h"

/* the two-unknown problems share one small solver */
struct sys2 {
	double G[3];	/* J^T J: G00, G01, G11 */
	double g[2];	/* J^T r */
	double H[3];	/* sum over the records of (J_i r_i)(J_i r_i)^T,
			   for the sandwich covariance */
};

/* the most Gauss-Newton steps of a duct fit (exact, drift) */
#define GN_STEPS	60

/* a duct window under fit */
struct duct_ctx {
	const struct duct_rec *r;
	size_t m;
	int method;		/* DUCT_*: which records it can use */
	double gscale;		/* shear-rate scale of the window, 1/s */
	long neval;
	unsigned char *out;	/* records left out as outliers, or NULL */
	double th1;		/* tau_y of the exact fit, even if hidden */
	int crept;		/* the last fit ran out of steps with eta
				   falling to 0 */
};

static int	solve2(const struct sys2 *, double *, double *, double *);
static int	flowing(const struct duct_rec *);
static int	used(const struct duct_ctx *, size_t);
static double	sgn(double);
static int	model_dpdx(const struct duct_rec *, double, double, double *);
static double	exact_ssr(struct duct_ctx *, const double *);
static void	exact_jac(struct duct_ctx *, const double *, struct sys2 *,
		    double *, double *);
static int	linear_start(const struct duct_ctx *, double *);
static int	exact_refine(struct duct_ctx *, double *, double *);
static double	exact_obj(const double *, void *);
static int	gavin_resid(const struct duct_rec *, const double *, double *,
		    double *, double *);
static double	gavin_obj(const double *, void *);
static void	gavin_jac(struct duct_ctx *, const double *, struct sys2 *,
		    double *, double *);
static int	duct_exact(struct duct_ctx *, struct duct_fit *);
static int	duct_gavin(struct duct_ctx *, struct duct_fit *);
static int	duct_drift(struct duct_ctx *, struct duct_fit *);
static int	visc_seen(const struct duct_fit *, int);
static int	crept_to_zero(int, double, double);
static void	duct_judge(const struct sys2 *, double, double, double,
		    size_t, int, struct duct_fit *);
static int	power_point(double, double);
static double	power_ssr(const double *, const double *, size_t, double,
		    double);

const char *
ident_strerror(int r)
{
	switch (r) {
	case IDENT_OK:
		return "ok";
	case IDENT_ETOOFEW:
		return "too few records for the unknowns";
	case IDENT_ESINGULAR:
		return "the records do not determine the unknowns";
	case IDENT_ENOCONV:
		return "the iteration did not converge";
	}
	return "unknown error";
}

const char *
duct_status_name(int s)
{
	static const char *const names[] = {
		"ok", "no-flow", "one-rate", "yield-hidden", "no-fit",
		"viscosity-hidden"
	};

	return s >= 0 && s <= DUCT_VISC_HIDDEN ? names[s] : "?";
}

static double
sgn(double x)
{
	return x > 0 ? 1 : x < 0 ? -1 : 0;
}

/* ---- streamed normal equations ---- */

void
ident_lsq_init(struct ident_lsq *l, size_t p)
{
	memset(l, 0, sizeof(*l));
	l->p = p > IDENT_LSQ_MAXP ? IDENT_LSQ_MAXP : p;
}

void
ident_lsq_add(struct ident_lsq *l, const double *x, double y)
{
	size_t i, j, p = l->p;

	for (i = 0; i < p; i++) {
		for (j = 0; j <= i; j++)
			l->G[i * p + j] += x[i] * x[j];
		l->g[i] += x[i] * y;
	}
	l->yy += y * y;
	l->ys += y;
	l->n++;
}

void
ident_lsq_merge(struct ident_lsq *l, const struct ident_lsq *o)
{
	size_t i;

	for (i = 0; i < l->p * l->p; i++)
		l->G[i] += o->G[i];
	for (i = 0; i < l->p; i++)
		l->g[i] += o->g[i];
	l->yy += o->yy;
	l->ys += o->ys;
	l->n += o->n;
}

int
ident_lsq_solve(const struct ident_lsq *l, double *c, double *ssr,
    double *sst)
{
	double a[IDENT_LSQ_MAXP * IDENT_LSQ_MAXP], d[IDENT_LSQ_MAXP];
	double work[3 * IDENT_LSQ_MAXP], x[IDENT_LSQ_MAXP], anorm, rc, s;
	size_t i, j, p = l->p;

	if (p == 0 || l->n < (long)p)
		return IDENT_ETOOFEW;
	/* equilibrate: unit diagonal, so the condition test means what it
	   says whatever the units of the columns */
	for (i = 0; i < p; i++) {
		if (!(l->G[i * p + i] > 0) || !isfinite(l->G[i * p + i]))
			return IDENT_ESINGULAR;
		d[i] = 1 / sqrt(l->G[i * p + i]);
	}
	for (i = 0; i < p; i++) {
		for (j = 0; j <= i; j++)
			a[i * p + j] = a[j * p + i] = l->G[i * p + j] * d[i] *
			    d[j];
		x[i] = l->g[i] * d[i];
	}
	anorm = linalg_sym_norm1(a, p);
	if (linalg_chol(a, p) != 0)
		return IDENT_ESINGULAR;
	rc = linalg_chol_rcond(a, p, anorm, work);
	if (!(rc >= 1e-13))
		return IDENT_ESINGULAR;
	linalg_chol_solve(a, p, x);
	for (i = 0, s = 0; i < p; i++) {
		c[i] = x[i] * d[i];
		s += c[i] * l->g[i];
	}
	if (ssr)	/* y^T y - c^T X^T y at the solution; rounding below 0 */
		*ssr = l->yy - s > 0 ? l->yy - s : 0;
	if (sst) {
		s = l->yy - l->ys * l->ys / (double)l->n;
		*sst = s > 0 ? s : 0;
	}
	return IDENT_OK;
}

/*
 * G x = g for a 2 x 2 symmetric G, equilibrated; *inv (if not NULL) gets
 * G^-1 as G00, G01, G11 and *sin2 the squared sine of the angle between
 * the two columns of J (0: collinear).  -1 when singular.
 */
static int
solve2(const struct sys2 *s, double *x, double *inv, double *sin2)
{
	double d0, d1, c, s2, y0, y1;

	if (!(s->G[0] > 0) || !(s->G[2] > 0) || !isfinite(s->G[0]) ||
	    !isfinite(s->G[2]))
		return -1;
	d0 = sqrt(s->G[0]);
	d1 = sqrt(s->G[2]);
	c = s->G[1] / d0 / d1;
	s2 = (1 - c) * (1 + c);
	if (sin2)
		*sin2 = s2 > 0 ? s2 : 0;
	if (!(s2 > 4 * DBL_EPSILON))
		return -1;
	y0 = (s->g[0] / d0 - c * s->g[1] / d1) / s2;
	y1 = (s->g[1] / d1 - c * s->g[0] / d0) / s2;
	x[0] = y0 / d0;
	x[1] = y1 / d1;
	if (inv) {
		inv[0] = 1 / (s2 * d0 * d0);
		inv[1] = -c / (s2 * d0 * d1);
		inv[2] = 1 / (s2 * d1 * d1);
	}
	return 0;
}

/* ---- duct flow ---- */

/* Q = U = 0 holds any |p'| <= 2 tau_y / h: such a record fits nothing */
static int
flowing(const struct duct_rec *r)
{
	return r->Q != 0 || r->U != 0;
}

/* record i takes part in the fit: it flows, and for Gavin's residual
   (B.34) applies to it (which depends on the record alone) */
static int
used(const struct duct_ctx *c, size_t i)
{
	static const double th[2] = { 1, 0 };
	double e, pn, P;

	if (!flowing(&c->r[i]) || (c->out && c->out[i]))
		return 0;
	return c->method != DUCT_GAVIN ||
	    gavin_resid(&c->r[i], th, &e, &pn, &P) == 0;
}

static int
model_dpdx(const struct duct_rec *r, double eta, double tau_y, double *p)
{
	struct slit s = { r->U, tau_y, eta, r->h, r->b };
	struct slit_state st;

	if (slit_dpdx(&s, r->Q, &st) != SLIT_OK || !isfinite(st.dpdx))
		return -1;
	*p = st.dpdx;
	return 0;
}

/* sum of squared p' residuals at th = (eta, tau_y); INFINITY outside */
static double
exact_ssr(struct duct_ctx *c, const double *th)
{
	double s = 0, p, e;
	size_t i;

	c->neval++;
	if (!(th[0] > 0) || !(th[1] >= 0))
		return INFINITY;
	for (i = 0; i < c->m; i++) {
		if (!used(c, i))
			continue;
		if (model_dpdx(&c->r[i], th[0], th[1], &p) != 0)
			return INFINITY;
		e = c->r[i].dpdx - p;
		s += e * e;
	}
	return s;
}

static double
exact_obj(const double *th, void *ctx)
{
	return exact_ssr(ctx, th);
}

/*
 * The Jacobian of p' at th, summed into the normal equations (with the
 * residual), *taueff the largest |tau_y dp'/dtau_y| and *pmax the largest
 * |p'|.  dp'/dtau_y by a difference (central where tau_y allows);
 * dp'/deta from Euler's relation p' = eta dp'/deta + tau_y dp'/dtau_y,
 * exact because p' is homogeneous of degree one in (eta, tau_y).
 */
static void
exact_jac(struct duct_ctx *c, const double *th, struct sys2 *s,
    double *taueff, double *pmax)
{
	double p, pp, pm, jt, je, d, e;
	size_t i;

	memset(s, 0, sizeof(*s));
	*taueff = *pmax = 0;
	d = 1e-6 * (th[1] + th[0] * c->gscale);
	c->neval += 3;
	for (i = 0; i < c->m; i++) {
		const struct duct_rec *r = &c->r[i];

		if (!used(c, i) || model_dpdx(r, th[0], th[1], &p) != 0 ||
		    model_dpdx(r, th[0], th[1] + d, &pp) != 0)
			continue;
		if (th[1] >= d && model_dpdx(r, th[0], th[1] - d, &pm) == 0)
			jt = (pp - pm) / (2 * d);
		else
			jt = (pp - p) / d;
		je = (p - th[1] * jt) / th[0];
		e = r->dpdx - p;
		s->G[0] += je * je;
		s->G[1] += je * jt;
		s->G[2] += jt * jt;
		s->g[0] += je * e;
		s->g[1] += jt * e;
		s->H[0] += je * e * je * e;
		s->H[1] += je * e * jt * e;
		s->H[2] += jt * e * jt * e;
		if (fabs(th[1] * jt) > *taueff)
			*taueff = fabs(th[1] * jt);
		if (fabs(p) > *pmax)
			*pmax = fabs(p);
	}
}

/*
 * The start: p' = eta a + tau_y c with the Newtonian a = 12 D/(b h^3),
 * D = Q - b h U/2, and c = 3 sgn(D)/h, the slope dP/dT = 3 of the cubic
 * at T = 0 (the exact Jacobian at the ratio tau_y/eta = 0 when U = 0).
 * Falls back to tau_y = 0 when the pair comes out unphysical.
 */
static int
linear_start(const struct duct_ctx *c, double *th)
{
	struct sys2 s;
	double a, k, D, x[2];
	size_t i;

	memset(&s, 0, sizeof(s));
	for (i = 0; i < c->m; i++) {
		const struct duct_rec *r = &c->r[i];

		if (!used(c, i))
			continue;
		D = r->Q - r->b * r->h * r->U / 2;
		a = 12 * D / (r->b * r->h * r->h * r->h);
		k = 3 * sgn(D) / r->h;
		s.G[0] += a * a;
		s.G[1] += a * k;
		s.G[2] += k * k;
		s.g[0] += a * r->dpdx;
		s.g[1] += k * r->dpdx;
	}
	if (solve2(&s, x, NULL, NULL) == 0 && x[0] > 0 && x[1] >= 0) {
		th[0] = x[0];
		th[1] = x[1];
		return 0;
	}
	/* Newtonian: eta alone */
	th[1] = 0;
	th[0] = s.G[0] > 0 ? s.g[0] / s.G[0] : 0;
	if (!(th[0] > 0) || !isfinite(th[0]))
		return -1;
	return 0;
}

/*
 * Gauss-Newton with the bound tau_y >= 0 and a halving line search.
 * Returns 0 with th and *ssr at the estimate, -1 when no step helped from
 * the start (the caller tries the simplex).
 */
static int
exact_refine(struct duct_ctx *c, double *th, double *ssr)
{
	struct sys2 s;
	double f, fn, dx[2], tn[2], t, te, pm, eta0;
	int it, k, moved = 0;

	c->crept = 0;
	eta0 = th[0];
	f = exact_ssr(c, th);
	if (!isfinite(f))
		return -1;
	for (it = 0; it < GN_STEPS && f > 0; it++) {
		exact_jac(c, th, &s, &te, &pm);
		if (solve2(&s, dx, NULL, NULL) != 0) {
			/* one column: eta alone */
			if (!(s.G[0] > 0))
				break;
			dx[0] = s.g[0] / s.G[0];
			dx[1] = 0;
		}
		if (th[1] + dx[1] < 0) {
			/* on the bound: tau_y = 0, the best eta for it */
			dx[1] = -th[1];
			dx[0] = (s.g[0] - s.G[1] * dx[1]) / s.G[0];
		}
		for (k = 0, t = 1; k < 40; k++, t /= 2) {
			tn[0] = th[0] + t * dx[0];
			tn[1] = th[1] + t * dx[1];
			if (tn[1] < 0)
				tn[1] = 0;
			fn = exact_ssr(c, tn);
			if (fn <= f)
				break;
		}
		if (k == 40)
			break;	/* at the floor of rounding */
		moved = 1;
		th[0] = tn[0];
		th[1] = tn[1];
		if (fabs(t * dx[0]) <= 1e-15 * th[0] &&
		    fabs(t * dx[1]) <= 1e-15 * (th[1] + th[0] * c->gscale)) {
			f = fn;
			break;
		}
		f = fn;
	}
	c->crept = crept_to_zero(it, th[0], eta0);
	*ssr = f;
	return moved || f == 0 ? 0 : -1;
}

/*
 * What the estimate says, from the Jacobian at it (normal equations s,
 * residual sum of squares ssr over n records): collinear columns (one
 * flow state), the yield stress within two standard errors of zero or
 * below the resolution of p' (hidden), otherwise both identified.
 */
static void
duct_judge(const struct sys2 *s, double ssr, double taueff, double pmax,
    size_t n, int crept, struct duct_fit *fit)
{
	double x[2], inv[3], sin2, s2, f, ve, vt;
	const double *H = s->H;

	if (solve2(s, x, inv, &sin2) != 0 || sin2 < 1e-12) {
		fit->status = DUCT_ONE_RATE;
		return;
	}
	if (n > 2) {
		/* the larger of the classical s^2 (J^T J)^-1 and the
		   sandwich (J^T J)^-1 (sum J_i r_i^2 J_i^T) (J^T J)^-1 n/(n-2),
		   which holds where the errors are not alike from record to
		   record: noise in Q and U weighs by dp'/dQ, dp'/dU, largest
		   near a reversal */
		s2 = ssr / (double)(n - 2);
		f = (double)n / (double)(n - 2);
		ve = f * (inv[0] * (inv[0] * H[0] + inv[1] * H[1]) +
		    inv[1] * (inv[0] * H[1] + inv[1] * H[2]));
		vt = f * (inv[1] * (inv[1] * H[0] + inv[2] * H[1]) +
		    inv[2] * (inv[1] * H[1] + inv[2] * H[2]));
		fit->se_eta = sqrt(s2 * inv[0] > ve ? s2 * inv[0] : ve);
		fit->se_tau_y = sqrt(s2 * inv[2] > vt ? s2 * inv[2] : vt);
	}
	if (!(fit->tau_y > 2 * fit->se_tau_y) || taueff <= 1e-9 * pmax) {
		fit->status = DUCT_YIELD_HIDDEN;
		fit->tau_y = fit->se_tau_y = NAN;
		return;
	}
	fit->status = visc_seen(fit, crept);
}

/*
 * DUCT_OK, or DUCT_VISC_HIDDEN (duct_fit() then blanks eta) where eta is
 * within two standard errors of 0, or where the fit ran out of steps
 * with eta falling towards 0 (crept): records of a nearly plastic window,
 * whose least squares lie at eta = 0, approached without end (a
 * standard error from there shrinks with eta; tau_y is within a fraction
 * of its own).
 */
static int
visc_seen(const struct duct_fit *fit, int crept)
{
	return !crept && (fit->eta > 2 * fit->se_eta || isnan(fit->se_eta)) ?
	    DUCT_OK : DUCT_VISC_HIDDEN;
}

/* a fit that used all its it steps and left eta below 1e-3 of its start
 * eta0 crept towards eta = 0 (visc_seen()) */
static int
crept_to_zero(int it, double eta, double eta0)
{
	return it == GN_STEPS && eta < 1e-3 * eta0;
}

/* least squares of p' from the linear start: th and *ssr, or -1 */
static int
exact_solve(struct duct_ctx *c, double *th, double *ssr)
{
	struct simplex_opt o;
	double lo[2] = { 0, 0 }, step[2];

	if (linear_start(c, th) != 0)
		return -1;
	if (exact_refine(c, th, ssr) != 0) {
		simplex_defaults(&o);
		lo[0] = 1e-12 * th[0];
		step[0] = 0.1 * th[0];
		step[1] = 0.1 * th[1] + 0.01 * th[0] * c->gscale;
		o.lo = lo;
		o.step = step;
		if (simplex_min(exact_obj, c, 2, th, &o, NULL) != SIMPLEX_OK)
			return -1;
		*ssr = exact_ssr(c, th);
	}
	return 0;
}

static int
cmp_abs(const void *a, const void *b)
{
	double x = fabs(*(const double *)a), y = fabs(*(const double *)b);

	return x < y ? -1 : x > y;
}

/*
 * Records the estimate th cannot describe: a residual beyond
 * DUCT_OUTLIER robust standard deviations (1.4826 times the median
 * |residual| of the flowing records).  Near a flow reversal the flow
 * rate is within its noise of the plug's, so the measured p' may be on
 * either branch of the yield stress (p' jumps by about 4 tau_y/h there):
 * such a record is off by hundreds of standard deviations, and left in
 * it drags tau_y down by a third.  Marks them in c->out (all flowing
 * records are judged again each time) and returns whether the marks
 * changed; leaves at least three records in.
 */
#define DUCT_OUTLIER	5

static int
mark_outliers(struct duct_ctx *c, const double *th, double *res)
{
	double p, s;
	size_t i, n = 0, nin;
	int changed = 0;
	unsigned char o;

	for (i = 0; i < c->m; i++) {
		if (!flowing(&c->r[i]) ||
		    model_dpdx(&c->r[i], th[0], th[1], &p) != 0)
			continue;
		res[n++] = c->r[i].dpdx - p;
	}
	if (n < 4)
		return 0;
	qsort(res, n, sizeof(*res), cmp_abs);
	s = 1.4826 * (n % 2 ? fabs(res[n / 2]) : (fabs(res[n / 2 - 1]) +
	    fabs(res[n / 2])) / 2);
	for (i = 0, nin = 0; i < n; i++)
		nin += fabs(res[i]) <= DUCT_OUTLIER * s;
	if (!(s > 0) || nin < 3)
		return 0;
	for (i = 0; i < c->m; i++) {
		o = 0;
		if (flowing(&c->r[i]) && model_dpdx(&c->r[i], th[0], th[1],
		    &p) == 0)
			o = fabs(c->r[i].dpdx - p) > DUCT_OUTLIER * s;
		changed |= o != c->out[i];
		c->out[i] = o;
	}
	return changed;
}

static int
duct_exact(struct duct_ctx *c, struct duct_fit *fit)
{
	struct sys2 s;
	double th[2], ssr, te, pm, *res;
	size_t i;
	int pass;

	if (exact_solve(c, th, &ssr) != 0)
		return DUCT_NO_FIT;
	c->out = calloc(c->m, 1);
	res = malloc(c->m * sizeof(*res));
	for (pass = 0; c->out && res && pass < 5; pass++) {
		if (!mark_outliers(c, th, res))
			break;
		if (exact_solve(c, th, &ssr) != 0) {
			free(res);
			return DUCT_NO_FIT;
		}
	}
	free(res);
	for (i = 0, fit->nused = 0; i < c->m; i++)
		fit->nused += used(c, i);
	fit->eta = th[0];
	fit->tau_y = c->th1 = th[1];
	fit->rms = sqrt(ssr / (double)fit->nused);
	exact_jac(c, th, &s, &te, &pm);
	duct_judge(&s, ssr, te, pm, fit->nused, c->crept, fit);
	return fit->status;
}

/* ---- the exact solution with tau_y drifting across the window ---- */

/* record i's place in the window, -1/2 to 1/2: tau_y there is th[1] +
   th[2] drift_at(c, i) */
static double
drift_at(const struct duct_ctx *c, size_t i)
{
	return c->m > 1 ? ((double)i - (double)(c->m - 1) / 2) /
	    (double)(c->m - 1) : 0;
}

/* squared p' residuals at th = (eta, tau_y mid-window, drift); INFINITY
   where eta <= 0 or tau_y < 0 at a record used */
static double
drift_ssr(struct duct_ctx *c, const double *th)
{
	double s = 0, p, e, t;
	size_t i;

	c->neval++;
	if (!(th[0] > 0))
		return INFINITY;
	for (i = 0; i < c->m; i++) {
		if (!used(c, i))
			continue;
		t = th[1] + th[2] * drift_at(c, i);
		if (!(t >= 0) || model_dpdx(&c->r[i], th[0], t, &p) != 0)
			return INFINITY;
		e = c->r[i].dpdx - p;
		s += e * e;
	}
	return s;
}

/* normal equations G (3 x 3), g, and the sandwich's meat H at th */
static void
drift_jac(struct duct_ctx *c, const double *th, double *G, double *g,
    double *H)
{
	double p, pp, pm, d, t, jt, J[3], e;
	size_t i, a, b;

	memset(G, 0, 9 * sizeof(*G));
	memset(H, 0, 9 * sizeof(*H));
	memset(g, 0, 3 * sizeof(*g));
	d = 1e-6 * (fabs(th[1]) + fabs(th[2]) + th[0] * c->gscale);
	c->neval += 3;
	for (i = 0; i < c->m; i++) {
		const struct duct_rec *r = &c->r[i];

		t = th[1] + th[2] * drift_at(c, i);
		if (!used(c, i) || t < 0 || model_dpdx(r, th[0], t, &p) != 0 ||
		    model_dpdx(r, th[0], t + d, &pp) != 0)
			continue;
		if (t >= d && model_dpdx(r, th[0], t - d, &pm) == 0)
			jt = (pp - pm) / (2 * d);
		else
			jt = (pp - p) / d;
		J[0] = (p - t * jt) / th[0];	/* Euler, as exact_jac */
		J[1] = jt;
		J[2] = jt * drift_at(c, i);
		e = r->dpdx - p;
		for (a = 0; a < 3; a++) {
			g[a] += J[a] * e;
			for (b = 0; b < 3; b++) {
				G[a * 3 + b] += J[a] * J[b];
				H[a * 3 + b] += J[a] * e * J[b] * e;
			}
		}
	}
}

/*
 * The inverse of the symmetric 3 x 3 G, equilibrated and checked: -1
 * when its reciprocal condition is below 1e-12 (the three columns of J
 * are not independent).
 */
static int
inv3(const double *G, double *inv)
{
	double a[9], d[3], x[3], work[9], anorm;
	size_t i, j;

	for (i = 0; i < 3; i++) {
		if (!(G[i * 3 + i] > 0) || !isfinite(G[i * 3 + i]))
			return -1;
		d[i] = 1 / sqrt(G[i * 3 + i]);
	}
	for (i = 0; i < 9; i++)
		a[i] = G[i] * d[i / 3] * d[i % 3];
	anorm = linalg_sym_norm1(a, 3);
	if (linalg_chol(a, 3) != 0 ||
	    !(linalg_chol_rcond(a, 3, anorm, work) >= 1e-12))
		return -1;
	for (j = 0; j < 3; j++) {
		x[0] = x[1] = x[2] = 0;
		x[j] = 1;
		linalg_chol_solve(a, 3, x);
		for (i = 0; i < 3; i++)
			inv[i * 3 + j] = x[i] * d[i] * d[j];
	}
	return 0;
}

/*
 * DUCT_DRIFT: the exact method's fit (outliers left out as there), then
 * Gauss-Newton on (eta, tau_y, drift), tau_y linear in the record's
 * place and reported at the middle of the window.  Where tau_y changes
 * within the window (a field ramped), the constant fit mistakes the
 * change for viscosity, and its standard errors do not cover that.
 */
static int
duct_drift(struct duct_ctx *c, struct duct_fit *fit)
{
	double th[3], tn[3], G[9], H[9], g[3], inv[9], dx[3], f, fn, t;
	double s2, v[2], fr, pm, te, eta0;
	size_t i, a, b;
	int it, k, r;

	c->method = DUCT_EXACT;
	r = duct_exact(c, fit);
	c->method = DUCT_DRIFT;
	if (r == DUCT_NO_FIT || r == DUCT_ONE_RATE)
		return r;
	if (fit->nused < 4)
		return DUCT_NO_FIT;
	th[0] = fit->eta;
	th[1] = isnan(fit->tau_y) ? 0 : fit->tau_y;
	th[2] = 0;
	/* from the constant fit, the estimate before yield-hidden */
	if (isnan(fit->tau_y) && c->th1 >= 0)
		th[1] = c->th1;
	eta0 = th[0];
	f = drift_ssr(c, th);
	for (it = 0; it < GN_STEPS && isfinite(f) && f > 0; it++) {
		drift_jac(c, th, G, g, H);
		if (inv3(G, inv) != 0)
			break;
		for (a = 0; a < 3; a++)
			for (b = 0, dx[a] = 0; b < 3; b++)
				dx[a] += inv[a * 3 + b] * g[b];
		for (k = 0, t = 1; k < 40; k++, t /= 2) {
			for (a = 0; a < 3; a++)
				tn[a] = th[a] + t * dx[a];
			if ((fn = drift_ssr(c, tn)) <= f)
				break;
		}
		if (k == 40)
			break;
		memcpy(th, tn, sizeof(th));
		if (fabs(t * dx[0]) <= 1e-12 * th[0] && fabs(t * dx[1]) +
		    fabs(t * dx[2]) <= 1e-12 * (fabs(th[1]) + th[0] *
		    c->gscale)) {
			f = fn;
			break;
		}
		f = fn;
	}
	if (!isfinite(f))
		return DUCT_NO_FIT;
	drift_jac(c, th, G, g, H);
	fit->eta = th[0];
	fit->tau_y = th[1];
	fit->se_eta = fit->se_tau_y = NAN;
	fit->rms = sqrt(f / (double)fit->nused);
	if (inv3(G, inv) != 0)
		return DUCT_ONE_RATE;	/* drift and viscosity not apart */
	/* standard errors as duct_judge's: the larger of s^2 (J^T J)^-1
	   and the sandwich */
	s2 = f / (double)(fit->nused - 3);
	fr = (double)fit->nused / (double)(fit->nused - 3);
	for (k = 0; k < 2; k++) {
		for (a = 0, v[k] = 0; a < 3; a++)
			for (b = 0; b < 3; b++)
				v[k] += inv[k * 3 + a] * H[a * 3 + b] *
				    inv[b * 3 + k];
		v[k] *= fr;
		if (s2 * inv[k * 3 + k] > v[k])
			v[k] = s2 * inv[k * 3 + k];
	}
	fit->se_eta = sqrt(v[0]);
	fit->se_tau_y = sqrt(v[1]);
	/* resolution: as the constant fit's */
	pm = te = 0;
	for (i = 0; i < c->m; i++) {
		double p, pp, d = 1e-6 * (th[1] + th[0] * c->gscale);

		if (!used(c, i) || th[1] < 0 || model_dpdx(&c->r[i], th[0],
		    th[1], &p) != 0 || model_dpdx(&c->r[i], th[0], th[1] + d,
		    &pp) != 0)
			continue;
		if (fabs(th[1] * (pp - p) / d) > te)
			te = fabs(th[1] * (pp - p) / d);
		if (fabs(p) > pm)
			pm = fabs(p);
	}
	if (!(fit->tau_y > 2 * fit->se_tau_y) || te <= 1e-9 * pm) {
		fit->tau_y = fit->se_tau_y = NAN;
		return DUCT_YIELD_HIDDEN;
	}
	/* the constant fit's creep towards eta = 0 too: this one starts
	   from it */
	return visc_seen(fit, c->crept || crept_to_zero(it, th[0], eta0));
}

/*
 * The residual (B.36) of record r at th = (eta, tau_y): *e = P_approx -
 * P (dimensionless), *P and *pn = p'_N = 12 Q eta/(b h^3) (Pa/m), which
 * turns e into p'.  A record with Q < 0 is its mirror image (Q, U, p'
 * negated); -1 where (B.34) does not apply (Q = 0, V outside [0, 1/2]).
 */
static int
gavin_resid(const struct duct_rec *r, const double *th, double *e,
    double *pn, double *P)
{
	double sq = r->Q < 0 ? -1 : 1, Q = sq * r->Q, T, V, Pa;

	if (!(Q > 0))
		return -1;
	*pn = 12 * Q * th[0] / (r->b * r->h * r->h * r->h);
	*P = sq * r->dpdx / *pn;
	T = th[1] * r->b * r->h * r->h / (12 * Q * th[0]);
	V = r->b * r->h * sq * r->U / (2 * Q);
	if (!(V >= 0 && V <= 0.5) || slit_approx(T, V, &Pa) != 0)
		return -1;
	*e = Pa - *P;
	return 0;
}

/* J(eta, tau_y) = sum of e_m^2, the dissertation's objective */
static double
gavin_obj(const double *th, void *ctx)
{
	struct duct_ctx *c = ctx;
	double s = 0, e, pn, P;
	size_t i;

	c->neval++;
	if (!(th[0] > 0) || !(th[1] >= 0))
		return INFINITY;
	for (i = 0; i < c->m; i++)
		if (used(c, i) && gavin_resid(&c->r[i], th, &e, &pn, &P) == 0)
			s += e * e;
	return s;
}

/*
 * The Jacobian of (B.36) by central differences (one-sided at the bound
 * tau_y = 0), into normal equations, for the standard errors; *taueff
 * the largest |tau_y de/dtau_y|, *pmax the largest |P|.
 */
static void
gavin_jac(struct duct_ctx *c, const double *th, struct sys2 *s,
    double *taueff, double *pmax)
{
	double t[2], ep, em, pn, P, Pd, j[2], d[2], e;
	size_t i, k;

	memset(s, 0, sizeof(*s));
	*taueff = *pmax = 0;
	d[0] = 1e-6 * th[0];
	d[1] = 1e-6 * (th[1] + th[0] * c->gscale);
	c->neval += 4;
	for (i = 0; i < c->m; i++) {
		if (!used(c, i) || gavin_resid(&c->r[i], th, &e, &pn, &P) != 0)
			continue;
		for (k = 0; k < 2; k++) {
			t[0] = th[0];
			t[1] = th[1];
			t[k] = th[k] + d[k];
			if (gavin_resid(&c->r[i], t, &ep, &pn, &Pd) != 0)
				ep = e;
			t[k] = th[k] - d[k] >= 0 ? th[k] - d[k] : th[k];
			if (gavin_resid(&c->r[i], t, &em, &pn, &Pd) != 0)
				em = e;
			j[k] = (ep - em) / (th[k] + d[k] - t[k]);
		}
		s->G[0] += j[0] * j[0];
		s->G[1] += j[0] * j[1];
		s->G[2] += j[1] * j[1];
		s->g[0] += j[0] * e;
		s->g[1] += j[1] * e;
		s->H[0] += j[0] * e * j[0] * e;
		s->H[1] += j[0] * e * j[1] * e;
		s->H[2] += j[1] * e * j[1] * e;
		if (fabs(th[1] * j[1]) > *taueff)
			*taueff = fabs(th[1] * j[1]);
		if (fabs(P) > *pmax)
			*pmax = fabs(P);
	}
}

static int
duct_gavin(struct duct_ctx *c, struct duct_fit *fit)
{
	struct simplex_opt o;
	struct simplex_res res;
	struct sys2 s;
	double th[2], lo[2], step[2], e, pn, P, ss = 0, te, pm;
	size_t i;

	if (fit->nused < 3 || linear_start(c, th) != 0)
		return DUCT_NO_FIT;
	simplex_defaults(&o);
	lo[0] = 1e-12 * th[0];
	lo[1] = 0;
	step[0] = 0.1 * th[0];
	step[1] = 0.1 * th[1] + 0.01 * th[0] * c->gscale;
	o.lo = lo;
	o.step = step;
	o.maxeval = 4000;
	if (simplex_min(gavin_obj, c, 2, th, &o, &res) != SIMPLEX_OK)
		return DUCT_NO_FIT;
	fit->eta = th[0];
	fit->tau_y = th[1];
	for (i = 0; i < c->m; i++)
		if (used(c, i) && gavin_resid(&c->r[i], th, &e, &pn, &P) == 0)
			ss += e * pn * e * pn;
	fit->rms = sqrt(ss / (double)fit->nused);
	gavin_jac(c, th, &s, &te, &pm);
	/* standard errors from the residual the method minimises */
	duct_judge(&s, res.f, te, pm, fit->nused, 0, fit);
	return fit->status;
}

int
duct_fit(const struct duct_rec *r, size_t m, int method,
    struct duct_fit *fit)
{
	struct duct_ctx c;
	size_t i, nflow = 0;
	double g;

	memset(fit, 0, sizeof(*fit));
	fit->tau_y = fit->eta = fit->se_tau_y = fit->se_eta = NAN;
	fit->rms = NAN;
	memset(&c, 0, sizeof(c));
	c.r = r;
	c.m = m;
	c.method = method == DUCT_GAVIN || method == DUCT_DRIFT ? method :
	    DUCT_EXACT;
	c.th1 = -1;
	for (i = 0; i < m; i++) {
		if (!flowing(&r[i]))
			continue;
		nflow++;
		/* the Newtonian wall shear rate: the scale of tau_y / eta */
		g = 6 * fabs(r[i].Q - r[i].b * r[i].h * r[i].U / 2) /
		    (r[i].b * r[i].h * r[i].h) + fabs(r[i].U) / r[i].h;
		if (g > c.gscale)
			c.gscale = g;
		fit->nused += used(&c, i);
	}
	if (nflow == 0)
		fit->status = DUCT_NO_FLOW;
	else if (fit->nused < 2)
		fit->status = fit->nused == nflow ? DUCT_ONE_RATE : DUCT_NO_FIT;
	else if (c.method == DUCT_GAVIN)
		fit->status = duct_gavin(&c, fit);
	else if (c.method == DUCT_DRIFT)
		fit->status = duct_drift(&c, fit);
	else
		fit->status = duct_exact(&c, fit);
	free(c.out);
	fit->neval = c.neval;
	if (fit->status == DUCT_NO_FIT || fit->status == DUCT_ONE_RATE ||
	    fit->status == DUCT_NO_FLOW) {
		fit->tau_y = fit->eta = fit->se_tau_y = fit->se_eta = NAN;
		if (fit->status != DUCT_ONE_RATE)
			fit->rms = NAN;
	}
	if (fit->status == DUCT_VISC_HIDDEN)
		fit->eta = fit->se_eta = NAN;
	return fit->status;
}

/* ---- rheometer ---- */

void
bingham_init(struct bingham_acc *a, double rate_min, double rate_max)
{
	memset(a, 0, sizeof(*a));
	a->rate_min = rate_min;
	a->rate_max = rate_max;
	ident_lsq_init(&a->l, 2);
}

void
bingham_add(struct bingham_acc *a, double rate, double stress)
{
	double x[2];

	/* at rate 0 the stress is anywhere in [-tau_y, tau_y] */
	if (rate == 0 || !(fabs(rate) >= a->rate_min) ||
	    !(fabs(rate) <= a->rate_max))
		return;
	x[0] = sgn(rate);
	x[1] = rate;
	ident_lsq_add(&a->l, x, stress);
	a->smean += x[0] * stress;
	a->nmean++;
}

int
bingham_fit(const struct bingham_acc *a, int mean, struct bingham_fit *f)
{
	double c[2], ssr, sst;
	int r;

	f->tau_y = f->eta = f->r2 = NAN;
	f->n = a->nmean;
	if (mean) {
		if (a->nmean < 1)
			return IDENT_ETOOFEW;
		f->tau_y = a->smean / (double)a->nmean;
		return IDENT_OK;
	}
	if (a->l.n < 3)
		return IDENT_ETOOFEW;
	if ((r = ident_lsq_solve(&a->l, c, &ssr, &sst)) != IDENT_OK)
		return r;
	f->tau_y = c[0];
	f->eta = c[1];
	f->r2 = sst > 0 ? 1 - ssr / sst : NAN;
	return IDENT_OK;
}

/* a point of the power law: E > 0 (the zero field has no logarithm) */
static int
power_point(double E, double tau)
{
	return E > 0 && isfinite(E) && isfinite(tau);
}

static double
power_ssr(const double *E, const double *tau, size_t n, double alpha,
    double beta)
{
	double s = 0, e;
	size_t i;

	for (i = 0; i < n; i++) {
		if (!power_point(E[i], tau[i]))
			continue;
		e = tau[i] - alpha * pow(E[i], beta);
		s += e * e;
	}
	return s;
}

int
power_law_fit(const double *E, const double *tau, size_t n,
    struct power_fit *f)
{
	struct ident_lsq l;
	struct sys2 s;
	double c[2], x[2], th[2], dx[2], inv[3], ssr, fn, lam = 1e-3;
	double mean = 0, sst = 0, ek, lk;
	size_t i, np = 0;
	int it, conv = 0;

	memset(f, 0, sizeof(*f));
	f->alpha = f->beta = f->se_alpha = f->se_beta = f->r2 = NAN;
	ident_lsq_init(&l, 2);
	for (i = 0; i < n; i++) {
		if (!power_point(E[i], tau[i]))
			continue;
		np++;
		mean += tau[i];
		if (tau[i] > 0) {
			x[0] = 1;
			x[1] = log(E[i]);
			ident_lsq_add(&l, x, log(tau[i]));
		}
	}
	f->n = np;
	if (np < 2 || l.n < 2)
		return IDENT_ETOOFEW;
	if (ident_lsq_solve(&l, c, NULL, NULL) != IDENT_OK)
		return IDENT_ESINGULAR;
	th[0] = exp(c[0]);
	th[1] = c[1];
	mean /= (double)np;
	for (i = 0; i < n; i++)
		if (power_point(E[i], tau[i]))
			sst += (tau[i] - mean) * (tau[i] - mean);
	/* Levenberg-Marquardt on the residual tau - alpha E^beta */
	ssr = power_ssr(E, tau, n, th[0], th[1]);
	for (it = 0; it < 500 && !conv; it++) {
		memset(&s, 0, sizeof(s));
		for (i = 0; i < n; i++) {
			if (!power_point(E[i], tau[i]))
				continue;
			ek = pow(E[i], th[1]);
			lk = log(E[i]);
			x[0] = ek;
			x[1] = th[0] * ek * lk;
			s.G[0] += x[0] * x[0];
			s.G[1] += x[0] * x[1];
			s.G[2] += x[1] * x[1];
			s.g[0] += x[0] * (tau[i] - th[0] * ek);
			s.g[1] += x[1] * (tau[i] - th[0] * ek);
		}
		if (ssr == 0)
			break;
		for (;;) {
			struct sys2 d = s;

			d.G[0] *= 1 + lam;
			d.G[2] *= 1 + lam;
			if (solve2(&d, dx, NULL, NULL) != 0)
				return IDENT_ESINGULAR;
			fn = power_ssr(E, tau, n, th[0] + dx[0], th[1] + dx[1]);
			if (fn <= ssr) {
				conv = fabs(dx[0]) <= 1e-15 * fabs(th[0]) &&
				    fabs(dx[1]) <= 1e-15 * (fabs(th[1]) + 1);
				th[0] += dx[0];
				th[1] += dx[1];
				conv = conv || fn == ssr;
				ssr = fn;
				lam = lam / 10 > 1e-12 ? lam / 10 : 1e-12;
				break;
			}
			lam *= 10;
			if (lam > 1e16) {
				conv = 1;	/* no step helps: at the minimum */
				break;
			}
		}
	}
	if (!conv && ssr != 0)
		return IDENT_ENOCONV;
	f->alpha = th[0];
	f->beta = th[1];
	f->r2 = sst > 0 ? 1 - ssr / sst : NAN;
	if (np > 2 && solve2(&s, dx, inv, NULL) == 0) {
		double s2 = ssr / (double)(np - 2);

		f->se_alpha = sqrt(s2 * inv[0]);
		f->se_beta = sqrt(s2 * inv[2]);
	}
	return IDENT_OK;
}

int
power_law_judge(const struct power_fit *f)
{
	if (f->n < 3 || !(f->se_beta >= 0))
		return POWER_TOO_FEW;
	if (!(fabs(f->beta) > 2 * f->se_beta))
		return POWER_NO_TREND;
	if (!(f->r2 >= POWER_R2_MIN))
		return POWER_POOR_FIT;
	return POWER_OK;
}

const char *
power_status_name(int s)
{
	static const char *const names[] = {
		"ok", "too-few-fields", "no-trend", "poor-fit"
	};

	return s >= 0 && s <= POWER_POOR_FIT ? names[s] : "?";
}

/* ---- device ---- */

void
device_add(struct ident_lsq *l, double v, double f)
{
	double x[3];

	x[0] = sgn(v);
	x[1] = v;
	x[2] = 1;
	ident_lsq_add(l, x, f);
}

int
device_fit(const struct ident_lsq *l, struct device_fit *f)
{
	double c[3], ssr, sst;
	int r;

	f->fy = f->c = f->f_offset = f->r2 = NAN;
	f->n = l->n;
	if (l->n < 4)
		return IDENT_ETOOFEW;
	if ((r = ident_lsq_solve(l, c, &ssr, &sst)) != IDENT_OK)
		return r;
	f->fy = c[0];
	f->c = c[1];
	f->f_offset = c[2];
	f->r2 = sst > 0 ? 1 - ssr / sst : NAN;
	return IDENT_OK;
}
