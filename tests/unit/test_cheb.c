/*
 * Unit tests of lib/cheb.c (PHYSICS.md section 5).
 *
 * Expected values come from outside the code under test: T_n(u) =
 * cos(n arccos u) and the zeros cos(pi (m - 1/2) / M) evaluated with libm,
 * polynomials of chosen coefficients (which the fits must recover), the
 * interpolation (5.9) and the coefficients (5.8) evaluated here term by
 * term with pow() and cos(), a least-squares fit by Householder QR of the
 * explicitly built design matrix (a different algorithm from the normal
 * equations of moments), and cross-validation done by hand with one fit
 * per fold.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cheb.h"
#include "linalg.h"

#define PI	3.14159265358979323846

static double	Tcos(int, double);
static double	umap(double, double, double);
static double	direct_eval(int, const int *, const double *, const double *);
static void	setup(struct cheb_model *, int, const char *const *,
		    const int *, int);
static int	fit(const struct cheb_model *, int, long, int, size_t,
		    const double *, const double *, struct cheb_sums *);
static int	fit_model(const struct cheb_model *, int, size_t,
		    const double *, const double *, struct cheb_sums *,
		    struct cheb_model *);
static void	max_diff(const double *, const double *, int, double *,
		    double *);
static void	test_basis(void);
static void	test_grid_coef(void);
static void	test_shepard_direct(void);
static void	test_shepard_on_node(void);
static void	test_lsq_recover(void);
static void	test_lsq_vs_qr(void);
static void	test_lsq_illcond(void);
static void	test_partial_stream(void);
static void	test_constant(void);
static void	test_duplicates(void);
static void	test_threads(void);
static void	test_partial(void);
static void	test_model_file(void);
static void	test_model_errors(void);
static void	test_eval(void);
static void	test_cv(void);

static const char *const names3[] = { "x", "v", "E" };
static double
Tcos(int n, double u)
{
	if (u > 1)
		u = 1;
	if (u < -1)
		u = -1;
	return cos(n * acos(u));
}

static double
umap(double x, double lo, double hi)
{
	return hi > lo ? (2 * x - hi - lo) / (hi - lo) : 0;
}

/* sum of c[i] prod_d T_{i_d}(u_d) with T by cosines */
static double
direct_eval(int nvar, const int *deg, const double *c, const double *u)
{
	int idx[CHEB_MAXVAR] = { 0 }, d;
	double s = 0, p;
	size_t k, n = cheb_ncoef(nvar, deg);

	for (k = 0; k < n; k++) {
		for (d = 0, p = c[k]; d < nvar; d++)
			p *= Tcos(idx[d], u[d]);
		s += p;
		for (d = nvar - 1; d >= 0; d--) {
			if (++idx[d] <= deg[d])
				break;
			idx[d] = 0;
		}
	}
	return s;
}

static void
setup(struct cheb_model *m, int nvar, const char *const *names,
    const int *deg, int method)
{
	int d;

	cheb_model_init(m);
	m->nvar = nvar;
	strcpy(m->target, "f");
	for (d = 0; d < nvar; d++) {
		strcpy(m->name[d], names[d]);
		m->deg[d] = deg[d];
		m->lo[d] = m->hi[d] = NAN;	/* from the data */
		m->nodes[d] = deg[d] + 3;
	}
	m->method = method;
}

/* records X (n x nvar), Y through an accumulator */
static int
fit(const struct cheb_model *m, int folds, long cvblock, int threads,
    size_t n, const double *X, const double *Y, struct cheb_sums *s)
{
	struct cheb_acc *a;
	char err[256];
	size_t i;
	int r;

	a = cheb_acc_new(m, folds, cvblock, threads, err, sizeof(err));
	if (a == NULL) {
		fprintf(stderr, "    cheb_acc_new: %s\n", err);
		return -1;
	}
	for (i = 0; i < n; i++)
		cheb_acc_add(a, X + i * (size_t)m->nvar, Y[i]);
	r = cheb_acc_end(a, s, err, sizeof(err));
	if (r)
		fprintf(stderr, "    cheb_acc_end: %s\n", err);
	cheb_acc_free(a);
	return r;
}

/* fit() then cheb_fit() without a ridge: 0, or -1 with the failure
 * checked and said */
static int
fit_model(const struct cheb_model *m, int threads, size_t n, const double *X,
    const double *Y, struct cheb_sums *s, struct cheb_model *fm)
{
	char err[256] = "";

	if (fit(m, 1, 1, threads, n, X, Y, s) != 0 ||
	    cheb_fit(s, 0, fm, err, sizeof(err)) != 0) {
		CHECK_MSG(0, "%s", err);
		return -1;
	}
	return 0;
}

/* the largest |c[i] - x[i]| into *bad and |x[i]| into *big, i < n */
static void
max_diff(const double *c, const double *x, int n, double *bad, double *big)
{
	int i;

	for (i = 0; i < n; i++) {
		*bad = fmax(*bad, fabs(c[i] - x[i]));
		*big = fmax(*big, fabs(x[i]));
	}
}

