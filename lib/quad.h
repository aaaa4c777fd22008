/*
 * Gauss quadrature rules on [0, 1]: Gauss-Jacobi for the weight x^c
 * (c > -1; c = 0 is Gauss-Legendre), the rule the Herschel-Bulkley flows
 * integrate with, since their shear rate behaves like (distance from the
 * plug edge)^(1/n).  Plain functions on numbers: no I/O, no global state.
 */
#ifndef ERKIT_QUAD_H
#define ERKIT_QUAD_H

#define QUAD_MAXN	32

/*
 * The m-point rule (1 <= m <= QUAD_MAXN) for the integral over [0, 1] of
 * x^c f(x): nodes x[0..m) (increasing, in (0, 1)) and weights w[0..m),
 * exact for polynomials f of degree up to 2m - 1.  The nodes are the
 * eigenvalues of the Jacobi matrix (Golub-Welsch; implicit QL), polished
 * by Newton steps on the three-term recurrence, and the weights are the
 * Christoffel numbers from the same recurrence (accurate to a few ulps).
 * Returns 0, or -1 for m or c out of range or a failed iteration.
 */
int	quad_gauss_jacobi(int m, double c, double *x, double *w);

#endif
