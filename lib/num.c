/*
 * Number parsing and printing.
 *
 * Printing uses Schubfach (Raffaello Giulietti, "The Schubfach way to
 * render doubles", 2020; it replaced Ryu here, at 1.4 times its speed, with
 * the same output): the shortest digit string in the rounding interval of
 * x, found with three 128-bit fixed-point multiplications by a power of
 * 10 and no bignums.  Parsing validates the grammar in one pass, then tries
 * Clinger's fast path, then Eisel-Lemire (D. Lemire, "Number parsing at a
 * gigabyte per second", 2021), and leaves the rare undecidable cases to
 * strtod.  The tables come from gen_pow5.c at build time.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "floorlog.h"
#include "num.h"
#include "pow5_tables.h"

__extension__ typedef unsigned __int128 u128;

#define MANT_BITS	52
#define MANT_MASK	((UINT64_C(1) << MANT_BITS) - 1)
#define EXP_BIAS	1023
#define EXP_INF		0x7ff

/*
 * Digits kept for strtod: a double's rounding is decided by at most 767
 * significant digits (the longest exact midpoint), so the first 800 plus a
 * sticky nonzero digit give strtod the same answer as the whole string.
 */
#define SLOW_DIGITS	800

/* Exponent digits stop accumulating here: far beyond any possible effect */
#define EXP_CAP		INT64_C(100000000000000000)

struct decimal {
	uint64_t	 m;		/* value is m * 10^e */
	int32_t		 e;
};

/* A well-formed decimal: digits ip[0..ni) fp[0..nf) times 10^ex */
struct digits {
	const char	*ip, *fp;
	size_t		 ni, nf;
	int64_t		 ex;
	int		 neg;
};

static uint64_t	 round_odd(const uint64_t *, uint64_t);
static struct decimal d2d(uint64_t, uint32_t);
static int	 fields(double, uint64_t *, uint32_t *);
static struct decimal shortest(uint64_t, uint32_t);
static int	 declen(uint64_t);
static void	 put_digits(char *, uint64_t, int);
static uint64_t	 digits8(uint32_t);
static void	 store8(char *, uint64_t);
static int	 layout(char *, int, uint64_t, int, int, int);
static int	 special(char *, int, uint64_t);
static int	 parse_special(const char *, const char *, int, double *);
static int	 clz64(uint64_t);
static int32_t	 power10to2(int32_t);
static int	 eisel_lemire(uint64_t, int32_t, uint64_t *);
static int	 convert(const struct digits *, uint64_t, int64_t, int,
		    double *);
static int	 convert_long(const struct digits *, double *);
static int	 slow_convert(const struct digits *, double *);
static int	 is_digit(char);
static int64_t	 digits8_value(const char *);
static const char *scan_digits(const char *, const char *, uint64_t *);
static double	 bits2d(uint64_t);

static const char digits2[201] =
	"00010203040506070809" "10111213141516171819"
	"20212223242526272829" "30313233343536373839"
	"40414243444546474849" "50515253545556575859"
	"60616263646566676869" "70717273747576777879"
	"80818283848586878889" "90919293949596979899";

static const uint64_t pow10_u64[20] = {
	UINT64_C(1), UINT64_C(10), UINT64_C(100), UINT64_C(1000),
	UINT64_C(10000), UINT64_C(100000), UINT64_C(1000000),
	UINT64_C(10000000), UINT64_C(100000000), UINT64_C(1000000000),
	UINT64_C(10000000000), UINT64_C(100000000000),
	UINT64_C(1000000000000), UINT64_C(10000000000000),
	UINT64_C(100000000000000), UINT64_C(1000000000000000),
	UINT64_C(10000000000000000), UINT64_C(100000000000000000),
	UINT64_C(1000000000000000000), UINT64_C(10000000000000000000)
};

/* Exactly representable powers of ten, for Clinger's fast path */
static const double pow10_dbl[23] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

