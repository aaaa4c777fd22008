/*
 * Unit tests for lib/num.c: num_format (shortest round trip),
 * num_format_prec (== printf %.*g) and num_parse (== strtod, strict
 * grammar).  Oracles are glibc's printf and strtod, which are exact.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <regex.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "num.h"

#define NRANDOM		1000000
#define NLAB		1000000
#define NORACLE		200000
#define NSTRTOD		1000000
#define NPREC		300000
#define MAXSHOW		10	/* failures printed per group */
#define BIG		(10 * 1000 * 1000)

struct rng {
	uint64_t	 s;
};

struct fmtcase {
	double		 x;
	const char	*want;
};

struct bitcase {
	uint64_t	 bits;
	const char	*want;
};

struct parsecase {
	const char	*s;
	int		 len;		/* -1: strlen(s) */
	int		 status;
	double		 want;		/* when NUM_OK or NUM_RANGE */
};

static uint64_t	 next(struct rng *);
static int	 below(struct rng *, int);
static double	 d_of(uint64_t);
static uint64_t	 bits_of(double);
static int	 same(double, double);
static int	 parse_exact(const char *, size_t, double *);
static double	 strtod_exact(const char *, size_t, int *);
static int	 sci_digits(const char *, char *, int *);
static void	 from_ryu(const char *, char *);
static double	 lab_value(struct rng *);
static void	 test_format_cases(void);
static void	 test_ryu_cases(void);
static void	 test_roundtrip(void);
static void	 test_short_decimals(void);
static void	 test_integers(void);
static int	 reads_back(double, int, char *, size_t);
static int	 oracle(double, int, char *, size_t);
static int	 printf_shortest(double, int, char *, size_t);
static double	 format_value(struct rng *, long);
static void	 test_oracle(void);
static void	 test_prec_cases(void);
static void	 test_prec(void);
static void	 test_parse_cases(void);
static void	 test_parse_long(void);
static void	 random_decimal(struct rng *, char *, int);
static void	 test_parse_random(void);
static void	 test_parse_mutants(void);
static void	 test_parse_midpoints(void);

