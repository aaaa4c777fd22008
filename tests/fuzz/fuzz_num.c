/*
 * libFuzzer harness for the number parser and printers (lib/num.c).
 * num_parse must accept exactly the grammar of num.h, agree bit for bit
 * with strtod on what it accepts, and say NUM_RANGE exactly when a finite
 * literal overflows; num_format must read back to the same double, and
 * num_format_prec must be printf's %.*g.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

static int	grammar(const char *, size_t);
static int	word(const char *, size_t, const char *);
static int	same(double, double);

/* the case-insensitive word w, exactly */
static int
word(const char *s, size_t n, const char *w)
{
	size_t i;

	if (n != strlen(w))
		return 0;
	for (i = 0; i < n; i++)
		if ((s[i] | 0x20) != w[i])
			return 0;
	return 1;
}

/* 1: a decimal literal, 2: inf, infinity or nan, 0: not a number */
static int
grammar(const char *s, size_t n)
{
	size_t i = 0, d = 0;

	if (i < n && (s[i] == '+' || s[i] == '-'))
		i++;
	if (word(s + i, n - i, "inf") || word(s + i, n - i, "infinity") ||
	    word(s + i, n - i, "nan"))
		return 2;
	while (i < n && s[i] >= '0' && s[i] <= '9')
		i++, d++;
	if (i < n && s[i] == '.') {
		i++;
		while (i < n && s[i] >= '0' && s[i] <= '9')
			i++, d++;
	}
	if (d == 0)
		return 0;
	if (i < n && (s[i] == 'e' || s[i] == 'E')) {
		i++;
		if (i < n && (s[i] == '+' || s[i] == '-'))
			i++;
		d = 0;
		while (i < n && s[i] >= '0' && s[i] <= '9')
			i++, d++;
		if (d == 0)
			return 0;
	}
	return i == n;
}

static int
same(double a, double b)
{
	if (isnan(a) || isnan(b))
		return isnan(a) && isnan(b);
	return memcmp(&a, &b, sizeof(a)) == 0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *s = (const char *)data;
	char *z, buf[NUM_BUFSZ], ref[64];
	double x = 12345, y, r;
	int k, g, p;

	k = num_parse(s, size, &x);
	g = grammar(s, size);
	if (size == 0) {
		if (k != NUM_EMPTY)
			abort();
		return 0;
	}
	if (g == 0) {
		if (k != NUM_BAD || x != 12345)	/* *out untouched */
			abort();
		return 0;
	}
	if (k != NUM_OK && k != NUM_RANGE)
		abort();
	if (g == 1) {
		z = malloc(size + 1);
		if (z == NULL)
			return 0;
		memcpy(z, s, size);
		z[size] = '\0';
		errno = 0;
		r = strtod(z, NULL);
		free(z);
		if (!same(x, r))
			abort();
		if ((k == NUM_RANGE) != (isinf(r) && errno == ERANGE))
			abort();
	} else if (k != NUM_OK || (isnan(x) != (g == 2 && (s[size - 1] |
	    0x20) == 'n')))
		abort();
	/* the shortest form reads back exactly */
	num_format(x, buf);
	if (num_parse(buf, strlen(buf), &y) != NUM_OK || !same(x, y))
		abort();
	if (isnan(x) ? strcmp(buf, "nan") != 0 : strstr(buf, "nan") != NULL)
		abort();
	/* rounded: printf's %.*g, nan and inf as num_format spells them */
	p = 1 + (int)(data[0] % 17);
	num_format_prec(x, p, buf);
	if (isfinite(x)) {
		snprintf(ref, sizeof(ref), "%.*g", p, x);
		if (strcmp(buf, ref) != 0)
			abort();
	} else if (strcmp(buf, isnan(x) ? "nan" : x > 0 ? "inf" : "-inf"))
		abort();
	return 0;
}