/* ---------------------------------------------------------- Schubfach */

/* the top 64 bits of the 192-bit cp g, rounded to odd (Schubfach) */
static inline uint64_t
round_odd(const uint64_t *g, uint64_t cp)
{
	u128 x = (u128)cp * g[0];
	u128 y = (u128)cp * g[1] + (uint64_t)(x >> 64);

	return (uint64_t)(y >> 64) | ((uint64_t)y > 1);
}

/*
 * The shortest decimal in the rounding interval of the finite, nonzero
 * double with fields (mant, ex); among the shortest, the closest (ties to
 * even).  Schubfach (R. Giulietti, "The Schubfach way to render doubles",
 * 2020): x = c 2^q and its interval's ends, times 4 and 10^-k (k =
 * floor(log10) of the interval's width), in 64-bit fixed point with two
 * fraction bits, rounded to odd so that comparisons with integers are
 * exact; then the one multiple of 10^(k+1) in the interval if there is
 * one, else the nearer of s 10^k and (s + 1) 10^k that is in it.
 */
static struct decimal
d2d(uint64_t mant, uint32_t ex)
{
	struct decimal d;
	const uint64_t *g;
	uint64_t c, cb, vb, vbl, vbr, lower, upper, s, sp;
	int32_t q, k, h;
	int irregular, odd, up, wp, u, w;

	if (ex != 0) {
		c = (UINT64_C(1) << MANT_BITS) | mant;
		q = (int32_t)ex - EXP_BIAS - MANT_BITS;
	} else {
		c = mant;
		q = 1 - EXP_BIAS - MANT_BITS;
	}
	odd = (int)(c & 1);
	/* at a power of two (not the least normal) the gap below is half */
	irregular = mant == 0 && ex > 1;
	cb = 4 * c;
	k = floor_log10_pow2(q, irregular);
	h = q + floor_log2_pow10(-k) + 1;
	g = pow10_g[-k - POW10_G_MINE];
	vb = round_odd(g, cb << h);
	vbl = round_odd(g, (cb - 2 + (uint64_t)irregular) << h);
	vbr = round_odd(g, (cb + 2) << h);
	/* an odd c's interval is open: its ends round to the neighbours */
	lower = vbl + (uint64_t)odd;
	upper = vbr - (uint64_t)odd;
	s = vb >> 2;
	if (s >= 10) {
		sp = s / 10;
		up = lower <= 40 * sp;
		wp = 40 * sp + 40 <= upper;
		if (up != wp) {
			d.m = sp + (uint64_t)wp;
			d.e = k + 1;
			return d;
		}
	}
	u = lower <= 4 * s;
	w = 4 * s + 4 <= upper;
	d.e = k;
	if (u != w)
		d.m = s + (uint64_t)w;
	else
		d.m = s + (vb > 4 * s + 2 || (vb == 4 * s + 2 && (s & 1)));
	return d;
}

/*
 * d2d without trailing zeros in the digits.  Integers below 2^53 (counts,
 * indices: common in data) are their own shortest form, since any number
 * with fewer digits is a multiple of 10 that x is not, so at least 1 away.
 */
static struct decimal
shortest(uint64_t mant, uint32_t ex)
{
	struct decimal d;
	int32_t sh = EXP_BIAS + MANT_BITS - (int32_t)ex;
	uint64_t m2 = (UINT64_C(1) << MANT_BITS) | mant;

	if (ex != 0 && sh >= 0 && sh <= MANT_BITS &&
	    (m2 & ((UINT64_C(1) << sh) - 1)) == 0) {
		d.m = m2 >> sh;
		d.e = 0;
	} else
		d = d2d(mant, ex);

	while (d.m % 10 == 0) {
		d.m /= 10;
		d.e++;
	}
	return d;
}

/* ----------------------------------------------------------- output */