/* splitmix64: fixed seed, reproducible */
static uint64_t
next(struct rng *r)
{
	uint64_t z = (r->s += UINT64_C(0x9e3779b97f4a7c15));

	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

static int
below(struct rng *r, int n)
{
	return (int)(next(r) % (uint64_t)n);
}

static double
d_of(uint64_t b)
{
	double d;

	memcpy(&d, &b, sizeof(d));
	return d;
}

static uint64_t
bits_of(double d)
{
	uint64_t b;

	memcpy(&b, &d, sizeof(b));
	return b;
}

/* identical bits, or both NaN */
static int
same(double a, double b)
{
	if (isnan(a) || isnan(b))
		return isnan(a) && isnan(b);
	return bits_of(a) == bits_of(b);
}

/* num_parse on a copy of exactly len bytes: ASan catches s[len] reads */
static int
parse_exact(const char *s, size_t len, double *out)
{
	char *p = malloc(len ? len : 1);
	int rc;

	if (p == NULL) {
		perror("malloc");
		exit(2);
	}
	memcpy(p, s, len);
	rc = num_parse(p, len, out);
	free(p);
	return rc;
}

/* strtod on a NUL-terminated copy; *range set on overflow */
static double
strtod_exact(const char *s, size_t len, int *range)
{
	char *p = malloc(len + 1), *end;
	double d;

	if (p == NULL) {
		perror("malloc");
		exit(2);
	}
	memcpy(p, s, len);
	p[len] = '\0';
	errno = 0;
	d = strtod(p, &end);
	*range = errno == ERANGE && isinf(d);
	if (end != p + len)
		*range = -1;	/* strtod did not take it all */
	free(p);
	return d;
}

/*
 * Significant digits (no leading or trailing zeros) and the exponent of
 * the leading one, from any of "123.45", "0.00012", "1.5e-07", "-12e3".
 * Returns the number of digits (0 for zero).
 */
static int
sci_digits(const char *s, char *digs, int *x)
{
	int n = 0, nint = 0, seen_point = 0, lead = 0, e = 0;

	if (*s == '-' || *s == '+')
		s++;
	for (; *s != '\0' && *s != 'e' && *s != 'E'; s++) {
		if (*s == '.') {
			seen_point = 1;
			continue;
		}
		if (!seen_point)
			nint++;
		if (n == 0 && *s == '0') {
			lead++;
			continue;
		}
		digs[n++] = *s;
	}
	if (*s == 'e' || *s == 'E')
		e = atoi(s + 1);
	while (n > 0 && digs[n - 1] == '0')
		n--;
	digs[n] = '\0';
	*x = nint + e - 1 - lead;
	return n;
}

/*
 * Ryu's published test strings ("1.2345E-8") in our format, by plain
 * string surgery: fixed for -4 <= X < 17, else %g-like scientific.
 */
static void
from_ryu(const char *ryu, char *out)
{
	char digs[64], *o = out;
	int n, x, i;

	if (*ryu == '-')
		*o++ = '-';
	n = sci_digits(ryu, digs, &x);
	if (n == 0) {
		strcpy(o, "0");
		return;
	}
	if (x >= -4 && x < 17) {
		if (x < 0) {
			o += sprintf(o, "0.");
			for (i = 0; i < -x - 1; i++)
				*o++ = '0';
			strcpy(o, digs);
		} else if (x >= n - 1) {
			o += sprintf(o, "%s", digs);
			for (i = 0; i < x - n + 1; i++)
				*o++ = '0';
			*o = '\0';
		} else
			sprintf(o, "%.*s.%s", x + 1, digs, digs + x + 1);
	} else {
		*o++ = digs[0];
		if (n > 1)
			o += sprintf(o, ".%s", digs + 1);
		sprintf(o, "e%c%02d", x < 0 ? '-' : '+', x < 0 ? -x : x);
	}
}

/* random mantissa times 10^k, k in -12..12, like measured data */
static double
lab_value(struct rng *r)
{
	static const double p10[] = { 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7,
	    1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 1e1, 1e2, 1e3, 1e4, 1e5,
	    1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12 };
	double m;

	m = (double)(next(r) >> 11) / 9007199254740992.0 * 10;
	if (below(r, 2))	/* a few digits only, as a sensor gives */
		m = (double)(next(r) % 100000) / 1000;
	m *= p10[below(r, 25)];
	return below(r, 4) == 0 ? -m : m;
}

static void
test_format_cases(void)
{
	/* expected strings worked out by hand from the format rules */
	static const struct fmtcase cases[] = {
		{ 0.0, "0" },
		{ -0.0, "-0" },
		{ 1.0, "1" },
		{ -1.0, "-1" },
		{ 0.1, "0.1" },
		{ 0.3, "0.3" },
		{ 0.5, "0.5" },
		{ -0.5, "-0.5" },
		{ 1.5, "1.5" },
		{ 12.0, "12" },
		{ 100.0, "100" },
		{ 123.456, "123.456" },
		{ 0.001, "0.001" },
		{ 1e-4, "0.0001" },
		{ 1.5e-4, "0.00015" },
		{ 1e-5, "1e-05" },
		{ 5e-5, "5e-05" },
		{ 1.2345e-5, "1.2345e-05" },
		{ 1e-7, "1e-07" },
		{ 0.000123, "0.000123" },
		{ 1e15, "1000000000000000" },
		{ 1e16, "10000000000000000" },
		{ 1e17, "1e+17" },
		{ 1e22, "1e+22" },
		{ 1e23, "1e+23" },
		{ 1e100, "1e+100" },
		{ -2.5e300, "-2.5e+300" },
		{ 123456789.0, "123456789" },
		{ 123456789012345680.0, "1.2345678901234568e+17" },
		{ 9007199254740992.0, "9007199254740992" },
		{ 9007199254740991.0, "9007199254740991" },
		{ 9223372036854775808.0, "9.223372036854776e+18" },
		{ 1.0 / 3, "0.3333333333333333" },
		{ 2.0 / 3, "0.6666666666666666" },
		{ 4.35, "4.35" },
		{ 5e-324, "5e-324" },
		{ 1e-323, "1e-323" },
		{ DBL_MAX, "1.7976931348623157e+308" },
		{ -DBL_MAX, "-1.7976931348623157e+308" },
		{ DBL_MIN, "2.2250738585072014e-308" },
		{ DBL_EPSILON, "2.220446049250313e-16" },
		{ 1e308, "1e+308" },
		{ 1e-300, "1e-300" },
		{ 99999999999999999.0, "1e+17" },
		{ 9999999999999998.0, "9999999999999998" },
		{ 0.000099999, "9.9999e-05" },
		{ 0.00099999, "0.00099999" },
		{ INFINITY, "inf" },
		{ -INFINITY, "-inf" },
	};
	static const struct bitcase bcases[] = {
		{ UINT64_C(0x0000000000000001), "5e-324" },	/* 2^-1074 */
		{ UINT64_C(0x8000000000000001), "-5e-324" },
		{ UINT64_C(0x000fffffffffffff), "2.225073858507201e-308" },
		{ UINT64_C(0x0010000000000000), "2.2250738585072014e-308" },
		{ UINT64_C(0x7fefffffffffffff), "1.7976931348623157e+308" },
		{ UINT64_C(0x3ff0000000000001), "1.0000000000000002" },
		{ UINT64_C(0x3fefffffffffffff), "0.9999999999999999" },
		{ UINT64_C(0x7ff8000000000000), "nan" },
		{ UINT64_C(0xfff8000000000000), "nan" },	/* -nan */
		{ UINT64_C(0x7ff0000000000001), "nan" },	/* signalling */
		{ UINT64_C(0xfff0000000000001), "nan" },
		{ UINT64_C(0x7fffffffffffffff), "nan" },
		{ UINT64_C(0x7ff0000000000000), "inf" },
		{ UINT64_C(0xfff0000000000000), "-inf" },
	};
	char buf[NUM_BUFSZ];
	size_t i;
	int n;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		n = num_format(cases[i].x, buf);
		CHECK_MSG(strcmp(buf, cases[i].want) == 0 &&
		    n == (int)strlen(buf), "%.17g: got \"%s\", want \"%s\"",
		    cases[i].x, buf, cases[i].want);
	}
	for (i = 0; i < sizeof(bcases) / sizeof(bcases[0]); i++) {
		n = num_format(d_of(bcases[i].bits), buf);
		CHECK_MSG(strcmp(buf, bcases[i].want) == 0 &&
		    n == (int)strlen(buf), "%016llx: got \"%s\", want \"%s\"",
		    (unsigned long long)bcases[i].bits, buf, bcases[i].want);
	}
	/* NAN macro and computed NaNs of both signs */
	num_format(NAN, buf);
	CHECK(strcmp(buf, "nan") == 0);
	num_format(-NAN, buf);
	CHECK(strcmp(buf, "nan") == 0);
}

