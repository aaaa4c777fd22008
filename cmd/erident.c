/*
 * erident: identify material and device parameters (PHYSICS.md section
 * 6).  Three modes, the first operand:
 *   duct       tau_y and eta from windows of U, Q, p' records (Appendix
 *              B.3), by the exact solution or the dissertation's (B.36)
 *   rheometer  Bingham fits of flow curves per group and field, or the
 *              power law tau_y = alpha E^beta per group
 *   device     f = fy sgn(v) + c v + f_offset per field (Stanway)
 * Reads records, writes rows of results (readonly mode of erk.h).
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "erk.h"
#include "hysfile.h"
#include "hysfit.h"
#include "ident.h"
#include "ident_hb.h"
#include "num.h"
#include "opt.h"
#include "util.h"

static int	opt_duct(int, const char *);
static int	opt_rheo(int, const char *);
static int	opt_device(int, const char *);
static void	modes_help(void);
static int	run_duct(int, char **);
static void	duct_window(struct erk *, size_t);
static int	run_rheometer(int, char **);
static int	run_device(int, char **);
static int	opt_hys(int, const char *);
static int	run_hysteresis(int, char **);
static size_t	find_group(const char *, size_t);
static size_t	find_field(size_t, double);
static void	free_groups(void);
static void	rheo_rows(struct erk *);
static void	rheo_rows_hb(struct erk *);

enum { OPT_WINDOW = 512, OPT_STEP, OPT_METHOD, OPT_RATE_MIN, OPT_RATE_MAX,
	OPT_YIELD, OPT_POWER, OPT_BY, OPT_DEADBAND, OPT_FLUID };

static const char modes_usage[] =
"usage: erident duct [options] < records\n"
"       erident rheometer [options] < records\n"
"       erident device [options] < records\n"
"       erident hysteresis --control COL [options] < records\n"
"       erident MODE --help";

static void
modes_help(void)
{
	printf("%s\n\nIdentify material and device parameters from records "
	    "(Gavin 1994,\nappendix B.3 and chapter VI):\n"
	    "  duct       tau_y and eta from windows of U, Q, dpdx records\n"
	    "  rheometer  Bingham fits of flow curves per field; tau_y = "
	    "alpha E^beta\n"
	    "  device     Coulomb + viscous model f = fy sgn(v) + c v + "
	    "f_offset per field\n"
	    "  hysteresis Bouc-Wen or Spencer model with the control's lag\n"
	    "\nEvery mode takes the common options of erkit(7): --csv, --tsv, "
	    "-d,\n--ocsv, --otsv, --names, --map, --unit, -p/--precision,\n"
	    "-k/--keep-going, --replace, -h/--help, --version.\n"
	    "'erident MODE --help' lists the options of a mode.  See "
	    "erident(1) and\nerkit(7).\n", modes_usage);
}

int
main(int argc, char **argv)
{
	progname = "erident";
	if (argc >= 2 && strcmp(argv[1], "duct") == 0)
		return run_duct(argc - 1, argv + 1);
	if (argc >= 2 && strcmp(argv[1], "rheometer") == 0)
		return run_rheometer(argc - 1, argv + 1);
	if (argc >= 2 && strcmp(argv[1], "device") == 0)
		return run_device(argc - 1, argv + 1);
	if (argc >= 2 && strcmp(argv[1], "hysteresis") == 0)
		return run_hysteresis(argc - 1, argv + 1);
	if (argc >= 2 && (strcmp(argv[1], "-h") == 0 ||
	    strcmp(argv[1], "--help") == 0)) {
		modes_help();
		if (fflush(stdout) != 0 || ferror(stdout) || fclose(stdout)) {
			warnx("write error");
			return 1;
		}
		return 0;
	}
	if (argc >= 2 && strcmp(argv[1], "--version") == 0) {
		printf("erident (erkit) %s\n", ERKIT_VERSION);
		return fflush(stdout) != 0 || ferror(stdout) ? 1 : 0;
	}
	if (argc < 2)
		erk_usage("a mode is needed: duct, rheometer, device or "
		    "hysteresis");
	erk_usage("unknown mode '%s': duct, rheometer, device or hysteresis",
	    argv[1]);
}

/* ---- duct ---- */

enum { D_U, D_Q, D_DPDX, D_H, D_B, D_T, ND };
static struct erk_param dpar[ND] = {
	PARAM("U", DIM_VELOCITY, PAR_USED | PAR_REQUIRED, 0,
	    "speed of the sliding wall"),
	PARAM("Q", DIM_FLOW, PAR_USED | PAR_REQUIRED, 0, "flow rate"),
	PARAM("dpdx", DIM_PGRAD, PAR_USED | PAR_REQUIRED, 0,
	    "measured pressure gradient -dp/dx"),
	PARAM("h", DIM_LENGTH, PAR_USED | PAR_REQUIRED | PAR_POSITIVE, 0,
	    "gap"),
	PARAM("b", DIM_LENGTH, PAR_USED | PAR_REQUIRED | PAR_POSITIVE, 0,
	    "width"),
	PARAM("t", DIM_TIME, PAR_USED | PAR_NOOPTION, 0,
	    "time (optional: gives t_first, t_last)"),
};

enum { DO_IF, DO_IL, DO_TF, DO_TL, DO_TAU, DO_ETA, DO_SETAU, DO_SEETA,
	DO_RMS, DO_N, DO_STATUS, NDO };
static const char *dnames[NDO] = {
	"i_first", "i_last", "t_first", "t_last", "tau_y", "eta",
	"se_tau_y", "se_eta", "rms", "n", "status"
};