static void
test_basis(void)
{
	double t[61], u;
	int i, n, M, m, bad = 0;

	for (i = 0; i <= 200; i++) {
		u = -1 + i / 100.0;
		cheb_T(u, 40, t);
		for (n = 0; n <= 40; n++)
			if (fabs(t[n] - Tcos(n, u)) > 1e-13)
				bad++;
	}
	CHECK_MSG(bad == 0, "%d values of T_n off", bad);
	for (M = 1, bad = 0; M <= 60; M++)
		for (m = 0; m < M; m++) {
			if (fabs(cheb_node(m, M) - cos(PI * (m + 0.5) / M)) >
			    1e-15)
				bad++;
			if (cheb_node(m, M) != -cheb_node(M - 1 - m, M))
				bad++;
			cheb_T(cheb_node(m, M), M, t);
			if (fabs(t[M]) > 1e-12)	/* a zero of T_M */
				bad++;
		}
	CHECK_MSG(bad == 0, "%d nodes off", bad);
	CHECK(cheb_node(2, 5) == 0);
	CHECK(cheb_map(-3, -3, 5) == -1);
	CHECK(cheb_map(5, -3, 5) == 1);
	CHECK(cheb_map(1, -3, 5) == 0);
	CHECK(cheb_map(7, 2, 2) == 0);
	CHECK(cheb_map(-0.1, -0.1, 0.3) == -1);
	CHECK(cheb_ncoef(3, (int[]){ 11, 11, 4 }) == 720);
}

/* (5.8) is exact for a polynomial of degree < nodes sampled at the zeros */
static void
test_grid_coef(void)
{
	int deg[3] = { 3, 2, 1 }, nodes[3] = { 6, 5, 3 }, idx[3], d;
	double c[24], g[90], got[24], u[3];
	size_t k, nn = 90;

	for (k = 0; k < 24; k++)
		c[k] = check_urand() * 2 - 1;
	for (k = 0; k < nn; k++) {
		idx[0] = (int)(k / 15);
		idx[1] = (int)(k / 3 % 5);
		idx[2] = (int)(k % 3);
		for (d = 0; d < 3; d++)
			u[d] = cos(PI * (idx[d] + 0.5) / nodes[d]);
		g[k] = direct_eval(3, deg, c, u);
	}
	cheb_grid_coef(3, nodes, g, deg, got);
	for (k = 0; k < 24; k++)
		CHECK_NEAR(got[k], c[k], 1e-14);
}

/*
 * The Shepard path against (5.9) and (5.8) evaluated term by term:
 * f(node) = sum w f / sum w, w = 1 / sum_d (node_d - u_d)^n, and
 * C_ijk = (c_i c_j c_k / PQR) sum f(node) T_i T_j T_k with cosines.
 */
static void
test_shepard_direct(void)
{
	enum { NR = 57 };
	static const int pw[] = { 8, 2, 16 };
	int deg[3] = { 3, 2, 1 }, nodes[3] = { 6, 5, 3 }, d, p, q, r, i, j, k;
	int t, ip;
	double X[NR * 3], Y[NR], lo[3], hi[3], g[90], c[24], u[3], sw, swf;
	double w, dist, bad = 0, badc = 0, want;
	struct cheb_model m;
	struct cheb_sums s;
	struct cheb_model fm;
	char err[256];

	for (t = 0; t < NR; t++) {
		X[3 * t] = 0.02 * (check_urand() - 0.5);
		X[3 * t + 1] = check_urand() - 0.3;
		X[3 * t + 2] = 3 * check_urand();
		Y[t] = 1000 * sin(40 * X[3 * t]) + 300 * X[3 * t + 1] *
		    X[3 * t + 2] + 50 * check_urand();
	}
	for (d = 0; d < 3; d++) {
		lo[d] = INFINITY;
		hi[d] = -INFINITY;
		for (t = 0; t < NR; t++) {
			lo[d] = fmin(lo[d], X[3 * t + d]);
			hi[d] = fmax(hi[d], X[3 * t + d]);
		}
	}
	for (ip = 0; ip < 3; ip++) {
		setup(&m, 3, names3, deg, CHEB_SHEPARD);
		memcpy(m.nodes, nodes, sizeof(nodes));
		m.power = pw[ip];
		if (fit(&m, 1, 1, 2, NR, X, Y, &s) != 0) {
			CHECK(0);
			return;
		}
		CHECK(s.m.lo[0] == lo[0] && s.m.hi[2] == hi[2]);
		CHECK(cheb_grid(&s, -1, g) == 0);
		CHECK(cheb_fit(&s, 0, &fm, err, sizeof(err)) == 0);
		bad = badc = 0;
		for (p = 0; p < 6; p++)
			for (q = 0; q < 5; q++)
				for (r = 0; r < 3; r++) {
					sw = swf = 0;
					for (t = 0; t < NR; t++) {
						double nd[3];

						nd[0] = cos(PI * (p + 0.5) / 6);
						nd[1] = cos(PI * (q + 0.5) / 5);
						nd[2] = cos(PI * (r + 0.5) / 3);
						for (d = 0, dist = 0; d < 3; d++)
							dist += pow(nd[d] -
							    umap(X[3 * t + d],
							    lo[d], hi[d]),
							    pw[ip]);
						w = 1 / dist;
						sw += w;
						swf += w * Y[t];
					}
					want = swf / sw;
					bad = fmax(bad, fabs(g[(p * 5 + q) *
					    3 + r] - want) / fmax(1,
					    fabs(want)));
				}
		CHECK_MSG(bad < 1e-12, "power %d: grid off by %g", pw[ip],
		    bad);
		for (i = 0; i <= 3; i++)
			for (j = 0; j <= 2; j++)
				for (k = 0; k <= 1; k++) {
					double sum = 0;

					for (p = 0; p < 6; p++)
						for (q = 0; q < 5; q++)
							for (r = 0; r < 3; r++)
								sum += g[(p *
								    5 + q) * 3 +
								    r] *
								    cos(i * PI *
								    (p + 0.5) /
								    6) * cos(j *
								    PI * (q +
								    0.5) / 5) *
								    cos(k * PI *
								    (r + 0.5) /
								    3);
					want = (i ? 2 : 1) * (j ? 2 : 1) *
					    (k ? 2 : 1) * sum / 90;
					c[(i * 3 + j) * 2 + k] = want;
					badc = fmax(badc, fabs(fm.c[(i * 3 +
					    j) * 2 + k] - want) / fmax(1,
					    fabs(want)));
				}
		CHECK_MSG(badc < 1e-12, "power %d: coefficients off by %g",
		    pw[ip], badc);
		/* e (6.12) from the sums against the model at each record */
		for (t = 0, sw = swf = 0; t < NR; t++) {
			for (d = 0; d < 3; d++)
				u[d] = umap(X[3 * t + d], lo[d], hi[d]);
			w = Y[t] - direct_eval(3, deg, c, u);
			sw += w * w;
			swf += Y[t] * Y[t];
		}
		CHECK_REL(fm.e, sqrt(sw / swf), 1e-9);
		CHECK(isnan(fm.cond));
		cheb_model_free(&fm);
		cheb_sums_free(&s);
	}
}

