/*
 * Nelder-Mead with box bounds and restarts.  Bounds are kept by projecting
 * every trial point onto the box: a simplex flattened against a bound can
 * still slide along it, and the restarts rebuild a full simplex, which is
 * what keeps projection from stalling at a false minimum on the boundary.
 */
#include <math.h>
#include <string.h>

#include "simplex.h"

struct nm {
	simplex_fn f;
	void *ctx;
	size_t n;
	const double *lo, *hi;
	double step[SIMPLEX_MAXN];
	double v[(SIMPLEX_MAXN + 1) * SIMPLEX_MAXN];	/* vertex i at v + i n */
	double fv[SIMPLEX_MAXN + 1];
	size_t idx[SIMPLEX_MAXN + 1];	/* vertices from best to worst */
	long neval, maxeval;
	double xtol, ftol, fatol;
	double alpha, beta, gamma, delta;	/* reflect, expand, contract,
						   shrink */
};

static void	project(const struct nm *, double *);
static double	eval(struct nm *, double *);
static void	order(struct nm *);
static int	converged(const struct nm *);
static void	build(struct nm *, const double *);
static int	run(struct nm *, double *, double *);
static void	along(const struct nm *, const double *, const double *, double,
		    double *);
static int	step_once(struct nm *);

void
simplex_defaults(struct simplex_opt *o)
{
	memset(o, 0, sizeof(*o));
	o->xtol = 1e-10;
	o->ftol = 0;
	o->fatol = 0;
	o->maxeval = 0;		/* 200 n^2 + 2000, set by simplex_min */
	o->restarts = 2;
}

static void
project(const struct nm *s, double *x)
{
	size_t j;

	for (j = 0; j < s->n; j++) {
		if (s->lo && x[j] < s->lo[j])
			x[j] = s->lo[j];
		if (s->hi && x[j] > s->hi[j])
			x[j] = s->hi[j];
	}
}

static double
eval(struct nm *s, double *x)
{
	double fx;

	project(s, x);
	s->neval++;
	fx = s->f(x, s->ctx);
	return isnan(fx) ? INFINITY : fx;
}

/* insertion sort of the vertex indices by value; n + 1 <= 17 */
static void
order(struct nm *s)
{
	size_t i, j, k;

	for (i = 1; i <= s->n; i++) {
		k = s->idx[i];
		for (j = i; j > 0 && s->fv[s->idx[j - 1]] > s->fv[k]; j--)
			s->idx[j] = s->idx[j - 1];
		s->idx[j] = k;
	}
}

/*
 * Every vertex near the best in x and, when asked, in f (MATLAB's
 * fminsearch test).  Not in f by default: near a minimum of 0, a test
 * relative to f is never met.
 */
static int
converged(const struct nm *s)
{
	const double *b = s->v + s->idx[0] * s->n;
	double fb = s->fv[s->idx[0]], d;
	size_t i, j;

	for (i = 1; i <= s->n; i++) {
		const double *x = s->v + s->idx[i] * s->n;

		d = s->fv[s->idx[i]] - fb;
		if ((s->ftol > 0 || s->fatol > 0) &&
		    !(d <= s->ftol * fabs(fb) + s->fatol))
			return 0;
		if (isinf(d))
			return 0;
		for (j = 0; j < s->n; j++)
			if (!(fabs(x[j] - b[j]) <= s->xtol * (fabs(b[j]) +
			    s->step[j])))
				return 0;
	}
	return 1;
}

/* a fresh simplex: x0 and a step along each axis, inward at an upper bound */
static void
build(struct nm *s, const double *x0)
{
	size_t i, j, n = s->n;
	double *x;

	for (i = 0; i <= n; i++) {
		x = s->v + i * n;
		memcpy(x, x0, n * sizeof(*x));
		if (i > 0) {
			j = i - 1;
			x[j] += s->step[j];
			if (s->hi && x[j] > s->hi[j])
				x[j] = x0[j] - s->step[j];
		}
		s->fv[i] = eval(s, x);
		s->idx[i] = i;
	}
	order(s);
}

/* y = c + t (x - c), projected */
static void
along(const struct nm *s, const double *c, const double *x, double t,
    double *y)
{
	size_t j;

	for (j = 0; j < s->n; j++)
		y[j] = c[j] + t * (x[j] - c[j]);
	project(s, y);
}