/* Ryu's own published expectations (d2s_test.cc), restated in our format */
static void
test_ryu_cases(void)
{
	/* the ...fffff ones: Ryu's ieeeParts2Double(false, e, 2^53 - 1)
	 * ORs the 53-bit mantissa into the exponent, so e + 1 */
	static const struct bitcase cases[] = {
		{ UINT64_C(0x4830F0CF064DD592), "5.764607523034235E39" },
		{ UINT64_C(0x4840F0CF064DD592), "1.152921504606847E40" },
		{ UINT64_C(0x4850F0CF064DD592), "2.305843009213694E40" },
		{ UINT64_C(0x0040000000000000), "1.7800590868057611E-307" },
		{ UINT64_C(0x007fffffffffffff), "2.8480945388892175E-306" },
		{ UINT64_C(0x0290000000000000), "2.446494580089078E-296" },
		{ UINT64_C(0x029fffffffffffff), "4.8929891601781557E-296" },
		{ UINT64_C(0x4350000000000000), "1.8014398509481984E16" },
		{ UINT64_C(0x435fffffffffffff), "3.6028797018963964E16" },
		{ UINT64_C(0x1330000000000000), "2.900835519859558E-216" },
		{ UINT64_C(0x133fffffffffffff), "5.801671039719115E-216" },
		{ UINT64_C(0x3a6fa7161a4d6e0c), "3.196104012172126E-27" },
	};
	static const struct {
		double		 x;
		const char	*ryu;
	} dcases[] = {
		{ 2.98023223876953125E-8, "2.9802322387695312E-8" },
		{ -2.109808898695963E16, "-2.109808898695963E16" },
		{ 4.940656E-318, "4.940656E-318" },
		{ 1.18575755E-316, "1.18575755E-316" },
		{ 2.989102097996E-312, "2.989102097996E-312" },
		{ 9.0608011534336E15, "9.0608011534336E15" },
		{ 4.708356024711512E18, "4.708356024711512E18" },
		{ 9.409340012568248E18, "9.409340012568248E18" },
		{ 1.2345678, "1.2345678E0" },
		{ 1.234567895, "1.234567895E0" },
		{ 1.2345678901234567, "1.2345678901234567E0" },
		{ 4.294967294, "4.294967294E0" },
		{ 4.294967295, "4.294967295E0" },
		{ 4.294967296, "4.294967296E0" },
		{ 4.294967297, "4.294967297E0" },
		{ 1.0e15 + 1.0, "1.000000000000001E15" },
		{ 1.0e15 + 1.0e7, "1.00000001E15" },
		{ 65536.0, "6.5536E4" },
		{ 70368744177664.0, "7.0368744177664E13" },
		{ 8796093022208.0e+3, "8.796093022208E15" },
		{ 1.234567895e+9, "1.234567895E9" },
	};
	char buf[NUM_BUFSZ], want[64];
	size_t i;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		from_ryu(cases[i].want, want);
		num_format(d_of(cases[i].bits), buf);
		CHECK_MSG(strcmp(buf, want) == 0, "%016llx: got %s, want %s",
		    (unsigned long long)cases[i].bits, buf, want);
	}
	for (i = 0; i < sizeof(dcases) / sizeof(dcases[0]); i++) {
		from_ryu(dcases[i].ryu, want);
		num_format(dcases[i].x, buf);
		CHECK_MSG(strcmp(buf, want) == 0, "%s: got %s, want %s",
		    dcases[i].ryu, buf, want);
	}
}

/* format -> strtod and format -> num_parse give back the same bits */
static void
test_roundtrip(void)
{
	struct rng r = { 1 };
	char buf[NUM_BUFSZ];
	long i, n = 0, bad = 0, maxlen = 0;
	double x, y, z;
	int len, rc;

	for (i = 0; i < NRANDOM + NLAB; i++) {
		x = i < NRANDOM ? d_of(next(&r)) : lab_value(&r);
		if (isnan(x))
			continue;
		n++;
		len = num_format(x, buf);
		if (len > maxlen)
			maxlen = len;
		y = strtod(buf, NULL);
		rc = num_parse(buf, (size_t)len, &z);
		if (len != (int)strlen(buf) || !same(x, y) || !same(x, z) ||
		    rc != (isinf(x) ? NUM_RANGE : NUM_OK)) {
			if (bad++ < MAXSHOW)
				fprintf(stderr, "    roundtrip %a: \"%s\" -> "
				    "%a, parse %a (%d)\n", x, buf, y, z, rc);
		}
	}
	CHECK_MSG(bad == 0, "%ld of %ld failed round trip", bad, n);
	CHECK(maxlen < NUM_BUFSZ);
	printf("round trip: %ld values (random bits and lab-like), %ld bad, "
	    "longest output %ld\n", n, bad, maxlen);
}

/*
 * Decimals of at most 15 digits are distinct as doubles, so the shortest
 * output of strtod("<digits>e<k>") must give back exactly those digits.
 */
static void
test_short_decimals(void)
{
	struct rng r = { 2 };
	char in[64], buf[NUM_BUFSZ], d1[32], d2[32];
	long i, bad = 0;
	int nd, x1, x2, k;
	uint64_t m;

	for (i = 0; i < 300000; i++) {
		nd = 1 + below(&r, 15);
		m = next(&r) % 1000000000000000 % (uint64_t)pow(10, nd);
		if (m == 0)
			m = 1;
		/* normal range only: 15 digits are distinct there */
		k = below(&r, 2) ? below(&r, 25) - 12 : below(&r, 590) - 300;
		snprintf(in, sizeof(in), "%llue%d", (unsigned long long)m, k);
		num_format(strtod(in, NULL), buf);
		sci_digits(in, d1, &x1);
		sci_digits(buf, d2, &x2);
		if (strcmp(d1, d2) != 0 || x1 != x2) {
			if (bad++ < MAXSHOW)
				fprintf(stderr, "    %s -> %s\n", in, buf);
		}
	}
	CHECK_MSG(bad == 0, "%ld short decimals not given back", bad);
}

