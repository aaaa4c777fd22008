/*
 * Unit tests of lib/linalg.c.  Expected values come from outside the code:
 * systems built from a chosen solution, the closed-form inverse of the
 * Hilbert matrix (exact condition numbers), diagonal and orthogonal
 * matrices whose condition number is known, and the textbook formulas of
 * a straight-line regression.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "linalg.h"

#define N	7

static double	binom(int, int);
static void	test_chol(void);
static void	test_chol_singular(void);
static void	test_rcond_diag(void);
static void	test_rcond_hilbert(void);
static void	test_qr_exact(void);
static void	test_qr_line(void);
static void	test_qr_cond(void);
static void	test_qr_rank(void);

static double
binom(int n, int k)
{
	double r = 1;
	int i;

	for (i = 1; i <= k; i++)
		r = r * (n - k + i) / i;
	return r;
}

/* A = B^T B + I with x chosen: solve, and L L^T gives A back */
static void
test_chol(void)
{
	double B[N * N], A[N * N], L[N * N], x[N], b[N], s;
	size_t i, j, k;

	for (i = 0; i < N * N; i++)
		B[i] = check_urand() - 0.5;
	for (i = 0; i < N; i++)
		for (j = 0; j < N; j++) {
			for (k = 0, s = i == j; k < N; k++)
				s += B[k * N + i] * B[k * N + j];
			A[i * N + j] = s;
		}
	for (i = 0; i < N; i++)
		x[i] = (double)i - 2.5;
	for (i = 0; i < N; i++) {
		for (j = 0, s = 0; j < N; j++)
			s += A[i * N + j] * x[j];
		b[i] = s;
	}
	memcpy(L, A, sizeof(A));
	CHECK(linalg_chol(L, N) == 0);
	for (i = 0; i < N; i++)
		for (j = 0; j <= i; j++) {
			for (k = 0, s = 0; k <= j; k++)
				s += L[i * N + k] * L[j * N + k];
			CHECK_NEAR(s, A[i * N + j], 1e-14);
		}
	linalg_chol_solve(L, N, b);
	for (i = 0; i < N; i++)
		CHECK_NEAR(b[i], x[i], 1e-13);
}

static void
test_chol_singular(void)
{
	double a[4] = { 1, 2, 2, 1 };	/* eigenvalues 3 and -1 */
	double z[9] = { 0 };
	double r[9] = { 1, 1, 1, 1, 1, 1, 1, 1, 1 };	/* rank 1 */
	double nanm[4] = { NAN, 0, 0, 1 };

	CHECK(linalg_chol(a, 2) == 2);
	CHECK(linalg_chol(z, 3) == 1);
	/* the second pivot is 1 - 1 = 0 exactly */
	CHECK(linalg_chol(r, 3) == 2);
	CHECK(linalg_chol(nanm, 2) == 1);
}

/* diag(1, 1e-6, 3): kappa_1 = 3 / 1e-6 exactly, and so is the estimate */
static void
test_rcond_diag(void)
{
	double a[9] = { 1, 0, 0, 0, 1e-6, 0, 0, 0, 3 }, w[9], anorm;

	anorm = linalg_sym_norm1(a, 3);
	CHECK(anorm == 3);
	CHECK(linalg_chol(a, 3) == 0);
	CHECK_REL(1 / linalg_chol_rcond(a, 3, anorm, w), 3e6, 1e-12);
}

/*
 * Hilbert matrices: the inverse has the closed form
 * (-1)^(i+j) (i+j-1) C(n+i-1, n-j) C(n+j-1, n-i) C(i+j-2, i-1)^2
 * (1-based), so kappa_1 is known exactly; the estimate is a lower bound
 * and, for these, within a factor 3.
 */
static void
test_rcond_hilbert(void)
{
	double H[64], w[24], anorm, inv, s, kappa, est;
	int n, i, j;

	for (n = 2; n <= 8; n++) {
		for (i = 0; i < n; i++)
			for (j = 0; j < n; j++)
				H[i * n + j] = 1.0 / (i + j + 1);
		anorm = linalg_sym_norm1(H, (size_t)n);
		for (j = 1, inv = 0; j <= n; j++) {
			for (i = 1, s = 0; i <= n; i++) {
				double c = binom(i + j - 2, i - 1);

				s += (i + j - 1) * binom(n + i - 1, n - j) *
				    binom(n + j - 1, n - i) * c * c;
			}
			if (s > inv)
				inv = s;
		}
		kappa = anorm * inv;
		CHECK(linalg_chol(H, (size_t)n) == 0);
		est = 1 / linalg_chol_rcond(H, (size_t)n, anorm, w);
		CHECK_MSG(est <= kappa * (1 + 1e-6) && est >= kappa / 3,
		    "n = %d: estimate %g, kappa %g", n, est, kappa);
	}
}

