/*
 * Herschel-Bulkley fits of flow curves (ident_hb.h).  The rates are
 * scaled by their geometric mean gr, so that the model reads
 * stress = tau_y + Kp (rate/gr)^n with Kp = K gr^n of the order of the
 * stresses: the normal equations stay well conditioned over decades of
 * rate.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ident.h"
#include "ident_hb.h"
#include "linalg.h"
#include "util.h"

#define LN_NMIN	(-3.912023005428146)	/* ln 0.02 */
#define LN_NMAX	1.6094379124341003	/* ln 5 */
#define NGRID	80

struct data {
	const double *lg;	/* ln(rate/gr) */
	const double *s;
	size_t m;
};

static double	line(const struct data *, double, double *, double *);
static double	jrow(const double *, double, double, double *);
static void	jtj_add(double *, const double *);

void
hb_acc_init(struct hb_acc *a, double rate_min, double rate_max)
{
	memset(a, 0, sizeof(*a));
	a->rate_min = rate_min;
	a->rate_max = rate_max;
}

void
hb_acc_add(struct hb_acc *a, double rate, double stress)
{
	if (rate == 0 || !(fabs(rate) >= a->rate_min) ||
	    !(fabs(rate) <= a->rate_max) || !isfinite(rate) ||
	    !isfinite(stress))
		return;
	if (a->n == a->cap) {
		a->cap = a->cap ? 2 * a->cap : 64;
		a->g = xrealloc(a->g, a->cap * sizeof(*a->g));
		a->s = xrealloc(a->s, a->cap * sizeof(*a->s));
	}
	a->g[a->n] = fabs(rate);
	a->s[a->n] = rate > 0 ? stress : -stress;
	a->n++;
}

void
hb_acc_free(struct hb_acc *a)
{
	free(a->g);
	free(a->s);
	a->g = a->s = NULL;
	a->n = a->cap = 0;
}

/* the least-squares line stress = ty + kp x, x = (rate/gr)^n: its SSR */
/*
 * The row J of the Jacobian of stress = tau_y + Kp x^n, x = rate/rate_ref,
 * in th = (tau_y, Kp, n) at one point (lg = ln x), and the residual
 * s - model there.
 */
static double
jrow(const double *th, double lg, double s, double *J)
{
	double xi = exp(th[2] * lg);

	J[0] = 1;
	J[1] = xi;
	J[2] = th[1] * xi * lg;
	return s - th[0] - th[1] * xi;
}

/* the lower triangle of G += J J^T (3 x 3) */
static void
jtj_add(double *G, const double *J)
{
	int j, k;

	for (j = 0; j < 3; j++)
		for (k = 0; k <= j; k++)
			G[3 * j + k] += J[j] * J[k];
}

static double
line(const struct data *d, double n, double *ty, double *kp)
{
	double mx = 0, my = 0, sxx = 0, sxy = 0, x, r, ssr = 0;
	size_t i;

	for (i = 0; i < d->m; i++) {
		mx += exp(n * d->lg[i]);
		my += d->s[i];
	}
	mx /= (double)d->m;
	my /= (double)d->m;
	for (i = 0; i < d->m; i++) {
		x = exp(n * d->lg[i]) - mx;
		sxx += x * x;
		sxy += x * (d->s[i] - my);
	}
	if (!(sxx > 0))
		return NAN;
	*kp = sxy / sxx;
	*ty = my - *kp * mx;
	for (i = 0; i < d->m; i++) {
		r = d->s[i] - *ty - *kp * exp(n * d->lg[i]);
		ssr += r * r;
	}
	return ssr;
}

