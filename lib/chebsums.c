/*
 * The sums behind the Chebyshev fits (PHYSICS.md section 5): their setup,
 * one record into them, and the sum of two.  See cheb.h.
 *
 * Why sums: the Shepard interpolation (5.9) at a node is a ratio of two
 * sums over records, and the least-squares normal equations G c = b are
 * sums too.  G needs no outer product per record: with
 * T_i T_j = (T_{i+j} + T_{|i-j|}) / 2 in each variable, every entry of G
 * is 2^-D times a sum of 2^D moments sum_t prod_d T_{a_d}(u_td), a_d <=
 * 2 deg_d.  So a record costs prod_d (2 deg_d + 1) products (4761 for
 * degrees 11, 11, 4) instead of P (P + 1) / 2 (259560 for P = 720), and the
 * memory is bounded by the basis, not the records.  The same moments give
 * the training error of any coefficient vector, Shepard's included:
 * sum (y - c.phi)^2 = sum y^2 - 2 c.b + c^T G c (chebsolve.c).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "chebint.h"
#include "linalg.h"
#include "num.h"
#include "util.h"

#ifdef __clang__
#pragma STDC FP_CONTRACT OFF	/* the double-double sums need it */
#endif

/* a distance term (u_node - u)^n below this is taken as 0: the record is
   on the node in that variable; it keeps every weight 1 / sum below
   1e280, so w y and sum w cannot overflow for any sane record */
#define TERM_TINY	1e-280
/* the smallest inner block worth a loop of its own */
#define INNER_MIN	64

struct cheb_work {
	struct dd *t[CHEB_MAXVAR];	/* T_0 .. T_{2 deg} of each u */
	double *node[CHEB_MAXVAR];	/* Shepard node positions */
	double *term[CHEB_MAXVAR];	/* (node - u)^n */
	struct dd *inner;		/* one inner block */
	double *ih, *il;		/* its hi parts split (dd_split) */
	double *sinner;			/* Shepard's inner block */
	int msplit, bsplit, ssplit;	/* first variable of the inner block */
	size_t min, bin, sin;		/* inner block sizes */
};

static int	split_at(int, const int *);
static void	cheb_T_dd(double, int, struct dd *);
static size_t	outer_fill(struct dd *, int, int, const int *,
		    struct dd *const *, double);
static void	axpy_dd(struct dd *restrict, struct dd,
		    const struct dd *restrict, const double *restrict,
		    const double *restrict, size_t);
static void	outer_add(struct dd *, size_t, int, const int *,
		    struct dd *const *, struct cheb_work *);
static void	shepard_add(struct cheb_sums *, struct cheb_work *,
		    const double *, double, int);
static double	ipow(double, int);
static int	same_setup(const struct cheb_model *,
		    const struct cheb_model *);
static void	vadd(double *, const double *, size_t);
static size_t	nsums(const struct cheb_sums *, size_t *);

/*
 * The sums
 */

/* the first variable of the trailing block of at least INNER_MIN entries */
static int
split_at(int nvar, const int *len)
{
	size_t n = (size_t)len[nvar - 1];
	int s = nvar - 1;

	while (s > 0 && n < INNER_MIN)
		n *= (size_t)len[--s];
	return s;
}

