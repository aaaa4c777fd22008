/*
 * The floor logarithms of Schubfach (num.c), by multiplying and shifting:
 * lib/gen_pow5.c includes this too and checks them against bignums over
 * every exponent a double has, so what it checks is what num.c runs.
 */
#ifndef FLOORLOG_H
#define FLOORLOG_H

#include <stdint.h>

/* floor(x / 2^n) for x of either sign */
static inline int32_t
floor_shift(int32_t x, int n)
{
	return x < 0 ? ~(~x >> n) : x >> n;
}

/* floor(log10 2^q), or with three floor(log10 (3/4) 2^q), |q| <= 1074 */
static inline int32_t
floor_log10_pow2(int32_t q, int three)
{
	return floor_shift(q * 1262611 - (three ? 524031 : 0), 22);
}

/* floor(log2 10^e), -324 <= e <= 324 */
static inline int32_t
floor_log2_pow10(int32_t e)
{
	return floor_shift(e * 1741647, 19);
}

#endif
