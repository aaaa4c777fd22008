/* Dense matrices, Lyapunov and Riccati equations: see care.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "care.h"
#include "linalg.h"
#include "util.h"

#define SIGN_MAXIT	100
#define NK_MAXIT	8
/* the largest relative residual of a solution (the sign function stops
 * at its rounding floor; the refinement must then get this far) */
#define CARE_TOL	1e-8

void
mat_mul(const double *a, const double *b, double *c, size_t m, size_t k,
    size_t n)
{
	size_t i, j, l;

	for (i = 0; i < m; i++) {
		for (j = 0; j < n; j++)
			c[i * n + j] = 0;
		for (l = 0; l < k; l++) {
			double ail = a[i * k + l];

			if (ail == 0)
				continue;
			for (j = 0; j < n; j++)
				c[i * n + j] += ail * b[l * n + j];
		}
	}
}

void
mat_transpose(const double *a, double *b, size_t m, size_t n)
{
	size_t i, j;

	for (i = 0; i < m; i++)
		for (j = 0; j < n; j++)
			b[j * m + i] = a[i * n + j];
}

double
mat_norm_f(const double *a, size_t m, size_t n)
{
	double s = 0, scale = 0;
	size_t i;

	for (i = 0; i < m * n; i++)
		scale = fmax(scale, fabs(a[i]));
	if (scale == 0 || !isfinite(scale))
		return scale;
	for (i = 0; i < m * n; i++)
		s += (a[i] / scale) * (a[i] / scale);
	return scale * sqrt(s);
}

static double
norm1(const double *a, size_t n)
{
	double best = 0, s;
	size_t i, j;

	for (j = 0; j < n; j++) {
		for (s = 0, i = 0; i < n; i++)
			s += fabs(a[i * n + j]);
		best = fmax(best, s);
	}
	return best;
}

/* Gauss-Jordan elimination with partial pivoting */
int
mat_inv(const double *a, double *ai, size_t n, double *log2det)
{
	double *w = xmalloc(n * 2 * n * sizeof(*w)), ld = 0, amax = 0;
	size_t i, j, k, p, n2 = 2 * n;
	int rc = 0;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			w[i * n2 + j] = a[i * n + j];
			w[i * n2 + n + j] = i == j;
			amax = fmax(amax, fabs(a[i * n + j]));
		}
	for (k = 0; k < n && rc == 0; k++) {
		double piv, t;

		for (p = k, i = k + 1; i < n; i++)
			if (fabs(w[i * n2 + k]) > fabs(w[p * n2 + k]))
				p = i;
		piv = w[p * n2 + k];
		if (!(fabs(piv) > 1e-300 && fabs(piv) > amax * 1e-17)) {
			rc = -1;
			break;
		}
		if (p != k)
			for (j = 0; j < n2; j++) {
				t = w[k * n2 + j];
				w[k * n2 + j] = w[p * n2 + j];
				w[p * n2 + j] = t;
			}
		ld += log2(fabs(piv));
		for (j = 0; j < n2; j++)
			w[k * n2 + j] /= piv;
		for (i = 0; i < n; i++) {
			double fct = w[i * n2 + k];

			if (i == k || fct == 0)
				continue;
			for (j = 0; j < n2; j++)
				w[i * n2 + j] -= fct * w[k * n2 + j];
		}
	}
	if (rc == 0) {
		for (i = 0; i < n; i++)
			for (j = 0; j < n; j++) {
				ai[i * n + j] = w[i * n2 + n + j];
				if (!isfinite(ai[i * n + j]))
					rc = -1;
			}
		if (log2det)
			*log2det = ld;
	}
	free(w);
	return rc;
}

