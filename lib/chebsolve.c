/*
 * From the sums to the coefficients of a Chebyshev model (PHYSICS.md
 * section 5): least squares from the normal equations, Shepard from the
 * grid (5.9) and (5.8), the error (6.12) of a fit and its
 * cross-validation.  See cheb.h.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "chebint.h"
#include "linalg.h"
#include "util.h"

#ifdef __clang__
#pragma STDC FP_CONTRACT OFF	/* the double-double sums need it */
#endif

/* the normal equations are refused above this condition number: in
   double-double that still leaves 8 digits */
#define COND_MAX	1e24

static struct dd gram_entry(const struct cheb_sums *, const struct dd *,
		    const int *, const int *);
static void	select_folds(const struct cheb_sums *, int, int, struct dd *,
		    struct dd *, double *, struct dd *);
static int	solve_lsq(const struct cheb_sums *, const int *, int, double,
		    double *, double *, char *, size_t);
static int	solve_shepard(const struct cheb_sums *, const int *, int,
		    double *, char *, size_t);

int
cheb_grid(const struct cheb_sums *s, int skip, double *g)
{
	double num, den, hn, hs;
	size_t j, k;
	int f;

	for (j = 0; j < s->nnode; j++) {
		num = den = hn = hs = 0;
		for (f = 0; f < s->folds; f++) {
			if (f == skip)
				continue;
			k = (size_t)f * s->nnode + j;
			num += s->num[k];
			den += s->den[k];
			hn += s->hitn[k];
			hs += s->hits[k];
		}
		if (hn > 0)
			g[j] = hs / hn;	/* the mean of the records on it */
		else if (den > 0)
			g[j] = num / den;
		else
			return -1;
	}
	return 0;
}

void
cheb_grid_coef(int nvar, const int *nodes, const double *g, const int *deg,
    double *c)
{
	size_t size = cheb_prod(nodes, 0, nvar), pre, post, a, q, r;
	double *in = xmalloc(size * sizeof(double));
	double *out = xmalloc(size * sizeof(double)), *A, *tmp, s;
	int d, M, i, p, cur[CHEB_MAXVAR];

	memcpy(in, g, size * sizeof(double));
	memcpy(cur, nodes, (size_t)nvar * sizeof(int));
	/* (5.8) is separable: contract one variable at a time with
	   A[i][p] = (c_i / M) T_i(x_p), c_0 = 1, c_i = 2 */
	for (d = 0; d < nvar; d++) {
		M = nodes[d];
		A = xmalloc((size_t)M * (size_t)(deg[d] + 1) * sizeof(double));
		tmp = xmalloc((size_t)(deg[d] + 1) * sizeof(double));
		for (p = 0; p < M; p++) {
			cheb_T(cheb_node(p, M), deg[d], tmp);
			for (i = 0; i <= deg[d]; i++)
				A[(size_t)i * (size_t)M + (size_t)p] =
				    (i ? 2.0 : 1.0) / M * tmp[i];
		}
		pre = cheb_prod(cur, 0, d);
		post = cheb_prod(cur, d + 1, nvar);
		for (a = 0; a < pre; a++)
			for (i = 0; i <= deg[d]; i++)
				for (r = 0; r < post; r++) {
					s = 0;
					for (q = 0; q < (size_t)M; q++)
						s += A[(size_t)i * (size_t)M +
						    q] * in[(a * (size_t)M + q) *
						    post + r];
					out[(a * (size_t)(deg[d] + 1) +
					    (size_t)i) * post + r] = s;
				}
		cur[d] = deg[d] + 1;
		free(A);
		free(tmp);
		tmp = in;
		in = out;
		out = tmp;
	}
	memcpy(c, in, cheb_ncoef(nvar, deg) * sizeof(double));
	free(in);
	free(out);
}

/* the folds but skip (or only fold only, if only >= 0) summed */
static void
select_folds(const struct cheb_sums *s, int skip, int only, struct dd *mom,
    struct dd *b, double *n, struct dd *sff)
{
	int f;

	memset(mom, 0, s->nmom * sizeof(struct dd));
	memset(b, 0, s->nb * sizeof(struct dd));
	*n = 0;
	*sff = dd_from(0);
	for (f = 0; f < s->folds; f++) {
		if (f == skip || (only >= 0 && f != only))
			continue;
		cheb_vadd_dd(mom, s->mom + (size_t)f * s->nmom, s->nmom);
		cheb_vadd_dd(b, s->b + (size_t)f * s->nb, s->nb);
		*n += s->n[f];
		*sff = dd_add(*sff, s->sff[f]);
	}
}

/*
 * G[i][j] = sum_t prod_d T_{i_d} T_{j_d} = 2^-D sum over the 2^D choices
 * of a_d = i_d + j_d or |i_d - j_d| of mom[a].
 */
