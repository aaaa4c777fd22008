/*
 * A test filter for the shared record layer: quantities a (length,
 * required), b (force, >= 0, default 0) and c (> 0, default 1); results
 * sum = a + b and ratio = a / c, and a failure when a exceeds --limit.
 * It exercises everything a real program does, without any physics.
 */
#include <stdlib.h>

#include "erk.h"

enum { P_A, P_B, P_C, NPAR };
enum { O_SUM, O_RATIO, NOUT };

static struct erk_param par[NPAR] = {
	PARAM("a", DIM_LENGTH, PAR_USED | PAR_REQUIRED, 0, "a length"),
	PARAM("b", DIM_FORCE, PAR_USED | PAR_NONNEG, 0, "a force"),
	PARAM("c", DIM_ONE, PAR_USED | PAR_POSITIVE, 1, "a divisor"),
};
static const char *const outnames[NOUT] = { "sum", "ratio" };
static double limit = 1e300;

static const struct option longopts[] = {
	{ "limit", required_argument, NULL, 'L' },
	{ NULL, 0, NULL, 0 }
};

static int
opt(int c, const char *arg)
{
	if (c != 'L')
		return -1;
	limit = erk_parse_option_number("--limit", arg);
	return 0;
}

static const struct erk_spec spec = {
	"passthru", "usage: passthru [options] < records",
	"Test filter: sum = a + b, ratio = a / c.",
	"  --limit X             fail records with a > X\n",
	par, NPAR, longopts, NULL, opt
};

int
main(int argc, char **argv)
{
	struct erk e;
	double a, b, c;

	erk_init(&e, &spec, argc, argv);
	if (erk_open(&e))
		erk_columns(&e, outnames, NOUT);
	while (erk_next(&e)) {
		a = erk_get(&e, &par[P_A]);
		b = erk_get(&e, &par[P_B]);
		c = erk_get(&e, &par[P_C]);
		if (!erk_failed(&e) && a > limit)
			erk_fail(&e, &par[P_A], "above the limit");
		if (!erk_failed(&e)) {
			erk_num(&e, O_SUM, a + b);
			erk_num(&e, O_RATIO, a / c);
		}
		erk_emit(&e);
	}
	return erk_close(&e);
}
