/*
 * Small dense matrices for structural control: products, the inverse by
 * LU with partial pivoting, the matrix exponential (scaling and squaring
 * with a diagonal Pade approximant), the Lyapunov equation and the
 * continuous algebraic Riccati equation (CARE), both by the matrix sign
 * function (Roberts 1971; Byers 1987) with Newton-Kleinman refinement
 * (Kleinman 1968).  Row-major arrays, a[i * n + j].  Plain functions on
 * numbers; each allocates only its own scratch.  Return 0, or -1 when a
 * matrix is singular, an iteration does not converge or a result is not
 * finite.
 */
#ifndef ERKIT_CARE_H
#define ERKIT_CARE_H

#include <stddef.h>

/* c = a b, a m x k, b k x n (c must not alias a or b) */
void	mat_mul(const double *a, const double *b, double *c, size_t m,
	    size_t k, size_t n);
/* b = a^T, a m x n */
void	mat_transpose(const double *a, double *b, size_t m, size_t n);
/* the Frobenius norm of an m x n matrix */
double	mat_norm_f(const double *a, size_t m, size_t n);
/* the inverse of the n x n matrix a into ai (may alias a); *det the
 * log2 of |det a| (may be NULL) */
int	mat_inv(const double *a, double *ai, size_t n, double *log2det);
/* e = exp(a), n x n */
int	mat_expm(const double *a, double *e, size_t n);

/*
 * The Lyapunov equation A^T P + P A + Q = 0 for a stable A (every
 * eigenvalue in the open left half-plane), n x n, Q symmetric: P
 * symmetric.  *resid (may be NULL): ||A^T P + P A + Q||_F / ||Q||_F.
 */
int	lyap_solve(const double *a, const double *q, double *p, size_t n,
	    double *resid);

/*
 * The CARE A^T X + X A - (X B + N) R^-1 (B^T X + N^T) + Q = 0 (n states,
 * m inputs; N n x m may be NULL for none; R m x m symmetric positive
 * definite), the stabilising solution X, and the LQR gain
 * G = R^-1 (B^T X + N^T) (m x n; u = -G z minimises the integral of
 * z^T Q z + 2 z^T N u + u^T R u).  *resid: the residual's Frobenius norm
 * over that of Q + the quadratic term (a relative residual).
 */
int	care_solve(const double *a, const double *b, const double *q,
	    const double *r, const double *nx, size_t n, size_t m, double *x,
	    double *g, double *resid);

#endif
