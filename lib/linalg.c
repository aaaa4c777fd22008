/*
 * Dense linear algebra for small systems (up to a few thousand unknowns):
 * Cholesky, Householder QR, Hager-Higham condition estimates.  Written for
 * clarity and fixed operation order; the sizes the fits need take well
 * under a second.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "linalg.h"

#ifdef __clang__
#pragma STDC FP_CONTRACT OFF	/* the double-double algorithms need it */
#endif

struct tri {
	const double *a;
	size_t n;
};

static double	dot(const double *, const double *, size_t);
static double	norm1(const double *, size_t);
static void	chol_solve_cb(void *, double *);
static void	upper_solve(const double *, size_t, size_t, double *);
static void	upper_solve_t(const double *, size_t, size_t, double *);
static void	r_solve_cb(void *, double *);
static void	r_solve_t_cb(void *, double *);
static struct dd dot_dd(const struct dd *, const struct dd *, size_t,
		    struct dd);

/* four partial sums: the same order on every machine, and no long
   dependency chain */
static double
dot(const double *x, const double *y, size_t n)
{
	double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
	size_t i = 0;

	for (; i + 4 <= n; i += 4) {
		s0 += x[i] * y[i];
		s1 += x[i + 1] * y[i + 1];
		s2 += x[i + 2] * y[i + 2];
		s3 += x[i + 3] * y[i + 3];
	}
	for (; i < n; i++)
		s0 += x[i] * y[i];
	return (s0 + s1) + (s2 + s3);
}

static double
norm1(const double *x, size_t n)
{
	double s = 0;
	size_t i;

	for (i = 0; i < n; i++)
		s += fabs(x[i]);
	return s;
}

size_t
linalg_chol(double *a, size_t n)
{
	double s, *ri, *rj;
	size_t i, j;

	/* row by row (Cholesky-Banachiewicz): each entry is one dot product
	   of two contiguous rows of L */
	for (i = 0; i < n; i++) {
		ri = a + i * n;
		for (j = 0; j < i; j++) {
			rj = a + j * n;
			ri[j] = (ri[j] - dot(ri, rj, j)) / rj[j];
		}
		s = ri[i] - dot(ri, ri, i);
		if (!(s > 0) || !isfinite(s))
			return i + 1;
		ri[i] = sqrt(s);
	}
	return 0;
}

void
linalg_chol_solve(const double *l, size_t n, double *b)
{
	size_t i, k;
	double s;

	for (i = 0; i < n; i++)
		b[i] = (b[i] - dot(l + i * n, b, i)) / l[i * n + i];
	for (i = n; i-- > 0;) {
		s = b[i];
		for (k = i + 1; k < n; k++)
			s -= l[k * n + i] * b[k];
		b[i] = s / l[i * n + i];
	}
}

double
linalg_sym_norm1(const double *a, size_t n)
{
	double s, best = 0;
	size_t i, j;

	/* column j of a symmetric matrix: a[j][0..j] then a[j+1..n)[j] */
	for (j = 0; j < n; j++) {
		s = 0;
		for (i = 0; i < n; i++)
			s += fabs(i <= j ? a[j * n + i] : a[i * n + j]);
		if (s > best || isnan(s))
			best = s;
	}
	return best;
}

static void
chol_solve_cb(void *ctx, double *x)
{
	const struct tri *t = ctx;

	linalg_chol_solve(t->a, t->n, x);
}

double
linalg_chol_rcond(const double *l, size_t n, double anorm, double *work)
{
	struct tri t = { l, n };
	double inv;

	if (n == 0 || !(anorm > 0))
		return 0;
	/* A is symmetric: A^-T = A^-1 */
	inv = linalg_inv_norm1(n, chol_solve_cb, chol_solve_cb, &t, work);
	return inv > 0 && isfinite(inv) ? 1 / (anorm * inv) : 0;
}

double
linalg_inv_norm1(size_t n, void (*solve)(void *, double *),
    void (*solve_t)(void *, double *), void *ctx, double *work)
{
	double *x = work, *xi = work + n, est, old, alt;
	size_t i, j, jlast;
	int iter, same;

	if (n == 0)
		return 0;
	for (i = 0; i < n; i++)
		x[i] = 1 / (double)n;
	solve(ctx, x);
	if (n == 1)
		return fabs(x[0]);
	est = norm1(x, n);
	for (i = 0; i < n; i++)
		x[i] = xi[i] = x[i] >= 0 ? 1 : -1;
	solve_t(ctx, x);
	for (i = j = 0; i < n; i++)
		if (fabs(x[i]) > fabs(x[j]))
			j = i;
	for (iter = 2;; iter++) {
		memset(x, 0, n * sizeof(*x));
		x[j] = 1;
		solve(ctx, x);
		old = est;
		est = norm1(x, n);
		for (i = 0, same = 1; i < n; i++)
			if ((x[i] >= 0 ? 1 : -1) != xi[i])
				same = 0;
		/* converged: the sign pattern repeats or the estimate stalls */
		if (same || est <= old) {
			if (est < old)
				est = old;
			break;
		}
		for (i = 0; i < n; i++)
			x[i] = xi[i] = x[i] >= 0 ? 1 : -1;
		solve_t(ctx, x);
		jlast = j;
		for (i = j = 0; i < n; i++)
			if (fabs(x[i]) > fabs(x[j]))
				j = i;
		if (fabs(x[jlast]) == fabs(x[j]) || iter >= 5)
			break;
	}
	/* Higham's extra vector guards against the method's blind spots */
	for (i = 0; i < n; i++)
		x[i] = (i % 2 ? -1 : 1) * (1 + (double)i / (double)(n - 1));
	solve(ctx, x);
	alt = 2 * norm1(x, n) / (3 * (double)n);
	return alt > est ? alt : est;
}