/* integers below 2^53 are their own shortest form: == %.0f */
static void
test_integers(void)
{
	struct rng r = { 8 };
	char buf[NUM_BUFSZ], want[64];
	long i, bad = 0;
	double x;

	for (i = 0; i < 400000; i++) {
		if (i < 200000)
			x = (double)(i + 1);
		else if (i < 200100)
			x = 9007199254740992.0 - (double)(i - 200000);
		else
			x = (double)(next(&r) >> (11 + below(&r, 40)));
		if (i % 2)
			x = -x;
		num_format(x, buf);
		snprintf(want, sizeof(want), "%.0f", x);
		if (strcmp(buf, want) != 0 && bad++ < MAXSHOW)
			fprintf(stderr, "    integer %s: got %s\n", want, buf);
	}
	CHECK_MSG(bad == 0, "%ld integers differ from %%.0f", bad);
}

/* %.*e of x with p digits into buf; does it read back to x? */
static int
reads_back(double x, int p, char *buf, size_t size)
{
	snprintf(buf, size, "%.*e", p - 1, x);
	return same(strtod(buf, NULL), x);
}

/*
 * The shortest decimal that reads back, by printf and strtod alone: the
 * smallest p whose correctly rounded %.*e (left in buf) gives back x.
 * Away from powers of two the rounding interval is symmetric, so the
 * nearer decimal of p + 1 digits reads back whenever that of p digits
 * does: there a guess g is the answer when g reads back and g - 1 does
 * not (two conversions); otherwise, or at a power of two, every p from 1
 * is tried.
 */
static int
oracle(double x, int g, char *buf, size_t size)
{
	char tmp[64];
	int p;

	if ((bits_of(x) & ((UINT64_C(1) << 52) - 1)) != 0 && g >= 1 &&
	    g <= 17 && reads_back(x, g, buf, size) &&
	    (g == 1 || !reads_back(x, g - 1, tmp, sizeof(tmp))))
		return g;
	for (p = 1; p < 17; p++)
		if (reads_back(x, p, buf, size))
			return p;
	reads_back(x, 17, buf, size);
	return 17;
}

/*
 * What num_format must print for x, from printf alone: the shortest %.*e
 * that reads back (p digits, exponent X), laid out as num.h says: %.*g
 * with p digits where that is fixed (-4 <= X < p) or scientific (X < -4,
 * X >= 17); for p <= X < 17 (fixed there, scientific for %g) printf's
 * digits followed by zeros.  Returns p.
 */
static int
printf_shortest(double x, int guess, char *want, size_t size)
{
	char e[64], *q = e, *o = want;
	int p, xe;

	p = oracle(x, guess, e, sizeof(e));
	xe = atoi(strchr(e, 'e') + 1);
	if (xe < p || xe >= 17) {
		snprintf(want, size, "%.*g", p, x);
		return p;
	}
	for (; *q != 'e'; q++)		/* sign and digits, no point */
		if (*q != '.')
			*o++ = *q;
	for (; xe >= p; xe--)
		*o++ = '0';
	*o = '\0';
	return p;
}

/* a test value of family k (of 8): the hard places of the format */
static double
format_value(struct rng *r, long i)
{
	char s[32];
	uint64_t b = next(r);
	double x;
	int k;

	switch (i % 8) {
	case 0:		/* random bits: every exponent and mantissa */
	case 1:
		x = d_of(b);
		break;
	case 2:		/* each exponent field in turn, random mantissa */
		x = d_of((uint64_t)(i / 8 % 2047) << 52 |
		    (b & ((UINT64_C(1) << 52) - 1)));
		break;
	case 3:		/* subnormals, from the largest to the tiniest */
		x = d_of(b >> (12 + below(r, 52)));
		break;
	case 4:		/* powers of ten and their neighbours */
		k = below(r, 632) - 323;
		snprintf(s, sizeof(s), "1e%d", k);
		x = strtod(s, NULL);
		for (k = below(r, 7) - 3; k > 0; k--)
			x = nextafter(x, INFINITY);
		for (; k < 0; k++)
			x = nextafter(x, 0);
		break;
	case 5:		/* powers of two, where the interval is lopsided */
		x = d_of(b & ~((UINT64_C(1) << 52) - 1));
		break;
	case 6:		/* short decimals, as data are */
		snprintf(s, sizeof(s), "%de%d", below(r, 10000000),
		    below(r, 50) - 25);
		x = strtod(s, NULL);
		break;
	default:
		x = lab_value(r);
		break;
	}
	if (below(r, 2))
		x = -x;
	return x;
}

/*
 * num_format == the shortest %.*g that reads back, in num.h's layout,
 * byte for byte, with printf and strtod as the only oracle.
 */
static void
test_oracle(void)
{
	struct rng r = { 3 };
	char buf[NUM_BUFSZ], want[64], nd[32];
	long i, n = 0, shorter = 0, shorter_off = 0, mismatch = 0;
	int len, nn, p, nx;
	double x;

	for (i = 0; i < NORACLE; i++) {
		x = format_value(&r, i);
		if (isnan(x) || isinf(x) || x == 0)
			continue;
		n++;
		len = num_format(x, buf);
		nn = sci_digits(buf, nd, &nx);
		p = printf_shortest(x, nn, want, sizeof(want));
		if (nn < p) {
			/* legitimate only where the gap below is halved */
			shorter++;
			if ((bits_of(x) & ((UINT64_C(1) << 52) - 1)) != 0 ||
			    !same(strtod(buf, NULL), x)) {
				if (shorter_off++ < MAXSHOW)
					fprintf(stderr, "    shorter off a "
					    "power of 2: %a %s\n", x, buf);
			}
		} else if (strcmp(buf, want) != 0 ||
		    len != (int)strlen(buf)) {
			if (mismatch++ < MAXSHOW)
				fprintf(stderr, "    %a: ours %s, printf %s\n",
				    x, buf, want);
		}
	}
	CHECK_MSG(mismatch == 0, "%ld differ from printf", mismatch);
	CHECK_MSG(shorter_off == 0, "%ld shorter away from powers of 2",
	    shorter_off);
	printf("oracle: %ld compared byte for byte with the shortest %%.*g "
	    "that reads back, %ld shorter (all at powers of 2: %s), %ld "
	    "mismatches\n", n, shorter, shorter_off == 0 ? "yes" : "NO",
	    mismatch);
}