/* exp(a) by scaling and squaring with the (6, 6) Pade approximant */
int
mat_expm(const double *a, double *e, size_t n)
{
	size_t nn = n * n, i, k;
	double *x = xmalloc(nn * sizeof(*x)), *p = xmalloc(nn * sizeof(*p));
	double *num = xmalloc(nn * sizeof(*num));
	double *den = xmalloc(nn * sizeof(*den)), *t = xmalloc(nn * sizeof(*t));
	double nrm = norm1(a, n), c = 1, sc;
	int s = 0, q = 6, rc = 0;

	if (!isfinite(nrm)) {
		rc = -1;
		goto out;
	}
	if (nrm > 0.5)
		s = (int)ceil(log2(nrm / 0.5));
	sc = ldexp(1, -s);
	for (i = 0; i < nn; i++) {
		x[i] = a[i] * sc;
		p[i] = 0;
		num[i] = den[i] = 0;
	}
	for (i = 0; i < n; i++)
		p[i * n + i] = num[i * n + i] = den[i * n + i] = 1;
	for (k = 1; k <= (size_t)q; k++) {
		c *= (double)(q - (int)k + 1) / (double)(k * (2 * q - k + 1));
		mat_mul(p, x, t, n, n, n);
		memcpy(p, t, nn * sizeof(*p));
		for (i = 0; i < nn; i++) {
			num[i] += c * p[i];
			den[i] += (k % 2 ? -c : c) * p[i];
		}
	}
	if (mat_inv(den, den, n, NULL) != 0) {
		rc = -1;
		goto out;
	}
	mat_mul(den, num, e, n, n, n);
	for (k = 0; k < (size_t)s; k++) {
		mat_mul(e, e, t, n, n, n);
		memcpy(e, t, nn * sizeof(*e));
	}
out:
	free(x);
	free(p);
	free(num);
	free(den);
	free(t);
	return rc;
}

/* r = a^T p + p a + q, n x n */
static void
lyap_resid(const double *a, const double *p, const double *q, double *r,
    size_t n)
{
	size_t i, j, k;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			double s = q[i * n + j];

			for (k = 0; k < n; k++)
				s += a[k * n + i] * p[k * n + j] +
				    p[i * n + k] * a[k * n + j];
			r[i * n + j] = s;
		}
}

static void
symmetrise(double *x, size_t n)
{
	size_t i, j;

	for (i = 0; i < n; i++)
		for (j = 0; j < i; j++)
			x[i * n + j] = x[j * n + i] =
			    0.5 * (x[i * n + j] + x[j * n + i]);
}

/*
 * One step of the scaled Newton iteration for the matrix sign over the n
 * entries of a: a = (c a + ai / c) / 2, ai the inverse of a.  1 when it
 * has converged, -1 when it overflowed, 0 to go on.  Converged: after
 * the first step, the change (relative to the new norm) is at most tol,
 * or it is below 1e-6 and no less than half the last (*last): the
 * iteration, quadratic until then, has reached the noise of the
 * inverses of an ill-conditioned a (Higham, Functions of Matrices, 5.8),
 * and the refinement that follows is what makes the solution exact.
 */
static int
sign_step(double *a, const double *ai, size_t n, double c, double tol,
    size_t it, double *last)
{
	double diff = 0, nrm = 0, nv, d;
	size_t i;

	for (i = 0; i < n; i++) {
		nv = 0.5 * (c * a[i] + ai[i] / c);
		diff += fabs(nv - a[i]);
		nrm += fabs(nv);
		a[i] = nv;
	}
	if (!isfinite(nrm))
		return -1;
	d = diff / nrm;
	if (it == 0) {
		*last = d;
		return 0;
	}
	if (d <= tol || (d <= 1e-6 && d > 0.5 * *last))
		return 1;
	*last = d;
	return 0;
}

/*
 * A^T P + P A + Q = 0 by the sign function: with A_0 = A, Q_0 = Q,
 *	A_{k+1} = (c A_k + (c A_k)^-1) / 2,
 *	Q_{k+1} = (c Q_k + A_k^-T Q_k A_k^-1 / c) / 2,
 * A_k -> -I and Q_k -> 2 P (Roberts 1971), c the determinant scaling.
 */