static struct dd
gram_entry(const struct cheb_sums *s, const struct dd *mom, const int *i,
    const int *j)
{
	size_t plus[CHEB_MAXVAR], minus[CHEB_MAXVAR], stride = 1, off;
	int d, nvar = s->m.nvar;
	unsigned mask, nmask = 1u << nvar;
	struct dd sum = { 0, 0 };

	for (d = nvar - 1; d >= 0; d--) {
		plus[d] = (size_t)(i[d] + j[d]) * stride;
		minus[d] = (size_t)abs(i[d] - j[d]) * stride;
		stride *= (size_t)s->mdim[d];
	}
	for (mask = 0; mask < nmask; mask++) {
		for (d = 0, off = 0; d < nvar; d++)
			/* cppcheck-suppress uninitvar ; set above for d < nvar */
			off += mask >> d & 1 ? minus[d] : plus[d];
		sum = dd_add(sum, mom[off]);
	}
	sum.hi = ldexp(sum.hi, -nvar);	/* exact */
	sum.lo = ldexp(sum.lo, -nvar);
	return sum;
}

/* the basis of degree deg: multi-indices and places in the sums' b */
static size_t *
basis(const struct cheb_sums *s, const int *deg, int **idx)
{
	int len[CHEB_MAXVAR], d, nvar = s->m.nvar;
	size_t P = cheb_ncoef(nvar, deg), k, *at, stride;

	for (d = 0; d < nvar; d++)
		len[d] = deg[d] + 1;
	*idx = xmalloc(P * (size_t)nvar * sizeof(int));
	at = xmalloc(P * sizeof(size_t));
	for (k = 0; k < P; k++) {
		cheb_multi_index(nvar, len, k, *idx + k * (size_t)nvar);
		at[k] = 0;
		for (d = nvar - 1, stride = 1; d >= 0; d--) {
			at[k] += (size_t)(*idx)[k * (size_t)nvar +
			    (size_t)d] * stride;
			stride *= (size_t)s->m.deg[d] + 1;
		}
	}
	return at;
}

/*
 * The normal equations G c = b in double-double: scaled to a unit
 * diagonal (so the condition estimate measures the basis on these
 * records, not the scale of the variables), factored by Cholesky.  The
 * condition estimate comes from the factor's leading parts, in double.
 */
static int
solve_lsq(const struct cheb_sums *s, const int *deg, int skip, double ridge,
    double *c, double *cond, char *err, size_t esz)
{
	int nvar = s->m.nvar, *idx, d;
	size_t P = cheb_ncoef(nvar, deg), i, j, *at, bad;
	struct dd *mom = xmalloc(s->nmom * sizeof(struct dd));
	struct dd *b = xmalloc(s->nb * sizeof(struct dd));
	struct dd *G = xmalloc(P * P * sizeof(struct dd));
	struct dd *y = xmalloc(P * sizeof(struct dd)), sff;
	double *sc = xmalloc(P * sizeof(double));
	double *work = xmalloc(3 * P * sizeof(double)), *H = NULL;
	double n, anorm, rc;
	int r = -1;

	at = basis(s, deg, &idx);
	select_folds(s, skip, -1, mom, b, &n, &sff);
	if (n < 1) {
		errf(err, esz, "no records to fit");
		goto out;
	}
	for (i = 0; i < P; i++) {
		for (j = 0; j <= i; j++)
			G[i * P + j] = gram_entry(s, mom, idx + i *
			    (size_t)nvar, idx + j * (size_t)nvar);
		G[i * P + i] = dd_add(G[i * P + i], dd_from(ridge * n));
		y[i] = b[at[i]];
	}
	for (i = 0; i < P; i++)
		sc[i] = G[i * P + i].hi > 0 ? 1 / sqrt(G[i * P + i].hi) : 0;
	H = xmalloc(P * P * sizeof(double));
	for (i = 0; i < P; i++) {
		for (j = 0; j <= i; j++) {
			G[i * P + j] = dd_mul_d(dd_mul_d(G[i * P + j], sc[i]),
			    sc[j]);
			H[i * P + j] = G[i * P + j].hi;
		}
		y[i] = dd_mul_d(y[i], sc[i]);
	}
	anorm = linalg_sym_norm1(H, P);
	if ((bad = linalg_chol_dd(G, P)) != 0) {
		int *ix = idx + (bad - 1) * (size_t)nvar, k;
		char b2[128];

		for (d = 0, k = 0; d < nvar && k < 100; d++)
			k += snprintf(b2 + k, sizeof(b2) - (size_t)k, "%s%d",
			    d ? "," : "", ix[d]);
		errf(err, esz, "the normal equations are singular at "
		    "coefficient (%s): the records do not determine a model "
		    "of this degree (too few distinct values of a variable?); "
		    "lower the degree or add a ridge", b2);
		goto out;
	}
	for (i = 0; i < P; i++)
		for (j = 0; j <= i; j++)
			H[i * P + j] = G[i * P + j].hi;
	rc = linalg_chol_rcond(H, P, anorm, work);
	*cond = rc > 0 ? 1 / rc : INFINITY;
	if (!(*cond <= COND_MAX)) {
		errf(err, esz, "the normal equations are too ill-conditioned "
		    "(condition number %.3g > %.0e): the records do not "
		    "determine a model of this degree; lower the degree or "
		    "add a ridge", *cond, COND_MAX);
		goto out;
	}
	linalg_chol_solve_dd(G, P, y);
	for (i = 0; i < P; i++)
		c[i] = dd_mul_d(y[i], sc[i]).hi;
	r = 0;
out:
	free(mom);
	free(b);
	free(G);
	free(H);
	free(y);
	free(sc);
	free(work);
	free(at);
	free(idx);
	return r;
}