/* The setup's own consistency; bounds too when with_bounds. */
int
cheb_check_setup(const struct cheb_model *m, int with_bounds, char *err,
    size_t esz)
{
	double big = 1;
	int d;

	if (m->nvar < 1 || m->nvar > CHEB_MAXVAR)
		return errf(err, esz, "1 to %d variables, not %d",
		    CHEB_MAXVAR, m->nvar);
	if (m->method != CHEB_LSQ && m->method != CHEB_SHEPARD)
		return errf(err, esz, "unknown method");
	if (m->method == CHEB_SHEPARD && (m->power < 2 || m->power >
	    CHEB_MAXPOWER || m->power % 2))
		return errf(err, esz, "the Shepard power must be even, 2 to "
		    "%d, not %d", CHEB_MAXPOWER, m->power);
	for (d = 0; d < m->nvar; d++) {
		if (m->deg[d] < 0 || m->deg[d] > CHEB_MAXDEG)
			return errf(err, esz, "variable %s: degree %d is not "
			    "in 0..%d", m->name[d], m->deg[d], CHEB_MAXDEG);
		big *= 2.0 * m->deg[d] + 1;
		if (m->method == CHEB_SHEPARD) {
			if (m->nodes[d] < m->deg[d] + 1 || m->nodes[d] >
			    CHEB_MAXNODES)
				return errf(err, esz, "variable %s: %d nodes: "
				    "a degree %d fit needs %d to %d",
				    m->name[d], m->nodes[d], m->deg[d],
				    m->deg[d] + 1, CHEB_MAXNODES);
			big *= m->nodes[d];
		}
		if (!with_bounds)
			continue;
		if (!isfinite(m->lo[d]) || !isfinite(m->hi[d]) ||
		    m->lo[d] > m->hi[d])
			return errf(err, esz, "variable %s: bad bounds",
			    m->name[d]);
		if (m->lo[d] == m->hi[d] && m->deg[d] != 0) {
			char b[NUM_BUFSZ];

			num_format(m->lo[d], b);
			return errf(err, esz, "variable %s has the single value "
			    "%s: its degree must be 0, not %d", m->name[d], b,
			    m->deg[d]);
		}
	}
	if (big > 4e8)
		return errf(err, esz, "the model is too big (%.3g sums)", big);
	return 0;
}

int
cheb_sums_init(struct cheb_sums *s, const struct cheb_model *m, int folds,
    char *err, size_t esz)
{
	size_t nf, ndd;
	int d;

	memset(s, 0, sizeof(*s));
	if (cheb_check_setup(m, 1, err, esz))
		return -1;
	if (folds < 1 || folds > 1000)
		return errf(err, esz, "1 to 1000 folds, not %d", folds);
	s->m = *m;
	s->m.c = NULL;
	s->folds = folds;
	for (d = 0; d < m->nvar; d++) {
		s->mdim[d] = 2 * m->deg[d] + 1;
		if (m->lo[d] == m->hi[d])
			s->m.nodes[d] = 1;	/* at 0, where the data map */
		if (m->method != CHEB_SHEPARD)
			s->m.nodes[d] = 0;
	}
	s->m.ncoef = s->nb = cheb_ncoef(m->nvar, m->deg);
	s->nmom = cheb_prod(s->mdim, 0, m->nvar);
	s->nnode = m->method == CHEB_SHEPARD ? cheb_prod(s->m.nodes, 0,
	    m->nvar) : 0;
	nf = (size_t)folds;
	s->n = xmalloc(nsums(s, &ndd) * sizeof(double));
	s->sff = xmalloc(ndd * sizeof(struct dd));
	s->mom = s->sff + nf;
	s->b = s->mom + nf * s->nmom;
	if (s->nnode) {
		s->num = s->n + nf;
		s->den = s->num + nf * s->nnode;
		s->hitn = s->den + nf * s->nnode;
		s->hits = s->hitn + nf * s->nnode;
	}
	cheb_sums_zero(s);
	return 0;
}

/* the sums' doubles (n, num, den, hitn, hits), and *ndd double-doubles
   (sff, mom, b): the two blocks they are in */
static size_t
nsums(const struct cheb_sums *s, size_t *ndd)
{
	size_t nf = (size_t)s->folds;

	*ndd = nf * (1 + s->nmom + s->nb);
	return nf * (1 + 4 * s->nnode);
}

void
cheb_sums_free(struct cheb_sums *s)
{
	free(s->n);
	free(s->sff);
	memset(s, 0, sizeof(*s));
}

void
cheb_sums_zero(struct cheb_sums *s)
{
	size_t nd, ndd;

	nd = nsums(s, &ndd);
	memset(s->n, 0, nd * sizeof(double));
	memset(s->sff, 0, ndd * sizeof(struct dd));
}