static int
lyap_sign(const double *a, const double *q, double *p, size_t n)
{
	size_t nn = n * n, i, it;
	double *ak = xmalloc(nn * sizeof(*ak)), *ai = xmalloc(nn * sizeof(*ai));
	double *qk = xmalloc(nn * sizeof(*qk)), *t = xmalloc(nn * sizeof(*t));
	double *t2 = xmalloc(nn * sizeof(*t2)), *u = xmalloc(nn * sizeof(*u));
	double ld, c, last = 0;
	int rc = -1, st;

	memcpy(ak, a, nn * sizeof(*ak));
	memcpy(qk, q, nn * sizeof(*qk));
	for (it = 0; it < SIGN_MAXIT; it++) {
		if (mat_inv(ak, ai, n, &ld) != 0)
			goto out;
		c = it < 20 ? exp2(-ld / (double)n) : 1;
		/* Q_k: A^-T Q A^-1 */
		mat_mul(qk, ai, t, n, n, n);
		mat_transpose(ai, t2, n, n);
		mat_mul(t2, t, u, n, n, n);
		for (i = 0; i < nn; i++)
			qk[i] = 0.5 * (c * qk[i] + u[i] / c);
		if ((st = sign_step(ak, ai, nn, c, 1e-13, it, &last)) < 0)
			goto out;
		if (st)
			break;
	}
	if (it == SIGN_MAXIT)
		goto out;
	for (i = 0; i < nn; i++)
		p[i] = 0.5 * qk[i];
	symmetrise(p, n);
	rc = 0;
out:
	free(ak);
	free(ai);
	free(qk);
	free(t);
	free(t2);
	free(u);
	return rc;
}

/* the sign function's solution, then refinement steps on the residual
 * (A^T D + D A = -(A^T P + P A + Q)) while it falls */
int
lyap_solve(const double *a, const double *q, double *p, size_t n,
    double *resid)
{
	size_t nn = n * n, i, it;
	double *r = xmalloc(nn * sizeof(*r)), *dp = xmalloc(nn * sizeof(*dp));
	double *pn = xmalloc(nn * sizeof(*pn)), nq = mat_norm_f(q, n, n), rr,
	    best;
	int rc = -1;

	if (nq == 0)
		nq = 1;
	if (lyap_sign(a, q, p, n) != 0)
		goto out;
	lyap_resid(a, p, q, r, n);
	best = mat_norm_f(r, n, n) / nq;
	for (it = 0; it < 3 && best > 1e-15; it++) {
		if (lyap_sign(a, r, dp, n) != 0)
			break;
		for (i = 0; i < nn; i++)
			pn[i] = p[i] + dp[i];
		lyap_resid(a, pn, q, r, n);
		rr = mat_norm_f(r, n, n) / nq;
		if (!(rr < best)) {
			lyap_resid(a, p, q, r, n);
			break;
		}
		best = rr;
		memcpy(p, pn, nn * sizeof(*p));
	}
	if (!(best <= CARE_TOL))
		goto out;
	if (resid)
		*resid = best;
	rc = 0;
out:
	free(r);
	free(dp);
	free(pn);
	return rc;
}

/* r = A^T X + X A - X G X + Q; *scale = ||Q|| + ||X G X|| */
static double
care_resid(const double *a, const double *g, const double *q,
    const double *x, double *r, double *t, size_t n)
{
	double *xgx = xmalloc(n * n * sizeof(*xgx)), sc;
	size_t i;

	mat_mul(g, x, t, n, n, n);
	mat_mul(x, t, xgx, n, n, n);
	lyap_resid(a, x, q, r, n);
	for (i = 0; i < n * n; i++)
		r[i] -= xgx[i];
	sc = mat_norm_f(q, n, n) + mat_norm_f(xgx, n, n);
	free(xgx);
	return mat_norm_f(r, n, n) / (sc > 0 ? sc : 1);
}

