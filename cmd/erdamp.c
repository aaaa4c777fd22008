/*
 * erdamp: the mixed-mode parallel-plate ER damper (Gavin 1994, section
 * 6.1 and appendix B.2; PHYSICS.md section 3).  Per record: the exact
 * split of the flow between the inner and outer gaps, the pressure
 * gradient, the force (6.8) beside the equal-flow force (6.2) and the
 * field-off force, and the dynamic range.  --loops: energy per cycle and
 * equivalent damping (6.11) of a force-displacement record.  --generate:
 * the dissertation's test motions.  Frames and signs: lib/damper.h.
 */
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "damper.h"
#include "erk.h"
#include "num.h"
#include "opt.h"
#include "util.h"

enum {
	P_PLATES, P_THICK, P_L, P_B, P_HI, P_HO, P_ETA, P_TAU_Y, P_ALPHA,
	P_BETA, P_E, P_V, P_T, P_X, P_F, P_BY, NPAR
};

static struct erk_param par[NPAR] = {
	PARAM("plates", DIM_ONE, PAR_POSITIVE, 0,
	    "number of plates N (odd)"),
	PARAM("thick", DIM_LENGTH, PAR_POSITIVE, 0, "plate thickness"),
	PARAM("l", DIM_LENGTH, PAR_POSITIVE, 0, "plate length along the "
	    "motion"),
	PARAM("b", DIM_LENGTH, PAR_POSITIVE, 0, "plate width"),
	PARAM("hi", DIM_LENGTH, PAR_POSITIVE, 0, "inner gap, between plates "
	    "(default ho)"),
	PARAM("ho", DIM_LENGTH, PAR_POSITIVE, 0, "outer gap, plate to case "
	    "(default hi)"),
	PARAM("eta", DIM_VISCOSITY, PAR_POSITIVE, 0, "plastic viscosity"),
	PARAM("tau_y", DIM_PRESSURE, PAR_NONNEG, 0, "yield stress (or alpha, "
	    "beta and E)"),
	PARAM("alpha", DIM_PRESSURE, PAR_NONNEG, 0, "tau_y = alpha |E|^beta"),
	PARAM("beta", DIM_ONE, PAR_POSITIVE, 0, "exponent of the power law"),
	PARAM("E", DIM_FIELD, 0, 0, "field (--map E=I for a current)"),
	PARAM("v", DIM_VELOCITY, 0, 0, "plate velocity (or columns t and x)"),
	PARAM("t", DIM_TIME, PAR_NOOPTION, 0, "time"),
	PARAM("x", DIM_LENGTH, PAR_NOOPTION, 0, "displacement"),
	PARAM("f", DIM_FORCE, PAR_NOOPTION, 0, "force (--loops; see --force)"),
	PARAM("by", DIM_ONE, PAR_NOOPTION | PAR_NONFINITE, 0,
	    "--loops: the column named by --by (text)"),
};

enum {
	O_VEL, O_V, O_QI, O_QO, O_DPDX, O_DP, O_FMODEL, O_FEQUAL, O_F0,
	O_RANGE, NOUT
};
static const char *outnames[NOUT] = {
	"v", "V", "Qi", "Qo", "dpdx", "dp", "f_model", "f_equal", "f0", "range"
};

enum { L_BY, L_CYCLE, L_TSTART, L_PERIOD, L_AMP, L_WD, L_CEQ, L_FMAX, L_FMIN,
	NL };
static const char *loopnames[NL] = {
	NULL, "cycle", "t_start", "period", "amp", "wd", "c_eq", "f_max",
	"f_min"
};

/* --loops: a test, the records between restarts of time (or changes of
   the --by label) */
struct test {
	size_t first, n;	/* its samples */
	long line;		/* of its first record */
	char *label;		/* --by, or NULL */
};

enum { G_T, G_X, G_V, G_E, NG };
static const char *gennames[NG] = { "t", "x", "v", "E" };

static const char *const kinds[] = { "sine", "triangle", "random" };

