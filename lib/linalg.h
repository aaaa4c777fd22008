/*
 * Small dense linear algebra for the fits (erfit's least squares, erident's
 * parameter estimates): Cholesky with a condition estimate, Householder QR
 * least squares.  Matrices are row-major arrays of double, a[i * n + j].
 * Plain functions on numbers: no I/O, no allocation except where stated.
 */
#ifndef ERKIT_LINALG_H
#define ERKIT_LINALG_H

#include <math.h>
#include <stddef.h>

/*
 * Double-double numbers: hi + lo with |lo| <= ulp(hi) / 2, about 32
 * significant digits from plain double arithmetic (Dekker 1971; the
 * algorithms of Hida, Li and Bailey's QD library, "sloppy" addition).
 * For sums that must survive cancellation: normal equations whose
 * condition number is beyond 1 / DBL_EPSILON.  They need the default
 * round-to-nearest and no contraction of a * b + c into one rounding,
 * which cheb.c and linalg.c ask of the compiler.
 */
struct dd {
	double hi, lo;
};

static inline struct dd
dd_from(double a)
{
	struct dd r = { a, 0 };

	return r;
}

/* a + b exactly as s + e */
static inline struct dd
dd_two_sum(double a, double b)
{
	struct dd r;
	double bb;

	r.hi = a + b;
	bb = r.hi - a;
	r.lo = (a - (r.hi - bb)) + (b - bb);
	return r;
}

/* Dekker's split of a into two 26-bit halves */
static inline void
dd_split(double a, double *h, double *l)
{
	double t = 134217729.0 * a;	/* 2^27 + 1 */

	*h = t - (t - a);
	*l = a - *h;
}

/* a * b exactly as p + e */
static inline struct dd
dd_two_prod(double a, double b)
{
	double ah, al, bh, bl;
	struct dd r;

	r.hi = a * b;
	dd_split(a, &ah, &al);
	dd_split(b, &bh, &bl);
	r.lo = ((ah * bh - r.hi) + ah * bl + al * bh) + al * bl;
	return r;
}

static inline struct dd
dd_norm(double s, double e)
{
	struct dd r;

	r.hi = s + e;
	r.lo = e - (r.hi - s);
	return r;
}

static inline struct dd
dd_add(struct dd a, struct dd b)
{
	struct dd s = dd_two_sum(a.hi, b.hi);

	return dd_norm(s.hi, s.lo + (a.lo + b.lo));
}

static inline struct dd
dd_neg(struct dd a)
{
	a.hi = -a.hi;
	a.lo = -a.lo;
	return a;
}

static inline struct dd
dd_mul(struct dd a, struct dd b)
{
	struct dd p = dd_two_prod(a.hi, b.hi);

	return dd_norm(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

static inline struct dd
dd_mul_d(struct dd a, double b)
{
	struct dd p = dd_two_prod(a.hi, b);

	return dd_norm(p.hi, p.lo + a.lo * b);
}

static inline struct dd
dd_div(struct dd a, struct dd b)
{
	double q1 = a.hi / b.hi, q2;
	struct dd r = dd_add(a, dd_neg(dd_mul_d(b, q1)));

	q2 = r.hi / b.hi;
	return dd_norm(q1, q2);
}

/* sqrt(a), a > 0: one Newton step from the double root */
static inline struct dd
dd_sqrt(struct dd a)
{
	double x = 1 / sqrt(a.hi), ax = a.hi * x;
	struct dd d = dd_add(a, dd_neg(dd_two_prod(ax, ax)));

	return dd_two_sum(ax, d.hi * (x * 0.5));
}

/*
 * Cholesky of an n x n symmetric positive definite matrix of
 * double-double entries (row-major, lower triangle), in place, as
 * linalg_chol; linalg_chol_solve_dd solves with its factor.
 */
size_t	linalg_chol_dd(struct dd *a, size_t n);
void	linalg_chol_solve_dd(const struct dd *l, size_t n, struct dd *b);

/*
 * Cholesky factorisation A = L L^T of the symmetric positive definite
 * n x n matrix a, in place: the lower triangle of a becomes L (the strict
 * upper triangle is not read and is left as it was).  Returns 0, or k + 1
 * when the leading minor of order k + 1 is not positive definite (a
 * pivot <= 0 or not finite): the matrix is singular or indefinite.
 */
size_t	linalg_chol(double *a, size_t n);

/* Solve L L^T x = b with the factor of linalg_chol; b becomes x. */
void	linalg_chol_solve(const double *l, size_t n, double *b);

/*
 * The 1-norm of the symmetric matrix whose lower triangle is in a (call
 * before linalg_chol overwrites it).
 */
double	linalg_sym_norm1(const double *a, size_t n);

/*
 * Reciprocal 1-norm condition number 1 / (||A||_1 ||A^-1||_1) of A = L L^T
 * from its factor and anorm = ||A||_1, with ||A^-1||_1 estimated by
 * Hager's method as refined by Higham (LAPACK's dlacon): a lower bound,
 * almost always within a factor 3 and usually exact.  work: 3n doubles.
 */
double	linalg_chol_rcond(const double *l, size_t n, double anorm,
	    double *work);

/*
 * Least squares: x minimising ||A x - b||_2 for the m x n matrix a
 * (m >= n >= 1) by Householder QR.  a and b are overwritten (a by R and
 * the reflectors, b by Q^T b); x gets n values; *resid (if not NULL) the
 * residual norm ||A x - b||_2 = ||(Q^T b)[n..m)||; *rcond (if not NULL)
 * the reciprocal 1-norm condition estimate of R, which is that of A in
 * the 2-norm sense up to a factor of about n.  work: 3n doubles.  Returns
 * 0, or k + 1 when column k is (numerically) a combination of the ones
 * before it (then x is not set).
 */
size_t	linalg_qr_lsq(double *a, size_t m, size_t n, double *b, double *x,
	    double *resid, double *rcond, double *work);

/*
 * The estimate of ||B^-1||_1 used above, for any nonsingular n x n B given
 * by two solvers: solve(ctx, x) overwrites x with B^-1 x, solve_t(ctx, x)
 * with B^-T x.  work: 3n doubles.
 */
double	linalg_inv_norm1(size_t n, void (*solve)(void *, double *),
	    void (*solve_t)(void *, double *), void *ctx, double *work);

#endif