/* One Nelder-Mead iteration; returns 1 when the budget is spent. */
static int
step_once(struct nm *s)
{
	double c[SIMPLEX_MAXN], xr[SIMPLEX_MAXN], xe[SIMPLEX_MAXN];
	double fr, fe, fc, *w, *b;
	size_t i, j, n = s->n, iw = s->idx[n];

	w = s->v + iw * n;
	for (j = 0; j < n; j++) {
		c[j] = 0;
		for (i = 0; i < n; i++)
			c[j] += s->v[s->idx[i] * n + j];
		c[j] /= (double)n;
	}
	along(s, c, w, -s->alpha, xr);
	fr = eval(s, xr);
	if (fr < s->fv[s->idx[0]]) {
		along(s, c, xr, s->beta, xe);
		fe = eval(s, xe);
		if (fe < fr) {
			memcpy(w, xe, n * sizeof(*w));
			s->fv[iw] = fe;
		} else {
			memcpy(w, xr, n * sizeof(*w));
			s->fv[iw] = fr;
		}
		return s->neval >= s->maxeval;
	}
	if (fr < s->fv[s->idx[n - 1]]) {
		memcpy(w, xr, n * sizeof(*w));
		s->fv[iw] = fr;
		return s->neval >= s->maxeval;
	}
	/* contract: outside (towards xr) when xr beats the worst, else inside */
	if (fr < s->fv[iw]) {
		along(s, c, xr, s->gamma, xe);
		fc = eval(s, xe);
		if (fc <= fr) {
			memcpy(w, xe, n * sizeof(*w));
			s->fv[iw] = fc;
			return s->neval >= s->maxeval;
		}
	} else {
		along(s, c, w, s->gamma, xe);
		fc = eval(s, xe);
		if (fc < s->fv[iw]) {
			memcpy(w, xe, n * sizeof(*w));
			s->fv[iw] = fc;
			return s->neval >= s->maxeval;
		}
	}
	/* shrink towards the best vertex */
	b = s->v + s->idx[0] * n;
	for (i = 1; i <= n; i++) {
		double *x = s->v + s->idx[i] * n;

		along(s, b, x, s->delta, x);
		s->fv[s->idx[i]] = eval(s, x);
		if (s->neval >= s->maxeval)
			return 1;
	}
	return s->neval >= s->maxeval;
}

/* One simplex from x to convergence; x and *fx become its best vertex. */
static int
run(struct nm *s, double *x, double *fx)
{
	int st = SIMPLEX_OK;

	build(s, x);
	while (!converged(s)) {
		if (s->neval >= s->maxeval || step_once(s)) {
			st = SIMPLEX_MAXEVAL;
			order(s);
			break;
		}
		order(s);
	}
	memcpy(x, s->v + s->idx[0] * s->n, s->n * sizeof(*x));
	*fx = s->fv[s->idx[0]];
	return st;
}

int
simplex_min(simplex_fn f, void *ctx, size_t n, double *x,
    const struct simplex_opt *opt, struct simplex_res *res)
{
	struct simplex_opt def;
	struct nm s;
	double best[SIMPLEX_MAXN], fbest, fx;
	size_t j;
	int st, k = 0;

	if (opt == NULL) {
		simplex_defaults(&def);
		opt = &def;
	}
	if (res)
		memset(res, 0, sizeof(*res));
	if (n < 1 || n > SIMPLEX_MAXN || !(opt->xtol >= 0) ||
	    !(opt->ftol >= 0) || !(opt->fatol >= 0) || opt->restarts < 0)
		return SIMPLEX_EDOMAIN;
	memset(&s, 0, sizeof(s));
	s.f = f;
	s.ctx = ctx;
	s.n = n;
	s.lo = opt->lo;
	s.hi = opt->hi;
	s.xtol = opt->xtol;
	s.ftol = opt->ftol;
	s.fatol = opt->fatol;
	s.maxeval = opt->maxeval > 0 ? opt->maxeval :
	    200 * (long)(n * n) + 2000;
	/* Gao and Han's coefficients; the classic 1, 2, 1/2, 1/2 for n <= 2 */
	s.alpha = 1;
	s.beta = n > 2 ? 1 + 2.0 / (double)n : 2;
	s.gamma = n > 2 ? 0.75 - 0.5 / (double)n : 0.5;
	s.delta = n > 2 ? 1 - 1.0 / (double)n : 0.5;
	project(&s, x);
	for (j = 0; j < n; j++) {
		s.step[j] = opt->step ? fabs(opt->step[j]) :
		    x[j] != 0 ? 0.05 * fabs(x[j]) : 2.5e-4;
		if (!(s.step[j] > 0) || !isfinite(s.step[j]) ||
		    !isfinite(x[j]))
			return SIMPLEX_EDOMAIN;
	}
	memcpy(best, x, n * sizeof(*x));
	fbest = eval(&s, best);
	if (!isfinite(fbest))
		return SIMPLEX_EDOMAIN;
	st = run(&s, best, &fbest);
	/* restart while a fresh simplex still finds something better */
	while (st == SIMPLEX_OK && k < opt->restarts) {
		memcpy(x, best, n * sizeof(*x));
		st = run(&s, x, &fx);
		k++;
		if (fx < fbest) {
			int better = fbest - fx > s.ftol * fabs(fbest) +
			    s.fatol;

			memcpy(best, x, n * sizeof(*x));
			fbest = fx;
			if (!better)
				break;
		} else
			break;
	}
	memcpy(x, best, n * sizeof(*x));
	if (res) {
		res->f = fbest;
		res->neval = s.neval;
		res->restarts = k;
		res->status = st;
	}
	return st;
}
