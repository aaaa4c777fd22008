/*
 * gen_pow5: print pow5_tables.h, the 128-bit power-of-5 and power-of-10
 * tables used by lib/num.c, computed exactly with a tiny bignum so that
 * no magic numbers need to be trusted.
 *
 * Tables (every entry is { low 64 bits, high 64 bits }):
 *
 *   pow5_128[q+342]    5^q for -342 <= q <= 308, normalized so bit 127 is
 *                      set, as in Eisel-Lemire (fast_float), parsing:
 *                      q >= 0:        5^q shifted, truncated;
 *                      -27 <= q < 0:  floor(2^(z+127) / 5^-q) + 1;
 *                      q < -27:       floor(2^(2z+128) / 5^-q) + 1,
 *                                     truncated to 128 bits;
 *                      where z = len(5^-q).
 *   pow10_g[e+292]     ceil(10^e / 2^(floor(log2 10^e) - 127)) for -292
 *                      <= e <= 324: Schubfach, printing.
 *
 * len(v) is the bit length of v.  The program also checks floorlog.h's
 * floor logarithms, which num.c computes by multiplying and shifting,
 * over every exponent a double has, since num.c relies on them.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "floorlog.h"

#define NLIMB	80		/* 2560 bits; the largest value is ~1720 bits */

#define EL_MINQ			(-342)
#define EL_MAXQ			308
#define G_MINE			(-292)	/* Schubfach: 10^e, e = -k */
#define G_MAXE			324

struct bn {
	uint32_t	 w[NLIMB];	/* little endian limbs */
};

static void	 bn_set(struct bn *, uint32_t);
static void	 bn_mul_small(struct bn *, uint32_t);
static void	 bn_add_small(struct bn *, uint32_t);
static int	 bn_len(const struct bn *);
static void	 bn_shl(struct bn *, int);
static void	 bn_shr(struct bn *, int);
static int	 bn_cmp(const struct bn *, const struct bn *);
static void	 bn_sub(struct bn *, const struct bn *);
static void	 bn_pow2_div(struct bn *, int, const struct bn *);
static void	 bn_pow5(struct bn *, int);
static void	 bn_fit(struct bn *, int);
static void	 emit(const struct bn *, int);
static int	 schubfach(void);
static void	 bn_m2a10b(struct bn *, uint32_t, int, int);
static int	 log10_ok(int, int, int);

static void
bn_set(struct bn *a, uint32_t v)
{
	memset(a, 0, sizeof(*a));
	a->w[0] = v;
}

static void
bn_mul_small(struct bn *a, uint32_t m)
{
	uint64_t carry = 0;
	int i;

	for (i = 0; i < NLIMB; i++) {
		carry += (uint64_t)a->w[i] * m;
		a->w[i] = (uint32_t)carry;
		carry >>= 32;
	}
	if (carry != 0) {
		fprintf(stderr, "gen_pow5: bignum overflow\n");
		exit(1);
	}
}

static void
bn_add_small(struct bn *a, uint32_t v)
{
	uint64_t carry = v;
	int i;

	for (i = 0; i < NLIMB && carry != 0; i++) {
		carry += a->w[i];
		a->w[i] = (uint32_t)carry;
		carry >>= 32;
	}
}

static int
bn_len(const struct bn *a)
{
	int i, b;

	for (i = NLIMB - 1; i >= 0; i--)
		if (a->w[i] != 0)
			for (b = 31; b >= 0; b--)
				if (a->w[i] >> b & 1)
					return i * 32 + b + 1;
	return 0;
}

static void
bn_shl(struct bn *a, int n)
{
	int i, limbs = n / 32, bits = n % 32;

	if (bn_len(a) + n > NLIMB * 32) {
		fprintf(stderr, "gen_pow5: bignum overflow\n");
		exit(1);
	}
	for (i = NLIMB - 1; i >= 0; i--) {
		uint32_t hi = i - limbs >= 0 ? a->w[i - limbs] : 0;
		uint32_t lo = i - limbs - 1 >= 0 ? a->w[i - limbs - 1] : 0;

		a->w[i] = bits == 0 ? hi :
		    hi << bits | lo >> (32 - bits);
	}
}

