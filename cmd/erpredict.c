/*
 * erpredict: apply an erfit model to new records.  Forward: the model's
 * target (f_hat) and the residual where the record has the target; or a
 * summary of the errors, overall or per group.  Inverse: the field needed
 * for a wanted force, held within the field's limits with the forward
 * model.  Surfaces: the model on a grid over its bounds, as gnuplot splot
 * blocks.  Records outside the model's bounds are evaluated at the bound
 * and counted, never extrapolated.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "erk.h"
#include "hysfile.h"
#include "hysteresis.h"
#include "lagvar.h"
#include "num.h"
#include "opt.h"
#include "util.h"

#define MAXPAR	(2 * CHEB_MAXVAR + 6)

static struct erk_param par[MAXPAR];
static size_t npar;

static struct cheb_model model, fwd;	/* -m, and --forward */
static const char *model_path, *fwd_path;
static int summary, strict_bounds, refine, window = 1, gridn[2];
static const char *summary_by;
static double emin = NAN, emax = NAN;
static char *at_list;

/* where each model variable comes from */
static int vpar[CHEB_MAXVAR];	/* its parameter */
static int fvpar[CHEB_MAXVAR];	/* --forward's variables */
static int p_target = -1, p_t = -1, p_x = -1, p_group = -1;
static long nclamped;		/* records taken at the bounds */
static int derive = -1;		/* the model variable derived from t, x */
/* lagged variables, lag(COL,RATE): u_f of column COL along t, recomputed
   here record by record as erfit computed them */
static struct lagvar lagv[CHEB_MAXVAR];
static int islag[CHEB_MAXVAR], nlag, p_lagt = -1;
static double lagval[CHEB_MAXVAR];	/* at the current record */

/* a hysteretic model (erident hysteresis): integrated along the records */
static struct hys_model hmodel;
static struct hys_run hrun;
static char hcontrol[HYS_NAMESZ];
static int hysteretic, state, p_v = -1, p_u = -1;
static double hprev_t = NAN;

enum { OPT_MODEL = 'm', OPT_SUMMARY = 512, OPT_SUMMARY_BY, OPT_STRICT,
	OPT_FORWARD, OPT_EMIN, OPT_EMAX, OPT_GRID, OPT_AT, OPT_WINDOW,
	OPT_REFINE, OPT_STATE };