static void
test_prec_cases(void)
{
	static const struct {
		double		 x;
		int		 prec;
		const char	*want;
	} cases[] = {
		{ 0.0, 6, "0" },
		{ -0.0, 3, "-0" },
		{ 1.0, 1, "1" },
		{ 2.5, 1, "2" },		/* exact tie: to even */
		{ 3.5, 1, "4" },
		{ 0.125, 2, "0.12" },
		{ 0.375, 2, "0.38" },
		{ 2.675, 3, "2.67" },	/* 2.67499999... */
		{ 1.005, 3, "1" },		/* 1.00499999... */
		{ 123456.0, 6, "123456" },
		{ 1234567.0, 6, "1.23457e+06" },
		{ 999999.5, 6, "1e+06" },
		{ 0.0001, 3, "0.0001" },
		{ 0.00001234, 3, "1.23e-05" },
		{ 0.1, 17, "0.10000000000000001" },
		{ 0.1, 16, "0.1" },
		{ 1.0 / 3, 5, "0.33333" },
		{ 5e-324, 1, "5e-324" },
		{ 5e-324, 2, "4.9e-324" },
		{ 5e-324, 17, "4.9406564584124654e-324" },
		{ DBL_MAX, 17, "1.7976931348623157e+308" },
		{ DBL_MAX, 3, "1.8e+308" },
		{ 100.0, 2, "1e+02" },
		{ 99.0, 1, "1e+02" },
		{ 9.5, 1, "1e+01" },
		{ 8.5, 1, "8" },
		{ NAN, 6, "nan" },
		{ -NAN, 6, "nan" },
		{ INFINITY, 6, "inf" },
		{ -INFINITY, 6, "-inf" },
	};
	char buf[NUM_BUFSZ];
	size_t i;
	int n;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		n = num_format_prec(cases[i].x, cases[i].prec, buf);
		CHECK_MSG(strcmp(buf, cases[i].want) == 0 &&
		    n == (int)strlen(buf), "%.17g %%.%dg: got %s, want %s",
		    cases[i].x, cases[i].prec, buf, cases[i].want);
	}
	/* out of range precisions are clamped */
	num_format_prec(0.1, 0, buf);
	CHECK(strcmp(buf, "0.1") == 0);
	num_format_prec(0.1, 40, buf);
	CHECK(strcmp(buf, "0.10000000000000001") == 0);
}

/* num_format_prec == snprintf %.*g */
static void
test_prec(void)
{
	struct rng r = { 4 };
	char buf[NUM_BUFSZ], want[64], in[64];
	long i, n = 0, bad = 0;
	int p, p0, p1, len;
	double x;

	for (i = 0; i < NPREC; i++) {
		switch (i % 3) {
		case 0:
			x = d_of(next(&r));
			break;
		case 1:
			x = lab_value(&r);
			break;
		default:	/* short decimals: ties of the shown digits */
			snprintf(in, sizeof(in), "%de%d", below(&r, 100000),
			    below(&r, 30) - 15);
			x = strtod(in, NULL);
			break;
		}
		if (isnan(x) || isinf(x))
			continue;
		if (i % 20 == 0) {
			p0 = 1;
			p1 = 17;
		} else
			p0 = p1 = 1 + below(&r, 17);
		for (p = p0; p <= p1; p++) {
			n++;
			len = num_format_prec(x, p, buf);
			snprintf(want, sizeof(want), "%.*g", p, x);
			if (strcmp(buf, want) != 0 || len != (int)strlen(buf)) {
				if (bad++ < MAXSHOW)
					fprintf(stderr, "    %a %%.%dg: got %s,"
					    " want %s\n", x, p, buf, want);
			}
		}
	}
	CHECK_MSG(bad == 0, "%ld of %ld differ from %%.*g", bad, n);
	printf("prec: %ld conversions compared with %%.*g, %ld bad\n", n, bad);
}