/* A record exactly on a node gives the node its value; two: their mean. */
static void
test_shepard_on_node(void)
{
	static const char *const nm[] = { "x" };
	int deg[1] = { 2 };
	double X[6], Y[6], g[5], sw, swf, w;
	struct cheb_model m;
	struct cheb_sums s;
	int t, p;

	setup(&m, 1, nm, deg, CHEB_SHEPARD);
	m.nodes[0] = 5;
	m.lo[0] = -1;
	m.hi[0] = 1;
	X[0] = cos(PI * 1.5 / 5);	/* node 1 */
	X[1] = 0;			/* node 2 */
	X[2] = 0.9;
	X[3] = -0.95;
	X[4] = 0;			/* node 2 again */
	X[5] = 0.2;
	for (t = 0; t < 6; t++)
		Y[t] = t + 1;
	CHECK(X[0] == cheb_node(1, 5));
	if (fit(&m, 1, 1, 1, 6, X, Y, &s) != 0) {
		CHECK(0);
		return;
	}
	CHECK(cheb_grid(&s, -1, g) == 0);
	CHECK(g[1] == 1);
	CHECK(g[2] == (2 + 5) / 2.0);
	for (p = 0; p < 5; p += 1) {
		if (p == 1 || p == 2)
			continue;
		for (t = 0, sw = swf = 0; t < 6; t++) {
			w = 1 / pow(cos(PI * (p + 0.5) / 5) - X[t], 8);
			sw += w;
			swf += w * Y[t];
		}
		CHECK_NEAR(g[p], swf / sw, 1e-13);
	}
	cheb_sums_free(&s);
}

/* A polynomial surface of the fitted degrees comes back from lsq. */
static void
test_lsq_recover(void)
{
	enum { NR = 3000 };
	int deg[3] = { 5, 4, 3 }, d, t;
	size_t k, P = 120;
	double *X = malloc(NR * 3 * sizeof(double)), Y[NR], c[120], u[3];
	double lo[3] = { -0.025, -0.3, 0 }, hi[3] = { 0.025, 0.4, 1 };
	double big = 0, bad = 0;
	struct cheb_model m, fm;
	struct cheb_sums s;

	for (k = 0; k < P; k++) {
		c[k] = (check_urand() - 0.5) * 1000;
		big = fmax(big, fabs(c[k]));
	}
	for (t = 0; t < NR; t++) {
		for (d = 0; d < 3; d++) {
			X[3 * t + d] = lo[d] + (hi[d] - lo[d]) * check_urand();
			u[d] = umap(X[3 * t + d], lo[d], hi[d]);
		}
		Y[t] = direct_eval(3, deg, c, u);
	}
	setup(&m, 3, names3, deg, CHEB_LSQ);
	memcpy(m.lo, lo, sizeof(lo));
	memcpy(m.hi, hi, sizeof(hi));
	if (fit_model(&m, 2, NR, X, Y, &s, &fm) != 0) {
		free(X);
		return;
	}
	for (k = 0; k < P; k++)
		bad = fmax(bad, fabs(fm.c[k] - c[k]) / big);
	CHECK_MSG(bad < 1e-10, "coefficients off by %g relative", bad);
	CHECK(fm.cond >= 1 && fm.cond < 1e6);
	CHECK(fm.e < 1e-6);
	CHECK(fm.nrec == NR);
	cheb_model_free(&fm);
	cheb_sums_free(&s);
	free(X);
}

/* The normal equations of moments against QR of the design matrix. */
static void
test_lsq_vs_qr(void)
{
	enum { NR = 400, P = 36 };
	int deg[2] = { 5, 5 }, i, j, t;
	static const char *const nm[] = { "x", "v" };
	double *A = malloc(NR * P * sizeof(double)), Y[NR], b[NR], X[2 * NR];
	double x[P], w[3 * P], resid, bad = 0, big = 0, sff = 0;
	struct cheb_model m, fm;
	struct cheb_sums s;
	char err[256];

	for (t = 0; t < NR; t++) {
		X[2 * t] = check_urand() * 2 - 1;
		X[2 * t + 1] = check_urand() * 2 - 1;
		Y[t] = exp(X[2 * t]) * sin(3 * X[2 * t + 1]) +
		    0.1 * check_urand();
		b[t] = Y[t];
		sff += Y[t] * Y[t];
		for (i = 0; i <= 5; i++)
			for (j = 0; j <= 5; j++)
				A[t * P + i * 6 + j] = Tcos(i, X[2 * t]) *
				    Tcos(j, X[2 * t + 1]);
	}
	CHECK(linalg_qr_lsq(A, NR, P, b, x, &resid, NULL, w) == 0);
	setup(&m, 2, nm, deg, CHEB_LSQ);
	m.lo[0] = m.lo[1] = -1;
	m.hi[0] = m.hi[1] = 1;
	if (fit_model(&m, 3, NR, X, Y, &s, &fm) != 0) {
		free(A);
		return;
	}
	max_diff(fm.c, x, P, &bad, &big);
	CHECK_MSG(bad < 1e-10 * big, "lsq vs QR: %g", bad);
	CHECK_REL(fm.e, resid / sqrt(sff), 1e-8);
	/* a ridge shrinks the coefficients and raises the error */
	cheb_model_free(&fm);
	CHECK(cheb_fit(&s, 1e-3, &fm, err, sizeof(err)) == 0);
	CHECK(fm.ridge == 1e-3 && fm.e > resid / sqrt(sff));
	cheb_model_free(&fm);
	cheb_sums_free(&s);
	free(A);
}

