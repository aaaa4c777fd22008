/*
 * Chebyshev models (PHYSICS.md section 5): the basis, the model and its
 * evaluation.  See cheb.h for the conventions; the file formats are in
 * chebfile.c, the sums and the fits in chebsums.c and chebsolve.c, the
 * threaded accumulator in chebacc.c.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "chebint.h"

#define PI		3.14159265358979323846

const char *const cheb_method_name[CHEB_NMETHOD] = {
	[CHEB_LSQ] = "lsq", [CHEB_SHEPARD] = "shepard"
};

/*
 * The basis
 */

double
cheb_map(double x, double lo, double hi)
{
	double u;

	if (!(hi > lo))
		return 0;	/* a constant variable drops out */
	u = (2 * x - hi - lo) / (hi - lo);
	/* rounding can step just outside at the bounds */
	return u < -1 ? -1 : u > 1 ? 1 : u;
}

void
cheb_T(double u, int n, double *t)
{
	double tu = 2 * u;
	int k;

	t[0] = 1;
	if (n >= 1)
		t[1] = u;
	for (k = 2; k <= n; k++)
		t[k] = tu * t[k - 1] - t[k - 2];
}

double
cheb_node(int m, int M)
{
	/* cos(pi (m + 1/2) / M) written as a sine of a symmetric angle:
	   the nodes come out exactly antisymmetric, the middle one of an
	   odd M exactly 0 (as NumPy's chebpts1) */
	return sin(PI * (double)(M - 1 - 2 * m) / (2.0 * M));
}

size_t
cheb_ncoef(int nvar, const int *deg)
{
	size_t n = 1;
	int d;

	for (d = 0; d < nvar; d++)
		n *= (size_t)deg[d] + 1;
	return n;
}

size_t
cheb_prod(const int *len, int from, int to)
{
	size_t n = 1;
	int d;

	for (d = from; d < to; d++)
		n *= (size_t)len[d];
	return n;
}

/* the multi-index of flat index k (row-major, last fastest) */
void
cheb_multi_index(int nvar, const int *len, size_t k, int *idx)
{
	int d;

	for (d = nvar - 1; d >= 0; d--) {
		idx[d] = (int)(k % (size_t)len[d]);
		k /= (size_t)len[d];
	}
}

/*
 * Models
 */

void
cheb_model_init(struct cheb_model *m)
{
	memset(m, 0, sizeof(*m));
	m->absvar = -1;
	m->power = 8;
	m->cond = NAN;
	m->e = NAN;
	m->tlo = NAN;
	m->thi = NAN;
}

void
cheb_model_free(struct cheb_model *m)
{
	free(m->c);
	m->c = NULL;
	m->ncoef = 0;
}

double
cheb_eval(const struct cheb_model *m, const double *vars, int *clamped)
{
	double t[CHEB_MAXVAR][CHEB_MAXDEG + 1], pre[CHEB_MAXVAR + 1];
	double x, s, acc;
	const double *cc, *tl;
	int d, idx[CHEB_MAXVAR], cl = 0, last = m->nvar - 1, k, nk;
	size_t o, nouter;

	if (clamped)
		*clamped = 0;
	for (d = 0; d <= last; d++) {
		x = d == m->absvar ? fabs(vars[d]) : vars[d];
		if (isnan(x))
			return NAN;
		if (x < m->lo[d]) {
			x = m->lo[d];
			cl = 1;
		} else if (x > m->hi[d]) {
			x = m->hi[d];
			cl = 1;
		}
		cheb_T(cheb_map(x, m->lo[d], m->hi[d]), m->deg[d], t[d]);
		idx[d] = 0;
	}
	if (clamped)
		*clamped = cl;
	/* sum over the last index inside, weighted by the product of the
	   others (kept as prefix products along an odometer) */
	nk = m->deg[last] + 1;
	nouter = m->ncoef / (size_t)nk;
	tl = t[last];
	pre[0] = 1;
	for (d = 0; d < last; d++)
		pre[d + 1] = pre[d] * t[d][0];
	acc = 0;
	for (o = 0, cc = m->c; o < nouter; o++, cc += nk) {
		for (k = 0, s = 0; k < nk; k++)
			s += cc[k] * tl[k];
		acc += pre[last] * s;
		for (d = last - 1; d >= 0; d--) {
			if (++idx[d] <= m->deg[d])
				break;
			idx[d] = 0;
		}
		if (d < 0)
			break;
		for (; d < last; d++)
			pre[d + 1] = pre[d] * t[d][idx[d]];
	}
	return acc;
}

void
cheb_vars3(const struct cheb_model *m, double *vars, int i0, double x0,
    int i1, double x1, int i2, double x2)
{
	int d;

	for (d = 0; d < m->nvar; d++)
		vars[d] = 0;
	if (i0 >= 0)
		vars[i0] = x0;
	if (i1 >= 0)
		vars[i1] = x1;
	if (i2 >= 0)
		vars[i2] = x2;
}

double
cheb_rel_rms(double sse, double sff)
{
	if (!(sff > 0))
		return NAN;
	return sqrt((sse > 0 ? sse : 0) / sff);
}