/* R x = b for the upper triangle of the first n rows of a (row length ld) */
static void
upper_solve(const double *a, size_t n, size_t ld, double *b)
{
	size_t i;

	for (i = n; i-- > 0;)
		b[i] = (b[i] - dot(a + i * ld + i + 1, b + i + 1, n - i - 1)) /
		    a[i * ld + i];
}

/* R^T x = b */
static void
upper_solve_t(const double *a, size_t n, size_t ld, double *b)
{
	size_t i, k;
	double s;

	for (i = 0; i < n; i++) {
		s = b[i];
		for (k = 0; k < i; k++)
			s -= a[k * ld + i] * b[k];
		b[i] = s / a[i * ld + i];
	}
}

static void
r_solve_cb(void *ctx, double *x)
{
	const struct tri *t = ctx;

	upper_solve(t->a, t->n, t->n, x);
}

static void
r_solve_t_cb(void *ctx, double *x)
{
	const struct tri *t = ctx;

	upper_solve_t(t->a, t->n, t->n, x);
}

size_t
linalg_qr_lsq(double *a, size_t m, size_t n, double *b, double *x,
    double *resid, double *rcond, double *work)
{
	double *w = work, *cn = work + n, nrm, alpha, tau, s, rn, rmax;
	size_t i, j, k;
	struct tri t;

	if (m < n || n == 0)
		return 1;
	/* original column norms: the scale for the rank test */
	for (j = 0; j < n; j++) {
		for (i = 0, s = 0; i < m; i++)
			s += a[i * n + j] * a[i * n + j];
		cn[j] = sqrt(s);
	}
	for (k = 0; k < n; k++) {
		for (i = k, s = 0; i < m; i++)
			s += a[i * n + k] * a[i * n + k];
		nrm = sqrt(s);
		if (!(nrm > 10 * (double)m * DBL_EPSILON * cn[k]) ||
		    !isfinite(nrm))
			return k + 1;
		/* the sign that avoids cancellation in v_k = a_kk - alpha */
		alpha = a[k * n + k] > 0 ? -nrm : nrm;
		a[k * n + k] -= alpha;
		/* H = I - tau v v^T with v the column below and on the
		   diagonal; tau = 2 / v^T v = 1 / (nrm^2 - a_kk alpha) */
		tau = 1 / (nrm * nrm - (a[k * n + k] + alpha) * alpha);
		for (j = k + 1; j < n; j++)
			w[j] = 0;
		s = 0;
		for (i = k; i < m; i++) {
			for (j = k + 1; j < n; j++)
				w[j] += a[i * n + k] * a[i * n + j];
			s += a[i * n + k] * b[i];
		}
		for (i = k; i < m; i++) {
			for (j = k + 1; j < n; j++)
				a[i * n + j] -= tau * a[i * n + k] * w[j];
			b[i] -= tau * a[i * n + k] * s;
		}
		a[k * n + k] = alpha;
	}
	memcpy(x, b, n * sizeof(*x));
	upper_solve(a, n, n, x);
	if (resid) {
		for (i = n, s = 0; i < m; i++)
			s += b[i] * b[i];
		*resid = sqrt(s);
	}
	if (rcond) {
		/* ||R||_1: the largest column sum of the upper triangle */
		for (j = 0, rmax = 0; j < n; j++) {
			for (i = 0, rn = 0; i <= j; i++)
				rn += fabs(a[i * n + j]);
			if (rn > rmax)
				rmax = rn;
		}
		t.a = a;
		t.n = n;
		s = linalg_inv_norm1(n, r_solve_cb, r_solve_t_cb, &t, work);
		*rcond = s > 0 && isfinite(s) ? 1 / (rmax * s) : 0;
	}
	return 0;
}

/* sum of -l[i] l[j] over k < len, in double-double */
static struct dd
dot_dd(const struct dd *x, const struct dd *y, size_t n, struct dd acc)
{
	size_t k;

	for (k = 0; k < n; k++)
		acc = dd_add(acc, dd_neg(dd_mul(x[k], y[k])));
	return acc;
}

size_t
linalg_chol_dd(struct dd *a, size_t n)
{
	struct dd *ri, *rj, s;
	size_t i, j;

	for (i = 0; i < n; i++) {
		ri = a + i * n;
		for (j = 0; j < i; j++) {
			rj = a + j * n;
			ri[j] = dd_div(dot_dd(ri, rj, j, ri[j]), rj[j]);
		}
		s = dot_dd(ri, ri, i, ri[i]);
		if (!(s.hi > 0) || !isfinite(s.hi))
			return i + 1;
		ri[i] = dd_sqrt(s);
	}
	return 0;
}

void
linalg_chol_solve_dd(const struct dd *l, size_t n, struct dd *b)
{
	struct dd s;
	size_t i, k;

	for (i = 0; i < n; i++)
		b[i] = dd_div(dot_dd(l + i * n, b, i, b[i]), l[i * n + i]);
	for (i = n; i-- > 0;) {
		s = b[i];
		for (k = i + 1; k < n; k++)
			s = dd_add(s, dd_neg(dd_mul(l[k * n + i], b[k])));
		b[i] = dd_div(s, l[i * n + i]);
	}
}