static void
test_parse_cases(void)
{
	static const struct parsecase cases[] = {
		{ "", -1, NUM_EMPTY, 0 },
		{ " 1", -1, NUM_BAD, 0 },
		{ "1 ", -1, NUM_BAD, 0 },
		{ "\t1", -1, NUM_BAD, 0 },
		{ "1\n", -1, NUM_BAD, 0 },
		{ "1,5", -1, NUM_BAD, 0 },
		{ "12abc", -1, NUM_BAD, 0 },
		{ "0x10", -1, NUM_BAD, 0 },
		{ "0X1p3", -1, NUM_BAD, 0 },
		{ "1e", -1, NUM_BAD, 0 },
		{ "1e+", -1, NUM_BAD, 0 },
		{ "1e-", -1, NUM_BAD, 0 },
		{ "1E", -1, NUM_BAD, 0 },
		{ "e5", -1, NUM_BAD, 0 },
		{ ".e5", -1, NUM_BAD, 0 },
		{ ".", -1, NUM_BAD, 0 },
		{ "-", -1, NUM_BAD, 0 },
		{ "+", -1, NUM_BAD, 0 },
		{ "-.", -1, NUM_BAD, 0 },
		{ "+-1", -1, NUM_BAD, 0 },
		{ "--1", -1, NUM_BAD, 0 },
		{ "1.2.3", -1, NUM_BAD, 0 },
		{ "1e5.0", -1, NUM_BAD, 0 },
		{ "1e5e5", -1, NUM_BAD, 0 },
		{ "1d5", -1, NUM_BAD, 0 },
		{ "1_000", -1, NUM_BAD, 0 },
		{ "infinit", -1, NUM_BAD, 0 },
		{ "in", -1, NUM_BAD, 0 },
		{ "infinityy", -1, NUM_BAD, 0 },
		{ "nana", -1, NUM_BAD, 0 },
		{ "nan(1)", -1, NUM_BAD, 0 },
		{ "nan()", -1, NUM_BAD, 0 },
		{ "inf ", -1, NUM_BAD, 0 },
		{ "- inf", -1, NUM_BAD, 0 },
		{ "1\0002", 3, NUM_BAD, 0 },
		{ "\0001", 2, NUM_BAD, 0 },
		{ "1\000", 2, NUM_BAD, 0 },
		{ "\000", 1, NUM_BAD, 0 },
		{ "12", 1, NUM_OK, 1 },	/* only s[0..len) counts */
		{ "0", -1, NUM_OK, 0 },
		{ "-0", -1, NUM_OK, -0.0 },
		{ "+0", -1, NUM_OK, 0 },
		{ "00000", -1, NUM_OK, 0 },
		{ "0.000", -1, NUM_OK, 0 },
		{ "1", -1, NUM_OK, 1 },
		{ "+.5", -1, NUM_OK, 0.5 },
		{ "-.5", -1, NUM_OK, -0.5 },
		{ ".5", -1, NUM_OK, 0.5 },
		{ "5.", -1, NUM_OK, 5 },
		{ "5.e1", -1, NUM_OK, 50 },
		{ ".5e1", -1, NUM_OK, 5 },
		{ "1e+5", -1, NUM_OK, 1e5 },
		{ "1E5", -1, NUM_OK, 1e5 },
		{ "1e-5", -1, NUM_OK, 1e-5 },
		{ "1e005", -1, NUM_OK, 1e5 },
		{ "0.1", -1, NUM_OK, 0.1 },
		{ "123.456", -1, NUM_OK, 123.456 },
		{ "-123.456e-7", -1, NUM_OK, -123.456e-7 },
		{ "007", -1, NUM_OK, 7 },
		{ "nan", -1, NUM_OK, NAN },
		{ "NaN", -1, NUM_OK, NAN },
		{ "NAN", -1, NUM_OK, NAN },
		{ "+nan", -1, NUM_OK, NAN },
		{ "-nan", -1, NUM_OK, NAN },
		{ "inf", -1, NUM_OK, INFINITY },
		{ "-inf", -1, NUM_OK, -INFINITY },
		{ "+INF", -1, NUM_OK, INFINITY },
		{ "Infinity", -1, NUM_OK, INFINITY },
		{ "-iNfInItY", -1, NUM_OK, -INFINITY },
		{ "1e999", -1, NUM_RANGE, INFINITY },
		{ "-1e999", -1, NUM_RANGE, -INFINITY },
		{ "1e-999", -1, NUM_OK, 0 },
		{ "-1e-999", -1, NUM_OK, -0.0 },
		{ "0e999999999999999999999", -1, NUM_OK, 0 },
		{ "1e99999999999999999999999", -1, NUM_RANGE, INFINITY },
		{ "1e-99999999999999999999999", -1, NUM_OK, 0 },
		{ "1.7976931348623157e308", -1, NUM_OK, DBL_MAX },
		{ "1.7976931348623158e308", -1, NUM_OK, DBL_MAX },
		{ "1.7976931348623159e308", -1, NUM_RANGE, INFINITY },
		/* DBL_MAX + 2^970, the midpoint to 2^1024: the tie goes to
		 * the even side, which is overflow; one less is DBL_MAX */
		{ "179769313486231580793728971405303415079934132710037826936"
		  "173778980444968292764750946649017977587207096330286416692"
		  "887910946555547851940402630657488671505820681908902000708"
		  "383676273854845817711531764475730270069855571366959622842"
		  "914819860834936475292719074168444365510704342711559699508"
		  "093042880177904174497792", -1, NUM_RANGE, INFINITY },
		{ "179769313486231580793728971405303415079934132710037826936"
		  "173778980444968292764750946649017977587207096330286416692"
		  "887910946555547851940402630657488671505820681908902000708"
		  "383676273854845817711531764475730270069855571366959622842"
		  "914819860834936475292719074168444365510704342711559699508"
		  "093042880177904174497791", -1, NUM_OK, DBL_MAX },
		{ "2.2250738585072014e-308", -1, NUM_OK, DBL_MIN },
		{ "2.2250738585072011e-308", -1, NUM_OK,	/* largest subnormal */
		  DBL_MIN - 4.9406564584124654e-324 },
		{ "4.9406564584124654e-324", -1, NUM_OK, 5e-324 },
		{ "2.4703282292062328e-324", -1, NUM_OK, 5e-324 },
		{ "2.4703282292062327e-324", -1, NUM_OK, 0 },
		{ "9007199254740993", -1, NUM_OK, 9007199254740992.0 },
		{ "9007199254740995", -1, NUM_OK, 9007199254740996.0 },
		{ "9007199254740993.0000000000000000000001", -1, NUM_OK,
		  9007199254740994.0 },
		{ "9007199254740992.9999999999999999999999", -1, NUM_OK,
		  9007199254740992.0 },
		{ "0.1000000000000000055511151231257827021181583404541015625",
		  -1, NUM_OK, 0.1 },
		{ "12345678901234567890123456789", -1, NUM_OK,
		  12345678901234567890123456789.0 },
	};
	size_t i, len;
	double got, ref;
	int rc, range;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		len = cases[i].len < 0 ? strlen(cases[i].s) :
		    (size_t)cases[i].len;
		got = 12345;
		rc = parse_exact(cases[i].s, len, &got);
		CHECK_MSG(rc == cases[i].status, "\"%s\": status %d, want %d",
		    cases[i].s, rc, cases[i].status);
		if (rc != cases[i].status)
			continue;
		if (rc == NUM_BAD || rc == NUM_EMPTY) {
			CHECK_MSG(got == 12345, "\"%s\": *out written",
			    cases[i].s);
			continue;
		}
		CHECK_MSG(same(got, cases[i].want), "\"%s\": got %a, want %a",
		    cases[i].s, got, cases[i].want);
		if (isnan(got))
			CHECK(!signbit(got) == (cases[i].s[0] != '-'));
		if (len < strlen(cases[i].s))
			continue;	/* strtod would read on */
		ref = strtod_exact(cases[i].s, len, &range);
		CHECK_MSG(same(got, ref), "\"%s\": got %a, strtod %a",
		    cases[i].s, got, ref);
		CHECK_MSG((rc == NUM_RANGE) == (range == 1),
		    "\"%s\": status %d, strtod range %d", cases[i].s, rc,
		    range);
	}	/* plain sanity on top of the bit-exact checks */
	CHECK(num_parse("3.14159", 7, &got) == NUM_OK);
	CHECK_NEAR(got, 3.14159, 1e-15);
	CHECK(num_parse("-2.5e-3", 7, &got) == NUM_OK);
	CHECK_REL(got, -2.5e-3, 1e-15);
}