/*
 * Normal equations beyond 1 / DBL_EPSILON: records on half the domain,
 * degree 14: kappa(A) about 1e11, kappa(G) about 1e21 (the mr-sine
 * records at 11, 11, 4 have 1e17).  Householder QR of the design matrix in
 * double is accurate to about kappa(A) eps = 1e-5.
 */
static void
test_lsq_illcond(void)
{
	enum { NR = 600, P = 15 };
	static const char *const nm[] = { "x" };
	int deg[1] = { 14 }, i, t;
	double *A = malloc(NR * P * sizeof(double)), X[NR], Y[NR], b[NR];
	double x[P], w[3 * P], resid, rc, bad = 0, big = 0, sff = 0;
	struct cheb_model m, fm;
	struct cheb_sums s;

	for (t = 0; t < NR; t++) {
		X[t] = (t + 0.5) / NR;
		Y[t] = 1 / (1 + 25 * X[t] * X[t]) + 1e-3 * sin(1e3 * X[t]);
		b[t] = Y[t];
		sff += Y[t] * Y[t];
		for (i = 0; i < P; i++)
			A[t * P + i] = Tcos(i, X[t]);
	}
	CHECK(linalg_qr_lsq(A, NR, P, b, x, &resid, &rc, w) == 0);
	CHECK_MSG(1 / rc > 1e10, "kappa(A) only %g", 1 / rc);
	setup(&m, 1, nm, deg, CHEB_LSQ);
	m.lo[0] = -1;
	m.hi[0] = 1;
	if (fit_model(&m, 2, NR, X, Y, &s, &fm) != 0) {
		free(A);
		return;
	}
	max_diff(fm.c, x, P, &bad, &big);
	CHECK_MSG(fm.cond > 1e19, "cond only %g", fm.cond);
	CHECK_MSG(bad < 1e-4 * big, "lsq vs QR: %g of %g", bad, big);
	CHECK_REL(fm.e, resid / sqrt(sff), 1e-6);
	cheb_model_free(&fm);
	cheb_sums_free(&s);
	free(A);
}

/* One constant field: it maps to 0, degree 0 works, degree 1 does not. */
static void
test_constant(void)
{
	enum { NR = 200 };
	int deg[3] = { 2, 2, 0 }, t, meth;
	double X[3 * NR], Y[NR], u[3];
	double c[9] = { 1, 2, 3, 4, 5, 6, 7, 8, 9 }, bad;
	struct cheb_model m, fm;
	struct cheb_sums s;
	struct cheb_acc *a;
	char err[256];
	size_t k;

	for (t = 0; t < NR; t++) {
		X[3 * t] = check_urand();
		X[3 * t + 1] = check_urand();
		X[3 * t + 2] = 0.5;
		u[0] = umap(X[3 * t], 0, 1);
		u[1] = umap(X[3 * t + 1], 0, 1);
		u[2] = 0;
		Y[t] = direct_eval(3, deg, c, u);
	}
	for (meth = 0; meth < 2; meth++) {
		setup(&m, 3, names3, deg, meth ? CHEB_SHEPARD : CHEB_LSQ);
		m.lo[0] = m.lo[1] = 0;
		m.hi[0] = m.hi[1] = 1;
		m.nodes[0] = m.nodes[1] = 40;
		m.nodes[2] = 5;
		if (fit_model(&m, 2, NR, X, Y, &s, &fm) != 0) {
			return;
		}
		CHECK(fm.lo[2] == 0.5 && fm.hi[2] == 0.5);
		CHECK(!meth || s.m.nodes[2] == 1);
		for (k = 0, bad = 0; k < 9; k++)
			bad = fmax(bad, fabs(fm.c[k] - c[k]));
		/* lsq: exact */
		CHECK_MSG(meth || bad < 1e-11, "lsq: %g", bad);
		if (meth) {
			/* Shepard: E drops out, as if it were not there */
			struct cheb_model m2, f2;
			struct cheb_sums s2;
			double X2[2 * NR];

			for (t = 0; t < NR; t++) {
				X2[2 * t] = X[3 * t];
				X2[2 * t + 1] = X[3 * t + 1];
			}
			setup(&m2, 2, names3, deg, CHEB_SHEPARD);
			m2.nodes[0] = m2.nodes[1] = 40;
			m2.lo[0] = m2.lo[1] = 0;
			m2.hi[0] = m2.hi[1] = 1;
			if (fit(&m2, 1, 1, 1, NR, X2, Y, &s2) == 0 &&
			    cheb_fit(&s2, 0, &f2, err, sizeof(err)) == 0) {
				for (k = 0, bad = 0; k < 9; k++)
					bad = fmax(bad, fabs(fm.c[k] -
					    f2.c[k]));
				CHECK_MSG(bad < 1e-13, "Shepard: %g", bad);
				CHECK(f2.lo[0] == fm.lo[0]);
				cheb_model_free(&f2);
				cheb_sums_free(&s2);
			} else
				CHECK(0);
		}
		cheb_model_free(&fm);
		cheb_sums_free(&s);
	}
	setup(&m, 3, names3, (int[]){ 2, 2, 1 }, CHEB_LSQ);
	a = cheb_acc_new(&m, 1, 1, 1, err, sizeof(err));
	for (t = 0; t < NR; t++)
		cheb_acc_add(a, X + 3 * t, Y[t]);
	CHECK(cheb_acc_end(a, &s, err, sizeof(err)) == -1);
	CHECK_MSG(strcmp(err, "variable E has the single value 0.5: its "
	    "degree must be 0, not 1") == 0, "%s", err);
	cheb_acc_free(a);
}