int
care_solve(const double *a, const double *b, const double *q,
    const double *r, const double *nx, size_t n, size_t m, double *x,
    double *g, double *resid)
{
	size_t n2 = 2 * n, nn = n * n, i, j, k, it;
	double *ri = xmalloc(m * m * sizeof(*ri));
	double *ap = xmalloc(nn * sizeof(*ap)), *qp = xmalloc(nn * sizeof(*qp));
	double *gg = xmalloc(nn * sizeof(*gg)), *t = xmalloc(nn * sizeof(*t));
	double *rb = xmalloc(m * n * sizeof(*rb));	/* R^-1 B^T */
	double *rn = xmalloc(m * n * sizeof(*rn));	/* R^-1 N^T */
	double *z = xmalloc(n2 * n2 * sizeof(*z));
	double *zi = xmalloc(n2 * n2 * sizeof(*zi));
	double *ls = xmalloc(n2 * n * sizeof(*ls));
	double *rhs = xmalloc(n2 * sizeof(*rhs)), *col = xmalloc(n * sizeof(*col));
	double *work = xmalloc(3 * n * sizeof(*work));
	double *res = xmalloc(nn * sizeof(*res)), *xn = xmalloc(nn * sizeof(*xn));
	double *ak = xmalloc(nn * sizeof(*ak)), *qk = xmalloc(nn * sizeof(*qk));
	double ld, c, rr, best, last = 0;
	int rc = -1, st;

	if (mat_inv(r, ri, m, NULL) != 0)
		goto out;
	/* R^-1 B^T and R^-1 N^T */
	for (i = 0; i < m; i++)
		for (j = 0; j < n; j++) {
			double sb = 0, sn = 0;

			for (k = 0; k < m; k++) {
				sb += ri[i * m + k] * b[j * m + k];
				if (nx)
					sn += ri[i * m + k] * nx[j * m + k];
			}
			rb[i * n + j] = sb;
			rn[i * n + j] = sn;
		}
	/* A' = A - B R^-1 N^T, Q' = Q - N R^-1 N^T, G = B R^-1 B^T */
	mat_mul(b, rn, t, n, m, n);
	for (i = 0; i < nn; i++)
		ap[i] = a[i] - t[i];
	mat_mul(b, rb, gg, n, m, n);
	for (i = 0; i < nn; i++)
		qp[i] = q[i];
	if (nx) {
		mat_mul(nx, rn, t, n, m, n);
		for (i = 0; i < nn; i++)
			qp[i] -= t[i];
	}
	symmetrise(qp, n);
	symmetrise(gg, n);
	/* the Hamiltonian [[A', -G], [-Q', -A'^T]] and its sign */
	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			z[i * n2 + j] = ap[i * n + j];
			z[i * n2 + n + j] = -gg[i * n + j];
			z[(n + i) * n2 + j] = -qp[i * n + j];
			z[(n + i) * n2 + n + j] = -ap[j * n + i];
		}
	for (it = 0; it < SIGN_MAXIT; it++) {
		if (mat_inv(z, zi, n2, &ld) != 0)
			goto out;
		c = it < 30 ? exp2(-ld / (double)n2) : 1;
		if ((st = sign_step(z, zi, n2 * n2, c, 1e-12, it, &last)) <
		    0)
			goto out;
		if (st)
			break;
	}
	if (it == SIGN_MAXIT)
		goto out;
	/* [W12; W22 + I] X = -[W11 + I; W21], column by column */
	for (j = 0; j < n; j++) {
		for (i = 0; i < n2; i++) {
			for (k = 0; k < n; k++)
				ls[i * n + k] = z[i * n2 + n + k] +
				    (i >= n && i - n == k);
			rhs[i] = -(z[i * n2 + j] + (i == j));
		}
		if (linalg_qr_lsq(ls, n2, n, rhs, col, NULL, NULL, work) != 0)
			goto out;
		for (i = 0; i < n; i++)
			x[i * n + j] = col[i];
	}
	symmetrise(x, n);
	/* Newton-Kleinman refinement: (A' - G X)^T X+ + X+ (A' - G X)
	   + Q' + X G X = 0, while the residual falls */
	best = care_resid(ap, gg, qp, x, res, t, n);
	for (it = 0; it < NK_MAXIT && best > 1e-15; it++) {
		mat_mul(gg, x, t, n, n, n);
		for (i = 0; i < nn; i++)
			ak[i] = ap[i] - t[i];
		mat_mul(x, t, qk, n, n, n);
		for (i = 0; i < nn; i++)
			qk[i] += qp[i];
		symmetrise(qk, n);
		if (lyap_solve(ak, qk, xn, n, NULL) != 0)
			break;
		rr = care_resid(ap, gg, qp, xn, res, t, n);
		if (!(rr < best))
			break;
		best = rr;
		memcpy(x, xn, nn * sizeof(*x));
	}
	if (!(best <= CARE_TOL))
		goto out;
	if (resid)
		*resid = best;
	/* G = R^-1 (B^T X + N^T) */
	mat_mul(rb, x, g, m, n, n);
	for (i = 0; i < m * n; i++)
		g[i] += rn[i];
	rc = 0;
out:
	free(ri);
	free(ap);
	free(qp);
	free(gg);
	free(t);
	free(rb);
	free(rn);
	free(z);
	free(zi);
	free(ls);
	free(rhs);
	free(col);
	free(work);
	free(res);
	free(xn);
	free(ak);
	free(qk);
	return rc;
}
