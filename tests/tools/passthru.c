/*
 * A test filter for the shared record layer: quantities a (length,
 * required), b (force, >= 0, default 0) and c (> 0, default 1); results
 * sum = a + b and ratio = a / c, and a failure when a exceeds --limit.
 * --velocity W adds v = dx/dt from columns t and x over a window of W
 * records each side; --count reads only and prints a count at the end.
 * It exercises everything a real program does, without any physics.
 */
#include <stdio.h>
#include <stdlib.h>

#include "erk.h"

enum { P_A, P_B, P_C, P_T, P_X, NPAR };
enum { O_SUM, O_RATIO, O_V, NOUT };

static struct erk_param par[NPAR] = {
	PARAM("a", DIM_LENGTH, PAR_USED | PAR_REQUIRED, 0, "a length"),
	PARAM("b", DIM_FORCE, PAR_USED | PAR_NONNEG, 0, "a force"),
	PARAM("c", DIM_ONE, PAR_USED | PAR_POSITIVE, 1, "a divisor"),
	PARAM("t", DIM_TIME, PAR_NOOPTION, 0, "time (--velocity)"),
	PARAM("x", DIM_LENGTH, PAR_NOOPTION, 0, "displacement (--velocity)"),
};
static const char *outnames[NOUT] = { "sum", "ratio", "v" };
static double limit = 1e300;
static int window, count;

static const struct option longopts[] = {
	{ "limit", required_argument, NULL, 'L' },
	{ "velocity", required_argument, NULL, 'V' },
	{ "count", no_argument, NULL, 'C' },
	{ NULL, 0, NULL, 0 }
};

static int
opt(int c, const char *arg)
{
	switch (c) {
	case 'L':
		limit = erk_parse_option_number("--limit", arg);
		return 0;
	case 'V':
		window = atoi(arg);
		return 0;
	case 'C':
		count = 1;
		return 0;
	}
	return -1;
}

static const struct erk_spec spec = {
	"passthru", "usage: passthru [options] < records",
	"Test filter: sum = a + b, ratio = a / c.",
	"  --limit X             fail records with a > X\n"
	"  --velocity W          v from t and x, W records each side\n"
	"  --count               read only; print the count of good records\n",
	par, NPAR, longopts, NULL, opt
};

int
main(int argc, char **argv)
{
	struct erk e;
	double a, b, c, v = 0, suma = 0;
	long n = 0;

	erk_init(&e, &spec, argc, argv);
	if (window > 0) {
		par[P_T].flags |= PAR_USED | PAR_REQUIRED;
		par[P_X].flags |= PAR_USED | PAR_REQUIRED;
		erk_window(&e, window);
	} else
		outnames[O_V] = NULL;
	e.readonly = count;
	if (erk_open(&e) && !count)
		erk_columns(&e, outnames, NOUT);
	while (erk_next(&e)) {
		a = erk_get(&e, &par[P_A]);
		b = erk_get(&e, &par[P_B]);
		c = erk_get(&e, &par[P_C]);
		if (window > 0)
			v = erk_velocity(&e, &par[P_T], &par[P_X], window);
		if (!erk_failed(&e) && a > limit)
			erk_fail(&e, &par[P_A], "above the limit");
		if (!erk_failed(&e) && !count) {
			erk_num(&e, O_SUM, a + b);
			erk_num(&e, O_RATIO, a / c);
			erk_num(&e, O_V, v);
		}
		if (!erk_failed(&e)) {
			n++;
			suma += a;
		}
		erk_emit(&e);
	}
	if (count)
		printf("%ld records, sum of a %g\n", n, suma);
	return erk_close(&e);
}