/* Every record twice: the same fit; both on a node: their mean there. */
static void
test_duplicates(void)
{
	enum { NR = 300 };
	int deg[3] = { 3, 3, 2 }, t, meth;
	double X[6 * NR], Y[2 * NR], bad;
	struct cheb_model m, f1, f2;
	struct cheb_sums s1, s2;
	char err[256];
	size_t k;

	for (t = 0; t < NR; t++) {
		X[3 * t] = check_urand();
		X[3 * t + 1] = check_urand();
		X[3 * t + 2] = check_urand();
		Y[t] = X[3 * t] * X[3 * t + 1] + sin(X[3 * t + 2]);
	}
	memcpy(X + 3 * NR, X, 3 * NR * sizeof(double));
	memcpy(Y + NR, Y, NR * sizeof(double));
	for (meth = 0; meth < 2; meth++) {
		setup(&m, 3, names3, deg, meth ? CHEB_SHEPARD : CHEB_LSQ);
		if (fit(&m, 1, 1, 2, NR, X, Y, &s1) || fit(&m, 1, 1, 2, 2 * NR,
		    X, Y, &s2) || cheb_fit(&s1, 0, &f1, err, sizeof(err)) ||
		    cheb_fit(&s2, 0, &f2, err, sizeof(err))) {
			CHECK_MSG(0, "%s", err);
			return;
		}
		for (k = 0, bad = 0; k < f1.ncoef; k++)
			bad = fmax(bad, fabs(f1.c[k] - f2.c[k]));
		CHECK_MSG(bad < 1e-12, "method %d: %g", meth, bad);
		CHECK_NEAR(f1.e, f2.e, 1e-9);
		CHECK(f2.nrec == 2 * NR);
		cheb_model_free(&f1);
		cheb_model_free(&f2);
		cheb_sums_free(&s1);
		cheb_sums_free(&s2);
	}
}

/* The sums do not depend on the number of threads, to the bit. */
static void
test_threads(void)
{
	enum { NR = 5000 };
	int deg[3] = { 4, 3, 2 }, t, th;
	double *X = malloc(3 * NR * sizeof(double)), Y[NR];
	struct cheb_model m;
	struct cheb_sums s0, s;
	int same;

	for (t = 0; t < NR; t++) {
		X[3 * t] = check_urand();
		X[3 * t + 1] = check_urand();
		X[3 * t + 2] = check_urand();
		Y[t] = check_urand();
	}
	setup(&m, 3, names3, deg, CHEB_SHEPARD);
	if (fit(&m, 3, 100, 1, NR, X, Y, &s0)) {
		CHECK(0);
		free(X);
		return;
	}
	for (th = 2; th <= 5; th += 3) {
		if (fit(&m, 3, 100, th, NR, X, Y, &s)) {
			CHECK(0);
			break;
		}
		same = memcmp(s.mom, s0.mom, 3 * s.nmom * sizeof(double)) ==
		    0 && memcmp(s.b, s0.b, 3 * s.nb * sizeof(double)) == 0 &&
		    memcmp(s.num, s0.num, 3 * s.nnode * sizeof(double)) == 0 &&
		    memcmp(s.den, s0.den, 3 * s.nnode * sizeof(double)) == 0 &&
		    memcmp(s.sff, s0.sff, 3 * sizeof(double)) == 0;
		CHECK_MSG(same, "%d threads differ from 1", th);
		/* folds of 100 records in turn: 5000 records, 3 folds */
		CHECK(s.n[0] == 1700 && s.n[1] == 1700 && s.n[2] == 1600);
		cheb_sums_free(&s);
	}
	cheb_sums_free(&s0);
	free(X);
}

