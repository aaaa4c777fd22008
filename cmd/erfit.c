/*
 * erfit: non-parametric Chebyshev models of a damper (Gavin 1994, chapter
 * V; PHYSICS.md section 5): the force f(x, v, E), or the inverse E(x, v,
 * |f|), or any target in any variables, fitted to test records by the
 * dissertation's Shepard interpolation onto the Chebyshev grid or by
 * least squares.  Writes a model file (erpredict(1) applies it), or the
 * partial sums of one slice of the records (--partial) that --merge adds
 * up, or a cross-validation table over degrees (--cv).  The numerics are
 * in lib/cheb.c; this file reads options and records.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cheb.h"
#include "erk.h"
#include "num.h"
#include "util.h"

#define MAXPAR	(CHEB_MAXVAR + 4)
#define MAXDEG	256		/* degree tuples for --cv */

static struct erk_param par[MAXPAR];
static size_t npar;

static struct cheb_model setup_m;	/* what to fit */
static char *names[CHEB_MAXVAR + 1];
static int nnames, inverse, method = CHEB_LSQ, power = 8, folds;
static int degs[MAXDEG][CHEB_MAXVAR], ndeg, nodes[CHEB_MAXVAR], have_nodes;
static int partial, merge, clamp, window = 1, nthreads;
static long cvblock = 1000;
static double ridge;
static const char *target, *outpath, *bounds_arg;
static int vpar[CHEB_MAXVAR], p_target = -1, p_t = -1, p_x = -1;
static int derive = -1;		/* the variable derived from t and x */

enum { OPT_VARS = 512, OPT_TARGET, OPT_INVERSE, OPT_METHOD, OPT_DEGREE,
	OPT_NODES, OPT_POWER, OPT_RIDGE, OPT_BOUNDS, OPT_CLAMP, OPT_CV,
	OPT_CVBLOCK, OPT_PARTIAL, OPT_MERGE, OPT_THREADS, OPT_WINDOW };