/* the same fit: everything that shapes the sums, bounds to the bit */
static int
same_setup(const struct cheb_model *a, const struct cheb_model *b)
{
	int d;

	if (a->nvar != b->nvar || a->method != b->method || a->absvar !=
	    b->absvar || strcmp(a->target, b->target) != 0 ||
	    (a->method == CHEB_SHEPARD && a->power != b->power))
		return 0;
	for (d = 0; d < a->nvar; d++)
		if (strcmp(a->name[d], b->name[d]) != 0 || a->deg[d] !=
		    b->deg[d] || a->nodes[d] != b->nodes[d] ||
		    memcmp(&a->lo[d], &b->lo[d], sizeof(double)) != 0 ||
		    memcmp(&a->hi[d], &b->hi[d], sizeof(double)) != 0)
			return 0;
	return 1;
}

static void
vadd(double *a, const double *b, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		a[i] += b[i];
}

void
cheb_vadd_dd(struct dd *a, const struct dd *b, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		a[i] = dd_add(a[i], b[i]);
}

void
cheb_sums_add_arrays(struct cheb_sums *dst, const struct cheb_sums *src)
{
	size_t nd, ndd;

	nd = nsums(dst, &ndd);
	vadd(dst->n, src->n, nd);
	cheb_vadd_dd(dst->sff, src->sff, ndd);
}

int
cheb_sums_add(struct cheb_sums *dst, const struct cheb_sums *src, char *err,
    size_t esz)
{
	if (!same_setup(&dst->m, &src->m) || dst->folds != src->folds)
		return errf(err, esz, "not sums of the same fit (variables, "
		    "bounds, degrees, method, nodes, power and folds must "
		    "agree)");
	cheb_sums_add_arrays(dst, src);
	dst->m.nrec += src->m.nrec;
	dst->m.nclamped += src->m.nclamped;
	/* fmin/fmax: a NAN range (no records yet) gives way */
	dst->m.tlo = fmin(dst->m.tlo, src->m.tlo);
	dst->m.thi = fmax(dst->m.thi, src->m.thi);
	return 0;
}

struct cheb_work *
cheb_work_new(const struct cheb_sums *s)
{
	const struct cheb_model *m = &s->m;
	struct cheb_work *w = xmalloc(sizeof(*w));
	int d, p, blen[CHEB_MAXVAR] = { 0 };
	size_t big;

	memset(w, 0, sizeof(*w));
	for (d = 0; d < m->nvar; d++) {
		w->t[d] = xmalloc((size_t)s->mdim[d] * sizeof(struct dd));
		blen[d] = m->deg[d] + 1;
		if (m->method != CHEB_SHEPARD)
			continue;
		w->node[d] = xmalloc((size_t)m->nodes[d] * sizeof(double));
		w->term[d] = xmalloc((size_t)m->nodes[d] * sizeof(double));
		for (p = 0; p < m->nodes[d]; p++)
			w->node[d][p] = cheb_node(p, m->nodes[d]);
	}
	w->msplit = split_at(m->nvar, s->mdim);
	w->min = cheb_prod(s->mdim, w->msplit, m->nvar);
	w->bsplit = split_at(m->nvar, blen);
	w->bin = cheb_prod(blen, w->bsplit, m->nvar);
	big = w->min > w->bin ? w->min : w->bin;
	w->inner = xmalloc(big * sizeof(struct dd));
	w->ih = xmalloc(big * sizeof(double));
	w->il = xmalloc(big * sizeof(double));
	if (m->method == CHEB_SHEPARD) {
		w->ssplit = split_at(m->nvar, m->nodes);
		w->sin = cheb_prod(m->nodes, w->ssplit, m->nvar);
		w->sinner = xmalloc(w->sin * sizeof(double));
	}
	return w;
}