/* a string of n digits (10 MB here) must work like any other */
static void
test_parse_long(void)
{
	static const struct {
		const char	*head, *tail;
		char		 fill;
		int		 status;
		double		 want;
	} cases[] = {
		{ "1", ".0", '0', NUM_RANGE, INFINITY },
		{ "-1", "", '0', NUM_RANGE, -INFINITY },
		{ "0.", "1", '0', NUM_OK, 0 },
		{ "", "1.5", '0', NUM_OK, 1.5 },
		{ "-", "1.5e-3", '0', NUM_OK, -1.5e-3 },
		{ "1.", "", '0', NUM_OK, 1 },
		{ "1.", "1", '0', NUM_OK, 1 },
		{ "0.", "1e10000000", '0', NUM_OK, 0.1 },
		{ "1", "e-10000000", '0', NUM_OK, 1 },
		{ "9007199254740993.", "", '0', NUM_OK, 9007199254740992.0 },
		{ "9007199254740993.", "1", '0', NUM_OK, 9007199254740994.0 },
		{ "9007199254740992.", "", '9', NUM_OK, 9007199254740992.0 },
		{ "0.", "", '9', NUM_OK, 1 },
		{ "", "e-9999990", '3', NUM_OK, 3333333333.3333333333333 },
	};
	char *s;
	size_t i, len, hl, tl;
	double got, ref;
	int rc, range;

	s = malloc(BIG + 64);
	if (s == NULL) {
		perror("malloc");
		exit(2);
	}
	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		hl = strlen(cases[i].head);
		tl = strlen(cases[i].tail);
		memcpy(s, cases[i].head, hl);
		memset(s + hl, cases[i].fill, BIG);
		memcpy(s + hl + BIG, cases[i].tail, tl);
		len = hl + BIG + tl;
		rc = num_parse(s, len, &got);
		ref = strtod_exact(s, len, &range);
		CHECK_MSG(rc == cases[i].status, "long %s%c...%s: status %d",
		    cases[i].head, cases[i].fill, cases[i].tail, rc);
		CHECK_MSG(same(got, ref), "long %s%c...%s: got %a, strtod %a",
		    cases[i].head, cases[i].fill, cases[i].tail, got, ref);
		CHECK_MSG(same(got, cases[i].want), "long %s%c...%s: "
			    "got %a, want %a", cases[i].head, cases[i].fill,
			    cases[i].tail, got, cases[i].want);
	}
	/* 10 MB of random digits after the point */
	{
		struct rng r = { 5 };
		size_t k;

		memcpy(s, "3.", 2);
		for (k = 2; k < BIG; k++)
			s[k] = (char)('0' + below(&r, 10));
		rc = num_parse(s, BIG, &got);
		ref = strtod_exact(s, BIG, &range);
		CHECK(rc == NUM_OK && same(got, ref));
		s[5] = 'x';
		CHECK(num_parse(s, BIG, &got) == NUM_BAD);
		s[5] = '1';
		s[BIG - 1] = ' ';
		CHECK(num_parse(s, BIG, &got) == NUM_BAD);
	}
	free(s);
}

/* a well-formed decimal of 1..maxd digits, exponent -350..350 */
static void
random_decimal(struct rng *r, char *s, int maxd)
{
	int nd, point, i, k;

	switch (below(r, 4)) {
	case 0:
		*s++ = '-';
		break;
	case 1:
		if (below(r, 4) == 0)
			*s++ = '+';
		break;
	}
	nd = 1 + below(r, maxd);
	point = below(r, 3) == 0 ? -1 : below(r, nd + 1);
	for (i = 0; i < nd; i++) {
		if (i == point)
			*s++ = '.';
		/* leading zeros now and then */
		if (i == 0 && below(r, 8) == 0)
			*s++ = '0';
		else
			*s++ = (char)('0' + below(r, 10));
	}
	if (point == nd)
		*s++ = '.';
	if (below(r, 8) != 0) {
		*s++ = below(r, 2) ? 'e' : 'E';
		k = below(r, 701) - 350;
		if (k < 0)
			*s++ = '-';
		else if (below(r, 3) == 0)
			*s++ = '+';
		s += sprintf(s, below(r, 10) == 0 ? "0%d" : "%d",
		    k < 0 ? -k : k);
	}
	*s = '\0';
}

/*
 * num_parse == strtod on random well-formed strings: 1..25 digits, then
 * 1..60 (runs of eight digits that start anywhere, the point inside or
 * next to them), then data-like ones (%.6g and the like).
 */