static const struct option longopts[] = {
	{ "model", required_argument, NULL, OPT_MODEL },
	{ "summary", no_argument, NULL, OPT_SUMMARY },
	{ "summary-by", required_argument, NULL, OPT_SUMMARY_BY },
	{ "strict-bounds", no_argument, NULL, OPT_STRICT },
	{ "forward", required_argument, NULL, OPT_FORWARD },
	{ "emin", required_argument, NULL, OPT_EMIN },
	{ "emax", required_argument, NULL, OPT_EMAX },
	{ "grid", required_argument, NULL, OPT_GRID },
	{ "at", required_argument, NULL, OPT_AT },
	{ "window", required_argument, NULL, OPT_WINDOW },
	{ "refine", no_argument, NULL, OPT_REFINE },
	{ "state", no_argument, NULL, OPT_STATE },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  -m, --model FILE      the model (erfit or erident hysteresis output);\n"
"                        required\n"
"  --summary             instead of the records, one record of n, rmse, e,\n"
"                        max_abs, clamped\n"
"  --summary-by COL      one summary record per value of column COL\n"
"  --strict-bounds       a record outside the model's bounds is an error\n"
"                        (default: evaluated at the bound and counted)\n"
"  --forward FILE        inverse mode: -m is an inverse model E(x, v, |f|),\n"
"                        FILE the forward model f(x, v, E)\n"
"  --emin X, --emax X    inverse mode: the field's limits (default: the\n"
"                        forward model's bounds)\n"
"  --refine              inverse mode: from the inverse model's value,\n"
"                        solve the forward model for the field that gives\n"
"                        the wanted |f| exactly (Brent on [emin, emax])\n"
"  --grid NxM            the model on an N by M grid over the bounds of\n"
"                        its first two variables (gnuplot splot blocks)\n"
"  --at NAME=X,...       --grid: the value of each further variable\n"
"                        (default: the middle of its bounds)\n"
"  --window W            a model variable v missing from the input is\n"
"                        derived from t and x over W records each side\n"
"                        (default: the model's own window, else 1)\n"
"  --state               a hysteretic model: write its state z, y (Spencer)\n"
"                        and the lagged control u_f too\n";

static int	opt(int, const char *);
static size_t	declare(const char *const *);
static void	load(const char *, struct cheb_model *);
static void	setup(void);
static void	check_lags(void);
static void	lag_record(struct erk *);
static void	predict(struct erk *);
static void	hys_setup(void);
static int	run_hys(struct erk *);
static void	predict_hys(struct erk *);
static int	out_of_bounds(struct erk *, const double *);
static void	inverse(struct erk *);
static void	grid(struct erk *);
static void	add_group(const char *, size_t, double, double, int);
static void	write_summary(struct erk *);

/* the options that choose the quantities: see declare() */
static const int early[] = { OPT_MODEL, OPT_FORWARD, OPT_SUMMARY_BY, 0 };

static const struct erk_spec spec = {
	"erpredict",
	"usage: erpredict -m MODEL [options] < records\n"
	"       erpredict -m MODEL --summary[-by COL] [options] < records\n"
	"       erpredict -m INVERSE --forward MODEL [options] < records\n"
	"       erpredict -m MODEL --grid NxM [--at NAME=X,...]",
	"Evaluates a Chebyshev model written by erfit(1), or a hysteretic\n"
	"model written by erident(1) hysteresis along the records, and\n"
	"appends <target>_hat and, where the record has the target, <target>_res\n"
	"(measured minus predicted).  The quantities are the model's variables.",
	options_help, par, 0, longopts, "m:", opt
};

static int
opt(int c, const char *arg)
{
	char *end;
	long n, m;

	switch (c) {
	case OPT_MODEL:
	case OPT_FORWARD:
		return 0;	/* read by declare() */
	case OPT_SUMMARY_BY:
		summary = 1;
		return 0;
	case OPT_SUMMARY:
		summary = 1;
		return 0;
	case OPT_STRICT:
		strict_bounds = 1;
		return 0;
	case OPT_REFINE:
		refine = 1;
		return 0;
	case OPT_STATE:
		state = 1;
		return 0;
	case OPT_EMIN:
		emin = erk_parse_option_number("--emin", arg);
		return 0;
	case OPT_EMAX:
		emax = erk_parse_option_number("--emax", arg);
		return 0;
	case OPT_GRID:
		/* each side through the checked parser: 4294967298x3 is
		   out of range, not 2x3 */
		if ((end = strchr(arg, 'x')) == NULL ||
		    erk_whole(arg, (size_t)(end - arg), 2, 100000, &n) != 0 ||
		    erk_whole(end + 1, strlen(end + 1), 2, 100000,
		    &m) != 0)
			erk_usage("--grid: NxM with N, M from 2 to 1e5, not "
			    "'%s'", arg);
		gridn[0] = (int)n;
		gridn[1] = (int)m;
		return 0;
	case OPT_AT:
		at_list = xstrdup(arg);
		return 0;
	case OPT_WINDOW:
		window = (int)erk_option_whole("--window", arg, 1, 64,
		    "1 to 64 records");
		return 0;
	}
	return -1;
}

static void
load(const char *path, struct cheb_model *m)
{
	char err[256];
	FILE *fp;

	if ((fp = fopen(path, "r")) == NULL)
		die("%s: %s", path, strerror(errno));
	if (hys_file_is_model(fp)) {
		if (m != &model)
			die("%s: a hysteretic model (erident hysteresis), not "
			    "the Chebyshev forward model --forward needs", path);
		if (hys_model_read(fp, &hmodel, hcontrol, sizeof(hcontrol), err,
		    sizeof(err)) != 0)
			die("%s: %s", path, err);
		hysteretic = 1;
		strcpy(model.target, "f");
	} else if (cheb_model_read(fp, m, err, sizeof(err)) != 0)
		die("%s: %s", path, err);
	fclose(fp);
}

/*
 * The quantities this run reads, from the models (val[] of early[]: -m,
 * --forward, --summary-by); from scratch each time (erk_init_early).
 */
static size_t
declare(const char *const *val)
{
	model_path = val[0];
	fwd_path = val[1];
	summary_by = val[2];
	npar = 0;
	nlag = hysteretic = 0;
	window = 1;
	derive = p_target = p_t = p_x = p_group = p_lagt = p_v = p_u = -1;
	memset(islag, 0, sizeof(islag));
	if (model_path)
		load(model_path, &model);
	if (fwd_path)
		load(fwd_path, &fwd);
	if (model_path)
		hysteretic ? hys_setup() : setup();
	return npar;
}

/* The quantities this run reads. */
static void
setup(void)
{
	int d;

	for (d = 0; d < model.nvar; d++) {
		if (lagvar_parse(model.name[d], 0, &lagv[d], NULL, 0) == 1) {
			/* checked when read */
			islag[d] = 1;
			nlag++;
			vpar[d] = erk_param_add(par, &npar, MAXPAR,
			    lagv[d].col, 0, "a lagged quantity");
			continue;
		}
		vpar[d] = erk_param_add(par, &npar, MAXPAR,
		    model.name[d], 0, "a model variable");
		if (strcmp(model.name[d], "v") == 0 ||
		    strcmp(model.name[d], model.derived) == 0)
			derive = d;
	}
	if (derive >= 0) {
		p_t = erk_param_add(par, &npar, MAXPAR,
		    model.dt[0] ? model.dt : "t", PAR_NOOPTION,
		    "time, to derive v when there is no v column");
		p_x = erk_param_add(par, &npar, MAXPAR,
		    model.dx[0] ? model.dx : "x", PAR_NOOPTION,
		    "displacement, to derive v");
		if (model.dwindow > 0)
			window = model.dwindow;
	}
	if (nlag)
		p_lagt = erk_param_add(par, &npar, MAXPAR, "t",
		    PAR_NOOPTION, "time, for the lagged variables");
	if (fwd_path) {
		for (d = 0; d < fwd.nvar; d++)
			fvpar[d] = strcmp(fwd.name[d], model.target) == 0 ? -1 :
			    erk_param_add(par, &npar, MAXPAR,
		    fwd.name[d], 0, "a forward model "
			    "variable");
	} else
		p_target = erk_param_add(par, &npar, MAXPAR,
		    model.target, 0,
		    "the measured target (for residuals and summaries)");
	if (summary_by)
		p_group = erk_param_add(par, &npar, MAXPAR,
		    summary_by, PAR_NOOPTION | PAR_NONFINITE,
		    "the column that groups the summaries");
}

int
main(int argc, char **argv)
{
	struct erk e;
	char name[2][CHEB_NAMESZ + 8];
	const char *outnames[2];
	int d;

	erk_init_early(&e, &spec, early, declare, argc, argv);
	if (model_path == NULL)
		erk_usage("-m MODEL is needed");
	if (hysteretic && (fwd_path || gridn[0] || refine || strict_bounds))
		erk_usage("a hysteretic model goes with none of --forward, "
		    "--grid, --refine, --strict-bounds");
	if (state && !hysteretic)
		erk_usage("--state: for hysteretic models (erident hysteresis) "
		    "only");
	if (hysteretic)
		return run_hys(&e);
	if (fwd_path && (summary || gridn[0]))
		erk_usage("--forward (the inverse) goes with neither --summary "
		    "nor --grid");
	if (fwd_path) {
		for (d = 0; d < fwd.nvar; d++)
			if (fvpar[d] < 0)
				break;
		if (d == fwd.nvar || model.absvar < 0)
			erk_usage("--forward: the forward model must have the "
			    "inverse model's target %s among its variables, "
			    "and -m must be an inverse model", model.target);
		if (isnan(emin))
			emin = fwd.lo[d];
		if (isnan(emax))
			emax = fwd.hi[d];
		if (!(emin <= emax))
			erk_usage("--emin must not exceed --emax");
		for (d = 0; d < fwd.nvar; d++)
			if (strncmp(fwd.name[d], "lag(", 4) == 0)
				break;
		if (nlag || d < fwd.nvar)
			erk_usage("--forward: the inverse of models with "
			    "lagged variables is not provided");
	}
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	if (gridn[0]) {
		grid(&e);
		return erk_close(&e);
	}
	if (derive >= 0)
		erk_window(&e, window);
	e.readonly = summary;
	if (!erk_open(&e)) {
		if (summary)
			write_summary(&e);
		return erk_close(&e);
	}
	check_lags();
	for (d = 0; d < model.nvar; d++)
		if (d != derive && !islag[d] && !erk_have(&par[vpar[d]]))
			erk_missing(&e, par[vpar[d]].colname, "missing column "
			    "%s, a variable of the model",
			    par[vpar[d]].colname);
	if (derive >= 0 && !erk_have(&par[vpar[derive]]) &&
	    (!erk_have(&par[p_t]) || !erk_have(&par[p_x])))
		erk_missing(&e, model.name[derive], "missing column %s (or "
		    "columns %s and %s to derive it)", model.name[derive],
		    par[p_t].name, par[p_x].name);
	if (summary && !erk_have(&par[p_target]))
		erk_missing(&e, par[p_target].colname, "missing column %s "
		    "(--summary needs the measured target)",
		    par[p_target].colname);
	if (p_group >= 0 && !erk_have(&par[p_group]))
		erk_missing(&e, summary_by, "missing column %s (--summary-by)",
		    summary_by);
	snprintf(name[0], sizeof(name[0]), "%s_hat", model.target);
	snprintf(name[1], sizeof(name[1]), "%s_%s", model.target,
	    fwd_path ? "clamp" : "res");
	outnames[0] = name[0];
	outnames[1] = fwd_path || erk_have(&par[p_target]) ? name[1] : NULL;
	if (!summary)
		erk_columns(&e, outnames, 2);
	while (erk_next(&e)) {
		if (nlag)
			lag_record(&e);
		if (fwd_path)
			inverse(&e);
		else
			predict(&e);
		erk_emit(&e);
	}
	if (summary)
		write_summary(&e);
	else if (nclamped > 0)
		warnx("%ld record%s outside the model's bounds, taken at the "
		    "bounds", nclamped, nclamped == 1 ? "" : "s");
	return erk_close(&e);
}

/* The lagged variables need their columns, and t as a column. */
static void
check_lags(void)
{
	int d;

	for (d = 0; d < model.nvar; d++) {
		if (!islag[d])
			continue;
		if (!erk_have(&par[vpar[d]]))
			die("missing column %s, lagged in %s (a variable of the "
			    "model)", par[vpar[d]].colname, model.name[d]);
		if (par[p_lagt].col < 0)
			die("%s needs the time: missing column %s",
			    model.name[d], par[p_lagt].colname);
	}
}

/*
 * The lagged variables at this record, as erfit(1) computes them: in
 * record order, before anything else is read, leaving out a record whose
 * t or lagged columns are bad.
 */
static void
lag_record(struct erk *e)
{
	double t, u[CHEB_MAXVAR];
	int d;

	t = erk_get(e, &par[p_lagt]);
	for (d = 0; d < model.nvar; d++)
		if (islag[d])
			u[d] = erk_get(e, &par[vpar[d]]);
	if (erk_failed(e))
		t = NAN;
	for (d = 0; d < model.nvar; d++)
		if (islag[d])
			lagval[d] = lagvar_next(&lagv[d], t, u[d]);
}

/* A model variable of the current record, derived when asked to be. */
static double
get_var(struct erk *e, int d)
{
	if (islag[d])
		return lagval[d];
	if (d == derive && !erk_have(&par[vpar[d]]))
		return erk_velocity(e, &par[p_t], &par[p_x], window);
	return erk_get(e, &par[vpar[d]]);
}

/*
 * A record outside the model's bounds: taken at the bound and counted, or
 * with --strict-bounds an error naming the first variable outside (then
 * returns 1).
 */
static int
out_of_bounds(struct erk *e, const double *vars)
{
	char lo[NUM_BUFSZ], hi[NUM_BUFSZ];
	double x;
	int d;

	if (!strict_bounds) {
		nclamped++;
		return 0;
	}
	for (d = 0; d < model.nvar - 1; d++) {
		x = d == model.absvar ? fabs(vars[d]) : vars[d];
		if (!(x >= model.lo[d] && x <= model.hi[d]))
			break;
	}
	erk_fail(e, &par[vpar[d]], "%s%soutside the model's bounds [%s, %s]",
	    islag[d] ? model.name[d] : "", islag[d] ? " " : "",
	    num_str(model.lo[d], lo), num_str(model.hi[d], hi));
	return 1;
}

static void
predict(struct erk *e)
{
	double vars[CHEB_MAXVAR], y, f = NAN;
	size_t glen = 0;
	const char *g = "";
	int d, clamped;

	for (d = 0; d < model.nvar; d++)
		vars[d] = get_var(e, d);
	if (erk_have(&par[p_target]))
		f = erk_get(e, &par[p_target]);
	if (erk_failed(e))
		return;
	y = cheb_eval(&model, vars, &clamped);
	if (clamped && out_of_bounds(e, vars))
		return;
	if (!summary) {
		erk_num(e, 0, y);
		if (!isnan(f))
			erk_num(e, 1, f - y);
	} else {
		if (p_group >= 0)
			g = erk_text(e, &par[p_group], &glen);
		add_group(g, glen, f, y, clamped);
	}
}

/*
 * The field for a wanted force (PHYSICS.md section 5.2.2): the inverse
 * model's value, except where the forward model says the wanted |f| is
 * out of reach at this motion: below what emin gives (emin), above what
 * emax gives (emax).
 */
static void
inverse(struct erk *e)
{
	double iv[CHEB_MAXVAR], fv[CHEB_MAXVAR], E, fw;
	int d, fe = -1, cl, status;

	for (d = 0; d < model.nvar; d++)
		iv[d] = get_var(e, d);
	for (d = 0; d < fwd.nvar; d++) {
		int k;

		if (fvpar[d] < 0) {
			fe = d;
			continue;
		}
		/* the same quantity as one of the inverse model's (a derived
		   v included), or one of its own */
		for (k = 0; k < model.nvar && vpar[k] != fvpar[d]; k++)
			;
		fv[d] = k < model.nvar ? iv[k] : erk_get(e, &par[fvpar[d]]);
	}
	if (erk_failed(e))
		return;
	fw = model.absvar >= 0 ? fabs(iv[model.absvar]) : NAN;
	E = cheb_eval(&model, iv, &cl);
	if (cl && out_of_bounds(e, iv))
		return;
	E = cheb_field(&fwd, fv, fe, fw, E, emin, emax, refine, &status, &cl);
	if (cl && out_of_bounds(e, iv))
		return;
	erk_num(e, 0, E);
	erk_str(e, 1, cheb_field_names[status]);
}

/* The model on a grid over the bounds of its first two variables. */
static void
grid(struct erk *e)
{
	const char *names[CHEB_MAXVAR + 1];
	char tname[CHEB_NAMESZ + 8], *rest = at_list, *item, *eq;
	double vars[CHEB_MAXVAR];
	int i, j, d, cl;

	if (model.nvar < 2)
		erk_usage("--grid needs a model of two or more variables");
	for (d = 0; d < model.nvar; d++)
		vars[d] = 0.5 * (model.lo[d] + model.hi[d]);
	/* NAME=X items, lag(u,100)=X one of them */
	while ((item = opt_item(&rest, OPT_PARENS | OPT_SKIP_EMPTY)) != NULL) {
		if ((eq = opt_value(item)) == NULL)
			erk_usage("--at: NAME=X, not '%s'", item);
		for (d = 2; d < model.nvar; d++)
			if (strcmp(model.name[d], item) == 0)
				break;
		if (d == model.nvar)
			erk_usage("--at: '%s' is not a further variable of the "
			    "model", item);
		vars[d] = erk_parse_option_number("--at", eq);
	}
	erk_no_input(e);
	snprintf(tname, sizeof(tname), "%s_hat", model.target);
	names[0] = model.name[0];
	names[1] = model.name[1];
	names[2] = tname;
	erk_columns(e, names, 3);
	for (i = 0; i < gridn[0]; i++) {
		if (i > 0)
			erk_blank(e);
		vars[0] = model.lo[0] + (model.hi[0] - model.lo[0]) * i /
		    (gridn[0] - 1);
		for (j = 0; j < gridn[1]; j++) {
			vars[1] = model.lo[1] + (model.hi[1] - model.lo[1]) *
			    j / (gridn[1] - 1);
			erk_num(e, 0, vars[0]);
			erk_num(e, 1, vars[1]);
			erk_num(e, 2, cheb_eval(&model, vars, &cl));
			erk_row(e);
		}
	}
	free(at_list);
}

/* Error sums per group, in the order the groups first appear. */
struct group {
	double n, sse, sff, maxabs, clamped;
};
static struct group *groups;
static struct labels glabels;

static void
add_group(const char *label, size_t len, double f, double y, int clamped)
{
	struct group *g;
	double r = f - y;
	size_t i;
	int added;

	i = labels_index(&glabels, label, len, &added);
	if (added) {
		groups = xrealloc(groups, glabels.n * sizeof(*groups));
		memset(&groups[i], 0, sizeof(groups[i]));
	}
	g = &groups[i];
	g->n++;
	g->sse += r * r;
	g->sff += f * f;
	if (fabs(r) > g->maxabs)
		g->maxabs = fabs(r);
	g->clamped += clamped;
}

static void
write_summary(struct erk *e)
{
	const char *names[] = { summary_by, "n", "rmse", "e", "max_abs",
		"clamped" };
	size_t i, off = summary_by ? 0 : 1;

	erk_columns(e, names + off, 6 - off);
	for (i = 0; i < glabels.n; i++) {
		struct group *g = &groups[i];

		if (summary_by)
			erk_str(e, 0, glabels.s[i]);
		erk_count(e, 1 - off, g->n);
		erk_num(e, 2 - off, sqrt(g->sse / g->n));
		erk_num(e, 3 - off, cheb_rel_rms(g->sse, g->sff));
		erk_num(e, 4 - off, g->maxabs);
		erk_count(e, 5 - off, g->clamped);
		erk_row(e);
	}
	labels_free(&glabels);
	free(groups);
}

/* The quantities a hysteretic model reads. */
static void
hys_setup(void)
{
	p_t = erk_param_add(par, &npar, MAXPAR, "t", PAR_REQUIRED | PAR_NOOPTION,
	    "time; where it goes back the model's state starts again");
	p_x = erk_param_add(par, &npar, MAXPAR, "x", PAR_REQUIRED | PAR_NOOPTION,
	    "displacement");
	p_v = erk_param_add(par, &npar, MAXPAR, "v", PAR_NOOPTION,
	    "velocity (derived from t and x when there is no v column)");
	if (strcmp(hcontrol, "none") != 0)
		p_u = erk_param_add(par, &npar, MAXPAR, hcontrol, PAR_REQUIRED |
		    PAR_NOOPTION, "the model's control");
	p_target = erk_param_add(par, &npar, MAXPAR, "f", PAR_NOOPTION,
	    "the measured force (for residuals and summaries)");
	if (summary_by)
		p_group = erk_param_add(par, &npar, MAXPAR, summary_by,
		    PAR_NOOPTION | PAR_NONFINITE,
		    "the column that groups the summaries");
}

/* The hysteretic model along the records: its state in record order. */
static int
run_hys(struct erk *e)
{
	const char *outnames[5] = { "f_hat", NULL, NULL, NULL, NULL };
	size_t nout = 1;
	int res;

	hys_run_init(&hrun, &hmodel);
	if (!erk_have(&par[p_v]))
		erk_window(e, window);
	e->readonly = summary;
	if (!erk_open(e)) {
		if (summary)
			write_summary(e);
		return erk_close(e);
	}
	if (summary && !erk_have(&par[p_target]))
		die("--summary needs the measured f column");
	if (p_group >= 0 && !erk_have(&par[p_group]))
		die("missing column %s (--summary-by)", summary_by);
	res = erk_have(&par[p_target]);
	if (res)
		outnames[nout++] = "f_res";
	if (state) {
		outnames[nout++] = "z";
		if (hmodel.kind == HYS_SPENCER)
			outnames[nout++] = "y";
		if (p_u >= 0)
			outnames[nout++] = "u_f";
	}
	if (!summary)
		erk_columns(e, outnames, nout);
	while (erk_next(e)) {
		predict_hys(e);
		erk_emit(e);
	}
	if (summary)
		write_summary(e);
	return erk_close(e);
}

static void
predict_hys(struct erk *e)
{
	double t, x, v, u = 0, f = NAN, y;
	size_t glen = 0, k = 1;
	const char *g = "";

	t = erk_get(e, &par[p_t]);
	x = erk_get(e, &par[p_x]);
	v = erk_have(&par[p_v]) ? erk_get(e, &par[p_v]) :
	    erk_velocity(e, &par[p_t], &par[p_x], window);
	if (p_u >= 0)
		u = erk_get(e, &par[p_u]);
	if (erk_have(&par[p_target]))
		f = erk_get(e, &par[p_target]);
	if (!erk_failed(e) && t == hprev_t)
		erk_fail(e, &par[p_t], "time does not increase (the model's "
		    "state starts again where it goes back)");
	if (erk_failed(e))
		return;
	hprev_t = t;
	y = hys_run_next(&hrun, t, x, v, u);
	if (isnan(y)) {
		erk_fail(e, NULL, "the model's state blew up (a record far "
		    "outside what the model was fitted to?)");
		return;
	}
	if (summary) {
		if (p_group >= 0)
			g = erk_text(e, &par[p_group], &glen);
		add_group(g, glen, f, y, 0);
		return;
	}
	erk_num(e, 0, y);
	if (!isnan(f) || erk_have(&par[p_target]))
		erk_num(e, k++, f - y);
	if (state) {
		erk_num(e, k++, hrun.s[0]);
		if (hmodel.kind == HYS_SPENCER)
			erk_num(e, k++, hrun.s[1]);
		if (p_u >= 0)
			erk_num(e, k++, hrun.uf);
	}
}