/* Slices summed apart, written, read back and added: the single fit. */
static void
test_partial(void)
{
	enum { NR = 2500 };
	int deg[3] = { 4, 3, 2 }, t, sl, meth;
	double *X = malloc(3 * NR * sizeof(double)), Y[NR], bad;
	size_t cut[4] = { 0, 700, 701, NR }, k;
	struct cheb_model m, f1, f2;
	struct cheb_sums all, part, back, sum;
	char err[256];
	FILE *fp;

	for (t = 0; t < NR; t++) {
		X[3 * t] = check_urand() - 0.5;
		X[3 * t + 1] = 2 * check_urand();
		X[3 * t + 2] = check_urand();
		Y[t] = 100 * X[3 * t] + X[3 * t + 1] * X[3 * t + 2] +
		    check_urand();
	}
	for (meth = 0; meth < 2; meth++) {
		setup(&m, 3, names3, deg, meth ? CHEB_SHEPARD : CHEB_LSQ);
		m.power = 6;
		m.lo[0] = -0.5;
		m.hi[0] = 0.5;
		m.lo[1] = m.lo[2] = 0;
		m.hi[1] = 2;
		m.hi[2] = 1;
		if (fit(&m, 1, 1, 2, NR, X, Y, &all)) {
			CHECK(0);
			break;
		}
		memset(&sum, 0, sizeof(sum));
		for (sl = 0; sl < 3; sl++) {
			if (fit(&m, 1, 1, 2, cut[sl + 1] - cut[sl], X + 3 *
			    cut[sl], Y + cut[sl], &part)) {
				CHECK(0);
				break;
			}
			fp = tmpfile();
			CHECK(cheb_sums_write(fp, &part) == 0);
			rewind(fp);
			CHECK_MSG(cheb_sums_read(fp, &back, err, sizeof(err))
			    == 0, "%s", err);
			fclose(fp);
			CHECK(memcmp(back.mom, part.mom, part.nmom *
			    sizeof(double)) == 0 && back.m.nrec ==
			    part.m.nrec && back.m.tlo == part.m.tlo);
			CHECK(!meth || memcmp(back.hits, part.hits,
			    part.nnode * sizeof(double)) == 0);
			if (sl == 0)
				sum = back;
			else {
				CHECK(cheb_sums_add(&sum, &back, err,
				    sizeof(err)) == 0);
				cheb_sums_free(&back);
			}
			cheb_sums_free(&part);
		}
		CHECK(cheb_fit(&all, 0, &f1, err, sizeof(err)) == 0);
		CHECK(cheb_fit(&sum, 0, &f2, err, sizeof(err)) == 0);
		for (k = 0, bad = 0; k < f1.ncoef; k++)
			bad = fmax(bad, fabs(f1.c[k] - f2.c[k]) / fmax(1,
			    fabs(f1.c[k])));
		CHECK_MSG(bad < 1e-12, "method %d: merged off by %g", meth,
		    bad);
		CHECK_NEAR(f1.e, f2.e, 1e-12);
		CHECK(f2.nrec == NR && f2.tlo == f1.tlo && f2.thi == f1.thi);
		/* other bounds: not the same fit */
		sum.m.hi[0] = 0.6;
		CHECK(cheb_sums_add(&sum, &all, err, sizeof(err)) == -1);
		cheb_model_free(&f1);
		cheb_model_free(&f2);
		cheb_sums_free(&all);
		cheb_sums_free(&sum);
	}
	free(X);
}

/* Partial files concatenated in one stream read as their sum; a bad one
   is reported at its line in the stream. */
static void
test_partial_stream(void)
{
	enum { NR = 900 };
	int deg[2] = { 3, 2 }, t;
	static const char *const nm[] = { "x", "v" };
	double X[2 * NR], Y[NR];
	struct cheb_model m;
	struct cheb_sums a, b, all, back;
	char err[256];
	FILE *fp;

	for (t = 0; t < NR; t++) {
		X[2 * t] = check_urand();
		X[2 * t + 1] = check_urand();
		Y[t] = X[2 * t] - X[2 * t + 1] * X[2 * t + 1];
	}
	setup(&m, 2, nm, deg, CHEB_SHEPARD);
	m.lo[0] = m.lo[1] = 0;
	m.hi[0] = m.hi[1] = 1;
	if (fit(&m, 1, 1, 1, 400, X, Y, &a) || fit(&m, 1, 1, 1, NR - 400,
	    X + 800, Y + 400, &b) || fit(&m, 1, 1, 1, NR, X, Y, &all)) {
		CHECK(0);
		return;
	}
	fp = tmpfile();
	cheb_sums_write(fp, &a);
	fputs("\n", fp);
	cheb_sums_write(fp, &b);
	rewind(fp);
	CHECK_MSG(cheb_sums_read(fp, &back, err, sizeof(err)) == 0, "%s", err);
	CHECK(back.m.nrec == NR && back.n[0] == NR);
	CHECK_NEAR(back.mom[5].hi, all.mom[5].hi, 1e-13);
	CHECK_NEAR(back.num[7], all.num[7], 1e-13);
	cheb_sums_free(&back);
	/* the second one cut short */
	fclose(fp);
	fp = tmpfile();
	cheb_sums_write(fp, &a);
	fputs("# erfit partial 1\n# target f\n", fp);
	rewind(fp);
	CHECK(cheb_sums_read(fp, &back, err, sizeof(err)) == -1);
	CHECK_MSG(strstr(err, "end of file in the header") != NULL, "%s", err);
	fclose(fp);
	cheb_sums_free(&a);
	cheb_sums_free(&b);
	cheb_sums_free(&all);
}