/* number of decimal digits of v > 0, without divisions */
static int
declen(uint64_t v)
{
	/* 1233 / 4096 ~ log10(2): t is floor(log10(v)) or one more */
	int t = ((64 - clz64(v)) * 1233) >> 12;

	return t + 1 - (v < pow10_u64[t]);
}

/*
 * The 8 digits of v < 10^8, leading zeros included, as ASCII bytes in a
 * 64-bit word whose lowest byte is the first digit: four 2-digit lanes
 * (SWAR), each divided by 10 and 100 with multiplications exact for
 * lanes below 10^4 (10486 / 2^20) and 100 (103 / 2^10).
 */
static inline uint64_t
digits8(uint32_t v)
{
	uint64_t hi = v / 10000, x, t, h;

	x = hi | (uint64_t)(v - hi * 10000) << 32;
	t = (x * 10486 >> 20) & (UINT64_C(0x7f) << 32 | 0x7f);
	h = (x - 100 * t) << 16 | t;
	t = (h * 103 >> 10) & UINT64_C(0x000f000f000f000f);
	return ((h - 10 * t) << 8 | t) + UINT64_C(0x3030303030303030);
}

/* the 8 bytes of w at d, lowest first (one store on little-endian) */
static inline void
store8(char *d, uint64_t w)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
	memcpy(d, &w, 8);
#else
	d[0] = (char)w;
	d[1] = (char)(w >> 8);
	d[2] = (char)(w >> 16);
	d[3] = (char)(w >> 24);
	d[4] = (char)(w >> 32);
	d[5] = (char)(w >> 40);
	d[6] = (char)(w >> 48);
	d[7] = (char)(w >> 56);
#endif
}

/*
 * The n digits of v (v < 10^n, n <= 17, leading zeros written) into
 * d[0..n); for n < 8 the bytes d[n..8) are overwritten too (with NULs).
 */
static void
put_digits(char *d, uint64_t v, int n)
{
	uint64_t hi, top;

	if (n <= 8) {
		store8(d, digits8((uint32_t)v) >> 8 * (8 - n));
		return;
	}
	hi = v / 100000000;
	if (n <= 16)
		store8(d, digits8((uint32_t)hi) >> 8 * (16 - n));
	else {
		top = hi / 100000000;
		d[0] = (char)('0' + top);
		store8(d + 1, digits8((uint32_t)(hi - top * 100000000)));
	}
	store8(d + n - 8, digits8((uint32_t)(v - hi * 100000000)));
}

/*
 * Write m (n digits, no trailing zeros) as %g would with its exponent x
 * (of the leading digit): fixed when -4 <= x < fixmax, else scientific.
 * Bytes of buf after the NUL may be overwritten (within NUM_BUFSZ).
 */
static int
layout(char *buf, int neg, uint64_t m, int n, int x, int fixmax)
{
	char *p = buf, d[32];

	if (neg)
		*p++ = '-';
	if (x >= -4 && x < fixmax) {
		if (x < 0) {
			memcpy(p, "0.0000", 6);
			p += 1 - x;
			put_digits(p, m, n);
			p += n;
		} else if (x >= n - 1) {
			/* x < 17: at most 16 zeros */
			put_digits(p, m, n);
			memcpy(p + n, "0000000000000000", 16);
			p += x + 1;
		} else {
			/* n <= 17 digits with a point after x + 1 <= 16 of
			   them: two fixed 16-byte copies */
			memset(d, 0, sizeof(d));
			put_digits(d, m, n);
			memcpy(p, d, 16);
			p[x + 1] = '.';
			memcpy(p + x + 2, d + x + 1, 16);
			p += n + 1;
		}
	} else {
		put_digits(p + 1, m, n);
		p[0] = p[1];
		if (n > 1) {
			p[1] = '.';
			p += n + 1;
		} else
			p++;
		*p++ = 'e';
		if (x < 0) {
			*p++ = '-';
			x = -x;
		} else
			*p++ = '+';
		if (x >= 100) {
			*p++ = (char)('0' + x / 100);
			x %= 100;
		}
		memcpy(p, digits2 + 2 * x, 2);
		p += 2;
	}
	*p = '\0';
	return (int)(p - buf);
}