void
cheb_work_free(struct cheb_work *w)
{
	int d;

	if (w == NULL)
		return;
	for (d = 0; d < CHEB_MAXVAR; d++) {
		free(w->t[d]);
		free(w->node[d]);
		free(w->term[d]);
	}
	free(w->inner);
	free(w->ih);
	free(w->il);
	free(w->sinner);
	free(w);
}

/* T_0 .. T_n at u in double-double (u itself is exact) */
static void
cheb_T_dd(double u, int n, struct dd *t)
{
	double tu = 2 * u;
	int k;

	t[0] = dd_from(1);
	if (n >= 1)
		t[1] = dd_from(u);
	for (k = 2; k <= n; k++)
		t[k] = dd_add(dd_mul_d(t[k - 1], tu), dd_neg(t[k - 2]));
}

/* out = scale * (v[from] x v[from+1] x ... x v[to-1]), the first len[d]
   entries of each v[d]; row-major */
static size_t
outer_fill(struct dd *out, int from, int to, const int *len,
    struct dd *const *v, double scale)
{
	size_t n = 1, i;
	int d, k;
	struct dd a;

	out[0] = dd_from(scale);
	for (d = from; d < to; d++) {
		/* expand in place from the end: out[i] is read before the
		   entries i*len.. (all >= i) are written */
		for (i = n; i-- > 0;) {
			a = out[i];
			for (k = len[d]; k-- > 0;)
				out[i * (size_t)len[d] + (size_t)k] =
				    dd_mul(a, v[d][k]);
		}
		n *= (size_t)len[d];
	}
	return n;
}

/*
 * acc[j] += w * in[j] for j < n in double-double: the hot loop of the
 * least-squares sums.  sh, sl: the split halves of in[j].hi, made once
 * per record; the product's error term and the sum are formed inline.
 */
static void
axpy_dd(struct dd *restrict acc, struct dd w, const struct dd *restrict in,
    const double *restrict sh, const double *restrict sl, size_t n)
{
	double wh, wl, p, e, s, bb, t, h;
	size_t j;

	dd_split(w.hi, &wh, &wl);
	for (j = 0; j < n; j++) {
		p = w.hi * in[j].hi;
		e = ((wh * sh[j] - p) + wh * sl[j] + wl * sh[j]) + wl * sl[j];
		e += w.hi * in[j].lo + w.lo * in[j].hi;
		s = acc[j].hi + p;
		bb = s - acc[j].hi;
		t = (acc[j].hi - (s - bb)) + (p - bb);
		t += acc[j].lo + e;
		h = s + t;
		acc[j].lo = t - (h - s);
		acc[j].hi = h;
	}
}

/* acc[o, j] += (prod_{d < split} v[d][o_d]) * inner[j] over the outer
   multi-indices o, inner blocks of ninner */
static void
outer_add(struct dd *acc, size_t ninner, int split, const int *len,
    struct dd *const *v, struct cheb_work *wk)
{
	struct dd pre[CHEB_MAXVAR + 1], *a;
	int idx[CHEB_MAXVAR], d;
	size_t j;

	for (j = 0; j < ninner; j++)
		dd_split(wk->inner[j].hi, &wk->ih[j], &wk->il[j]);
	pre[0] = dd_from(1);
	for (d = 0; d < split; d++) {
		idx[d] = 0;
		pre[d + 1] = dd_mul(pre[d], v[d][0]);
	}
	for (a = acc;; a += ninner) {
		axpy_dd(a, pre[split], wk->inner, wk->ih, wk->il, ninner);
		for (d = split - 1; d >= 0; d--) {
			if (++idx[d] < len[d])
				break;
			idx[d] = 0;
		}
		if (d < 0)
			return;
		for (; d < split; d++)
			pre[d + 1] = dd_mul(pre[d], v[d][idx[d]]);
	}
}

/* x^n for even n, by squaring */
static double
ipow(double x, int n)
{
	double r = 1, b = x * x;
	int e = n / 2;

	for (;;) {
		if (e & 1)
			r *= b;
		e >>= 1;
		if (e == 0)
			return r;
		b *= b;
	}
}