static void
bn_shr(struct bn *a, int n)
{
	int i, limbs = n / 32, bits = n % 32;

	for (i = 0; i < NLIMB; i++) {
		uint32_t lo = i + limbs < NLIMB ? a->w[i + limbs] : 0;
		uint32_t hi = i + limbs + 1 < NLIMB ? a->w[i + limbs + 1] : 0;

		a->w[i] = bits == 0 ? lo :
		    lo >> bits | hi << (32 - bits);
	}
}

static int
bn_cmp(const struct bn *a, const struct bn *b)
{
	int i;

	for (i = NLIMB - 1; i >= 0; i--)
		if (a->w[i] != b->w[i])
			return a->w[i] < b->w[i] ? -1 : 1;
	return 0;
}

/* a -= b, requires a >= b */
static void
bn_sub(struct bn *a, const struct bn *b)
{
	int64_t borrow = 0;
	int i;

	for (i = 0; i < NLIMB; i++) {
		borrow += (int64_t)a->w[i] - b->w[i];
		a->w[i] = (uint32_t)borrow;
		borrow = borrow < 0 ? -1 : 0;
	}
}

/* q = floor(2^e / d) by schoolbook binary long division */
static void
bn_pow2_div(struct bn *q, int e, const struct bn *d)
{
	struct bn r;
	int i;

	bn_set(q, 0);
	bn_set(&r, 0);
	for (i = e; i >= 0; i--) {
		bn_shl(&r, 1);
		if (i == e)
			r.w[0] |= 1;
		bn_shl(q, 1);
		if (bn_cmp(&r, d) >= 0) {
			bn_sub(&r, d);
			q->w[0] |= 1;
		}
	}
}

static void
bn_pow5(struct bn *a, int n)
{
	bn_set(a, 1);
	while (n-- > 0)
		bn_mul_small(a, 5);
}

/* shift a so that its bit length is exactly bits (truncating) */
static void
bn_fit(struct bn *a, int bits)
{
	int len = bn_len(a);

	if (len > bits)
		bn_shr(a, len - bits);
	else if (len < bits)
		bn_shl(a, bits - len);
}

/* print the low 128 bits of a as { low, high } */
static void
emit(const struct bn *a, int last)
{
	uint64_t lo, hi;

	if (bn_len(a) > 128) {
		fprintf(stderr, "gen_pow5: entry exceeds 128 bits\n");
		exit(1);
	}
	lo = (uint64_t)a->w[1] << 32 | a->w[0];
	hi = (uint64_t)a->w[3] << 32 | a->w[2];
	printf("\t{ UINT64_C(0x%016llx), UINT64_C(0x%016llx) }%s\n",
	    (unsigned long long)lo, (unsigned long long)hi, last ? "" : ",");
}

int
main(void)
{
	struct bn p, v;
	int q, z;

	printf("/* Generated by lib/gen_pow5.c; do not edit. */\n");
	printf("#ifndef POW5_TABLES_H\n#define POW5_TABLES_H\n\n");
	printf("#include <stdint.h>\n\n");
	printf("#define POW5_128_MINQ\t\t(%d)\n", EL_MINQ);
	printf("#define POW5_128_MAXQ\t\t%d\n\n", EL_MAXQ);

	printf("/* Eisel-Lemire: 5^q, q = %d..%d, normalized to 128 bits:"
	    " { low, high } */\n", EL_MINQ, EL_MAXQ);
	printf("static const uint64_t "
	    "pow5_128[POW5_128_MAXQ - POW5_128_MINQ + 1][2] = {\n");
	for (q = EL_MINQ; q <= EL_MAXQ; q++) {
		if (q >= 0) {
			bn_pow5(&v, q);
			bn_fit(&v, 128);
		} else {
			bn_pow5(&p, -q);
			z = bn_len(&p);
			if (q >= -27) {
				bn_pow2_div(&v, z + 127, &p);
				bn_add_small(&v, 1);
			} else {
				bn_pow2_div(&v, 2 * z + 128, &p);
				bn_add_small(&v, 1);
				if (bn_len(&v) > 128)
					bn_shr(&v, bn_len(&v) - 128);
			}
		}
		if (bn_len(&v) != 128) {
			fprintf(stderr, "gen_pow5: 5^%d not normalized\n", q);
			return 1;
		}
		emit(&v, q == EL_MAXQ);
	}
	printf("};\n\n");

	if (schubfach() != 0)
		return 1;
	printf("#endif\n");
	return 0;
}