/* nan, inf, zero: the spellings are ours, not printf's */
static int
special(char *buf, int neg, uint64_t mant)
{
	const char *s;

	if (mant != 0)
		s = "nan";
	else
		s = neg ? "-inf" : "inf";
	memcpy(buf, s, strlen(s) + 1);
	return (int)strlen(s);
}

/* x's sign (the return: 1 negative), mantissa and exponent fields */
static int
fields(double x, uint64_t *mant, uint32_t *ex)
{
	union { double d; uint64_t u; } v = { x };

	*mant = v.u & MANT_MASK;
	*ex = (uint32_t)(v.u >> MANT_BITS) & EXP_INF;
	return (int)(v.u >> 63);
}

int
num_format(double x, char *buf)
{
	struct decimal d;
	uint64_t mant;
	uint32_t ex;
	int neg, n;

	neg = fields(x, &mant, &ex);
	if (ex == EXP_INF)
		return special(buf, neg, mant);
	if (ex == 0 && mant == 0) {
		if (neg) {
			memcpy(buf, "-0", 3);
			return 2;
		}
		memcpy(buf, "0", 2);
		return 1;
	}
	d = shortest(mant, ex);
	n = declen(d.m);
	return layout(buf, neg, d.m, n, d.e + n - 1, 17);
}

/*
 * Rounding the shortest digits s to prec < n digits gives the same as
 * rounding x itself, unless s is exactly a prec-digit midpoint: any
 * midpoint strictly between x and s would be a number of at most n digits
 * in the rounding interval closer to x than s, which d2d() excludes.  With
 * n <= prec <= 15 and x normal, s is within half an ulp of x and the ulp
 * is below the prec-digit spacing, so s itself is the rounding.  All else
 * (prec 16, 17, subnormals, exact midpoints) goes to printf.
 */
int
num_format_prec(double x, int prec, char *buf)
{
	struct decimal d;
	uint64_t mant, hi, rem, half;
	uint32_t ex;
	int neg, n, xe;

	if (prec < 1)
		prec = 1;
	if (prec > 17)
		prec = 17;
	neg = fields(x, &mant, &ex);
	if (ex == EXP_INF)
		return special(buf, neg, mant);
	if (ex == 0 && mant == 0)
		return num_format(x, buf);
	d = shortest(mant, ex);
	n = declen(d.m);
	xe = d.e + n - 1;
	if (n > prec) {
		hi = d.m / pow10_u64[n - prec];
		rem = d.m - hi * pow10_u64[n - prec];
		half = pow10_u64[n - prec] / 2;
		if (rem == half)
			goto slow;
		if (rem > half && ++hi == pow10_u64[prec]) {
			hi /= 10;
			xe++;
		}
		while (hi % 10 == 0)
			hi /= 10;
		return layout(buf, neg, hi, declen(hi), xe, prec);
	}
	if (prec <= 15 && ex != 0)
		return layout(buf, neg, d.m, n, xe, prec);
slow:
	/* exact by definition; x is finite, and the C locale is in force */
	return snprintf(buf, NUM_BUFSZ, "%.*g", prec, x);
}

const char *
num_str(double x, char *buf)
{
	num_format(x, buf);
	return buf;
}

double
num_no_minus0(double x)
{
	return x + 0.0;
}

/* ------------------------------------------------------------ input */

static double
bits2d(uint64_t bits)
{
	union { uint64_t u; double d; } v = { bits };

	return v.d;
}

static int
clz64(uint64_t v)
{
	int n = 0;

#if defined(__GNUC__) || defined(__clang__)
	if (v != 0)
		return __builtin_clzll(v);
#endif
	if (v == 0)
		return 64;
	while (!(v >> 63)) {
		v <<= 1;
		n++;
	}
	return n;
}