static long window = 20, step;
static int method = DUCT_EXACT;

static const struct option dopts[] = {
	{ "window", required_argument, NULL, OPT_WINDOW },
	{ "step", required_argument, NULL, OPT_STEP },
	{ "method", required_argument, NULL, OPT_METHOD },
	{ NULL, 0, NULL, 0 }
};

static const struct erk_spec dspec = {
	"erident",
	"usage: erident duct [--window M] [--step S]\n"
	"       [--method exact|drift|gavin] [options] < records",
	"The yield stress tau_y and plastic viscosity eta of the fluid in a "
	"slit\n(gap h, width b, one wall sliding at U) from records of U, Q "
	"and the\npressure gradient dpdx, M records at a time: one row per "
	"window with the\nestimates, their standard errors, the rms residual "
	"(Pa/m) and a status\n(ok, no-flow, one-rate, yield-hidden, "
	"viscosity-hidden, no-fit).",
	"  --window M            records per window (default 20)\n"
	"  --step S              records from one window to the next "
	"(default M:\n"
	"                        blocks; 1: sliding)\n"
	"  --method exact|drift|gavin\n"
	"                        exact (default): p' against the exact "
	"solution, by\n"
	"                        Gauss-Newton from a linear start, records "
	"it cannot\n"
	"                        describe left out; drift: the same with "
	"tau_y\n"
	"                        changing linearly across the window "
	"(tau_y at its\n"
	"                        middle); gavin: the dissertation's "
	"residual (B.36)\n"
	"                        by Nelder-Mead\n",
	dpar, ND, dopts, NULL, opt_duct
};

/* the current window: at most M records */
static struct duct_rec *wrec;
static long *wnum;
static double *wt;
static size_t wlen;
static long wskip;	/* records to pass over before the next window */
static int have_t;

static const char *const duct_methods[] = {
	[DUCT_EXACT] = "exact", [DUCT_GAVIN] = "gavin", [DUCT_DRIFT] = "drift"
};

static int
opt_duct(int c, const char *arg)
{
	switch (c) {
	case OPT_WINDOW:
		window = erk_parse_option_count("--window", arg, 1, 100000000);
		return 0;
	case OPT_STEP:
		step = erk_parse_option_count("--step", arg, 1, 100000000);
		return 0;
	case OPT_METHOD:
		method = erk_keyword("--method", arg, duct_methods,
		    LEN(duct_methods), "exact, drift or gavin");
		return 0;
	}
	return -1;
}