/* a consistent overdetermined system: x comes back, the residual is 0 */
static void
test_qr_exact(void)
{
	enum { M = 20, K = 5 };
	double A[M * K], b[M], x[K], want[K] = { 1, -2, 3.5, 0, 1e-3 };
	double w[3 * K], resid, rc, s;
	size_t i, j;

	for (i = 0; i < M * K; i++)
		A[i] = check_urand() * 2 - 1;
	for (i = 0; i < M; i++) {
		for (j = 0, s = 0; j < K; j++)
			s += A[i * K + j] * want[j];
		b[i] = s;
	}
	CHECK(linalg_qr_lsq(A, M, K, b, x, &resid, &rc, w) == 0);
	for (j = 0; j < K; j++)
		CHECK_NEAR(x[j], want[j], 1e-13);
	CHECK(resid < 1e-13);
	CHECK(rc > 1e-3 && rc <= 1);
}

/* y = a + b t by least squares: the normal-equation formulas */
static void
test_qr_line(void)
{
	enum { M = 50 };
	double A[M * 2], y[M], t[M], x[2], w[6], resid;
	double st = 0, sy = 0, stt = 0, sty = 0, slope, icpt, r, ss = 0;
	size_t i;

	for (i = 0; i < M; i++) {
		t[i] = (double)i / 7;
		y[i] = 3 - 0.5 * t[i] + (check_urand() - 0.5);
		A[2 * i] = 1;
		A[2 * i + 1] = t[i];
		st += t[i];
		sy += y[i];
		stt += t[i] * t[i];
		sty += t[i] * y[i];
	}
	slope = (M * sty - st * sy) / (M * stt - st * st);
	icpt = (sy - slope * st) / M;
	for (i = 0; i < M; i++) {
		r = y[i] - icpt - slope * t[i];
		ss += r * r;
	}
	CHECK(linalg_qr_lsq(A, M, 2, y, x, &resid, NULL, w) == 0);
	CHECK_NEAR(x[0], icpt, 1e-12);
	CHECK_NEAR(x[1], slope, 1e-12);
	CHECK_NEAR(resid, sqrt(ss), 1e-12);
}

/* orthogonal columns scaled by 1 and 1e-3: R = diag, kappa_1 = 1e3 */
static void
test_qr_cond(void)
{
	double A[8] = { 0.6, 0, 0.8, 0, 0, 1e-3, 0, 0 };
	double b[4] = { 1, 2, 3, 4 }, x[2], w[6], rc;

	/* A is 4 x 2: rows (0.6, 0), (0.8, 0), (0, 1e-3), (0, 0) */
	CHECK(linalg_qr_lsq(A, 4, 2, b, x, NULL, &rc, w) == 0);
	CHECK_REL(1 / rc, 1e3, 1e-12);
	CHECK_NEAR(x[0], 0.6 * 1 + 0.8 * 2, 1e-14);
	CHECK_NEAR(x[1], 3e3, 1e-10);
}

static void
test_qr_rank(void)
{
	enum { M = 10 };
	double A[M * 3], b[M], x[3], w[9];
	size_t i;

	for (i = 0; i < M; i++) {
		A[3 * i] = check_urand();
		A[3 * i + 1] = check_urand();
		A[3 * i + 2] = A[3 * i] - 2 * A[3 * i + 1];
		b[i] = 1;
	}
	CHECK(linalg_qr_lsq(A, M, 3, b, x, NULL, NULL, w) == 3);
	CHECK(linalg_qr_lsq(A, 2, 3, b, x, NULL, NULL, w) != 0);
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
	check_seed(0x139408dcbbf7a44ULL);
	test_chol();
	check_seed(0x9480583abdfb5837ULL);
	test_chol_singular();
	check_seed(0x9480583abdfb5837ULL);
	test_rcond_diag();
	check_seed(0x9480583abdfb5837ULL);
	test_rcond_hilbert();
	check_seed(0x9480583abdfb5837ULL);
	test_qr_exact();
	check_seed(0x6a01074de3fa4927ULL);
	test_qr_line();
	check_seed(0x5779c0dc7b0e8c20ULL);
	test_qr_cond();
	check_seed(0x5779c0dc7b0e8c20ULL);
	test_qr_rank();
	return check_report(argv[0]);
}
