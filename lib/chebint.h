/*
 * What the parts of the Chebyshev models share, internal to lib/cheb*.c
 * (programs include cheb.h).  The parts:
 *	cheb.c		the basis, the model and its evaluation
 *	chebfile.c	the model and partial files: writing, reading
 *	chebsums.c	the sums: setup, one record in, the sum of two
 *	chebsolve.c	from the sums to coefficients, errors, cross-validation
 *	chebacc.c	the threaded accumulator: records in, sums out
 *	chebinv.c	the field for a wanted force
 */
#ifndef ERKIT_CHEBINT_H
#define ERKIT_CHEBINT_H

#include <stddef.h>

#include "cheb.h"
#include "linalg.h"

/* len[from] * ... * len[to - 1] (cheb.c) */
size_t	cheb_prod(const int *len, int from, int to);
/* the multi-index idx of flat index k, row-major, last fastest (cheb.c) */
void	cheb_multi_index(int nvar, const int *len, size_t k, int *idx);
/* the setup's own consistency, bounds too when with_bounds; 0, or -1
   with the reason in err (chebsums.c) */
int	cheb_check_setup(const struct cheb_model *, int with_bounds,
	    char *err, size_t);
/* a[i] += b[i], i < n (chebsums.c) */
void	cheb_vadd_dd(struct dd *a, const struct dd *b, size_t n);
/* dst += src, the arrays only: the records and fold sums (chebsums.c) */
void	cheb_sums_add_arrays(struct cheb_sums *dst,
	    const struct cheb_sums *src);

#endif