/* floor(q * log2(10)) + 63, for |q| <= 400 (217706 / 2^16 ~ log2 10) */
static int32_t
power10to2(int32_t q)
{
	int32_t t = 217706 * q;

	/* floor division without relying on >> of negative numbers */
	return (t >= 0 ? t / 65536 : -((-t + 65535) / 65536)) + 63;
}

/*
 * Eisel-Lemire: the bits of the double nearest w * 10^q (w != 0,
 * POW5_128_MINQ <= q <= POW5_128_MAXQ) from a 128-bit approximation of
 * w * 5^q.  Returns 0 when that approximation cannot decide.
 */
static int
eisel_lemire(uint64_t w, int32_t q, uint64_t *bits)
{
	const uint64_t *pow = pow5_128[q - POW5_128_MINQ];
	u128 prod;
	uint64_t hi, lo, m, h2;
	int lz, upper, shift;
	int32_t e2;

	lz = clz64(w);
	w <<= lz;
	prod = (u128)w * pow[1];
	hi = (uint64_t)(prod >> 64);
	lo = (uint64_t)prod;
	/* the bits below the mantissa + rounding bit are all ones: refine */
	if ((hi & 0x1ff) == 0x1ff) {
		h2 = (uint64_t)(((u128)w * pow[0]) >> 64);
		lo += h2;
		if (h2 > lo)
			hi++;
	}
	/* still ambiguous, and 5^q is not exact in 128 bits */
	if (lo == UINT64_MAX && (q < -27 || q > 55))
		return 0;
	upper = (int)(hi >> 63);
	shift = upper + 64 - MANT_BITS - 3;
	m = hi >> shift;		/* 54 bits: mantissa + rounding bit */
	e2 = power10to2(q) + upper - lz + EXP_BIAS;
	if (e2 <= 0) {
		/* subnormal: no exact ties are possible this far down */
		if (-e2 + 1 >= 64) {
			*bits = 0;
			return 1;
		}
		m >>= -e2 + 1;
		m += m & 1;
		m >>= 1;
		/* m == 2^52 after rounding up is DBL_MIN: same bits */
		*bits = m;
		return 1;
	}
	/* an exact tie (possible only for small q): round to even */
	if (lo <= 1 && q >= -4 && q <= 23 && (m & 3) == 1 &&
	    (m << shift) == hi)
		m &= ~UINT64_C(1);
	m += m & 1;
	m >>= 1;
	if (m >= UINT64_C(2) << MANT_BITS) {
		m = UINT64_C(1) << MANT_BITS;
		e2++;
	}
	m &= MANT_MASK;
	if (e2 >= EXP_INF) {
		*bits = (uint64_t)EXP_INF << MANT_BITS;
		return 1;
	}
	*bits = m | (uint64_t)e2 << MANT_BITS;
	return 1;
}

/* [+-]? ( inf | infinity | nan ), case-insensitive */
static int
parse_special(const char *p, const char *end, int neg, double *out)
{
	static const char *const names[] = { "inf", "infinity", "nan" };
	size_t len = (size_t)(end - p), i, j;

	for (i = 0; i < 3; i++) {
		if (strlen(names[i]) != len)
			continue;
		for (j = 0; j < len; j++)
			if ((p[j] | 0x20) != names[i][j])
				break;
		if (j < len)
			continue;
		if (i < 2)
			*out = neg ? -HUGE_VAL : HUGE_VAL;
		else
			*out = neg ? -NAN : NAN;
		return NUM_OK;
	}
	return NUM_BAD;
}

/*
 * Value of w * 10^q, with trunc set when nonzero digits were dropped after
 * w (the value then lies strictly between w and w + 1 times 10^q).  ds is
 * the whole digit string, for the slow path.
 */
