/*
 * Minimal unit-test helpers: each test program includes this file, calls
 * CHECK/CHECK_NEAR as often as it likes and ends main with
 * "return check_report(argv[0]);", which prints "N passed, M failed" and
 * returns non-zero when anything failed.
 */
#ifndef ERKIT_CHECK_H
#define ERKIT_CHECK_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

static long check_npass, check_nfail;

#define CHECK(cond) check_true((cond) != 0, #cond, __FILE__, __LINE__)
/* CHECK with a printf-style explanation on failure; an expression */
#define CHECK_MSG(cond, ...) \
	check_msg((cond) != 0, #cond, __FILE__, __LINE__, __VA_ARGS__)
/* |got - want| <= tol * max(1, |want|): relative for big, absolute for small */
#define CHECK_NEAR(got, want, tol) \
	check_near((got), (want), (tol), #got, __FILE__, __LINE__)
/* |got - want| <= tol * |want|, strictly relative */
#define CHECK_REL(got, want, tol) \
	check_rel((got), (want), (tol), #got, __FILE__, __LINE__)

static inline int
check_true(int ok, const char *what, const char *file, int line)
{
	if (ok) {
		check_npass++;
		return 1;
	}
	check_nfail++;
	fprintf(stderr, "%s:%d: FAIL: %s\n", file, line, what);
	return 0;
}

static inline int
check_msg(int ok, const char *what, const char *file, int line,
    const char *fmt, ...)
{
	va_list ap;

	if (check_true(ok, what, file, line))
		return 1;
	fprintf(stderr, "    ");
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	return 0;
}

static inline int
check_near(double got, double want, double tol, const char *what,
    const char *file, int line)
{
	double scale = fabs(want) > 1 ? fabs(want) : 1;

	if (fabs(got - want) <= tol * scale)
		return check_true(1, what, file, line);
	check_true(0, what, file, line);
	fprintf(stderr, "    got %.17g, want %.17g (tol %g)\n", got, want, tol);
	return 0;
}

static inline int
check_rel(double got, double want, double tol, const char *what,
    const char *file, int line)
{
	if (fabs(got - want) <= tol * fabs(want))
		return check_true(1, what, file, line);
	check_true(0, what, file, line);
	fprintf(stderr, "    got %.17g, want %.17g (rel tol %g)\n", got, want,
	    tol);
	return 0;
}

/*
 * check_urand: uniform on [0, 1), xorshift64, so the same numbers on
 * every machine; a program that uses it calls check_seed(S) (S not 0)
 * before each test that draws, each test its own S, so that no test's
 * cases depend on which tests ran before it.  CHECK_SEED=X in the
 * environment (a number, strtoull's base 0) XORs X into every S: other
 * random cases, to see which checks hold only for the usual ones (make
 * check never sets it).
 */
static unsigned long long check_rng = 0x9e3779b97f4a7c15ULL;

static inline void
check_seed(unsigned long long s)
{
	const char *x = getenv("CHECK_SEED");

	if (x != NULL)
		s ^= strtoull(x, NULL, 0);
	check_rng = s != 0 ? s : 0x9e3779b97f4a7c15ULL;
}

static inline double
check_urand(void)
{
	check_rng ^= check_rng << 13;
	check_rng ^= check_rng >> 7;
	check_rng ^= check_rng << 17;
	return (double)(check_rng >> 11) / 9007199254740992.0;
}

static inline int
check_report(const char *prog)
{
	printf("%s: %ld passed, %ld failed\n", prog, check_npass, check_nfail);
	return check_nfail != 0;
}

#endif