/* write, read back: the same bits, the same predictions */
static void
test_model_file(void)
{
	static const char *const nm[] = { "x", "v", "f" };
	struct cheb_model m, r;
	double v[3], y1, y2;
	char err[256];
	int t, c1, c2, same = 1;
	size_t k;
	FILE *fp;

	setup(&m, 3, nm, (int[]){ 3, 4, 2 }, CHEB_SHEPARD);
	strcpy(m.target, "E");
	m.absvar = 2;
	m.lo[0] = -0.0254;
	m.hi[0] = 0.0254;
	m.lo[1] = -1.0 / 3;
	m.hi[1] = 0.3;
	m.lo[2] = 0;
	m.hi[2] = 2100.5;
	m.nodes[0] = 50;
	m.nrec = 12345;
	m.tlo = 0;
	m.thi = 4;
	m.e = 0.123456789;
	strcpy(m.derived, "v");
	strcpy(m.dt, "t");
	strcpy(m.dx, "x");
	m.dwindow = 2;
	m.ncoef = 60;
	m.c = malloc(60 * sizeof(double));
	for (k = 0; k < 60; k++)
		m.c[k] = (check_urand() - 0.5) *
		    pow(10, (int)(check_urand() * 30) - 15);
	fp = tmpfile();
	CHECK(cheb_model_write(fp, &m) == 0);
	rewind(fp);
	CHECK_MSG(cheb_model_read(fp, &r, err, sizeof(err)) == 0, "%s", err);
	fclose(fp);
	CHECK(r.nvar == 3 && r.absvar == 2 && strcmp(r.target, "E") == 0);
	CHECK(r.method == CHEB_SHEPARD && r.power == 8 && r.nodes[0] == 50);
	CHECK(r.lo[1] == m.lo[1] && r.hi[2] == m.hi[2] && r.e == m.e);
	CHECK(r.nrec == 12345 && r.tlo == 0 && r.thi == 4);
	CHECK(strcmp(r.derived, "v") == 0 && r.dwindow == 2);
	CHECK(r.ncoef == 60 && memcmp(r.c, m.c, 60 * sizeof(double)) == 0);
	for (t = 0; t < 1000; t++) {
		v[0] = 0.06 * (check_urand() - 0.5);
		v[1] = check_urand() - 0.5;
		v[2] = 5000 * (check_urand() - 0.5);
		y1 = cheb_eval(&m, v, &c1);
		y2 = cheb_eval(&r, v, &c2);
		if (memcmp(&y1, &y2, sizeof(y1)) != 0 || c1 != c2)
			same = 0;
	}
	CHECK(same);
	cheb_model_free(&m);
	cheb_model_free(&r);
}

/* A truncated or edited file: an error naming the line. */
static void
test_model_errors(void)
{
	static const char good[] =
	    "# erfit model 1\n"			/* 1 */
	    "# target f\n"
	    "# variables x E\n"
	    "# absolute -\n"
	    "# lower -1 0\n"			/* 5 */
	    "# upper 1 2\n"
	    "# degree 1 1\n"
	    "# method lsq\n"
	    "# a comment\n"
	    "0 0 1.5\n"				/* 10 */
	    "0 1 -2\n"
	    "1 0 0.25\n"
	    "1 1 1e-3\n";
	static const struct { const char *from, *to, *msg; } ed[] = {
		{ "1 1 1e-3\n", "", "line 13: end of file after 3 of 4 "
		    "coefficients (truncated?)" },
		{ "0 1 -2\n", "", "line 11: expected the row of coefficient "
		    "0 1, found 1 0 (rows out of order, or one missing?)" },
		{ "1 0 0.25", "1 0 0,25", "line 12: not a finite number: "
		    "'0,25'" },
		{ "1 0 0.25", "1 0 nan", "line 12: not a finite number: "
		    "'nan'" },
		{ "1 0 0.25", "1 0", "line 12: expected 2 indices and a "
		    "coefficient" },
		{ "# degree 1 1\n", "", "line 9: no '# degree' line before "
		    "this one" },
		{ "# degree 1 1", "# degree 1 x", "line 7: degree: not an "
		    "integer from 0 to 60: x" },
		{ "# upper 1 2", "# upper 1", "line 6: upper: expected 2 "
		    "values, one per variable" },
		{ "# upper 1 2", "# upper 1 0", "line 10: variable E is "
		    "constant (lower = upper): its degree must be 0" },
		{ "# erfit model 1", "x,v,E,f", "line 1: not an erfit model "
		    "(expected '# erfit model 1')" },
		{ "1 1 1e-3\n", "1 1 1e-3\n2 0 1\n", "line 14: more "
		    "coefficient rows than the degrees give (4)" },
		{ "# absolute -", "# absolute f", "line 4: absolute: f is not "
		    "a variable" },
	};
	char text[1024], err[256];
	struct cheb_model m;
	const char *p;
	size_t i, n;
	double v[2] = { 0.5, 1 };

	CHECK(cheb_model_parse(good, strlen(good), &m, err, sizeof(err)) == 0);
	/* T_0 T_0 1.5 - 2 T_1(E') + 0.25 T_1(x') + 1e-3 T_1 T_1, E' = 0 */
	CHECK_NEAR(cheb_eval(&m, v, NULL), 1.5 + 0.125, 1e-15);
	cheb_model_free(&m);
	for (i = 0; i < sizeof(ed) / sizeof(ed[0]); i++) {
		p = strstr(good, ed[i].from);
		n = (size_t)(p - good);
		memcpy(text, good, n);
		strcpy(text + n, ed[i].to);
		strcat(text, p + strlen(ed[i].from));
		CHECK(cheb_model_parse(text, strlen(text), &m, err,
		    sizeof(err)) == -1);
		CHECK_MSG(strcmp(err, ed[i].msg) == 0, "case %zu: got '%s'", i,
		    err);
		cheb_model_free(&m);
	}
}

/* evaluation against the cosines; clamping at the bounds, flagged */
static void
test_eval(void)
{
	static const char *const nm[] = { "x", "v", "f", "w" };
	int deg[4] = { 3, 2, 4, 1 }, t, cl, d, bad = 0, badcl = 0, out;
	struct cheb_model m;
	double v[4], u[4], y, want, x;
	size_t k;

	setup(&m, 4, nm, deg, CHEB_LSQ);
	m.absvar = 2;
	for (d = 0; d < 4; d++) {
		m.lo[d] = -1 - d;
		m.hi[d] = 2 + d * d;
	}
	m.lo[2] = 10;
	m.hi[2] = 20;
	m.ncoef = cheb_ncoef(4, deg);
	m.c = malloc(m.ncoef * sizeof(double));
	for (k = 0; k < m.ncoef; k++)
		m.c[k] = check_urand() - 0.5;
	for (t = 0; t < 2000; t++) {
		out = 0;
		for (d = 0; d < 4; d++) {
			v[d] = m.lo[d] - 1 + (m.hi[d] - m.lo[d] + 2) *
			    check_urand();
			if (d == 2 && check_urand() < 0.5)
				v[d] = -v[d];
			x = d == 2 ? fabs(v[d]) : v[d];
			if (x < m.lo[d] || x > m.hi[d])
				out = 1;
			x = fmin(fmax(x, m.lo[d]), m.hi[d]);
			u[d] = umap(x, m.lo[d], m.hi[d]);
		}
		y = cheb_eval(&m, v, &cl);
		want = direct_eval(4, deg, m.c, u);
		if (fabs(y - want) > 1e-13)
			bad++;
		if (cl != out)
			badcl++;
	}
	CHECK_MSG(bad == 0, "%d values off", bad);
	CHECK_MSG(badcl == 0, "%d clamp flags wrong", badcl);
	v[0] = NAN;
	CHECK(isnan(cheb_eval(&m, v, &cl)) && cl == 0);
	cheb_model_free(&m);
}