static int
convert(const struct digits *ds, uint64_t w, int64_t q, int trunc,
    double *out)
{
	uint64_t b1, b2;
	double d;

	if (w == 0) {
		*out = ds->neg ? -0.0 : 0.0;
		return NUM_OK;
	}
	/* these are decided whatever the dropped digits are */
	if (q > POW5_128_MAXQ) {
		*out = ds->neg ? -HUGE_VAL : HUGE_VAL;
		return NUM_RANGE;
	}
	if (q < POW5_128_MINQ) {
		*out = ds->neg ? -0.0 : 0.0;
		return NUM_OK;
	}
#if FLT_EVAL_METHOD == 0
	/* Clinger: one correctly rounded operation on exact operands */
	if (!trunc && w <= UINT64_C(1) << 53 && q >= -22 && q <= 22) {
		d = (double)w;
		d = q < 0 ? d / pow10_dbl[-q] : d * pow10_dbl[q];
		*out = ds->neg ? -d : d;
		return NUM_OK;
	}
#endif
	if (!eisel_lemire(w, (int32_t)q, &b1))
		return slow_convert(ds, out);
	/* rounding is monotonic: if both ends agree, so does the value */
	if (trunc && (!eisel_lemire(w + 1, (int32_t)q, &b2) || b1 != b2))
		return slow_convert(ds, out);
	d = bits2d(b1);
	*out = ds->neg ? -d : d;
	return b1 >> MANT_BITS == EXP_INF ? NUM_RANGE : NUM_OK;
}

#define DIGIT(ds, k) ((k) < (ds)->ni ? (ds)->ip[(k)] : (ds)->fp[(k) - (ds)->ni])

/* More than 19 digits: keep the first 19 significant ones. */
static int
convert_long(const struct digits *ds, double *out)
{
	uint64_t w = 0;
	size_t k, nd = ds->ni + ds->nf, lead = 0, take;
	int trunc = 0;

	while (lead < nd && DIGIT(ds, lead) == '0')
		lead++;
	take = nd - lead <= 19 ? nd : lead + 19;
	for (k = lead; k < take; k++)
		w = w * 10 + (uint64_t)(DIGIT(ds, k) - '0');
	for (k = take; k < nd && !trunc; k++)
		trunc = DIGIT(ds, k) != '0';
	return convert(ds, w, ds->ex - (int64_t)ds->nf + (int64_t)(nd - take),
	    trunc, out);
}

/*
 * strtod on a NUL-terminated, bounded copy: the significant digits (at
 * most SLOW_DIGITS, then a sticky '1' if anything nonzero follows) and an
 * adjusted exponent.  Only reached with a moderate exponent.
 */
static int
slow_convert(const struct digits *ds, double *out)
{
	char buf[SLOW_DIGITS + 32], *p = buf;
	size_t k, nd = ds->ni + ds->nf, lead = 0;
	int64_t e;
	int saved = errno, rc = NUM_OK;
	double d;

	while (lead < nd && DIGIT(ds, lead) == '0')
		lead++;
	for (k = lead; k < nd && k < lead + SLOW_DIGITS; k++)
		*p++ = DIGIT(ds, k);
	e = ds->ex - (int64_t)ds->nf + (int64_t)(nd - k);
	for (; k < nd; k++)
		if (DIGIT(ds, k) != '0') {
			*p++ = '1';
			e--;
			break;
		}
	snprintf(p, sizeof(buf) - (size_t)(p - buf), "e%lld", (long long)e);
	errno = 0;
	d = strtod(buf, NULL);
	if (errno == ERANGE && isinf(d))
		rc = NUM_RANGE;
	errno = saved;
	*out = ds->neg ? -d : d;
	return rc;
}

#undef DIGIT

static int
is_digit(char c)
{
	return (unsigned char)(c - '0') < 10;
}

