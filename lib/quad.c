/*
 * Gauss-Jacobi rules on [0, 1] for the weight x^c.  The monic orthogonal
 * polynomials of that weight obey p_{k+1} = (x - a_k) p_k - b_k p_{k-1}
 * with the Jacobi coefficients (weight (1 - t)^0 (1 + t)^c on [-1, 1])
 * mapped by x = (1 + t)/2:
 *   a_k = (1 + c^2/((2k + c)(2k + c + 2)))/2   (a_0 = (c + 1)/(c + 2)),
 *   b_k = k^2 (k + c)^2 / ((2k + c)^2 (2k + c + 1)(2k + c - 1)),  k >= 1,
 * and the mass b_0 = 1/(c + 1).  The nodes are the eigenvalues of the
 * symmetric tridiagonal matrix with diagonal a_k and off-diagonal
 * sqrt(b_k) (implicit QL with Wilkinson shifts), polished by Newton on the
 * orthonormal recurrence, whose sum of squares gives the weights.
 */
#include <math.h>

#include "quad.h"

static void	coef(double, int, double *, double *);
static int	tql(int, double *, double *);
static void	orth(int, const double *, const double *, double, double *,
		    double *, double *);

static void
coef(double c, int k, double *a, double *b)
{
	double s = 2.0 * k + c;

	if (k == 0) {
		*a = (c + 1) / (c + 2);
		*b = 1 / (c + 1);
		return;
	}
	*a = 0.5 * (1 + c * c / (s * (s + 2)));
	*b = (double)k * k * (k + c) * (k + c) / (s * s * (s + 1) * (s - 1));
}

/* eigenvalues of the tridiagonal (d, e), e[i] coupling i-1 and i */
static int
tql(int n, double *d, double *e)
{
	int l, m, i, iter;
	double s, r, p, g, f, dd, c, b;

	for (i = 1; i < n; i++)
		e[i - 1] = e[i];
	e[n - 1] = 0;
	for (l = 0; l < n; l++) {
		iter = 0;
		do {
			for (m = l; m < n - 1; m++) {
				dd = fabs(d[m]) + fabs(d[m + 1]);
				if (fabs(e[m]) <= 1e-17 * dd)
					break;
			}
			if (m != l) {
				if (iter++ == 60)
					return -1;
				g = (d[l + 1] - d[l]) / (2 * e[l]);
				r = sqrt(g * g + 1);
				g = d[m] - d[l] + e[l] / (g + (g >= 0 ? r : -r));
				s = c = 1;
				p = 0;
				for (i = m - 1; i >= l; i--) {
					f = s * e[i];
					b = c * e[i];
					r = sqrt(f * f + g * g);
					e[i + 1] = r;
					if (r == 0) {
						d[i + 1] -= p;
						e[m] = 0;
						break;
					}
					s = f / r;
					c = g / r;
					g = d[i + 1] - p;
					r = (d[i] - g) * s + 2 * c * b;
					p = s * r;
					d[i + 1] = g + p;
					g = c * r - b;
				}
				if (r == 0 && i >= l)
					continue;
				d[l] -= p;
				e[l] = g;
				e[m] = 0;
			}
		} while (m != l);
	}
	return 0;
}

/*
 * The orthonormal q_m(x), its derivative, and the sum of q_k^2 for k < m
 * (the reciprocal of the Christoffel weight at a node).
 */
static void
orth(int m, const double *a, const double *sb, double x, double *q,
    double *dq, double *sum)
{
	double q0, q1, d0, d1, qn, dn, s;
	int k;

	q0 = 0;
	d0 = 0;
	q1 = 1 / sb[0];		/* sb[0] = sqrt(b_0) */
	d1 = 0;
	s = q1 * q1;
	for (k = 0; k < m; k++) {
		qn = ((x - a[k]) * q1 - (k > 0 ? sb[k] : 0) * q0) / sb[k + 1];
		dn = (q1 + (x - a[k]) * d1 - (k > 0 ? sb[k] : 0) * d0) /
		    sb[k + 1];
		q0 = q1;
		d0 = d1;
		q1 = qn;
		d1 = dn;
		if (k < m - 1)
			s += q1 * q1;
	}
	*q = q1;
	*dq = d1;
	*sum = s;
}

int
quad_gauss_jacobi(int m, double c, double *x, double *w)
{
	double a[QUAD_MAXN + 1], sb[QUAD_MAXN + 2], d[QUAD_MAXN],
	    e[QUAD_MAXN], b, q, dq, s, t, step;
	int i, k, it;

	if (m < 1 || m > QUAD_MAXN || !(c > -1) || !(c < 1e6))
		return -1;
	for (k = 0; k <= m; k++) {
		coef(c, k, &a[k], &b);
		sb[k] = sqrt(b);
	}
	coef(c, m + 1, &t, &b);
	sb[m + 1] = sqrt(b);
	for (i = 0; i < m; i++) {
		d[i] = a[i];
		e[i] = i > 0 ? sb[i] : 0;
	}
	if (tql(m, d, e) != 0)
		return -1;
	/* sort (insertion: m is small) */
	for (i = 1; i < m; i++) {
		t = d[i];
		for (k = i; k > 0 && d[k - 1] > t; k--)
			d[k] = d[k - 1];
		d[k] = t;
	}
	for (i = 0; i < m; i++) {
		t = d[i];
		for (it = 0; it < 4; it++) {
			orth(m, a, sb, t, &q, &dq, &s);
			if (dq == 0)
				break;
			step = q / dq;
			t -= step;
			if (fabs(step) <= 1e-17 * t)
				break;
		}
		if (!(t > 0 && t < 1))
			return -1;
		orth(m, a, sb, t, &q, &dq, &s);
		x[i] = t;
		w[i] = 1 / s;
	}
	return 0;
}