int
hb_fit(const struct hb_acc *a, struct hb_fit *f)
{
	struct data d;
	double *lg, lgr = 0, best = INFINITY, bx = 0, x, ssr, ty, kp, lo, hi,
	    x1, x2, f1, f2, th[3], G[9], L[9], g[3], dx[3], inv[9], e, ln,
	    mean = 0, sst = 0, s2, gk, c;
	double J[3];
	const double gold = 0.3819660112501051;
	size_t i, j, k, m = a->n, ndist = 0;
	int it, kb = 0, ok;

	memset(f, 0, sizeof(*f));
	f->tau_y = f->K = f->n = f->se_tau_y = f->se_K = f->se_n = f->r2 =
	    NAN;
	f->count = (long)m;
	for (i = 0; i < m; i++) {
		for (j = 0; j < i; j++)
			if (a->g[j] == a->g[i])
				break;
		if (j == i)
			ndist++;
	}
	if (m < 4 || ndist < 3)
		return IDENT_ETOOFEW;
	lg = xmalloc(m * sizeof(*lg));
	for (i = 0; i < m; i++)
		lgr += log(a->g[i]);
	lgr /= (double)m;
	for (i = 0; i < m; i++) {
		lg[i] = log(a->g[i]) - lgr;
		mean += a->s[i];
	}
	mean /= (double)m;
	for (i = 0; i < m; i++)
		sst += (a->s[i] - mean) * (a->s[i] - mean);
	d.lg = lg;
	d.s = a->s;
	d.m = m;
	/* the residual profiled over ln n: a grid, then golden sections */
	for (k = 0; k <= NGRID; k++) {
		x = LN_NMIN + (LN_NMAX - LN_NMIN) * (double)k / NGRID;
		ssr = line(&d, exp(x), &ty, &kp);
		if (ssr < best) {
			best = ssr;
			bx = x;
			kb = (int)k;
		}
	}
	if (!isfinite(best)) {
		free(lg);
		return IDENT_ESINGULAR;
	}
	f->n_at_bound = kb == 0 || kb == NGRID;
	lo = bx - (LN_NMAX - LN_NMIN) / NGRID;
	hi = bx + (LN_NMAX - LN_NMIN) / NGRID;
	if (lo < LN_NMIN)
		lo = LN_NMIN;
	if (hi > LN_NMAX)
		hi = LN_NMAX;
	x1 = lo + gold * (hi - lo);
	x2 = hi - gold * (hi - lo);
	f1 = line(&d, exp(x1), &ty, &kp);
	f2 = line(&d, exp(x2), &ty, &kp);
	for (it = 0; it < 100 && hi - lo > 1e-12; it++) {
		if (f1 <= f2) {
			hi = x2;
			x2 = x1;
			f2 = f1;
			x1 = lo + gold * (hi - lo);
			f1 = line(&d, exp(x1), &ty, &kp);
		} else {
			lo = x1;
			x1 = x2;
			f1 = f2;
			x2 = hi - gold * (hi - lo);
			f2 = line(&d, exp(x2), &ty, &kp);
		}
	}
	th[2] = exp(0.5 * (lo + hi));
	ssr = line(&d, th[2], &th[0], &th[1]);
	/* Gauss-Newton on (tau_y, Kp, n), the step halved until it helps */
	for (it = 0; it < 50; it++) {
		memset(G, 0, sizeof(G));
		memset(g, 0, sizeof(g));
		for (i = 0; i < m; i++) {
			e = jrow(th, lg[i], a->s[i], J);
			for (j = 0; j < 3; j++)
				g[j] += J[j] * e;
			jtj_add(G, J);
		}
		memcpy(L, G, sizeof(L));
		if (linalg_chol(L, 3) != 0)
			break;
		memcpy(dx, g, sizeof(dx));
		linalg_chol_solve(L, 3, dx);
		ok = 0;
		e = 0;
		for (c = 1; c > 1e-6; c *= 0.5) {
			double t[3] = { th[0] + c * dx[0], th[1] + c * dx[1],
			    th[2] + c * dx[2] }, s = 0, r;

			if (!(t[2] > 0))
				continue;
			for (i = 0; i < m; i++) {
				r = a->s[i] - t[0] - t[1] * exp(t[2] * lg[i]);
				s += r * r;
			}
			if (s <= ssr) {
				ok = 1;
				memcpy(th, t, sizeof(th));
				e = ssr - s;
				ssr = s;
				break;
			}
		}
		if (!ok || e <= 1e-15 * ssr)
			break;
	}
	ln = lgr;
	f->tau_y = th[0];
	f->n = th[2];
	f->K = th[1] * exp(-th[2] * ln);
	f->r2 = sst > 0 ? 1 - ssr / sst : NAN;
	/* the standard errors at the minimum: s^2 (J^T J)^-1 */
	memset(G, 0, sizeof(G));
	for (i = 0; i < m; i++) {
		jrow(th, lg[i], a->s[i], J);
		jtj_add(G, J);
	}
	free(lg);
	memcpy(L, G, sizeof(L));
	if (m > 3 && linalg_chol(L, 3) == 0) {
		for (j = 0; j < 3; j++) {
			double b[3] = { 0, 0, 0 };

			b[j] = 1;
			linalg_chol_solve(L, 3, b);
			for (k = 0; k < 3; k++)
				inv[3 * k + j] = b[k];
		}
		s2 = ssr / (double)(m - 3);
		f->se_tau_y = sqrt(s2 * inv[0]);
		f->se_n = sqrt(s2 * inv[8]);
		/* K = Kp gr^-n: dK = gr^-n dKp - K ln(gr) dn */
		gk = exp(-th[2] * ln);
		f->se_K = sqrt(s2 * (gk * gk * inv[4] + f->K * f->K * ln * ln *
		    inv[8] - 2 * gk * f->K * ln * inv[5]));
	} else if (m > 3)
		return IDENT_ESINGULAR;
	return IDENT_OK;
}