/*
 * Eight ASCII digits at p as one number, or -1 when they are not all
 * digits (SWAR, after Lemire: each byte tested and combined in place).
 */
static int64_t
digits8_value(const char *p)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
	uint64_t v;

	memcpy(&v, p, 8);
	/* every byte in '0'..'9': no high bit after +0x46, none below '0' */
	if (((v + UINT64_C(0x4646464646464646)) |
	    (v - UINT64_C(0x3030303030303030))) & UINT64_C(0x8080808080808080))
		return -1;
	v -= UINT64_C(0x3030303030303030);
	v = v * 10 + (v >> 8);		/* 2-digit values in even bytes */
	v = ((v & UINT64_C(0x000000ff000000ff)) * UINT64_C(0x000f424000000064) +
	    (v >> 16 & UINT64_C(0x000000ff000000ff)) *
	    UINT64_C(0x0000271000000001)) >> 32;
	return (int64_t)(uint32_t)v;
#else
	(void)p;
	return -1;
#endif
}

/*
 * The digits from p on, into *w (times 10 for each): eight at a time
 * while eight follow (long outputs of other programs), then one at a
 * time.  Returns where they end.
 */
static inline const char *
scan_digits(const char *p, const char *end, uint64_t *w)
{
	uint64_t v = *w;
	int64_t v8;
	unsigned d;

	while (end - p >= 8 && (v8 = digits8_value(p)) >= 0) {
		v = v * 100000000 + (uint64_t)v8;
		p += 8;
	}
	while (p < end && (d = (unsigned)(unsigned char)*p - '0') < 10) {
		v = v * 10 + d;
		p++;
	}
	*w = v;
	return p;
}

int
num_parse(const char *s, size_t len, double *out)
{
	struct digits ds;
	const char *p = s, *end = s + len, *ip, *fp = NULL;
	uint64_t w = 0;
	size_t ni, nf = 0;
	int64_t ex = 0, q;
	int neg = 0, eneg = 0;
	double x;

	/* in locals: ds is filled only for the slower paths */
	if (len == 0)
		return NUM_EMPTY;
	if (*p == '+' || *p == '-') {
		neg = *p == '-';
		p++;
	}
	if (p == end)
		return NUM_BAD;
	if (!is_digit(*p) && *p != '.')
		return parse_special(p, end, neg, out);
	/* w wraps for more than 19 digits; convert_long starts over then */
	ip = p;
	p = scan_digits(p, end, &w);
	ni = (size_t)(p - ip);
	if (p < end && *p == '.') {
		fp = ++p;
		p = scan_digits(p, end, &w);
		nf = (size_t)(p - fp);
	}
	if (ni + nf == 0)
		return NUM_BAD;
	if (p < end && (*p == 'e' || *p == 'E')) {
		p++;
		if (p < end && (*p == '+' || *p == '-')) {
			eneg = *p == '-';
			p++;
		}
		if (p == end || !is_digit(*p))
			return NUM_BAD;
		for (; p < end && is_digit(*p); p++)
			if (ex < EXP_CAP)
				ex = ex * 10 + (*p - '0');
		if (eneg)
			ex = -ex;
	}
	if (p != end)
		return NUM_BAD;
	q = ex - (int64_t)nf;
#if FLT_EVAL_METHOD == 0
	/* convert's first exit, for the common short decimal */
	if (ni + nf <= 19 && w <= UINT64_C(1) << 53 && q >= -22 && q <= 22) {
		x = (double)w;
		x = q < 0 ? x / pow10_dbl[-q] : x * pow10_dbl[q];
		*out = neg ? -x : x;
		return NUM_OK;
	}
#else
	(void)x;
#endif
	ds = (struct digits){ .ip = ip, .fp = fp, .ni = ni, .nf = nf,
	    .ex = ex, .neg = neg };
	if (ni + nf > 19)
		return convert_long(&ds, out);
	return convert(&ds, w, q, 0, out);
}
