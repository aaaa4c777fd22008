/*
 * gen_pow5: print pow5_tables.h, the 128-bit power-of-5 tables used by
 * lib/num.c, computed exactly with a tiny bignum so that no magic numbers
 * need to be trusted.
 *
 * Tables (every entry is { low 64 bits, high 64 bits }):
 *
 *   pow5_split[i]      5^i truncated (or padded) to exactly POW5_BITCOUNT
 *                      bits: floor(5^i / 2^(len(5^i) - 125)).   Ryu, e2 < 0.
 *   pow5_inv_split[i]  floor(2^(len(5^i) - 1 + 125) / 5^i) + 1.  Ryu, e2 >= 0.
 *   pow5_128[q+342]    5^q for -342 <= q <= 308, normalized so bit 127 is
 *                      set, as in Eisel-Lemire (fast_float):
 *                      q >= 0:        5^q shifted, truncated;
 *                      -27 <= q < 0:  floor(2^(z+127) / 5^-q) + 1;
 *                      q < -27:       floor(2^(2z+128) / 5^-q) + 1,
 *                                     truncated to 128 bits;
 *                      where z = len(5^-q).
 *
 * len(v) is the bit length of v.  The program also checks that Ryu's
 * pow5bits() approximation equals len(5^i) over the table range, since
 * num.c relies on it.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NLIMB	80		/* 2560 bits; the largest value is ~1720 bits */

#define POW5_BITCOUNT		125
#define POW5_INV_BITCOUNT	125
#define POW5_TABLE_SIZE		326	/* e2 < 0 needs i <= 325 */
#define POW5_INV_TABLE_SIZE	292	/* e2 >= 0 needs q <= 290 */
#define EL_MINQ			(-342)
#define EL_MAXQ			308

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
static int	 pow5bits(int);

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

/* Ryu's approximation of len(5^e), as used in num.c */
static int
pow5bits(int e)
{
	return (int)(((uint32_t)e * 1217359) >> 19) + 1;
}

int
main(void)
{
	struct bn p, v;
	int i, q, len, z;

	printf("/* Generated by lib/gen_pow5.c; do not edit. */\n");
	printf("#ifndef POW5_TABLES_H\n#define POW5_TABLES_H\n\n");
	printf("#include <stdint.h>\n\n");
	printf("#define POW5_BITCOUNT\t\t%d\n", POW5_BITCOUNT);
	printf("#define POW5_INV_BITCOUNT\t%d\n", POW5_INV_BITCOUNT);
	printf("#define POW5_TABLE_SIZE\t\t%d\n", POW5_TABLE_SIZE);
	printf("#define POW5_INV_TABLE_SIZE\t%d\n", POW5_INV_TABLE_SIZE);
	printf("#define POW5_128_MINQ\t\t(%d)\n", EL_MINQ);
	printf("#define POW5_128_MAXQ\t\t%d\n\n", EL_MAXQ);

	printf("/* 5^i in %d bits, truncated: { low, high } */\n",
	    POW5_BITCOUNT);
	printf("static const uint64_t pow5_split[POW5_TABLE_SIZE][2] = {\n");
	for (i = 0; i < POW5_TABLE_SIZE; i++) {
		bn_pow5(&p, i);
		if (pow5bits(i) != bn_len(&p)) {
			fprintf(stderr, "gen_pow5: pow5bits(%d) wrong\n", i);
			return 1;
		}
		bn_fit(&p, POW5_BITCOUNT);
		emit(&p, i == POW5_TABLE_SIZE - 1);
	}
	printf("};\n\n");

	printf("/* floor(2^(len(5^i) - 1 + %d) / 5^i) + 1: { low, high } */\n",
	    POW5_INV_BITCOUNT);
	printf("static const uint64_t "
	    "pow5_inv_split[POW5_INV_TABLE_SIZE][2] = {\n");
	for (i = 0; i < POW5_INV_TABLE_SIZE; i++) {
		bn_pow5(&p, i);
		len = bn_len(&p);
		if (pow5bits(i) != len) {
			fprintf(stderr, "gen_pow5: pow5bits(%d) wrong\n", i);
			return 1;
		}
		bn_pow2_div(&v, len - 1 + POW5_INV_BITCOUNT, &p);
		bn_add_small(&v, 1);
		emit(&v, i == POW5_INV_TABLE_SIZE - 1);
	}
	printf("};\n\n");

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
	printf("};\n\n#endif\n");
	return 0;
}