static int
run_duct(int argc, char **argv)
{
	struct erk e;
	struct duct_rec x;
	long pending = 0;	/* records read since the last window */

	erk_init(&e, &dspec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	if (step == 0)
		step = window;
	e.readonly = 1;
	if (!erk_open(&e))
		return erk_close(&e);
	have_t = erk_have(&dpar[D_T]);
	if (!have_t)
		dnames[DO_TF] = dnames[DO_TL] = NULL;
	erk_columns(&e, dnames, NDO);
	wrec = xmalloc((size_t)window * sizeof(*wrec));
	wnum = xmalloc((size_t)window * sizeof(*wnum));
	wt = xmalloc((size_t)window * sizeof(*wt));
	while (erk_next(&e)) {
		x.U = erk_get(&e, &dpar[D_U]);
		x.Q = erk_get(&e, &dpar[D_Q]);
		x.dpdx = erk_get(&e, &dpar[D_DPDX]);
		x.h = erk_get(&e, &dpar[D_H]);
		x.b = erk_get(&e, &dpar[D_B]);
		if (have_t)
			wt[wlen] = erk_get(&e, &dpar[D_T]);
		if (erk_failed(&e) || wskip > 0) {
			if (!erk_failed(&e))
				wskip--;
			erk_emit(&e);	/* a bad one stops us, or is skipped */
			continue;
		}
		wrec[wlen] = x;
		wnum[wlen] = e.nrec;
		wlen++;
		pending++;
		erk_emit(&e);
		if (wlen == (size_t)window) {
			duct_window(&e, wlen);
			pending = 0;
		}
	}
	/* the records no window has covered yet: a last, shorter one */
	if (pending > 0 && wlen > 0)
		duct_window(&e, wlen);
	free(wrec);
	free(wnum);
	free(wt);
	return erk_close(&e);
}

/* Fit the n records in the window, write its row, move on by --step. */
static void
duct_window(struct erk *e, size_t n)
{
	struct duct_fit f;
	size_t k;

	duct_fit(wrec, n, method, &f);
	erk_count(e, DO_IF, wnum[0]);
	erk_count(e, DO_IL, wnum[n - 1]);
	if (have_t) {
		erk_num(e, DO_TF, wt[0]);
		erk_num(e, DO_TL, wt[n - 1]);
	}
	erk_num_or_empty(e, DO_TAU, f.tau_y);
	erk_num_or_empty(e, DO_ETA, f.eta);
	erk_num_or_empty(e, DO_SETAU, f.se_tau_y);
	erk_num_or_empty(e, DO_SEETA, f.se_eta);
	erk_num_or_empty(e, DO_RMS, f.rms);
	erk_count(e, DO_N, (long)f.nused);
	erk_str(e, DO_STATUS, duct_status_name(f.status));
	erk_row(e);
	if ((size_t)step >= n) {
		wskip = step - (long)n;
		wlen = 0;
		return;
	}
	k = (size_t)step;
	memmove(wrec, wrec + k, (n - k) * sizeof(*wrec));
	memmove(wnum, wnum + k, (n - k) * sizeof(*wnum));
	memmove(wt, wt + k, (n - k) * sizeof(*wt));
	wlen = n - k;
}

/* ---- groups and fields (rheometer, device) ---- */

/* groups (by label) and their fields, in order of first appearance */
struct field {
	double E;
	struct bingham_acc acc;
	struct hb_acc hb;		/* --fluid herschel-bulkley */
	struct ident_lsq dev;
	size_t next;		/* the group's next field, or 0 */
};
struct group {
	const char *label;	/* glabels.s[its index] */
	size_t first, last;	/* fields (index + 1), 0: none */
};
static struct labels glabels;
static struct group *groups;
static size_t ngroups;
static struct field *fields;
static size_t nfields;
/* the rate window of every field's sums (rheometer --rate-min, --rate-max) */
static double rate_min = 0, rate_max = INFINITY;

static size_t
find_group(const char *s, size_t len)
{
	size_t i;
	int added;

	i = labels_index(&glabels, s, len, &added);
	if (added) {
		groups = xrealloc(groups, glabels.n * sizeof(*groups));
		groups[i].label = glabels.s[i];
		groups[i].first = groups[i].last = 0;
		ngroups = glabels.n;
	}
	return i;
}

/* the field E of group g, made on first sight */
static size_t
find_field(size_t g, double E)
{
	size_t i;

	for (i = groups[g].first; i != 0; i = fields[i - 1].next)
		if (fields[i - 1].E == E)
			return i - 1;
	if ((nfields & (nfields - 1)) == 0)	/* doubling: 0, 1, 2, 4, ... */
		fields = xrealloc(fields, (nfields ? 2 * nfields : 1) *
		    sizeof(*fields));
	memset(&fields[nfields], 0, sizeof(fields[nfields]));
	fields[nfields].E = E;
	bingham_init(&fields[nfields].acc, rate_min, rate_max);
	hb_acc_init(&fields[nfields].hb, rate_min, rate_max);
	ident_lsq_init(&fields[nfields].dev, 3);
	if (groups[g].last)
		fields[groups[g].last - 1].next = nfields + 1;
	else
		groups[g].first = nfields + 1;
	groups[g].last = nfields + 1;
	return nfields++;
}

static void
free_groups(void)
{
	size_t i;

	labels_free(&glabels);
	for (i = 0; i < nfields; i++)
		hb_acc_free(&fields[i].hb);
	free(groups);
	free(fields);
}

/* ---- rheometer ---- */


enum { R_E, R_RATE, R_STRESS, R_GROUP, NR };
static struct erk_param rpar[NR] = {
	PARAM("E", DIM_FIELD, PAR_USED | PAR_REQUIRED, 0, "field"),
	PARAM("rate", DIM_RATE, PAR_USED | PAR_REQUIRED, 0, "shear rate"),
	PARAM("stress", DIM_PRESSURE, PAR_USED | PAR_REQUIRED, 0,
	    "shear stress"),
	PARAM("group", DIM_ONE, PAR_NOOPTION, 0,
	    "the column named by --by (text)"),
};

enum { RO_G, RO_E, RO_TAU, RO_ETA, RO_R2, RO_N, RO_STATUS, NRO };
static const char *rnames[NRO] = {
	NULL, "E", "tau_y", "eta", "r2", "n", "status"
};
enum { PO_G, PO_ALPHA, PO_BETA, PO_SEA, PO_SEB, PO_R2, PO_N, PO_STATUS,
	NPO };
static const char *pnames[NPO] = {
	NULL, "alpha", "beta", "se_alpha", "se_beta", "r2", "n", "status"
};

/* --fluid herschel-bulkley: tau_y, K, n per curve beside the Bingham fit */
enum { HO_G, HO_E, HO_TAU, HO_K, HO_N, HO_SETAU, HO_SEK, HO_SEN, HO_R2,
	HO_BTAU, HO_BETA, HO_BR2, HO_COUNT, HO_STATUS, NHO };
static const char *hnames[NHO] = {
	NULL, "E", "tau_y", "K", "n", "se_tau_y", "se_K", "se_n", "r2",
	"tau_y_bingham", "eta_bingham", "r2_bingham", "count", "status"
};
static int rheo_hb;

static int yield_mean, power_law;
static const char *bycol;

static const struct option ropts[] = {
	{ "rate-min", required_argument, NULL, OPT_RATE_MIN },
	{ "rate-max", required_argument, NULL, OPT_RATE_MAX },
	{ "yield", required_argument, NULL, OPT_YIELD },
	{ "power-law", no_argument, NULL, OPT_POWER },
	{ "by", required_argument, NULL, OPT_BY },
	{ "fluid", required_argument, NULL, OPT_FLUID },
	{ NULL, 0, NULL, 0 }
};

static const struct erk_spec rspec = {
	"erident",
	"usage: erident rheometer [--by COL] [--rate-min G] [--rate-max G]\n"
	"       [--yield fit|mean] [--power-law] [options] < records\n"
	"       erident rheometer --fluid herschel-bulkley [options] < records",
	"Bingham parameters of rheometer flow curves (columns E, rate, "
	"stress):\none row per group and field with tau_y, eta, r2 and the "
	"number of\nrecords used; with --power-law one row per group with "
	"tau_y = alpha E^beta\nfitted by nonlinear least squares over the "
	"non-zero fields.",
	"  --by COL              group the records by the text of column COL "
	"(a\n"
	"                        sample), as well as by field\n"
	"  --rate-min G, --rate-max G\n"
	"                        use the records with G_min <= |rate| <= "
	"G_max (1/s;\n"
	"                        default all but rate = 0)\n"
	"  --yield fit|mean      fit (default): the Bingham line stress = "
	"tau_y +\n"
	"                        eta rate; mean: tau_y is the mean stress "
	"over the\n"
	"                        range (the dissertation's definition)\n"
	"  --power-law           one row per group: alpha, beta of tau_y = "
	"alpha E^beta\n"
	"  --fluid herschel-bulkley\n"
	"                        per group and field tau_y, K, n of stress = "
	"tau_y +\n"
	"                        K rate^n with standard errors, beside the "
	"Bingham\n"
	"                        fit (tau_y_bingham, eta_bingham, r2_bingham); "
	"with\n"
	"                        the power law, alpha and beta of the "
	"Herschel-Bulkley\n"
	"                        tau_y\n",
	rpar, NR, ropts, NULL, opt_rheo
};


static const char *const yields[] = { "fit", "mean" };
static const char *const rheo_fluids[] = { "bingham", "herschel-bulkley" };

static int
opt_rheo(int c, const char *arg)
{
	switch (c) {
	case OPT_RATE_MIN:
	case OPT_RATE_MAX: {
		const char *n = c == OPT_RATE_MIN ? "--rate-min" : "--rate-max";
		double x = erk_parse_option_number(n, arg);

		if (!(x >= 0))
			erk_usage("%s: must be >= 0: '%s'", n, arg);
		*(c == OPT_RATE_MIN ? &rate_min : &rate_max) = x;
		return 0;
	}
	case OPT_YIELD:
		yield_mean = erk_keyword("--yield", arg, yields, LEN(yields),
		    NULL);
		return 0;
	case OPT_POWER:
		power_law = 1;
		return 0;
	case OPT_BY:
		bycol = erk_option_column("--by", arg);
		return 0;
	case OPT_FLUID:
		rheo_hb = erk_keyword("--fluid", arg, rheo_fluids,
		    LEN(rheo_fluids), NULL);
		return 0;
	}
	return -1;
}


/*
 * One field's fit: its IDENT_* code and yield stress *tau_y, and its row
 * unless --power-law.
 */
typedef int field_fit(struct erk *, const char *, const struct field *,
    double *);

/*
 * The fits of every group and field, or with --power-law a row per group:
 * the power law of the fields' yield stresses, judged (power_law_judge())
 * when judge is set.
 */
static void
rheo_groups(struct erk *e, field_fit *fit, int judge)
{
	struct power_fit p;
	double *E, *ty, t;
	size_t g, i, n;
	int r;

	E = xmalloc((nfields + 1) * sizeof(*E));
	ty = xmalloc((nfields + 1) * sizeof(*ty));
	for (g = 0; g < ngroups; g++) {
		n = 0;
		for (i = groups[g].first; i != 0; i = fields[i - 1].next) {
			r = fit(e, groups[g].label, &fields[i - 1], &t);
			if (power_law && r == IDENT_OK) {
				E[n] = fields[i - 1].E;
				ty[n++] = t;
			}
		}
		if (!power_law)
			continue;
		r = power_law_fit(E, ty, n, &p);
		erk_str(e, PO_G, groups[g].label);
		erk_num_or_empty(e, PO_ALPHA, p.alpha);
		erk_num_or_empty(e, PO_BETA, p.beta);
		erk_num_or_empty(e, PO_SEA, p.se_alpha);
		erk_num_or_empty(e, PO_SEB, p.se_beta);
		erk_num_or_empty(e, PO_R2, p.r2);
		erk_count(e, PO_N, (long)p.n);
		erk_str(e, PO_STATUS, r != IDENT_OK ? ident_strerror(r) : judge ?
		    power_status_name(power_law_judge(&p)) : "ok");
		erk_row(e);
	}
	free(E);
	free(ty);
}

/* the Bingham line of a field */
static int
fit_bingham(struct erk *e, const char *label, const struct field *fl,
    double *tau_y)
{
	struct bingham_fit b;
	int r;

	r = bingham_fit(&fl->acc, yield_mean, &b);
	*tau_y = b.tau_y;
	if (power_law)
		return r;
	erk_str(e, RO_G, label);
	erk_num(e, RO_E, fl->E);
	erk_num_or_empty(e, RO_TAU, b.tau_y);
	erk_num_or_empty(e, RO_ETA, b.eta);
	erk_num_or_empty(e, RO_R2, b.r2);
	erk_count(e, RO_N, b.n);
	erk_str(e, RO_STATUS, r == IDENT_OK ? "ok" : ident_strerror(r));
	erk_row(e);
	return r;
}

static void
rheo_rows(struct erk *e)
{
	rheo_groups(e, fit_bingham, 1);
}

/* --fluid herschel-bulkley: tau_y, K, n beside the Bingham line */
static int
fit_hb(struct erk *e, const char *label, const struct field *fl,
    double *tau_y)
{
	struct bingham_fit b;
	struct hb_fit h;
	int r;

	r = hb_fit(&fl->hb, &h);
	*tau_y = h.tau_y;
	if (power_law)
		return r;
	/* a failed Bingham fit is NAN: empty */
	bingham_fit(&fl->acc, yield_mean, &b);
	erk_str(e, HO_G, label);
	erk_num(e, HO_E, fl->E);
	erk_num_or_empty(e, HO_TAU, h.tau_y);
	erk_num_or_empty(e, HO_K, h.K);
	erk_num_or_empty(e, HO_N, h.n);
	erk_num_or_empty(e, HO_SETAU, h.se_tau_y);
	erk_num_or_empty(e, HO_SEK, h.se_K);
	erk_num_or_empty(e, HO_SEN, h.se_n);
	erk_num_or_empty(e, HO_R2, h.r2);
	erk_num_or_empty(e, HO_BTAU, b.tau_y);
	erk_num_or_empty(e, HO_BETA, b.eta);
	erk_num_or_empty(e, HO_BR2, b.r2);
	erk_count(e, HO_COUNT, h.count);
	erk_str(e, HO_STATUS, r != IDENT_OK ? ident_strerror(r) :
	    h.n_at_bound ? "n at the end of its range [0.02, 5]" : "ok");
	erk_row(e);
	return r;
}

/* --fluid herschel-bulkley: a row per group and field, or the power law
 * of the Herschel-Bulkley yield stresses */
static void
rheo_rows_hb(struct erk *e)
{
	rheo_groups(e, fit_hb, 0);
}

static int
run_rheometer(int argc, char **argv)
{
	struct erk e;
	const char *s;
	double E, rate, stress;
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ];
	size_t len, g;

	erk_init(&e, &rspec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	if (rate_min > rate_max)
		erk_usage("--rate-min %s is above --rate-max %s",
		    num_str(rate_min, b1), num_str(rate_max, b2));
	if (bycol) {
		rpar[R_GROUP].colname = bycol;
		rpar[R_GROUP].flags |= PAR_USED | PAR_REQUIRED;
		rnames[RO_G] = pnames[PO_G] = hnames[HO_G] = bycol;
	}
	e.readonly = 1;
	if (!erk_open(&e))
		return erk_close(&e);
	if (bycol && rpar[R_GROUP].col >= 0 && rpar[R_GROUP].col ==
	    rpar[R_E].col)
		erk_usage("--by %s: that is the field's column, by which the "
		    "records are grouped anyway; --by names another (a "
		    "sample's)", bycol);
	if (power_law)
		erk_columns(&e, pnames, NPO);
	else if (rheo_hb)
		erk_columns(&e, hnames, NHO);
	else
		erk_columns(&e, rnames, NRO);
	while (erk_next(&e)) {
		E = erk_get(&e, &rpar[R_E]);
		rate = erk_get(&e, &rpar[R_RATE]);
		stress = erk_get(&e, &rpar[R_STRESS]);
		if (!erk_failed(&e)) {
			s = erk_text(&e, &rpar[R_GROUP], &len);
			g = find_group(s, len);
			g = find_field(g, E);	/* may move fields */
			bingham_add(&fields[g].acc, rate, stress);
			if (rheo_hb)
				hb_acc_add(&fields[g].hb, rate, stress);
		}
		erk_emit(&e);
	}
	if (rheo_hb)
		rheo_rows_hb(&e);
	else
		rheo_rows(&e);
	free_groups();
	return erk_close(&e);
}

/* ---- device ---- */

enum { V_V, V_F, V_E, NV };
static struct erk_param vpar[NV] = {
	PARAM("v", DIM_VELOCITY, PAR_USED | PAR_REQUIRED, 0, "velocity"),
	PARAM("f", DIM_FORCE, PAR_USED | PAR_REQUIRED, 0, "force"),
	PARAM("E", DIM_FIELD, PAR_USED, 0, "field or coil current "
	    "(default 0: one fit)"),
};

enum { VO_E, VO_FY, VO_C, VO_OFF, VO_R2, VO_N, VO_STATUS, NVO };
static const char *vnames[NVO] = {
	"E", "fy", "c", "f_offset", "r2", "n", "status"
};

static double deadband;

static const struct option vopts[] = {
	{ "deadband", required_argument, NULL, OPT_DEADBAND },
	{ NULL, 0, NULL, 0 }
};

static const struct erk_spec vspec = {
	"erident",
	"usage: erident device [--deadband V] [options] < records",
	"Stanway's parametric damper model f = fy sgn(v) + c v + f_offset "
	"(Coulomb\nfriction plus viscous damping) by least squares, one row "
	"per value of E\n(field or coil current) in order of first "
	"appearance.",
	"  --deadband V          leave out the records with |v| <= V (m/s; "
	"default 0,\n"
	"                        which leaves out only v = 0): the "
	"pre-yield part of\n"
	"                        the loop, which the model does not "
	"describe\n",
	vpar, NV, vopts, NULL, opt_device
};

static int
opt_device(int c, const char *arg)
{
	if (c == OPT_DEADBAND) {
		deadband = erk_option_real("--deadband", arg, 0, DBL_MAX,
		    "a speed >= 0 (m/s)");
		return 0;
	}
	return -1;
}

static int
run_device(int argc, char **argv)
{
	struct erk e;
	struct device_fit d;
	double v, f, E;
	size_t i;
	int r;

	erk_init(&e, &vspec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	e.readonly = 1;
	if (!erk_open(&e))
		return erk_close(&e);
	erk_columns(&e, vnames, NVO);
	find_group("", 0);
	while (erk_next(&e)) {
		v = erk_get(&e, &vpar[V_V]);
		f = erk_get(&e, &vpar[V_F]);
		E = erk_get(&e, &vpar[V_E]);
		if (!erk_failed(&e)) {
			i = find_field(0, E);
			if (fabs(v) > deadband)
				device_add(&fields[i].dev, v, f);
		}
		erk_emit(&e);
	}
	for (i = groups[0].first; i != 0; i = fields[i - 1].next) {
		r = device_fit(&fields[i - 1].dev, &d);
		erk_num(&e, VO_E, fields[i - 1].E);
		erk_num_or_empty(&e, VO_FY, d.fy);
		erk_num_or_empty(&e, VO_C, d.c);
		erk_num_or_empty(&e, VO_OFF, d.f_offset);
		erk_num_or_empty(&e, VO_R2, d.r2);
		erk_count(&e, VO_N, d.n);
		erk_str(&e, VO_STATUS, r == IDENT_OK ? "ok" :
		    ident_strerror(r));
		erk_row(&e);
	}
	free_groups();
	return erk_close(&e);
}

/* ---- hysteresis ---- */

enum { H_T, H_X, H_V, H_F, NHFIX };
#define NHMAX (NHFIX + 1)
static struct erk_param hpar[NHMAX] = {
	PARAM("t", DIM_TIME, PAR_USED | PAR_REQUIRED | PAR_NOOPTION, 0,
	    "time; where it goes back a new test starts"),
	PARAM("x", DIM_LENGTH, PAR_USED | PAR_REQUIRED | PAR_NOOPTION, 0,
	    "displacement"),
	PARAM("v", DIM_VELOCITY, PAR_USED | PAR_NOOPTION, 0,
	    "velocity (derived from t and x when there is no v column)"),
	PARAM("f", DIM_FORCE, PAR_USED | PAR_REQUIRED | PAR_NOOPTION, 0,
	    "measured force"),
};
static size_t nhpar = NHFIX;
static int h_u = -1;		/* the control's parameter */

enum { YO_NAME, YO_VALUE, YO_SE, NYO };
static const char *ynames[NYO] = { "name", "value", "se" };

enum { OPT_MODEL = 600, OPT_CONTROL, OPT_ORDER, OPT_LAG, OPT_FIX,
	OPT_START, OPT_BOUND, OPT_STARTS, OPT_MAXITER, OPT_THREADS,
	OPT_HMAX, OPT_HWINDOW, OPT_VARY };

static const struct option hopts[] = {
	{ "model", required_argument, NULL, OPT_MODEL },
	{ "control", required_argument, NULL, OPT_CONTROL },
	{ "order", required_argument, NULL, OPT_ORDER },
	{ "lag", required_argument, NULL, OPT_LAG },
	{ "fix", required_argument, NULL, OPT_FIX },
	{ "start", required_argument, NULL, OPT_START },
	{ "bound", required_argument, NULL, OPT_BOUND },
	{ "starts", required_argument, NULL, OPT_STARTS },
	{ "maxiter", required_argument, NULL, OPT_MAXITER },
	{ "threads", required_argument, NULL, OPT_THREADS },
	{ "hmax", required_argument, NULL, OPT_HMAX },
	{ "window", required_argument, NULL, OPT_HWINDOW },
	{ "vary", required_argument, NULL, OPT_VARY },
	{ NULL, 0, NULL, 0 }
};

static int hkind = HYS_SPENCER, horder = 1, hstarts = 1, hmaxiter = 100;
static int hthreads = 2, hwindow = 1;
static double hlag = NAN, hhmax;	/* hlag: NAN fit or none by rule */
static const char *hcontrol, *hout, *hfix, *hstart, *hbound, *hvary;

static size_t	hys_declare(const char *const *);
/* the option that chooses a quantity: see hys_declare() */
static const int hearly[] = { OPT_CONTROL, 0 };

static const struct erk_spec hspec = {
	"erident",
	"usage: erident hysteresis --control COL|none [--model bouc-wen|spencer]"
	"\n       [--order 1|2] [--lag RATE|none|fit] [-o FILE] [options] < "
	"records",
	"A hysteretic device model fitted to force records (t, x, v or derived,"
	"\nf, and the control): Bouc-Wen (Wen 1976) or Spencer's modified "
	"Bouc-Wen\n(Spencer et al. 1997), alpha, c0 (and c1) polynomials in the "
	"control through\nits first-order lag, by Levenberg-Marquardt with "
	"exact sensitivities.\nWrites the model file (stdout, or -o FILE; then "
	"stdout gets a table of the\nfitted values and standard errors).",
	"  --model M             bouc-wen or spencer (default spencer)\n"
	"  --control COL         the control column (I, u, E, ...), or none\n"
	"  --order N             alpha, c0, c1 of degree N in the control (1 "
	"or 2;\n"
	"                        default 1)\n"
	"  --vary LIST           the parameters that depend on the control "
	"(default\n"
	"                        alpha,c0 and c1 for Spencer; gamma follows A "
	"and beta)\n"
	"  --lag R               the control's lag rate eta (1/s), none, or fit"
	"\n"
	"                        (default: fit when the control changes within "
	"a test)\n"
	"  --fix LIST            NAME=VALUE,...: coefficients held (alpha, "
	"alpha_1,\n"
	"                        alpha_2, c0, ..., k0, k1, f0, beta, A, n, eta)"
	"\n"
	"  --start LIST          NAME=VALUE,...: starting values\n"
	"  --bound LIST          NAME=LO:HI,...: bounds\n"
	"  --starts N            the best N starting points run on (1 to 3;\n"
	"                        default 1)\n"
	"  --maxiter N           iterations at most (default 100)\n"
	"  --threads N           threads (1 to 16; default 2)\n"
	"  --hmax S              longest RK4 sub-step (s; default: from the "
	"stiffness)\n"
	"  --window W            records each side to derive v (default 1)\n"
	"  -o FILE               write the model to FILE\n",
	hpar, NHFIX, hopts, "o:", opt_hys
};

/* the control's column, a quantity unless --control none */
static size_t
hys_declare(const char *const *val)
{
	hcontrol = val[0];
	nhpar = NHFIX;
	h_u = -1;
	if (hcontrol != NULL && strcmp(hcontrol, "none") != 0)
		h_u = erk_param_add(hpar, &nhpar, NHMAX, hcontrol,
		    PAR_REQUIRED | PAR_NOOPTION,
		    "the control (--control)");
	return nhpar;
}

static int
opt_hys(int c, const char *arg)
{
	switch (c) {
	case OPT_MODEL:
		hkind = erk_keyword("--model", arg, hys_kind_names,
		    LEN(hys_kind_names), NULL);
		return 0;
	case OPT_CONTROL:
		return 0;	/* read by hys_declare() */
	case OPT_ORDER:
		horder = (int)erk_parse_option_count("--order", arg, 1, 2);
		return 0;
	case OPT_LAG:
		if (strcmp(arg, "none") == 0)
			hlag = INFINITY;
		else if (strcmp(arg, "fit") == 0)
			hlag = -1;
		else {
			hlag = erk_option_real("--lag", arg, DBL_TRUE_MIN,
			    DBL_MAX, "a rate > 0 (1/s), none or fit");
		}
		return 0;
	case OPT_FIX:
		hfix = arg;
		return 0;
	case OPT_START:
		hstart = arg;
		return 0;
	case OPT_BOUND:
		hbound = arg;
		return 0;
	case OPT_STARTS:
		hstarts = (int)erk_parse_option_count("--starts", arg, 1, 3);
		return 0;
	case OPT_MAXITER:
		hmaxiter = (int)erk_parse_option_count("--maxiter", arg, 1,
		    100000);
		return 0;
	case OPT_THREADS:
		hthreads = (int)erk_parse_option_count("--threads", arg, 1, 16);
		return 0;
	case OPT_HMAX:
		hhmax = erk_option_real("--hmax", arg, DBL_TRUE_MIN, DBL_MAX,
		    "a time > 0 (s)");
		return 0;
	case OPT_VARY:
		hvary = arg;
		return 0;
	case OPT_HWINDOW:
		hwindow = (int)erk_parse_option_count("--window", arg, 1, 64);
		return 0;
	case 'o':
		hout = arg;
		return 0;
	}
	return -1;
}

/*
 * --fix, --start, --bound: NAME=VALUE (or NAME=LO:HI) items into the fit
 * (what = 'f', 's' or 'b').
 */
static void
hys_items(struct hys_fit *F, const char *list, int what)
{
	const char *opt = what == 'f' ? "--fix" : what == 's' ? "--start" :
	    "--bound";
	char *s = xstrdup(list), *rest = s, *item, *eq, *colon;
	double a, b = 0;
	int j, k;

	while ((item = opt_item(&rest, OPT_SKIP_EMPTY)) != NULL) {
		if ((eq = opt_value(item)) == NULL)
			erk_usage("%s: NAME=%s, not '%s'", opt, what == 'b' ?
			    "LO:HI" : "VALUE", item);
		if (hys_coef_lookup(item, &j, &k) != 0)
			erk_usage("%s: no coefficient '%s' (alpha, alpha_1, "
			    "alpha_2, c0, c1, k0, k1, f0, gamma, beta, A, n, "
			    "eta)", opt, item);
		if (what == 'b') {
			if ((colon = strchr(eq, ':')) == NULL)
				erk_usage("--bound: NAME=LO:HI, not '%s'", eq);
			*colon++ = '\0';
			a = erk_parse_option_number("--bound", eq);
			b = erk_parse_option_number("--bound", colon);
			if (!(a <= b))
				erk_usage("--bound: %s: LO must not exceed HI",
				    item);
		} else
			a = erk_parse_option_number(opt, eq);
		if (j < 0) {
			if (what == 'b') {
				F->eta_lo = a;
				F->eta_hi = b;
			} else {
				if (!(a > 0))
					erk_usage("%s: eta must be > 0", opt);
				F->m.eta = a;
				if (what == 'f')
					F->fit_eta = 0;
			}
			continue;
		}
		if (j == HP_GAMMA && F->normalise && what != 'b')
			erk_usage("%s: gamma follows A - beta (z normalised); "
			    "set A and beta", opt);
		if (what == 'b') {
			F->lo[j][k] = a;
			F->hi[j][k] = b;
		} else {
			F->m.p[j][k] = a;
			F->given[j][k] = 1;
			if (what == 'f')
				F->free[j][k] = 0;
		}
	}
	free(s);
}

/* --vary: the parameters whose coefficients of u (to the order) are
 * fitted; the others constant */
static void
hys_vary(struct hys_fit *F, const char *list, int order)
{
	char *s = xstrdup(list), *rest = s, *item;
	int j, k;

	for (j = 0; j < HYS_NP; j++)
		for (k = 1; k < 3; k++)
			F->free[j][k] = 0;
	while ((item = opt_item(&rest, OPT_SKIP_EMPTY)) != NULL) {
		if (hys_coef_lookup(item, &j, &k) != 0 || j < 0 || k != 0)
			erk_usage("--vary: no parameter '%s' (alpha, c0, c1, k0, "
			    "k1, f0, beta, A, n)", item);
		if (j == HP_GAMMA)
			erk_usage("--vary: gamma follows A - beta; name A and "
			    "beta");
		if (!F->free[j][0])
			erk_usage("--vary: %s is held (--fix) or not in the %s "
			    "model", item, hys_kind_names[F->m.kind]);
		for (k = 1; k <= order; k++)
			F->free[j][k] = 1;
	}
	free(s);
}

static int
run_hysteresis(int argc, char **argv)
{
	struct erk e;
	struct hys_fit F;
	struct hys_data d;
	double *col[5] = { NULL }, tprev = NAN, val;
	size_t n = 0, cap = 0;
	char err[256], name[32];
	FILE *fp;
	int j, k, hv;

	erk_init_early(&e, &hspec, hearly, hys_declare, argc, argv);
	if (hcontrol == NULL)
		erk_usage("--control COL is needed (or --control none)");
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	e.readonly = 1;
	erk_window(&e, hwindow);
	if (!erk_open(&e))
		die("no records");
	hv = erk_have(&hpar[H_V]);
	while (erk_next(&e)) {
		double t = erk_get(&e, &hpar[H_T]), x = erk_get(&e, &hpar[H_X]);
		double v = hv ? erk_get(&e, &hpar[H_V]) :
		    erk_velocity(&e, &hpar[H_T], &hpar[H_X], hwindow);
		double f = erk_get(&e, &hpar[H_F]);
		double u = h_u >= 0 ? erk_get(&e, &hpar[h_u]) : 0;

		if (!erk_failed(&e) && t == tprev)
			erk_fail(&e, &hpar[H_T], "time does not increase (a "
			    "new test starts where it goes back)");
		if (!erk_failed(&e)) {
			if (n == cap) {
				cap = grow(cap, n + 1, 4096);
				for (j = 0; j < 5; j++)
					col[j] = xrealloc(col[j], cap *
					    sizeof(double));
			}
			col[0][n] = t;
			col[1][n] = x;
			col[2][n] = v;
			col[3][n] = u;
			col[4][n] = f;
			n++;
			tprev = t;
		}
		erk_emit(&e);
	}
	d.n = n;
	d.t = col[0];
	d.x = col[1];
	d.v = col[2];
	d.u = col[3];
	d.f = col[4];
	if (hys_fit_defaults(&F, hkind, horder, &d, err, sizeof err) != 0)
		die("%s", err);
	F.starts = hstarts;
	F.maxiter = hmaxiter;
	F.threads = hthreads;
	F.m.hmax = hhmax;
	if (!isnan(hlag)) {
		if (hlag < 0) {
			if (h_u < 0)
				erk_usage("--lag fit needs a control");
			F.fit_eta = 1;
			F.m.eta = 100;
			F.eta_lo = 1;
			F.eta_hi = 1e5;
		} else {
			F.fit_eta = 0;
			F.m.eta = hlag;
		}
	}
	if (hstart)
		hys_items(&F, hstart, 's');
	if (hfix)
		hys_items(&F, hfix, 'f');
	if (hvary) {
		if (h_u < 0)
			erk_usage("--vary needs a control");
		/* the defaults' order: 0 when the control has one value */
		hys_vary(&F, hvary, F.free[HP_ALPHA][1] ? horder : 0);
	}
	if (hbound)
		hys_items(&F, hbound, 'b');
	if (hys_fit_run(&d, &F, err, sizeof err) != 0)
		die("%s", err);
	if (!F.converged)
		warnx("the fit did not converge in --maxiter %d iterations",
		    F.maxiter);
	fp = stdout;
	if (hout != NULL && strcmp(hout, "-") != 0 &&
	    (fp = fopen(hout, "w")) == NULL)
		die("%s: %s", hout, strerror(errno));
	if (hys_model_write(fp, &F.m, h_u >= 0 ? hcontrol : "none", &F) != 0 ||
	    (fp != stdout && fclose(fp) != 0))
		die("%s: write error", hout ? hout : "stdout");
	if (fp != stdout) {
		/* the table of fitted values */
		erk_columns(&e, ynames, NYO);
		for (j = -1; j < HYS_NP; j++)
			for (k = 0; k < 3; k++) {
				if (j < 0 ? !F.fit_eta || k > 0 :
				    !F.free[j][k] && !(F.normalise &&
				    j == HP_GAMMA && (F.free[HP_A][k] ||
				    F.free[HP_BETA][k])))
					continue;
				snprintf(name, sizeof name, "%s%s", j < 0 ?
				    "eta" : hys_param_names[j], k == 0 ? "" :
				    k == 1 ? "_1" : "_2");
				val = j < 0 ? F.m.eta : F.m.p[j][k];
				erk_str(&e, YO_NAME, name);
				erk_num(&e, YO_VALUE, val);
				erk_num_or_empty(&e, YO_SE, j < 0 ? F.se_eta :
				    F.se[j][k]);
				erk_row(&e);
			}
		erk_str(&e, YO_NAME, "e");
		erk_num(&e, YO_VALUE, F.e);
		erk_num_or_empty(&e, YO_SE, NAN);
		erk_row(&e);
		erk_str(&e, YO_NAME, "rms");
		erk_num(&e, YO_VALUE, F.rms);
		erk_num_or_empty(&e, YO_SE, NAN);
		erk_row(&e);
		erk_str(&e, YO_NAME, "records");
		erk_count(&e, YO_VALUE, (double)F.n);
		erk_num_or_empty(&e, YO_SE, NAN);
		erk_row(&e);
		erk_str(&e, YO_NAME, "tests");
		erk_count(&e, YO_VALUE, (double)F.ntests);
		erk_num_or_empty(&e, YO_SE, NAN);
		erk_row(&e);
	}
	for (j = 0; j < 5; j++)
		free(col[j]);
	return erk_close(&e);
}