static int
solve_shepard(const struct cheb_sums *s, const int *deg, int skip, double *c,
    char *err, size_t esz)
{
	double *g = xmalloc(s->nnode * sizeof(double));
	int r = 0;

	if (cheb_grid(s, skip, g) != 0)
		r = errf(err, esz, "no records to interpolate from");
	else
		cheb_grid_coef(s->m.nvar, s->m.nodes, g, deg, c);
	free(g);
	return r;
}

int
cheb_solve(const struct cheb_sums *s, const int *deg, int skip, double ridge,
    double *c, double *cond, char *err, size_t esz)
{
	int d;

	for (d = 0; d < s->m.nvar; d++)
		if (deg[d] < 0 || deg[d] > s->m.deg[d])
			return errf(err, esz, "variable %s: degree %d is above "
			    "the %d of the sums", s->m.name[d], deg[d],
			    s->m.deg[d]);
	*cond = NAN;
	if (s->m.method == CHEB_SHEPARD)
		return solve_shepard(s, deg, skip, c, err, esz);
	return solve_lsq(s, deg, skip, ridge, c, cond, err, esz);
}

double
cheb_sse(const struct cheb_sums *s, const int *deg, const double *c,
    int fold)
{
	int nvar = s->m.nvar, *idx;
	size_t P = cheb_ncoef(nvar, deg), i, j, *at;
	struct dd *mom = xmalloc(s->nmom * sizeof(struct dd));
	struct dd *b = xmalloc(s->nb * sizeof(struct dd));
	struct dd sff, quad = { 0, 0 }, cb = { 0, 0 }, row;
	double n;

	at = basis(s, deg, &idx);
	select_folds(s, -1, fold, mom, b, &n, &sff);
	/* sum (y - c.phi)^2 = sum y^2 - 2 c.b + c^T G c, in double-double:
	   the cancellation leaves the small residuals of a good fit */
	for (i = 0; i < P; i++) {
		row = dd_from(0);
		for (j = 0; j < P; j++)
			row = dd_add(row, dd_mul_d(gram_entry(s, mom, idx + i *
			    (size_t)nvar, idx + j * (size_t)nvar), c[j]));
		quad = dd_add(quad, dd_mul_d(row, c[i]));
		cb = dd_add(cb, dd_mul_d(b[at[i]], c[i]));
	}
	free(mom);
	free(b);
	free(at);
	free(idx);
	return dd_add(dd_add(sff, dd_mul_d(cb, -2)), quad).hi;
}

int
cheb_fit(const struct cheb_sums *s, double ridge, struct cheb_model *m,
    char *err, size_t esz)
{
	double sff = 0;
	int f;

	*m = s->m;
	m->ncoef = cheb_ncoef(m->nvar, m->deg);
	m->c = xmalloc(m->ncoef * sizeof(double));
	m->ridge = m->method == CHEB_LSQ ? ridge : 0;
	if (cheb_solve(s, m->deg, -1, ridge, m->c, &m->cond, err, esz)) {
		cheb_model_free(m);
		return -1;
	}
	for (f = 0; f < s->folds; f++)
		sff += s->sff[f].hi;
	m->e = cheb_rel_rms(cheb_sse(s, m->deg, m->c, -1), sff);
	return 0;
}

int
cheb_cv(const struct cheb_sums *s, const int *deg, double ridge, double *ecv,
    double *etrain, double *cond, char *err, size_t esz)
{
	size_t P = cheb_ncoef(s->m.nvar, deg);
	double *c = xmalloc(P * sizeof(double)), sse = 0, sff = 0, cd;
	int f, r = -1;

	if (s->folds < 2) {
		errf(err, esz, "cross-validation needs 2 folds or more");
		goto out;
	}
	for (f = 0; f < s->folds; f++) {
		if (!(s->n[f] > 0)) {
			errf(err, esz, "fold %d has no records (fewer records "
			    "than folds times the block length?)", f + 1);
			goto out;
		}
		if (cheb_solve(s, deg, f, ridge, c, &cd, err, esz))
			goto out;
		sse += fmax(cheb_sse(s, deg, c, f), 0);
		sff += s->sff[f].hi;
	}
	*ecv = cheb_rel_rms(sse, sff);
	if (cheb_solve(s, deg, -1, ridge, c, cond, err, esz))
		goto out;
	*etrain = cheb_rel_rms(cheb_sse(s, deg, c, -1), sff);
	r = 0;
out:
	free(c);
	return r;
}