static const struct option longopts[] = {
	{ "vars", required_argument, NULL, OPT_VARS },
	{ "target", required_argument, NULL, OPT_TARGET },
	{ "inverse", no_argument, NULL, OPT_INVERSE },
	{ "method", required_argument, NULL, OPT_METHOD },
	{ "degree", required_argument, NULL, OPT_DEGREE },
	{ "nodes", required_argument, NULL, OPT_NODES },
	{ "power", required_argument, NULL, OPT_POWER },
	{ "ridge", required_argument, NULL, OPT_RIDGE },
	{ "bounds", required_argument, NULL, OPT_BOUNDS },
	{ "clamp", no_argument, NULL, OPT_CLAMP },
	{ "cv", required_argument, NULL, OPT_CV },
	{ "cv-block", required_argument, NULL, OPT_CVBLOCK },
	{ "partial", no_argument, NULL, OPT_PARTIAL },
	{ "merge", no_argument, NULL, OPT_MERGE },
	{ "threads", required_argument, NULL, OPT_THREADS },
	{ "window", required_argument, NULL, OPT_WINDOW },
	{ "output", required_argument, NULL, 'o' },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  --vars LIST           the model's variables, e.g. x,v,E (1 to 8)\n"
"  --target NAME         the fitted quantity (default f; E with --inverse)\n"
"  --inverse             the variable f enters as |f| (E(x, v, |f|))\n"
"  --degree LIST         degree per variable, e.g. 11,11,4; with --cv a\n"
"                        list of tuples: repeat it, or step with A:B\n"
"  --method M            lsq (default: least squares) or shepard (the\n"
"                        dissertation's interpolation onto the grid)\n"
"  --nodes LIST          shepard: grid zeros per variable (default:\n"
"                        degree + 1)\n"
"  --power N             shepard: the L_n exponent, even, 2..16 (default 8)\n"
"  --ridge L             lsq: add L times the record count to the diagonal\n"
"  --bounds LIST         LO:HI per variable, or NAME=LO:HI,... (default:\n"
"                        from the data, which are then held in memory)\n"
"  --clamp               a record outside --bounds is clamped and counted\n"
"                        (default: an error)\n"
"  --cv K                K-fold cross-validation: a table of e per degree\n"
"  --cv-block N          the folds take blocks of N records in turn (1000)\n"
"  --partial             write the partial sums of these records\n"
"  --merge               add up the partial files named as operands\n"
"  -o, --output FILE     write to FILE instead of standard output\n"
"  --threads N           worker threads (default: the online processors)\n"
"  --window W            a variable v missing from the input is derived\n"
"                        from t and x over W records each side (default 1)\n";

static int	opt(int, const char *);
static void	declare(int, char **);
static void	run_merge(int, char **);
static int	default_threads(void);
static char	**split(const char *, int *);
static void	parse_ints(const char *, const char *, int *, int, int);
static void	parse_degrees(const char *);
static void	parse_bounds(const char *);
static void	prepare(void);
static void	read_records(struct erk *, struct cheb_acc *);
static void	merge_files(int, char **, struct cheb_sums *);
static FILE	*output(void);
static void	finish(FILE *);
static void	write_model(const struct cheb_sums *);
static void	write_cv(struct erk *, const struct cheb_sums *);

static const struct erk_spec spec_template = {
	"erfit",
	"usage: erfit --vars LIST --degree LIST [options] < records > model\n"
	"       erfit --vars LIST --degree LIST --cv K [options] < records\n"
	"       erfit --vars LIST --degree LIST --bounds LIST --partial "
	"[options] < slice\n"
	"       erfit --merge [-o FILE] [--ridge L] partial-file ...",
	"Fits a Chebyshev model of the target in the variables to the\n"
	"records (Gavin 1994, chapter V) and writes the model file that\n"
	"erpredict(1) applies: by least squares, or by the dissertation's\n"
	"inverse-distance interpolation onto the grid of Chebyshev zeros.",
	options_help, par, 0, longopts, "o:", opt
};

static int
opt(int c, const char *arg)
{
	switch (c) {
	case OPT_VARS:
	case OPT_TARGET:
		return 0;	/* read before the options (prescan) */
	case OPT_INVERSE:
		inverse = 1;
		return 0;
	case OPT_METHOD:
		if (strcmp(arg, "lsq") == 0)
			method = CHEB_LSQ;
		else if (strcmp(arg, "shepard") == 0)
			method = CHEB_SHEPARD;
		else
			erk_usage("--method: lsq or shepard, not '%s'", arg);
		return 0;
	case OPT_DEGREE:
		parse_degrees(arg);
		return 0;
	case OPT_NODES:
		parse_ints("--nodes", arg, nodes, 1, CHEB_MAXNODES);
		have_nodes = 1;
		return 0;
	case OPT_POWER:
		power = (int)erk_parse_option_count("--power",
		    arg, 2, CHEB_MAXPOWER);
		if (power % 2)
			erk_usage("--power: an even number, not %d", power);
		return 0;
	case OPT_RIDGE:
		ridge = erk_parse_option_number("--ridge", arg);
		if (!(ridge >= 0) || !isfinite(ridge))
			erk_usage("--ridge: a number >= 0, not '%s'", arg);
		return 0;
	case OPT_BOUNDS:
		bounds_arg = arg;
		return 0;
	case OPT_CLAMP:
		clamp = 1;
		return 0;
	case OPT_CV:
		folds = (int)erk_parse_option_count("--cv", arg, 2, 1000);
		return 0;
	case OPT_CVBLOCK:
		cvblock = (int)erk_parse_option_count("--cv-block",
		    arg, 1, 1000000000);
		return 0;
	case OPT_PARTIAL:
		partial = 1;
		return 0;
	case OPT_MERGE:
		merge = 1;
		return 0;
	case OPT_THREADS:
		nthreads = (int)erk_parse_option_count("--threads", arg, 1, 64);
		return 0;
	case OPT_WINDOW:
		window = (int)erk_parse_option_count("--window", arg, 1, 64);
		return 0;
	case 'o':
		outpath = arg;
		return 0;
	}
	return -1;
}

/* a comma-separated list, each item non-empty */
static char **
split(const char *s, int *n)
{
	char **v = NULL, *c;
	const char *p = s;
	size_t len;

	for (*n = 0;; p = c + 1) {
		c = strchr(p, ',');
		len = c ? (size_t)(c - p) : strlen(p);
		v = xrealloc(v, (size_t)(*n + 1) * sizeof(*v));
		v[*n] = xmalloc(len + 1);
		memcpy(v[*n], p, len);
		v[(*n)++][len] = '\0';
		if (!c)
			return v;
	}
}

static void
parse_ints(const char *o, const char *arg, int *out, int lo, int hi)
{
	char **v;
	int n, i;

	v = split(arg, &n);
	if (n > CHEB_MAXVAR)
		erk_usage("%s: at most %d values", o, CHEB_MAXVAR);
	for (i = 0; i < n; i++) {
		out[i] = (int)erk_parse_option_count(o, v[i], lo, hi);
		free(v[i]);
	}
	for (; i < CHEB_MAXVAR; i++)
		out[i] = -1;	/* the count is checked against --vars */
	free(v);
}

/*
 * One --degree: a tuple, or tuples stepping together where an item is
 * A:B (3:11,3:11,4 is 9 tuples).
 */
static void
parse_degrees(const char *arg)
{
	int lo[CHEB_MAXVAR], hi[CHEB_MAXVAR], n, i, k, steps = 1;
	char **v, *colon;

	v = split(arg, &n);
	if (n > CHEB_MAXVAR)
		erk_usage("--degree: at most %d values", CHEB_MAXVAR);
	for (i = 0; i < n; i++) {
		if ((colon = strchr(v[i], ':')) != NULL) {
			*colon = '\0';
			lo[i] = (int)erk_parse_option_count("--degree",
			    v[i], 0, CHEB_MAXDEG);
			hi[i] = (int)erk_parse_option_count("--degree",
			    colon + 1, lo[i],
			    CHEB_MAXDEG);
			if (steps > 1 && hi[i] - lo[i] + 1 != steps)
				erk_usage("--degree: the ranges in '%s' must "
				    "have the same length", arg);
			steps = hi[i] - lo[i] + 1;
		} else
			lo[i] = hi[i] = (int)erk_parse_option_count("--degree",
			    v[i], 0,
			    CHEB_MAXDEG);
		free(v[i]);
	}
	free(v);
	for (k = 0; k < steps; k++) {
		if (ndeg == MAXDEG)
			erk_usage("--degree: at most %d tuples", MAXDEG);
		for (i = 0; i < CHEB_MAXVAR; i++)
			degs[ndeg][i] = i < n ? (lo[i] == hi[i] ? lo[i] :
			    lo[i] + k) : -1;
		ndeg++;
	}
}

/* --bounds LO:HI,... in the order of --vars, or NAME=LO:HI,... */
static void
parse_bounds(const char *arg)
{
	char **v, *eq, *colon, *s;
	int n, i, d;
	double lo, hi;

	v = split(arg, &n);
	for (i = 0; i < n; i++) {
		s = v[i];
		d = i;
		if ((eq = strchr(s, '=')) != NULL) {
			*eq = '\0';
			for (d = 0; d < nnames; d++)
				if (strcmp(names[d], s) == 0)
					break;
			if (d == nnames)
				erk_usage("--bounds: %s is not one of --vars",
				    s);
			s = eq + 1;
		} else if (i >= nnames)
			erk_usage("--bounds: more bounds than variables");
		if ((colon = strchr(s + 1, ':')) == NULL)
			erk_usage("--bounds: LO:HI, not '%s'", s);
		*colon = '\0';
		lo = erk_parse_option_number("--bounds", s);
		hi = erk_parse_option_number("--bounds", colon + 1);
		if (!isfinite(lo) || !isfinite(hi) || lo > hi)
			erk_usage("--bounds: %s: LO <= HI, both finite",
			    names[d]);
		setup_m.lo[d] = lo;
		setup_m.hi[d] = hi;
		free(v[i]);
	}
	free(v);
}

/* The fit's setup from the options, checked. */
static void
prepare(void)
{
	int d, k;

	setup_m.nvar = nnames;
	setup_m.method = method;
	setup_m.power = power;
	snprintf(setup_m.target, sizeof(setup_m.target), "%s", target);
	if (ndeg == 0)
		erk_usage("--degree is needed");
	if (ndeg > 1 && !folds)
		erk_usage("several degrees need --cv");
	for (k = 0; k < ndeg; k++)
		for (d = 0; d < CHEB_MAXVAR; d++)
			if ((d < nnames) != (degs[k][d] >= 0))
				erk_usage("--degree: one per variable (%d)",
				    nnames);
	if (have_nodes)
		for (d = 0; d < CHEB_MAXVAR; d++)
			if ((d < nnames) != (nodes[d] >= 0))
				erk_usage("--nodes: one per variable (%d)",
				    nnames);
	for (d = 0; d < nnames; d++) {
		if (strlen(names[d]) >= CHEB_NAMESZ || strpbrk(names[d],
		    " \t\r\n#") || names[d][0] == '\0')
			erk_usage("--vars: '%s' cannot name a model variable "
			    "(empty, long, or with blanks or '#')", names[d]);
		strcpy(setup_m.name[d], names[d]);
		/* the sums cover the highest degree of the list */
		for (k = 0; k < ndeg; k++)
			if (degs[k][d] > setup_m.deg[d])
				setup_m.deg[d] = degs[k][d];
		setup_m.nodes[d] = have_nodes ? nodes[d] : setup_m.deg[d] + 1;
		setup_m.lo[d] = setup_m.hi[d] = NAN;
		if (inverse && strcmp(names[d], "f") == 0)
			setup_m.absvar = d;
	}
	if (inverse && setup_m.absvar < 0)
		erk_usage("--inverse: one of --vars must be f (it enters as "
		    "|f|)");
	if (method != CHEB_SHEPARD && (have_nodes || power != 8))
		erk_usage("--nodes and --power go with --method shepard");
	if (method != CHEB_LSQ && ridge > 0)
		erk_usage("--ridge goes with --method lsq");
	if (bounds_arg)
		parse_bounds(bounds_arg);
	if (partial) {
		if (folds)
			erk_usage("--cv does not go with --partial");
		for (d = 0; d < nnames; d++)
			if (isnan(setup_m.lo[d]))
				erk_usage("--partial needs --bounds for every "
				    "variable (%s has none), so that all slices "
				    "share one mapping", names[d]);
	}
	if (clamp && !bounds_arg)
		erk_usage("--clamp goes with --bounds");
	if (folds && outpath)
		erk_usage("--cv writes its table to standard output, not -o");
}

/* The quantities this run reads: parameters named by --vars, --target. */
static void
declare(int argc, char **argv)
{
	const char *vars;
	char **v;
	int d, i;

	vars = erk_prescan(argc, argv, NULL, "--vars");
	target = erk_prescan(argc, argv, NULL, "--target");
	for (i = 1; i < argc && target == NULL; i++)
		if (strcmp(argv[i], "--inverse") == 0)
			target = "E";
	if (target == NULL)
		target = "f";
	if (vars == NULL)
		return;
	v = split(vars, &nnames);
	if (nnames > CHEB_MAXVAR)
		erk_usage("--vars: at most %d variables", CHEB_MAXVAR);
	for (d = 0; d < nnames; d++) {
		names[d] = v[d];
		for (i = 0; i < d; i++)
			if (strcmp(names[i], names[d]) == 0)
				erk_usage("--vars: %s twice", names[d]);
		if (strcmp(names[d], target) == 0)
			erk_usage("--vars: %s is the target", names[d]);
		vpar[d] = erk_param_add(par, &npar, MAXPAR,
		    names[d], 0, "a model variable");
		if (strcmp(names[d], "v") == 0)
			derive = d;
	}
	free(v);
	p_target = erk_param_add(par, &npar, MAXPAR,
		    target, PAR_REQUIRED, "the target");
	if (derive >= 0) {
		p_t = erk_param_add(par, &npar, MAXPAR,
		    "t", 0, "time, to derive v when there is no v "
		    "column");
		p_x = erk_param_add(par, &npar, MAXPAR,
		    "x", 0, "displacement, to derive v");
	}
}

/* --merge: the partial files' sum, as a model or as sums again */
static void
run_merge(int n, char **files)
{
	struct cheb_sums sums;
	FILE *fp;

	if (nnames || ndeg || folds || bounds_arg || have_nodes)
		erk_usage("--merge takes the fit from the partial files (only "
		    "-o, --ridge and --partial go with it)");
	if (n == 0)
		erk_usage("--merge: name the partial files");
	merge_files(n, files, &sums);
	if (partial) {
		fp = output();
		if (cheb_sums_write(fp, &sums) != 0)
			finish(fp);
		finish(fp);
	} else
		write_model(&sums);
	cheb_sums_free(&sums);
}

static int
default_threads(void)
{
	long n = 1;

#ifdef _SC_NPROCESSORS_ONLN
	n = sysconf(_SC_NPROCESSORS_ONLN);
#endif
	return n < 1 ? 1 : n > 64 ? 64 : (int)n;
}

int
main(int argc, char **argv)
{
	struct erk_spec spec = spec_template;
	struct cheb_sums sums;
	struct cheb_acc *acc;
	struct erk e;
	char err[512];
	FILE *fp;

	progname = "erfit";
	declare(argc, argv);
	spec.npar = npar;
	cheb_model_init(&setup_m);
	erk_init(&e, &spec, argc, argv);
	if (merge) {
		run_merge(argc - e.argi, argv + e.argi);
		return 0;
	}
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	if (nnames == 0)
		erk_usage("--vars is needed");
	prepare();
	acc = cheb_acc_new(&setup_m, folds ? folds : 1, cvblock, nthreads ?
	    nthreads : default_threads(), err, sizeof(err));
	if (acc == NULL)
		die("%s", err);
	if (derive >= 0)
		erk_window(&e, window);
	e.readonly = 1;
	if (erk_open(&e))
		read_records(&e, acc);
	if (cheb_acc_end(acc, &sums, err, sizeof(err)) != 0)
		die("%s", err);
	cheb_acc_free(acc);
	if (sums.m.nclamped > 0)
		warnx("%.0f record%s clamped to --bounds", sums.m.nclamped,
		    sums.m.nclamped == 1 ? "" : "s");
	if (derive >= 0 && !erk_have(&par[vpar[derive]])) {
		strcpy(sums.m.derived, "v");
		strcpy(sums.m.dt, "t");
		strcpy(sums.m.dx, "x");
		sums.m.dwindow = window;
	}
	if (folds)
		write_cv(&e, &sums);
	else if (partial) {
		fp = output();
		if (cheb_sums_write(fp, &sums) != 0)
			finish(fp);
		finish(fp);
	} else
		write_model(&sums);
	cheb_sums_free(&sums);
	return erk_close(&e);
}

/* The record loop: each record's variables and target into the sums. */
static void
read_records(struct erk *e, struct cheb_acc *acc)
{
	double x[CHEB_MAXVAR], y, lo, hi;
	char a[NUM_BUFSZ], b[NUM_BUFSZ], c[NUM_BUFSZ];
	int d, derived = 0, cl;

	if (derive >= 0 && !erk_have(&par[vpar[derive]])) {
		if (!erk_have(&par[p_t]) || !erk_have(&par[p_x]))
			die("missing column v (or columns t and x to derive "
			    "it)");
		derived = 1;
	}
	for (d = 0; d < nnames; d++)
		if (d != derive && !erk_have(&par[vpar[d]]))
			die("missing column %s (or option --%s)",
			    par[vpar[d]].colname, names[d]);
	while (erk_next(e)) {
		for (d = 0, cl = 0; d < nnames; d++) {
			x[d] = d == derive && derived ? erk_velocity(e,
			    &par[p_t], &par[p_x], window) :
			    erk_get(e, &par[vpar[d]]);
			if (d == setup_m.absvar)
				x[d] = fabs(x[d]);
			lo = setup_m.lo[d];
			hi = setup_m.hi[d];
			if (erk_failed(e) || isnan(lo) || (x[d] >= lo &&
			    x[d] <= hi))
				continue;
			if (clamp) {
				x[d] = x[d] < lo ? lo : hi;
				cl = 1;
				continue;
			}
			num_format(lo, a);
			num_format(hi, b);
			num_format(x[d], c);
			erk_fail(e, &par[vpar[d]], "%s%s outside --bounds "
			    "[%s, %s] (--clamp to clamp it)", d ==
			    setup_m.absvar ? "|value| " : "", c, a, b);
		}
		y = erk_get(e, &par[p_target]);
		if (!erk_failed(e)) {
			cheb_acc_add(acc, x, y);
			if (cl)
				cheb_acc_clamped(acc);
		}
		erk_emit(e);
	}
}

/* The partial files added up in the order given. */
static void
merge_files(int n, char **files, struct cheb_sums *sums)
{
	struct cheb_sums s;
	char err[512];
	FILE *fp;
	int i;

	for (i = 0; i < n; i++) {
		fp = strcmp(files[i], "-") == 0 ? stdin : fopen(files[i],
		    "r");
		if (fp == NULL)
			die("%s: %s", files[i], strerror(errno));
		if (cheb_sums_read(fp, i ? &s : sums, err, sizeof(err)) != 0)
			die("%s: %s", files[i], err);
		if (fp != stdin)
			fclose(fp);
		if (i == 0)
			continue;
		if (cheb_sums_add(sums, &s, err, sizeof(err)) != 0)
			die("%s: %s", files[i], err);
		cheb_sums_free(&s);
	}
}

static FILE *
output(void)
{
	FILE *fp;

	if (outpath == NULL || strcmp(outpath, "-") == 0)
		return stdout;
	if ((fp = fopen(outpath, "w")) == NULL)
		die("%s: %s", outpath, strerror(errno));
	return fp;
}

/* close the output, which must have reached its file */
static void
finish(FILE *fp)
{
	if (fp == NULL)
		return;
	if (fflush(fp) == 0 && !ferror(fp) && (fp == stdout || fclose(fp) ==
	    0))
		return;
	if (fp == stdout)
		die("write error: %s", strerror(errno));
	die("%s: write error: %s", outpath, strerror(errno));
}

static void
write_model(const struct cheb_sums *s)
{
	struct cheb_model m;
	char err[512];
	size_t i;
	FILE *fp;

	if (cheb_fit(s, ridge, &m, err, sizeof(err)) != 0)
		die("%s", err);
	/* sums that overflowed (targets near DBL_MAX) give no model */
	for (i = 0; i < m.ncoef; i++)
		if (!isfinite(m.c[i]))
			die("the fit overflowed: coefficient %zu is not finite "
			    "(targets too large?)", i);
	fp = output();
	if (cheb_model_write(fp, &m) != 0)
		finish(fp);
	finish(fp);
	cheb_model_free(&m);
}

/* One row per degree tuple: the degrees, e on the training data, e held
   out (6.12), and the condition estimate (lsq). */
static void
write_cv(struct erk *e, const struct cheb_sums *s)
{
	const char *cols[CHEB_MAXVAR + 3];
	char name[CHEB_MAXVAR][CHEB_NAMESZ + 8], err[512];
	double ecv, etr, cond;
	int k, d, n = nnames;

	for (d = 0; d < n; d++) {
		snprintf(name[d], sizeof(name[d]), "deg_%s", names[d]);
		cols[d] = name[d];
	}
	cols[n] = "e_train";
	cols[n + 1] = "e_cv";
	cols[n + 2] = method == CHEB_LSQ ? "cond" : NULL;
	erk_columns(e, cols, (size_t)n + 3);
	for (k = 0; k < ndeg; k++) {
		if (cheb_cv(s, degs[k], ridge, &ecv, &etr, &cond, err,
		    sizeof(err)) != 0)
			die("degree %d...: %s", degs[k][0], err);
		for (d = 0; d < n; d++)
			erk_num(e, (size_t)d, degs[k][d]);
		erk_num(e, (size_t)n, etr);
		erk_num(e, (size_t)n + 1, ecv);
		erk_num(e, (size_t)n + 2, cond);
		erk_row(e);
	}
}
