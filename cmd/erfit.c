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
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cheb.h"
#include "erk.h"
#include "lagvar.h"
#include "num.h"
#include "opt.h"
#include "progress.h"
#include "util.h"

#define MAXPAR	(CHEB_MAXVAR + 4)
#define MAXDEG	256		/* degree tuples for --cv */
#define MAXRATE	64		/* --lag-rates */
#define LAG_CV_FOLDS 5		/* folds choosing the rate of lag(COL,cv)
				   without --cv */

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

/* lagged variables, lag(COL,RATE): u_f of the column COL along t */
static struct lagvar lagv[CHEB_MAXVAR];
static int islag[CHEB_MAXVAR], nlag;
static int cvvar = -1;		/* the lag(COL,cv) variable, or -1 */
static double rates[MAXRATE] = { 10, 20, 50, 100, 200, 500, 1000 };
static int nrates = 7, have_rates;
static struct lagvar cvlag[MAXRATE];	/* cvvar at each of the rates */

enum { OPT_VARS = 512, OPT_TARGET, OPT_INVERSE, OPT_METHOD, OPT_DEGREE,
	OPT_NODES, OPT_POWER, OPT_RIDGE, OPT_BOUNDS, OPT_CLAMP, OPT_CV,
	OPT_CVBLOCK, OPT_PARTIAL, OPT_MERGE, OPT_THREADS, OPT_WINDOW,
	OPT_LAG_RATES };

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
	{ "lag-rates", required_argument, NULL, OPT_LAG_RATES },
	{ "output", required_argument, NULL, 'o' },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  --vars LIST           the model's variables, e.g. x,v,E (1 to 8);\n"
"                        lag(u,RATE) is column u through the first-order\n"
"                        lag du_f/dt = -RATE (u_f - u) along t (RATE in\n"
"                        1/s, or cv: chosen by cross-validation)\n"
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
"                        from t and x over W records each side (default 1)\n"
"  --lag-rates LIST      the rates (1/s) lag(COL,cv) chooses from (default\n"
"                        10,20,50,100,200,500,1000)\n";

static int	opt(int, const char *);
static size_t	declare(const char *const *);
static void	run_merge(int, char **);
static int	default_threads(void);
static char	**split(const char *, int *);
static void	parse_ints(const char *, const char *, int *, int, int);
static void	parse_degrees(const char *);
static void	parse_bounds(const char *);
static void	parse_rates(const char *);
static void	declare_lag(int);
static void	check_lags(void);
static void	lag_record(struct erk *, double *, double *);
static int	in_bounds(struct erk *, int, double *);
static int	choose_rate(const struct cheb_sums *);
static void	prepare(void);
static void	read_records(struct erk *, struct cheb_acc **, int);
static void	merge_files(int, char **, struct cheb_sums *);
static FILE	*output(void);
static void	finish(FILE *);
static void	write_model(const struct cheb_sums *);
static void	write_cv(struct erk *, const struct cheb_sums *, int);
static void	sum_progress(double, double);

/* the options that choose the quantities: see declare() */
static const int early[] = { OPT_VARS, OPT_TARGET, OPT_INVERSE, 0 };

static const struct erk_spec spec = {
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
	case OPT_INVERSE:
		return 0;	/* read by declare() */
	case OPT_METHOD:
		method = erk_keyword("--method", arg, cheb_method_name, CHEB_NMETHOD,
		    NULL);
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
		ridge = erk_option_real("--ridge", arg, 0, DBL_MAX,
		    "a number >= 0");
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
	case OPT_LAG_RATES:
		parse_rates(arg);
		return 0;
	case 'o':
		outpath = arg;
		return 0;
	}
	return -1;
}