/*
 * Schubfach's table, pow10_g[e - G_MINE] = ceil(10^e / 2^r) with r =
 * floor(log2 10^e) - 127, so that 2^127 <= g < 2^128, for e = G_MINE..
 * G_MAXE; and a check of the three floor-logarithm approximations num.c
 * uses, over all the exponents of doubles, against the bignums.
 */
static int
schubfach(void)
{
	struct bn p, v, w;
	int e, q, k, len, f;

	printf("#define POW10_G_MINE\t\t(%d)\n", G_MINE);
	printf("#define POW10_G_MAXE\t\t%d\n\n", G_MAXE);
	printf("/* Schubfach: ceil(10^e / 2^(floor(log2 10^e) - 127)), e = %d.."
	    "%d: { low, high } */\n", G_MINE, G_MAXE);
	printf("static const uint64_t "
	    "pow10_g[POW10_G_MAXE - POW10_G_MINE + 1][2] = {\n");
	for (e = G_MINE; e <= G_MAXE; e++) {
		if (e >= 0) {
			bn_pow5(&v, e);
			bn_shl(&v, e);
			len = bn_len(&v);
			f = len - 1;
			w = v;
			bn_fit(&v, 128);
			if (len > 128) {
				/* truncated: up unless exact */
				p = v;
				bn_shl(&p, len - 128);
				if (bn_cmp(&p, &w) != 0)
					bn_add_small(&v, 1);
			}
		} else {
			bn_pow5(&p, -e);
			bn_shl(&p, -e);
			len = bn_len(&p);
			f = -len;	/* 10^-e is no power of 2 */
			bn_pow2_div(&v, 127 + len, &p);
			bn_add_small(&v, 1);
		}
		if (bn_len(&v) != 128) {
			fprintf(stderr, "gen_pow5: 10^%d not normalized\n", e);
			return 1;
		}
		if (floor_log2_pow10(e) != f) {
			fprintf(stderr, "gen_pow5: floor(log2 10^%d) wrong\n",
			    e);
			return 1;
		}
		emit(&v, e == G_MAXE);
	}
	printf("};\n\n");
	/* k = floor(log10 2^q) and floor(log10 (3/4) 2^q), by log10_ok() */
	for (q = -1074; q <= 971; q++) {
		int i;

		for (i = 0; i < 2; i++) {
			k = floor_log10_pow2(q, i);
			if (!log10_ok(q, k, i)) {
				fprintf(stderr, "gen_pow5: floor(log10 %s2^%d) "
				    "wrong\n", i ? "3/4 " : "", q);
				return 1;
			}
		}
	}
	return 0;
}

/* v = m 2^a 10^b, a, b >= 0 */
static void
bn_m2a10b(struct bn *v, uint32_t m, int a, int b)
{
	bn_pow5(v, b);
	bn_mul_small(v, m);
	bn_shl(v, a + b);
}

/*
 * 10^k <= x < 10^(k+1), x = 2^q or (3/4) 2^q (three): exactly, with all
 * three times 4 2^A 10^B (A = max(0, -q), B = max(0, -k)) integers.
 */
static int
log10_ok(int q, int k, int three)
{
	struct bn x, lo, hi;
	int a = q < 0 ? -q : 0, b = k < 0 ? -k : 0;

	bn_m2a10b(&x, three ? 3 : 4, q + a, b);
	bn_m2a10b(&lo, 4, a, k + b);
	bn_m2a10b(&hi, 4, a, k + 1 + b);
	return bn_cmp(&lo, &x) <= 0 && bn_cmp(&x, &hi) < 0;
}