/* K-fold cross-validation against one fit per fold by hand */
static void
test_cv(void)
{
	enum { NR = 1200, K = 4, B = 50 };
	static const char *const nm[] = { "x", "v" };
	int deg[2] = { 6, 6 }, low[2] = { 3, 2 }, t, f, i, meth, *dd, pass;
	double X[2 * NR], Y[NR], Xf[2 * NR], Yf[NR], sse, sff, u[2], r;
	double ecv, etr, cond;
	struct cheb_model m, fm;
	struct cheb_sums s, sf;
	char err[256];
	size_t n;

	for (t = 0; t < NR; t++) {
		X[2 * t] = check_urand();
		X[2 * t + 1] = check_urand();
		Y[t] = exp(X[2 * t]) * cos(4 * X[2 * t + 1]) + 0.01 *
		    (check_urand() - 0.5);
	}
	for (meth = 0; meth < 2; meth++)
		for (pass = 0; pass < 2; pass++) {
			dd = pass ? low : deg;
			setup(&m, 2, nm, deg, meth ? CHEB_SHEPARD : CHEB_LSQ);
			m.lo[0] = m.lo[1] = 0;
			m.hi[0] = m.hi[1] = 1;
			m.nodes[0] = m.nodes[1] = 12;
			if (fit(&m, K, B, 2, NR, X, Y, &s) ||
			    cheb_cv(&s, dd, 0, &ecv, &etr, &cond, err,
			    sizeof(err))) {
				CHECK_MSG(0, "%s", err);
				return;
			}
			m.deg[0] = dd[0];
			m.deg[1] = dd[1];
			for (f = 0, sse = sff = 0; f < K; f++) {
				for (t = 0, n = 0; t < NR; t++)
					if (t / B % K != f) {
						Xf[2 * n] = X[2 * t];
						Xf[2 * n + 1] = X[2 * t + 1];
						Yf[n++] = Y[t];
					}
				if (fit(&m, 1, 1, 1, n, Xf, Yf, &sf) ||
				    cheb_fit(&sf, 0, &fm, err, sizeof(err))) {
					CHECK_MSG(0, "%s", err);
					return;
				}
				for (t = 0; t < NR; t++) {
					if (t / B % K != f)
						continue;
					for (i = 0; i < 2; i++)
						u[i] = umap(X[2 * t + i], 0, 1);
					r = Y[t] - direct_eval(2, dd, fm.c, u);
					sse += r * r;
					sff += Y[t] * Y[t];
				}
				cheb_model_free(&fm);
				cheb_sums_free(&sf);
			}
			CHECK_MSG(fabs(ecv - sqrt(sse / sff)) < 1e-9 *
			    sqrt(sse / sff) + 1e-12, "method %d pass %d: %g vs "
			    "%g", meth, pass, ecv, sqrt(sse / sff));
			/* least squares minimise the training error; Shepard
			   need not */
			CHECK(meth || ecv >= etr);
			CHECK(meth ? isnan(cond) : cond >= 1);
			cheb_sums_free(&s);
		}
}

/*
 * Each test starts its own random stream (the seeds are where one
 * stream stood when the tests ran in one sequence, so their cases are
 * those they were written against), so that adding, removing or
 * reordering tests changes no other test's cases.
 */
int
main(int argc, char **argv)
{
	(void)argc;
	check_seed(0x9e3779b97f4a7c15ULL);
	test_basis();
	check_seed(0x9e3779b97f4a7c15ULL);
	test_grid_coef();
	check_seed(0x80ae2120826571deULL);
	test_shepard_direct();
	check_seed(0xd4a6fbbb463c77d3ULL);
	test_shepard_on_node();
	check_seed(0xd4a6fbbb463c77d3ULL);
	test_lsq_recover();
	check_seed(0xc1332c82d51fc202ULL);
	test_lsq_vs_qr();
	check_seed(0xbe7bcb1f55ea2617ULL);
	test_lsq_illcond();
	check_seed(0xbe7bcb1f55ea2617ULL);
	test_constant();
	check_seed(0x3468e8c51afd1f5eULL);
	test_duplicates();
	check_seed(0xcb7a95631f96c52dULL);
	test_threads();
	check_seed(0xd0b517ad00cf8ae8ULL);
	test_partial();
	check_seed(0x640be5cef62da257ULL);
	test_partial_stream();
	check_seed(0x2750808d603b13d5ULL);
	test_model_file();
	check_seed(0xdbe42245040593cfULL);
	test_model_errors();
	check_seed(0xdbe42245040593cfULL);
	test_eval();
	check_seed(0xfb8bbdf3eeadc9c7ULL);
	test_cv();
	return check_report(argv[0]);
}