/* a comma-separated list; a comma inside lag(u,100) separates nothing */
static char **
split(const char *s, int *n)
{
	size_t k;
	char **v = opt_split(s, OPT_PARENS, &k);

	*n = (int)k;
	return v;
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
	int lo[CHEB_MAXVAR] = { 0 }, hi[CHEB_MAXVAR] = { 0 }, n, i, k, steps = 1;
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

/* --lag-rates: the rates lag(COL,cv) chooses from */
static void
parse_rates(const char *arg)
{
	char **v;
	int n, i;

	v = split(arg, &n);
	if (n > MAXRATE)
		erk_usage("--lag-rates: at most %d rates", MAXRATE);
	for (i = 0; i < n; i++) {
		rates[i] = erk_option_real("--lag-rates", v[i], DBL_TRUE_MIN,
		    DBL_MAX, "rates > 0 (1/s)");
		free(v[i]);
	}
	free(v);
	nrates = n;
	have_rates = 1;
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
	if (have_rates && cvvar < 0)
		erk_usage("--lag-rates goes with a variable lag(COL,cv)");
	if (cvvar >= 0 && partial)
		erk_usage("%s: --partial needs the rate (partial sums of "
		    "slices must be of one fit)", names[cvvar]);
	if (folds && outpath)
		erk_usage("--cv writes its table to standard output, not -o");
}

/*
 * The quantities this run reads: parameters named by --vars, --target
 * (val[] of early[]); from scratch each time (see erk_init_early).
 */
static size_t
declare(const char *const *val)
{
	const char *vars = val[0];
	char **v;
	int d, i;

	for (d = 0; d < nnames; d++)
		free(names[d]);
	npar = 0;
	nnames = nlag = 0;
	cvvar = derive = p_t = p_x = -1;
	memset(islag, 0, sizeof(islag));
	inverse = val[2] != NULL;
	target = val[1] ? val[1] : inverse ? "E" : "f";
	if (vars == NULL)
		return npar;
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
		if (strncmp(names[d], "lag(", 4) == 0) {
			declare_lag(d);
			continue;
		}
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
	if (nlag)
		p_t = erk_param_add(par, &npar, MAXPAR,
		    "t", 0, "time, for the lagged variables");
	return npar;
}

/* Variable d is lag(COL,RATE): it reads COL (and t). */
static void
declare_lag(int d)
{
	char err[256];
	int r;

	if (lagvar_parse(names[d], 1, &lagv[d], err, sizeof(err)) != 1)
		erk_usage("--vars: %s", err);
	islag[d] = 1;
	nlag++;
	vpar[d] = erk_param_add(par, &npar, MAXPAR, lagv[d].col, 0,
	    "a lagged quantity");
	if (lagv[d].rate != LAGVAR_CV)
		return;
	if (cvvar >= 0)
		erk_usage("--vars: one lag(COL,cv) at a time (%s and %s)",
		    names[cvvar], names[d]);
	cvvar = d;
	for (r = 0; r < MAXRATE; r++)
		cvlag[r] = lagv[d];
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
	struct cheb_sums sums[MAXRATE];
	struct cheb_acc *acc[MAXRATE];
	struct cheb_model m;
	struct erk e;
	char err[512], b1[NUM_BUFSZ];
	FILE *fp;
	int r, nacc, best = 0, nth;

	cheb_model_init(&setup_m);
	erk_init_early(&e, &spec, early, declare, argc, argv);
	if (merge) {
		run_merge(argc - e.argi, argv + e.argi);
		return 0;
	}
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	if (nnames == 0)
		erk_usage("--vars is needed");
	prepare();
	/* lag(COL,cv): one fit per rate, the threads shared among them */
	nacc = cvvar >= 0 ? nrates : 1;
	nth = nthreads ? nthreads : default_threads();
	nth = nth / nacc > 1 ? nth / nacc : 1;
	for (r = 0; r < nacc; r++) {
		m = setup_m;
		if (cvvar >= 0) {
			cvlag[r].rate = rates[r];
			lagvar_reset(&cvlag[r]);
			if (lagvar_name(m.name[cvvar], CHEB_NAMESZ,
			    lagv[cvvar].col, rates[r]) >= CHEB_NAMESZ)
				erk_usage("%s: the name at rate %s is too long",
				    names[cvvar], num_str(rates[r], b1));
		}
		acc[r] = cheb_acc_new(&m, folds ? folds : cvvar >= 0 ?
		    LAG_CV_FOLDS : 1, cvblock, nth, err, sizeof(err));
		if (acc[r] == NULL)
			die("%s", err);
	}
	if (derive >= 0)
		erk_window(&e, window);
	e.readonly = 1;
	if (erk_open(&e))
		read_records(&e, acc, nacc);
	cheb_acc_progress = sum_progress;
	for (r = 0; r < nacc; r++) {
		if (cheb_acc_end(acc[r], &sums[r], err, sizeof(err)) != 0)
			die("%s", err);
		cheb_acc_free(acc[r]);
		if (derive >= 0 && !erk_have(&par[vpar[derive]])) {
			strcpy(sums[r].m.derived, "v");
			strcpy(sums[r].m.dt, "t");
			strcpy(sums[r].m.dx, "x");
			sums[r].m.dwindow = window;
		}
	}
	progress_done();
	if (cvvar >= 0 && !folds)
		best = choose_rate(sums);
	if (sums[best].m.nclamped > 0)
		warnx("%.0f record%s clamped to --bounds",
		    sums[best].m.nclamped, sums[best].m.nclamped == 1 ? "" :
		    "s");
	if (folds)
		write_cv(&e, sums, nacc);
	else if (partial) {
		fp = output();
		if (cheb_sums_write(fp, &sums[0]) != 0)
			finish(fp);
		finish(fp);
	} else
		write_model(&sums[best]);
	for (r = 0; r < nacc; r++)
		cheb_sums_free(&sums[r]);
	return erk_close(&e);
}

/* The lagged variables need their columns, and t as a column. */
static void
check_lags(void)
{
	int d;

	for (d = 0; d < nnames; d++) {
		if (!islag[d])
			continue;
		if (!erk_have(&par[vpar[d]]))
			die("missing column %s, lagged in %s (or option --%s)",
			    par[vpar[d]].colname, names[d], lagv[d].col);
		if (par[p_t].col < 0)
			die("%s needs the time: missing column %s",
			    names[d], par[p_t].colname);
	}
}

/*
 * The lagged variables at this record, in record order and before
 * anything else is read: a record whose t or lagged columns are bad is
 * left out of the lags (lagvar_next); any other record goes into them.
 * xcv: lag(COL,cv) at each of the rates.
 */
static void
lag_record(struct erk *e, double *x, double *xcv)
{
	double t, u[CHEB_MAXVAR];
	int d, r;

	t = erk_get(e, &par[p_t]);
	for (d = 0; d < nnames; d++)
		if (islag[d])
			u[d] = erk_get(e, &par[vpar[d]]);
	if (erk_failed(e))
		t = NAN;
	for (d = 0; d < nnames; d++)
		if (islag[d] && d != cvvar)
			x[d] = lagvar_next(&lagv[d], t, u[d]);
	if (cvvar >= 0)
		for (r = 0; r < nrates; r++)
			xcv[r] = lagvar_next(&cvlag[r], t, u[cvvar]);
}

/*
 * Variable d's value *x inside --bounds: 1 when clamped to them (--clamp),
 * else 0; outside them without --clamp the record is bad.
 */
static int
in_bounds(struct erk *e, int d, double *x)
{
	char a[NUM_BUFSZ], b[NUM_BUFSZ], c[NUM_BUFSZ];
	double lo = setup_m.lo[d], hi = setup_m.hi[d];

	if (erk_failed(e) || isnan(lo) || (*x >= lo && *x <= hi))
		return 0;
	if (clamp) {
		*x = *x < lo ? lo : hi;
		return 1;
	}
	num_format(lo, a);
	num_format(hi, b);
	num_format(*x, c);
	erk_fail(e, &par[vpar[d]], "%s%s%s%s outside --bounds [%s, %s] "
	    "(--clamp to clamp it)", islag[d] ? names[d] : "", islag[d] ?
	    " " : "", d == setup_m.absvar ? "|value| " : "", c, a, b);
	return 0;
}

/* The record loop: each record's variables and target into the sums. */
static void
read_records(struct erk *e, struct cheb_acc **acc, int nacc)
{
	double x[CHEB_MAXVAR] = { 0 }, xcv[MAXRATE] = { 0 }, y;
	int d, r, derived = 0, cl, clr[MAXRATE];

	if (derive >= 0 && !erk_have(&par[vpar[derive]])) {
		if (!erk_have(&par[p_t]) || !erk_have(&par[p_x]))
			erk_missing(e, "v,t,x", "missing column v (or columns "
			    "t and x to derive it)");
		derived = 1;
	}
	check_lags();
	for (d = 0; d < nnames; d++)
		if (d != derive && !islag[d] && !erk_have(&par[vpar[d]]))
			erk_missing(e, par[vpar[d]].colname, "missing column "
			    "%s (or option --%s)", par[vpar[d]].colname,
			    names[d]);
	while (erk_next(e)) {
		if (nlag)
			lag_record(e, x, xcv);
		for (d = 0, cl = 0; d < nnames; d++) {
			if (d == cvvar)
				continue;	/* per rate, below */
			if (!islag[d])
				x[d] = d == derive && derived ?
				    erk_velocity(e, &par[p_t], &par[p_x],
				    window) : erk_get(e, &par[vpar[d]]);
			if (d == setup_m.absvar)
				x[d] = fabs(x[d]);
			cl |= in_bounds(e, d, &x[d]);
		}
		for (r = 0; r < nacc; r++)
			clr[r] = cl | (cvvar >= 0 ? in_bounds(e, cvvar,
			    &xcv[r]) : 0);
		y = erk_get(e, &par[p_target]);
		for (r = 0; r < nacc && !erk_failed(e); r++) {
			if (cvvar >= 0)
				x[cvvar] = xcv[r];
			cheb_acc_add(acc[r], x, y);
			if (clr[r])
				cheb_acc_clamped(acc[r]);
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

/*
 * lag(COL,cv) without --cv: the rate whose fit at the degree has the
 * least held-out error (6.12) over LAG_CV_FOLDS folds; said on stderr.
 */
static int
choose_rate(const struct cheb_sums *s)
{
	char err[MAXRATE][512], a[NUM_BUFSZ], b[NUM_BUFSZ];
	double ecv, etr, cond, least = NAN;
	int r, best = -1;

	for (r = 0; r < nrates; r++) {
		err[r][0] = '\0';
		if (cheb_cv(&s[r], degs[0], ridge, &ecv, &etr, &cond, err[r],
		    sizeof(err[r])) == 0 && !isnan(ecv) && (best < 0 ||
		    ecv < least)) {
			best = r;
			least = ecv;
		}
	}
	if (best < 0)
		die("%s: no rate gives a fit (%d folds of --cv-block records): "
		    "%s", names[cvvar], LAG_CV_FOLDS, err[0]);
	for (r = 0; r < nrates; r++)
		if (err[r][0] != '\0') {
			num_format(rates[r], a);
			warnx("%s: rate %s: %s", names[cvvar], a, err[r]);
		}
	num_format(rates[best], a);
	num_format(least, b);
	warnx("%s: rate %s 1/s chosen by %d-fold cross-validation (e_cv %s)",
	    names[cvvar], a, LAG_CV_FOLDS, b);
	return best;
}

/* One row per rate of lag(COL,cv) (if any) and degree tuple: the
   degrees, the rate, e on the training data, e held out (6.12), and the
   condition estimate (lsq).  A lagged variable's degree column is
   deg_lag_COL_RATE (no parentheses or commas in a column name). */
static void
write_cv(struct erk *e, const struct cheb_sums *s, int nacc)
{
	const char *cols[CHEB_MAXVAR + 4];
	char name[CHEB_MAXVAR][CHEB_NAMESZ + 8], err[512], *p;
	double ecv, etr, cond;
	int k, d, r, n = nnames, c;

	for (d = 0; d < n; d++) {
		snprintf(name[d], sizeof(name[d]), "deg_%s", names[d]);
		if (islag[d]) {
			for (p = name[d]; *p; p++)
				if (*p == '(' || *p == ',')
					*p = '_';
			if ((p = strchr(name[d], ')')) != NULL)
				*p = '\0';	/* (cut off in a long name) */
		}
		cols[d] = name[d];
	}
	c = n;
	if (cvvar >= 0)
		cols[c++] = "lag_rate";
	cols[c] = "e_train";
	cols[c + 1] = "e_cv";
	cols[c + 2] = method == CHEB_LSQ ? "cond" : NULL;
	erk_columns(e, cols, (size_t)c + 3);
	progress_start("cross-validation", "degree tuples", ndeg * nacc);
	for (r = 0; r < nacc; r++)
		for (k = 0; k < ndeg; k++) {
			if (cheb_cv(&s[r], degs[k], ridge, &ecv, &etr, &cond,
			    err, sizeof(err)) != 0)
				die("degree %d...: %s", degs[k][0], err);
			for (d = 0; d < n; d++)
				erk_num(e, (size_t)d, degs[k][d]);
			if (cvvar >= 0)
				erk_num(e, (size_t)n, rates[r]);
			erk_num(e, (size_t)c, etr);
			erk_num(e, (size_t)c + 1, ecv);
			erk_num(e, (size_t)c + 2, cond);
			erk_row(e);
			progress_update(r * ndeg + k + 1, -1);
		}
	progress_done();
}

/* the records kept for bounds from the data, summed: a phase of its own */
static void
sum_progress(double done, double total)
{
	static int started;

	if (!started)
		progress_start("summing", "records", total);
	started = 1;
	progress_update(done, -1);
}