/*
 * (5.9) at every node: w = 1 / sum_d (node_d - u_d)^n.  The sum over the
 * variables is separable, so each variable's terms are computed once per
 * record and each node costs an add, a division and two updates.  A
 * record on a node (every term 0) is kept apart in hitn and hits: it gives
 * that node its value, and it weighs nothing elsewhere (its w there is
 * finite and summed as usual).
 */
static void
shepard_add(struct cheb_sums *s, struct cheb_work *w, const double *u,
    double y, int fold)
{
	const struct cheb_model *m = &s->m;
	int d, p, hit[CHEB_MAXVAR], allhit = 1, idx[CHEB_MAXVAR];
	int split = w->ssplit, n;
	double *num = s->num + (size_t)fold * s->nnode;
	double *den = s->den + (size_t)fold * s->nnode;
	double pre[CHEB_MAXVAR + 1], base, sum, wt, *in = w->sinner, t;
	size_t h = 0, j, o, ni = w->sin, i;

	for (d = 0; d < m->nvar; d++) {
		hit[d] = -1;
		for (p = 0; p < m->nodes[d]; p++) {
			t = ipow(w->node[d][p] - u[d], m->power);
			if (t < TERM_TINY) {
				t = 0;
				hit[d] = p;
			}
			w->term[d][p] = t;
		}
		if (hit[d] < 0)
			allhit = 0;
		h = h * (size_t)m->nodes[d] + (size_t)(hit[d] < 0 ? 0 :
		    hit[d]);
	}
	if (allhit) {
		s->hitn[(size_t)fold * s->nnode + h] += 1;
		s->hits[(size_t)fold * s->nnode + h] += y;
	}
	/* the inner block: sums of the trailing variables' terms */
	in[0] = 0;
	for (d = split, n = 1; d < m->nvar; d++) {
		for (i = (size_t)n; i-- > 0;) {
			base = in[i];
			for (p = m->nodes[d]; p-- > 0;)
				in[i * (size_t)m->nodes[d] + (size_t)p] =
				    base + w->term[d][p];
		}
		n *= m->nodes[d];
	}
	pre[0] = 0;
	for (d = 0; d < split; d++) {
		idx[d] = 0;
		pre[d + 1] = pre[d] + w->term[d][0];
	}
	for (o = 0;; o += ni) {
		base = pre[split];
		for (j = 0; j < ni; j++) {
			sum = base + in[j];
			if (sum > 0) {	/* 0 only on the node a record hits */
				wt = 1 / sum;
				num[o + j] += wt * y;
				den[o + j] += wt;
			}
		}
		for (d = split - 1; d >= 0; d--) {
			if (++idx[d] < m->nodes[d])
				break;
			idx[d] = 0;
		}
		if (d < 0)
			return;
		for (; d < split; d++)
			pre[d + 1] = pre[d] + w->term[d][idx[d]];
	}
}

void
cheb_accumulate(struct cheb_sums *s, struct cheb_work *w, const double *u,
    double y, int fold)
{
	const struct cheb_model *m = &s->m;
	int d, blen[CHEB_MAXVAR];

	for (d = 0; d < m->nvar; d++) {
		cheb_T_dd(u[d], s->mdim[d] - 1, w->t[d]);
		blen[d] = m->deg[d] + 1;
	}
	s->n[fold] += 1;
	s->sff[fold] = dd_add(s->sff[fold], dd_two_prod(y, y));
	outer_fill(w->inner, w->msplit, m->nvar, s->mdim, w->t, 1);
	outer_add(s->mom + (size_t)fold * s->nmom, w->min, w->msplit, s->mdim,
	    w->t, w);
	outer_fill(w->inner, w->bsplit, m->nvar, blen, w->t, y);
	outer_add(s->b + (size_t)fold * s->nb, w->bin, w->bsplit, blen, w->t,
	    w);
	if (m->method == CHEB_SHEPARD)
		shepard_add(s, w, u, y, fold);
}