enum { MODE_FORCE, MODE_LOOPS, MODE_GENERATE };
static int mode = MODE_FORCE;
static int window;		/* --window, 0: not given */
static int derive;		/* velocity from t and x */
static int power_law;		/* tau_y from alpha, beta and E */
static double hyst;		/* --hysteresis, m */
static struct damper_motion motion = {
	MOTION_SINE, 200, 2, 0.05, 10, 2, 0, 1
};
static int field_set;
static const char *gen_opt;	/* a --generate option given, for messages */
static const char *bycol;	/* --by */

enum {
	OPT_LOOPS = 512, OPT_FORCE, OPT_HYST, OPT_WINDOW, OPT_GENERATE,
	OPT_RATE, OPT_DURATION, OPT_PERIOD, OPT_AMP, OPT_FMAX, OPT_FIELD,
	OPT_SEED, OPT_BY
};
static const struct option longopts[] = {
	{ "loops", no_argument, NULL, OPT_LOOPS },
	{ "force", required_argument, NULL, OPT_FORCE },
	{ "hysteresis", required_argument, NULL, OPT_HYST },
	{ "window", required_argument, NULL, OPT_WINDOW },
	{ "generate", required_argument, NULL, OPT_GENERATE },
	{ "rate", required_argument, NULL, OPT_RATE },
	{ "duration", required_argument, NULL, OPT_DURATION },
	{ "period", required_argument, NULL, OPT_PERIOD },
	{ "amp", required_argument, NULL, OPT_AMP },
	{ "fmax", required_argument, NULL, OPT_FMAX },
	{ "field", required_argument, NULL, OPT_FIELD },
	{ "seed", required_argument, NULL, OPT_SEED },
	{ "by", required_argument, NULL, OPT_BY },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  --window W            derive v from t and x over W records each side\n"
"                        (default: the v column, else W = 1, central\n"
"                        differences)\n"
"  --loops               one row per complete cycle of t, x and a force:\n"
"                        cycle, t_start, period, amp, wd, c_eq, f_max, f_min\n"
"  --force NAME          the force column for --loops (default f)\n"
"  --by COL              --loops: a new test where the text of column COL\n"
"                        changes (as where time restarts), COL first in\n"
"                        each cycle's row\n"
"  --hysteresis H        --loops: x must fall H (m) below its mean before\n"
"                        the next upward crossing counts (default 0)\n"
"  --generate KIND       write a test motion t, x, v (and E): sine (period\n"
"                        fixed, amplitude growing linearly), triangle\n"
"                        (constant speed, field on while x > 0), random\n"
"                        (smooth, seeded)\n"
"  --rate HZ             samples per second (default 200)\n"
"  --duration S          seconds (default 10)\n"
"  --period S            sine and triangle period (default 2)\n"
"  --amp M               amplitude, m (default 0.05)\n"
"  --fmax HZ             random: highest frequency (default 2)\n"
"  --field E             the field while on, kV/mm: adds column E\n"
"  --seed N              random: the seed (default 1)\n";

static int	opt(int, const char *);
static void	use_params(void);
static void	check_params(struct erk *);
static int	odd_count(double);
static double	option_positive(const char *, const char *);
static void	force_record(struct erk *);
static int	get_damper(struct erk *, struct damper *);
static int	run_loops(struct erk *);
static int	run_generate(struct erk *);

static const struct erk_spec spec = {
	"erdamp",
	"usage: erdamp --plates N --thick T --l L --b B --hi H [--ho H]\n"
	"              --eta ETA (--tau_y TY | --alpha A --beta B) [options]"
	" < records\n"
	"       erdamp --loops [--force NAME] [--by COL] [options] < records\n"
	"       erdamp --generate sine|triangle|random [options]",
	"The mixed-mode parallel-plate ER damper: N plates moving at v inside "
	"a\ncase, N - 1 inner gaps hi and 2 outer gaps ho.  Per record: the "
	"exact\nsplit of the flow between the gaps (same p' in every gap, "
	"continuity\n(6.3), the exact Bingham slit solution), the force (6.8) "
	"beside the\nequal-flow force (6.2) and the field-off force, and the "
	"dynamic range.\nResults are appended to each record; signed results "
	"have the sign of v.",
	options_help, par, NPAR, longopts, NULL, opt
};

static double
option_positive(const char *name, const char *arg)
{
	double x = erk_parse_option_number(name, arg);

	if (!(x > 0 && isfinite(x)))
		erk_usage("%s: must be a finite number > 0: '%s'", name, arg);
	return x;
}

static int
opt(int c, const char *arg)
{
	/* the motion's numbers > 0, OPT_RATE to OPT_FMAX */
	static const char *const gen_names[] = { "--rate", "--duration",
	    "--period", "--amp", "--fmax" };
	static double *const gen_to[] = { &motion.rate, &motion.duration,
	    &motion.period, &motion.amp, &motion.fmax };

	switch (c) {
	case OPT_LOOPS:
		if (mode == MODE_GENERATE)
			erk_usage("--loops and --generate exclude each other");
		mode = MODE_LOOPS;
		return 0;
	case OPT_FORCE:
		par[P_F].colname = arg;
		return 0;
	case OPT_BY:
		bycol = erk_option_column("--by", arg);
		return 0;
	case OPT_HYST:
		hyst = erk_parse_option_number("--hysteresis", arg);
		if (!(hyst >= 0 && isfinite(hyst)))
			erk_usage("--hysteresis: must be >= 0: '%s'", arg);
		return 0;
	case OPT_WINDOW:
		window = (int)erk_option_whole("--window", arg, 1, 64,
		    "a number of records from 1 to 64");
		return 0;
	case OPT_GENERATE:
		motion.kind = (enum damper_motion_kind)erk_keyword("--generate",
		    arg, kinds, LEN(kinds), "one of sine, triangle, random");
		if (mode == MODE_LOOPS)
			erk_usage("--loops and --generate exclude each other");
		mode = MODE_GENERATE;
		return 0;
	case OPT_RATE:
	case OPT_DURATION:
	case OPT_PERIOD:
	case OPT_AMP:
	case OPT_FMAX:
		gen_opt = gen_names[c - OPT_RATE];
		*gen_to[c - OPT_RATE] = option_positive(gen_opt, arg);
		return 0;
	case OPT_FIELD:
		gen_opt = "--field";
		motion.field = erk_parse_option_number("--field", arg);
		if (!isfinite(motion.field))
			erk_usage("--field: not a finite number: '%s'", arg);
		field_set = 1;
		return 0;
	case OPT_SEED:
		gen_opt = "--seed";
		motion.seed = (uint64_t)erk_parse_option_count("--seed", arg, 0,
		    LONG_MAX);
		return 0;
	}
	return -1;
}

/* Which quantities this mode reads. */
static void
use_params(void)
{
	size_t i;

	if (mode == MODE_LOOPS) {
		par[P_T].flags |= PAR_USED | PAR_REQUIRED;
		par[P_X].flags |= PAR_USED | PAR_REQUIRED;
		par[P_F].flags |= PAR_USED | PAR_REQUIRED;
		if (bycol) {
			par[P_BY].colname = bycol;
			par[P_BY].flags |= PAR_USED | PAR_REQUIRED;
			loopnames[L_BY] = bycol;
		}
		return;
	}
	if (mode == MODE_GENERATE)
		return;
	for (i = P_PLATES; i <= P_V; i++)
		par[i].flags |= PAR_USED;
	par[P_PLATES].flags |= PAR_REQUIRED;
	par[P_THICK].flags |= PAR_REQUIRED;
	par[P_L].flags |= PAR_REQUIRED;
	par[P_B].flags |= PAR_REQUIRED;
	par[P_ETA].flags |= PAR_REQUIRED;
	/* t and x only when v is not a column; known after erk_open */
	par[P_T].flags |= PAR_USED;
	par[P_X].flags |= PAR_USED;
}

/* a plate count: odd, whole, and small enough for an int */
static int
odd_count(double n)
{
	return n >= 1 && n <= 1e6 && n == floor(n) && fmod(n, 2) == 1;
}

/* The combinations a column list can only be checked against. */
static void
check_params(struct erk *e)
{
	if (!erk_have(&par[P_HI]) && !erk_have(&par[P_HO]))
		erk_missing(e, "hi,ho", "missing column hi or ho (or option "
		    "--hi or --ho)");
	if (erk_have(&par[P_TAU_Y])) {
		if (erk_have(&par[P_ALPHA]) || erk_have(&par[P_BETA]))
			erk_usage("tau_y and the power law (alpha, beta) "
			    "exclude each other");
	} else {
		if (!erk_have(&par[P_ALPHA]) || !erk_have(&par[P_BETA]) ||
		    !erk_have(&par[P_E]))
			erk_missing(e, "tau_y,alpha,beta,E", "missing column "
			    "tau_y (or option --tau_y), or alpha, beta and E "
			    "for tau_y = alpha |E|^beta");
		power_law = 1;
	}
	derive = window > 0 || !erk_have(&par[P_V]);
	if (derive && (!erk_have(&par[P_T]) || !erk_have(&par[P_X])))
		erk_missing(e, "v,t,x", "missing column v (or option --v), or "
		    "columns t and x to derive it from");
	if (window > 0 && par[P_V].optset)
		erk_usage("--window derives v from t and x: not with --v");
}

int
main(int argc, char **argv)
{
	struct erk e;

	erk_init(&e, &spec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	use_params();
	if (mode != MODE_LOOPS && (hyst > 0 || bycol ||
	    strcmp(par[P_F].colname, "f") != 0))
		erk_usage("--force, --hysteresis and --by go with --loops");
	if (mode != MODE_GENERATE && gen_opt)
		erk_usage("%s goes with --generate", gen_opt);
	if (mode == MODE_GENERATE)
		return run_generate(&e);
	if (mode == MODE_LOOPS)
		return run_loops(&e);
	if (par[P_PLATES].optset && !odd_count(par[P_PLATES].value))
		erk_usage("--plates: an odd whole number >= 1, not '%s'",
		    par[P_PLATES].arg);
	/* what the options alone contradict, even with no input */
	if (par[P_TAU_Y].optset && (par[P_ALPHA].optset ||
	    par[P_BETA].optset))
		erk_usage("tau_y and the power law (alpha, beta) exclude each "
		    "other");
	if (window > 0 && par[P_V].optset)
		erk_usage("--window derives v from t and x: not with --v");
	if (window > 0 || !par[P_V].optset)
		erk_window(&e, window > 0 ? window : 1);
	if (!erk_open(&e))
		return erk_close(&e);
	check_params(&e);
	if (!derive)
		outnames[O_VEL] = NULL;
	erk_columns(&e, outnames, NOUT);
	while (erk_next(&e)) {
		force_record(&e);
		erk_emit(&e);
	}
	return erk_close(&e);
}

/* The damper of this record; 0, or -1 with the record marked bad. */
static int
get_damper(struct erk *e, struct damper *d)
{
	double n, E;

	n = erk_get(e, &par[P_PLATES]);
	d->thick = erk_get(e, &par[P_THICK]);
	d->l = erk_get(e, &par[P_L]);
	d->b = erk_get(e, &par[P_B]);
	d->hi = erk_get(e, &par[erk_have(&par[P_HI]) ? P_HI : P_HO]);
	d->ho = erk_get(e, &par[erk_have(&par[P_HO]) ? P_HO : P_HI]);
	d->eta = erk_get(e, &par[P_ETA]);
	if (power_law) {
		E = erk_get(e, &par[P_E]);
		d->tau_y = damper_tau_y_power(erk_get(e, &par[P_ALPHA]),
		    erk_get(e, &par[P_BETA]), E);
	} else
		d->tau_y = erk_get(e, &par[P_TAU_Y]);
	if (erk_failed(e))
		return -1;
	if (!odd_count(n)) {
		char b[NUM_BUFSZ];

		erk_fail(e, &par[P_PLATES], "must be an odd whole number: %s",
		    num_str(n, b));
		return -1;
	}
	d->plates = (int)n;
	if (!isfinite(d->tau_y)) {
		erk_fail(e, &par[P_E], "alpha |E|^beta is not finite");
		return -1;
	}
	return 0;
}

static void
force_record(struct erk *e)
{
	struct damper d;
	struct damper_state s, s0;
	double v, fe;
	int r;

	if (get_damper(e, &d) != 0)
		return;
	v = derive ? erk_velocity(e, &par[P_T], &par[P_X],
	    window > 0 ? window : 1) : erk_get(e, &par[P_V]);
	if (erk_failed(e))
		return;
	r = damper_split(&d, v, &s);
	if (r == DAMPER_OK || r == DAMPER_STATIC)
		r = damper_force_equal(&d, v, &fe, NULL);
	if (r == DAMPER_OK || r == DAMPER_STATIC)
		r = damper_newtonian(&d, v, &s0);
	if (r != DAMPER_OK && r != DAMPER_STATIC) {
		erk_fail(e, NULL, "%s", damper_strerror(r));
		return;
	}
	if (derive)
		erk_num(e, O_VEL, v);
	erk_num(e, O_V, damper_V(&d));
	erk_num_or_empty(e, O_QI, num_no_minus0(s.Qi));
	erk_num(e, O_QO, num_no_minus0(s.Qo));	/* no "-0" at rest */
	erk_num_or_empty(e, O_DPDX, num_no_minus0(s.dpdx));
	erk_num_or_empty(e, O_DP, num_no_minus0(s.dpdx * d.l));
	erk_num(e, O_FMODEL, num_no_minus0(s.f));
	erk_num(e, O_FEQUAL, num_no_minus0(fe));
	erk_num(e, O_F0, num_no_minus0(s0.f));
	if (r == DAMPER_STATIC) {
		/* 0/0: with a yield stress the plug holds the plates */
		if (d.tau_y > 0)
			erk_str(e, O_RANGE, "static");
	} else if (s0.f != 0)	/* 0 when v underflows it: undefined */
		erk_num(e, O_RANGE, s.f / s0.f);
}

/*
 * --loops: read t, x, f whole, split into tests where time goes back (the
 * records of several tests joined end to end, as erfit's velocity windows
 * split them) or the --by label changes, then one row per complete cycle
 * of each test.
 */
static int
run_loops(struct erk *e)
{
	struct damper_cycle *cyc;
	struct damper_cycles_info info;
	struct test *tests = NULL;
	double *t = NULL, *x = NULL, *f = NULL, tt, xx, ff;
	size_t n = 0, cap = 0, ntest = 0, tcap = 0, nc, i, k, ncyc = 0, nnone;
	const char *lab;
	char where[256], b1[NUM_BUFSZ], b2[NUM_BUFSZ];
	size_t len;
	int newtest;

	e->readonly = 1;
	if (!erk_open(e))
		return erk_close(e);
	while (erk_next(e)) {
		tt = erk_get(e, &par[P_T]);
		xx = erk_get(e, &par[P_X]);
		ff = erk_get(e, &par[P_F]);
		lab = erk_text(e, &par[P_BY], &len);
		newtest = ntest == 0 || tt < t[n - 1] || (bycol &&
		    (strlen(tests[ntest - 1].label) != len ||
		    memcmp(tests[ntest - 1].label, lab, len) != 0));
		if (!erk_failed(e) && !newtest && !(tt > t[n - 1]))
			erk_fail(e, &par[P_T], "time does not increase: %s "
			    "after %s", num_str(tt, b1), num_str(t[n - 1], b2));
		if (!erk_failed(e)) {
			if (n == cap) {
				cap = grow(cap, n + 1, 4096);
				t = xrealloc(t, cap * sizeof(*t));
				x = xrealloc(x, cap * sizeof(*x));
				f = xrealloc(f, cap * sizeof(*f));
			}
			if (newtest) {
				if (ntest == tcap) {
					tcap = grow(tcap, ntest + 1, 16);
					tests = xrealloc(tests, tcap *
					    sizeof(*tests));
				}
				tests[ntest].first = n;
				tests[ntest].n = 0;
				tests[ntest].line = erk_line(e);
				tests[ntest].label = NULL;
				if (bycol) {
					tests[ntest].label = xmalloc(len + 1);
					memcpy(tests[ntest].label, lab, len);
					tests[ntest].label[len] = '\0';
				}
				ntest++;
			}
			t[n] = tt;
			x[n] = xx;
			f[n] = ff;
			n++;
			tests[ntest - 1].n++;
		}
		erk_emit(e);
	}
	cyc = xmalloc((n / 2 + 1) * sizeof(*cyc));
	if (!bycol)
		loopnames[L_BY] = NULL;
	erk_columns(e, loopnames, NL);
	memset(&info, 0, sizeof(info));
	for (k = 0, nnone = 0; k < ntest; k++) {
		i = tests[k].first;
		nc = damper_cycles(t + i, x + i, f + i, tests[k].n, hyst, cyc,
		    n / 2 + 1, &info);
		for (i = 0; i < nc; i++) {
			if (bycol)
				erk_str(e, L_BY, tests[k].label);
			erk_num(e, L_CYCLE, (double)(++ncyc));
			erk_num(e, L_TSTART, cyc[i].t_start);
			erk_num(e, L_PERIOD, cyc[i].period);
			erk_num(e, L_AMP, cyc[i].amp);
			erk_num(e, L_WD, cyc[i].wd);
			erk_num(e, L_CEQ, cyc[i].c_eq);
			erk_num(e, L_FMAX, cyc[i].f_max);
			erk_num(e, L_FMIN, cyc[i].f_min);
			erk_row(e);
		}
		if (ntest == 1) {
			if (nc == 0)
				warnx("no complete cycle: %zu upward crossing%s "
				    "of the mean of x in %zu samples",
				    info.ncross, info.ncross == 1 ? "" : "s", n);
			else if (info.head || info.tail)
				warnx("%zu complete cycle%s; left out the "
				    "partial cycles before t = %s and after t "
				    "= %s", nc, nc == 1 ? "" : "s",
				    num_str(info.t_first, b1),
				    num_str(info.t_last, b2));
		} else if (nc == 0) {
			nnone++;
			where[0] = '\0';
			if (bycol)
				snprintf(where, sizeof(where), " (%s = %s)",
				    bycol, tests[k].label);
			warnx("no complete cycle in the test from line %ld%s: "
			    "%zu upward crossing%s of the mean of x in %zu "
			    "samples", tests[k].line, where, info.ncross,
			    info.ncross == 1 ? "" : "s", tests[k].n);
		}
	}
	if (ntest > 1)
		warnx("%zu tests (where time goes back%s): %zu complete cycles, "
		    "the partial cycles at the ends of each left out", ntest,
		    bycol ? " or the --by label changes" : "", ncyc);
	for (k = 0; k < ntest; k++)
		free(tests[k].label);
	free(tests);
	free(t);
	free(x);
	free(f);
	free(cyc);
	return erk_close(e);
}

/* --generate: no input; t, x, v (and E) for every sample */
static int
run_generate(struct erk *e)
{
	double t, x, v, E;
	long i, n;

	n = damper_motion_count(&motion);
	if (n < 0)
		erk_usage("--duration times --rate: too many samples");
	erk_no_input(e);
	if (!field_set)
		gennames[G_E] = NULL;
	erk_columns(e, gennames, NG);
	for (i = 0; i < n; i++) {
		if (damper_motion_at(&motion, i, &t, &x, &v, &E) != 0)
			die("bad motion parameters");
		erk_num(e, G_T, t);
		erk_num(e, G_X, num_no_minus0(x));
		erk_num(e, G_V, num_no_minus0(v));
		erk_num(e, G_E, E);
		erk_row(e);
	}
	return erk_close(e);
}
