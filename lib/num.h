/*
 * Number parsing and printing for every erkit program: exact (correctly
 * rounded, round-trip safe) and fast.  No locale is consulted.
 */
#ifndef ERKIT_NUM_H
#define ERKIT_NUM_H

#include <stddef.h>

#define NUM_BUFSZ 40		/* enough for any output of num_format*() */

enum num_status { NUM_OK = 0, NUM_EMPTY, NUM_BAD, NUM_RANGE };

/*
 * Parse the whole of s[0..len) as a number, C locale, correctly rounded
 * (same result as glibc strtod).  s need not be NUL-terminated and may
 * contain NUL bytes: s[len] is never read.  Grammar, nothing else accepted:
 *   [+-]? ( digits [. digits?] | . digits ) ( [eE] [+-]? digits )?
 *   [+-]? ( inf | infinity | nan )      (case-insensitive)
 * No whitespace, no hex, no "nan(...)", no decimal comma.
 * Returns NUM_OK; NUM_EMPTY when len == 0; NUM_BAD when the grammar does
 * not match (*out untouched); NUM_RANGE when a finite literal overflows
 * (*out = +-inf).  Underflow to a subnormal or zero is NUM_OK.  "-nan"
 * gives a NaN with the sign bit set, as strtod does.
 */
int	num_parse(const char *s, size_t len, double *out);

/*
 * Shortest decimal that reads back to exactly x (Schubfach; among the
 * shortest, the nearest), written with a NUL into buf (>= NUM_BUFSZ
 * bytes); returns the length.  With d1.d2...dn x
 * 10^X the shortest digits, fixed notation when -4 <= X < 17 ("0.001",
 * "123.456", "10000000000000000"), otherwise scientific like %g ("1e-05",
 * "1.2345678901234568e+17").  NaN -> "nan", "inf", "-inf", "0", "-0".
 * Bytes of buf after the NUL (within NUM_BUFSZ) may be written over.
 */
int	num_format(double x, char *buf);
/* num_format into buf, returning buf: for messages, "%s" of num_str */
const char *num_str(double x, char *buf);

/*
 * x rounded to prec significant digits (clamped to 1..17): exactly
 * printf("%.*g", prec, x), except nan/inf spelled as num_format does.
 * Derived from the shortest digits when that is provably the same; prec
 * 16 and 17, subnormals and exact ties of the shortest digits take the
 * (slower, exact) snprintf route.
 */
int	num_format_prec(double x, int prec, char *buf);

/*
 * x, except +0 for -0 (x + 0.0): for a quantity printed that is 0 at
 * rest and would otherwise print "-0" there (a flow or force of a
 * negative velocity that vanishes).
 */
double	num_no_minus0(double x);

#endif