static void
test_parse_random(void)
{
	struct rng r = { 6 };
	char s[120];
	long i, n = 0, bad = 0;
	double got, ref;
	int rc, range;
	size_t len;

	for (i = 0; i < NSTRTOD + 400000; i++) {
		if (i < NSTRTOD)
			random_decimal(&r, s, 25);
		else if (i < NSTRTOD + 200000)
			random_decimal(&r, s, 60);
		else
			snprintf(s, sizeof(s), "%.*g", 1 + below(&r, 17),
			    lab_value(&r));
		len = strlen(s);
		n++;
		rc = parse_exact(s, len, &got);
		errno = 0;
		ref = strtod(s, NULL);
		range = errno == ERANGE && isinf(ref);
		if (!same(got, ref) || rc != (range ? NUM_RANGE : NUM_OK)) {
			if (bad++ < MAXSHOW)
				fprintf(stderr, "    \"%s\": got %a (%d), "
				    "strtod %a\n", s, got, rc, ref);
		}
	}
	CHECK_MSG(bad == 0, "%ld of %ld random strings differ from strtod",
	    bad, n);
	printf("parse: %ld random decimal strings vs strtod, %ld bad\n", n,
	    bad);
}

/*
 * Well-formed strings with one or two bytes changed (a digit, a point, a
 * sign, 'e', a letter, a space, a control or high byte): the grammar of
 * num.h, as a POSIX regular expression, says whether each is a number;
 * if so it must be strtod's, else NUM_BAD.
 */
static void
test_parse_mutants(void)
{
	static const char subst[] = "0123456789.+-eEx /:\x01\x7f\x80\xff";
	struct rng r = { 9 };
	regex_t re;
	char s[120];
	long i, n = 0, good = 0, bad = 0;
	double got, ref;
	int rc, range, k, want;
	size_t len;

	if (regcomp(&re, "^[+-]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)"
	    "([eE][+-]?[0-9]+)?$", REG_EXTENDED | REG_NOSUB) != 0) {
		CHECK(!"regcomp");
		return;
	}
	for (i = 0; i < 300000; i++) {
		random_decimal(&r, s, 30);
		len = strlen(s);
		for (k = 1 + below(&r, 2); k > 0; k--)
			s[below(&r, (int)len)] = subst[below(&r,
			    (int)sizeof(subst) - 1)];
		n++;
		rc = parse_exact(s, len, &got);
		if (regexec(&re, s, 0, NULL, 0) == 0) {
			good++;
			errno = 0;
			ref = strtod(s, NULL);
			range = errno == ERANGE && isinf(ref);
			want = range ? NUM_RANGE : NUM_OK;
			rc = rc == want && same(got, ref) ? rc : -1;
		} else
			want = NUM_BAD;
		if (rc != want && bad++ < MAXSHOW)
			fprintf(stderr, "    mutant \"%s\": %d, want %d\n", s,
			    rc, want);
	}
	regfree(&re);
	CHECK_MSG(bad == 0, "%ld of %ld mutated strings misjudged", bad, n);
	printf("parse: %ld mutated strings (%ld still numbers) vs the "
	    "grammar and strtod, %ld bad\n", n, good, bad);
}

/*
 * The hard cases: exact midpoints between neighbouring doubles (printed
 * exactly through long double, up to ~770 significant digits), and the
 * same nudged up or down, or cut to 17..40 digits.
 */
static void
test_parse_midpoints(void)
{
#if LDBL_MANT_DIG >= 64 && LDBL_MAX_EXP > 1024
	struct rng r = { 7 };
	static char s[1300];
	long i, n = 0, bad = 0;
	long double mid;
	double x, y, got, ref;
	int rc, range, variant, cut;
	size_t len;
	char *e;

	for (i = 0; i < 40000; i++) {
		x = i % 2 ? d_of(next(&r) & ~(UINT64_C(1) << 63)) :
		    fabs(lab_value(&r));
		if (isnan(x) || isinf(x) || x == DBL_MAX)
			continue;
		if (i % 16 == 0)	/* subnormals */
			x = d_of(next(&r) >> 12);
		y = nextafter(x, INFINITY);
		mid = ((long double)x + y) / 2;
		variant = below(&r, 4);
		if (variant == 1)
			mid = nextafterl(mid, 0);
		else if (variant == 2)
			mid = nextafterl(mid, INFINITY);
		/* exact: long double has at most ~16500 bits of fraction, but
		 * in the double range 1200 digits are plenty */
		snprintf(s, sizeof(s), "%.1150Le", mid);
		e = strchr(s, 'e');
		if (variant == 3) {
			/* cut the mantissa to 17..40 digits */
			cut = 18 + below(&r, 24);
			memmove(s + cut, e, strlen(e) + 1);
		}
		len = strlen(s);
		n++;
		rc = num_parse(s, len, &got);
		errno = 0;
		ref = strtod(s, NULL);
		range = errno == ERANGE && isinf(ref);
		if (!same(got, ref) || rc != (range ? NUM_RANGE : NUM_OK)) {
			if (bad++ < MAXSHOW)
				fprintf(stderr, "    midpoint %a/%a v%d: got %a,"
				    " strtod %a\n", x, y, variant, got, ref);
		}
	}
	CHECK_MSG(bad == 0, "%ld of %ld near-midpoints differ from strtod",
	    bad, n);
	printf("parse: %ld exact or near midpoints vs strtod, %ld bad\n", n,
	    bad);
#endif
}

int
main(int argc, char *argv[])
{
	(void)argc;
	test_format_cases();
	test_ryu_cases();
	test_roundtrip();
	test_short_decimals();
	test_integers();
	test_oracle();
	test_prec_cases();
	test_prec();
	test_parse_cases();
	test_parse_long();
	test_parse_random();
	test_parse_mutants();
	test_parse_midpoints();
	return check_report(argv[0]);
}
