/*
 * ertransient: flow transients in a slit with fixed walls (Gavin 1994,
 * section 3.2; PHYSICS.md section 4).  Per record, the field-off series
 * solution: t_hat = rho h^2/eta and the first times the centre velocity
 * reaches given fractions of its final value, or the velocity profiles at
 * given times (--profile), or the centre velocity's history (--history).
 * With --solve the records are a time history, and an implicit
 * finite-difference solver appends the unknown pressure gradient or flow.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "damper.h"
#include "erk.h"
#include "num.h"
#include "opt.h"
#include "transient.h"
#include "util.h"

enum {
	P_H, P_B, P_ETA, P_RHO, P_U0, P_Q, P_DPDX, P_TAU_Y, P_E, P_ALPHA,
	P_BETA, P_T, NPAR
};

static struct erk_param par[NPAR] = {
	PARAM("h", DIM_LENGTH, PAR_POSITIVE, 0, "gap"),
	PARAM("b", DIM_LENGTH, PAR_POSITIVE, 0, "width (with Q)"),
	PARAM("eta", DIM_VISCOSITY, PAR_POSITIVE, 0, "plastic viscosity"),
	PARAM("rho", DIM_DENSITY, PAR_POSITIVE, 0, "density"),
	PARAM("U0", DIM_VELOCITY, 0, 0, "mean velocity of the final flow"),
	PARAM("Q", DIM_FLOW, 0, 0, "flow rate through the gap"),
	PARAM("dpdx", DIM_PGRAD, 0, 0, "pressure gradient -dp/dx"),
	PARAM("tau_y", DIM_PRESSURE, PAR_NONNEG, 0,
	    "yield stress (--bingham, --solve)"),
	PARAM("E", DIM_FIELD, PAR_NONNEG, 0, "field, for tau_y = alpha E^beta"),
	PARAM("alpha", DIM_PRESSURE, PAR_NONNEG, 0, "tau_y = alpha E^beta"),
	PARAM("beta", DIM_ONE, PAR_POSITIVE, 0, "tau_y = alpha E^beta"),
	PARAM("t", DIM_TIME, PAR_NOOPTION, 0, "time (--solve)"),
};

#define MAXFRAC	32
#define MAXTIMES 256

static double fractions[MAXFRAC] = { 0.707, 0.99 };
static size_t nfrac = 2;
static char fracnames[MAXFRAC + 1][NUM_BUFSZ + 4];
static const char *outnames[MAXFRAC + 1];

static double ptimes[MAXTIMES];	/* --profile */
static size_t nptimes;
static long exponent = 50, points = 50, grid = 400, perdecade = 20;
static double accuracy = 1e-12, tfrom = 1e-4, tto = 1, reg = 1e-5;
static double tol = 1e-5;
static int bingham, same_flow, history, seconds, solve, verbose;
static int exponent_set, law = TR_BIVISCOUS;

enum {
	OPT_EXPONENT = 512, OPT_BINGHAM, OPT_SAME_FLOW, OPT_FRACTIONS,
	OPT_ACCURACY, OPT_PROFILE, OPT_HISTORY, OPT_SECONDS, OPT_FROM, OPT_TO,
	OPT_PERDECADE, OPT_POINTS, OPT_SOLVE, OPT_LAW, OPT_REG, OPT_TOL,
	OPT_GRID, OPT_VERBOSE
};
static const struct option longopts[] = {
	{ "exponent", required_argument, NULL, OPT_EXPONENT },
	{ "bingham", no_argument, NULL, OPT_BINGHAM },
	{ "same-flow", no_argument, NULL, OPT_SAME_FLOW },
	{ "fractions", required_argument, NULL, OPT_FRACTIONS },
	{ "accuracy", required_argument, NULL, OPT_ACCURACY },
	{ "profile", required_argument, NULL, OPT_PROFILE },
	{ "history", no_argument, NULL, OPT_HISTORY },
	{ "seconds", no_argument, NULL, OPT_SECONDS },
	{ "from", required_argument, NULL, OPT_FROM },
	{ "to", required_argument, NULL, OPT_TO },
	{ "per-decade", required_argument, NULL, OPT_PERDECADE },
	{ "points", required_argument, NULL, OPT_POINTS },
	{ "solve", no_argument, NULL, OPT_SOLVE },
	{ "law", required_argument, NULL, OPT_LAW },
	{ "reg", required_argument, NULL, OPT_REG },
	{ "tol", required_argument, NULL, OPT_TOL },
	{ "grid", required_argument, NULL, OPT_GRID },
	{ "verbose", no_argument, NULL, OPT_VERBOSE },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"Field-off series solution (default):\n"
"  --exponent N          start profile (n+1)/n (1 - |2y/h - 1|^n), default 50\n"
"  --bingham             start from the steady Bingham flow (needs tau_y) under\n"
"                        the same pressure gradient\n"
"  --same-flow           with --bingham: the Bingham flow of the same mean\n"
"                        velocity instead (the normalisation of (3.28))\n"
"  --fractions LIST      columns t_F: first time the centre velocity reaches\n"
"                        F of 1.5 U0, 0 < F < 1 (default 0.707,0.99)\n"
"  --accuracy EPS        series error bound, in units of U0 (default 1e-12)\n"
"  --profile TIMES       velocity across the gap at these times (units of\n"
"                        t_hat, or s with --seconds): columns t, t_rel, y, u,\n"
"                        a gnuplot block per time\n"
"  --points N            intervals across the gap for --profile (default 50)\n"
"  --history             centre velocity on a log grid: t, t_rel, u_c, frac\n"
"  --from T, --to T      its range (default 1e-4 to 1 t_hat)\n"
"  --per-decade N        its density (default 20)\n"
"  --seconds             the times of --profile, --from, --to are in s\n"
"  --verbose             report series terms (or solver steps) on stderr\n"
"Time histories (--solve): records in time order, t with Q or dpdx, tau_y or\n"
"E (with alpha, beta); appends dpdx when Q is given, Q when dpdx is:\n"
"  --law NAME            biviscous (3.42, default) or papanastasiou\n"
"  --reg R               eta / eta0, the pre-yield viscosity's (default 1e-5)\n"
"  --tol T               error per time step, relative (default 1e-5)\n"
"  --grid N              intervals across the half gap (default 400)\n";

static int	opt(int, const char *);
static void	use_params(void);
static double	get_tau_y(struct erk *);
static int	get_U0(struct erk *, double, double, double *);
static void	series_record(struct erk *);
static void	put_times(struct erk *, struct tr_series *, double);
static void	put_profiles(struct erk *, struct tr_series *, double, double,
		    double);
static void	put_history(struct erk *, struct tr_series *, double, double);
static int	series_u(struct erk *, struct tr_series *, double, double,
		    double *, long *);
static void	series_said(struct erk *, const char *, long);
static void	solve_record(struct erk *, struct tr_fd *, int *);
static int	solve_setup(struct erk *, struct tr_fd *);

static const struct erk_spec spec = {
	"ertransient",
	"usage: ertransient [options] < records\n"
	"       ertransient --profile TIMES | --history [options] < records\n"
	"       ertransient --solve [options] < time-history",
	"Unsteady flow through a slit with fixed walls.  Per record, the field-"
	"off\nseries solution (3.36)-(3.41): t_hat = rho h^2/eta and the first "
	"times\nthe centre velocity reaches fractions of its final value, or "
	"profiles\nand histories.  With --solve, an implicit finite-difference "
	"solution\nof a time history of flow or pressure and yield stress "
	"(field on, off,\nvarying), appending the unknown dpdx or Q.",
	options_help, par, NPAR, longopts, NULL, opt
};

static const char *const laws[] = {
	[TR_BIVISCOUS] = "biviscous", [TR_PAPANASTASIOU] = "papanastasiou"
};

static int
opt(int c, const char *arg)
{
	char b[NUM_BUFSZ];
	size_t i;

	switch (c) {
	case OPT_EXPONENT:
		exponent = erk_parse_option_count("--exponent",
		    arg, 1, 1000000);
		exponent_set = 1;
		return 0;
	case OPT_BINGHAM:
		bingham = 1;
		return 0;
	case OPT_SAME_FLOW:
		same_flow = 1;
		return 0;
	case OPT_FRACTIONS:
		nfrac = erk_numbers("--fractions", arg, fractions, MAXFRAC, 0);
		for (i = 0; i < nfrac; i++)
			if (!(fractions[i] > 0 && fractions[i] < 1))
				erk_usage("--fractions: each must be between 0 "
				    "and 1 (exclusive), not %s",
				    num_str(fractions[i], b));
		return 0;
	case OPT_ACCURACY:
		accuracy = erk_option_real("--accuracy", arg, 1e-15, 0.1,
		    "from 1e-15 to 0.1");
		return 0;
	case OPT_PROFILE:
		nptimes = erk_numbers("--profile", arg, ptimes, MAXTIMES, 0);
		for (i = 0; i < nptimes; i++)
			if (!(ptimes[i] >= 0) || !isfinite(ptimes[i]))
				erk_usage("--profile: times must be >= 0, not "
				    "%s", num_str(ptimes[i], b));
		return 0;
	case OPT_HISTORY:
		history = 1;
		return 0;
	case OPT_SECONDS:
		seconds = 1;
		return 0;
	case OPT_FROM:
	case OPT_TO:
		*(c == OPT_FROM ? &tfrom : &tto) = erk_parse_option_number(
		    c == OPT_FROM ? "--from" : "--to", arg);
		return 0;
	case OPT_PERDECADE:
		perdecade = erk_parse_option_count("--per-decade",
		    arg, 1, 10000);
		return 0;
	case OPT_POINTS:
		points = erk_parse_option_count("--points", arg, 1, 10000000);
		return 0;
	case OPT_SOLVE:
		solve = 1;
		return 0;
	case OPT_LAW:
		law = erk_keyword("--law", arg, laws, LEN(laws), NULL);
		return 0;
	case OPT_REG:
		reg = erk_option_real("--reg", arg, 1e-12, 0.1,
		    "from 1e-12 to 0.1");
		return 0;
	case OPT_TOL:
		tol = erk_option_real("--tol", arg, 1e-12, 0.1,
		    "from 1e-12 to 0.1");
		return 0;
	case OPT_GRID:
		grid = erk_parse_option_count("--grid", arg, 4, 1000000);
		return 0;
	case OPT_VERBOSE:
		verbose = 1;
		return 0;
	}
	return -1;
}

/* Which quantities this run reads, which it must have; mode conflicts. */
static void
use_params(void)
{
	static const int flows[] = { P_U0, P_Q, P_DPDX };
	size_t i;

	if (!!nptimes + history + solve > 1)
		erk_usage("--profile, --history and --solve exclude each other");
	if (same_flow && !bingham)
		erk_usage("--same-flow goes with --bingham");
	if (bingham && exponent_set)
		erk_usage("--exponent and --bingham exclude each other");
	if (solve && (bingham || exponent_set))
		erk_usage("--solve starts from the steady state of its first "
		    "record: no --bingham or --exponent");
	if (!(tfrom > 0 && tto > tfrom) || !isfinite(tto))
		erk_usage("--from and --to: 0 < from < to");
	par[P_H].flags |= PAR_USED | PAR_REQUIRED;
	par[P_ETA].flags |= PAR_USED | PAR_REQUIRED;
	par[P_RHO].flags |= PAR_USED | PAR_REQUIRED;
	if (solve) {
		par[P_B].flags |= PAR_USED | PAR_REQUIRED;
		par[P_T].flags |= PAR_USED | PAR_REQUIRED;
		par[P_Q].flags |= PAR_USED;
		par[P_DPDX].flags |= PAR_USED;
	} else {
		for (i = 0; i < 3; i++)
			par[flows[i]].flags |= PAR_USED;
		par[P_B].flags |= PAR_USED;
	}
	if (solve || bingham) {
		par[P_TAU_Y].flags |= PAR_USED;
		par[P_E].flags |= PAR_USED;
		par[P_ALPHA].flags |= PAR_USED;
		par[P_BETA].flags |= PAR_USED;
	}
}

int
main(int argc, char **argv)
{
	static const char *const profnames[] = { "t", "t_rel", "y", "u" };
	static const char *const histnames[] = { "t", "t_rel", "u_c", "frac" };
	static const char *solvenames[1];
	struct erk e;
	struct tr_fd fd;
	char buf[NUM_BUFSZ];
	size_t i, nflow = 0;
	int first = 1;

	erk_init(&e, &spec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	use_params();
	if (!erk_open(&e))
		return erk_close(&e);
	nflow = (size_t)erk_have(&par[P_U0]) + (size_t)erk_have(&par[P_Q]) +
	    (size_t)erk_have(&par[P_DPDX]);
	if (nflow > 1)
		erk_usage("give the flow once: U0, Q or dpdx (%s)", solve ?
		    "Q or dpdx with --solve" : "columns or options");
	if (nflow == 0 && (solve || bingham || nptimes || history))
		erk_missing(&e, solve ? "Q,dpdx" : "U0,Q,dpdx", "missing the "
		    "flow: a column or option %s", solve ? "Q or dpdx" :
		    "U0, Q (with b) or dpdx");
	if (erk_have(&par[P_E]) && !erk_have(&par[P_TAU_Y]) &&
	    (!erk_have(&par[P_ALPHA]) || !erk_have(&par[P_BETA])))
		erk_missing(&e, "alpha,beta", "missing column alpha or beta "
		    "(or option --alpha, --beta): E needs them for tau_y = "
		    "alpha E^beta");
	if (bingham && !erk_have(&par[P_TAU_Y]) && !erk_have(&par[P_E]))
		erk_missing(&e, "tau_y,E", "missing column tau_y (or option "
		    "--tau_y), or E with alpha and beta: --bingham needs the "
		    "yield stress");
	if (erk_have(&par[P_Q]) && !erk_have(&par[P_B]) && !solve)
		erk_missing(&e, "b", "missing column b (or option --b): Q "
		    "needs the width (or give U0 or dpdx)");
	if (nptimes)
		erk_columns(&e, profnames, 4);
	else if (history)
		erk_columns(&e, histnames, 4);
	else if (solve) {
		solvenames[0] = erk_have(&par[P_Q]) ? "dpdx" : "Q";
		erk_columns(&e, solvenames, 1);
	} else {
		outnames[0] = "t_hat";
		for (i = 0; i < nfrac; i++) {
			num_format(fractions[i], buf);
			snprintf(fracnames[i], sizeof(fracnames[i]), "t_%s",
			    buf);
			outnames[i + 1] = fracnames[i];
		}
		erk_columns(&e, outnames, nfrac + 1);
	}
	while (erk_next(&e)) {
		if (solve)
			solve_record(&e, &fd, &first);
		else
			series_record(&e);
		erk_emit(&e);
	}
	if (solve && !first) {
		if (verbose)
			warnx("%ld steps (%ld rejected, %ld at the floor), %ld "
			    "Newton iterations, %ld intervals across the half "
			    "gap", fd.nsteps, fd.nreject, fd.nforced,
			    fd.nnewton, fd.n);
		tr_fd_free(&fd);
	}
	return erk_close(&e);
}

/* tau_y from its column or option, else alpha E^beta, else 0 */
static double
get_tau_y(struct erk *e)
{
	double E, alpha;

	if (erk_have(&par[P_TAU_Y]))
		return erk_get(e, &par[P_TAU_Y]);
	if (!erk_have(&par[P_E]))
		return 0;
	/* in this order: the first bad field is the one reported */
	E = erk_get(e, &par[P_E]);
	alpha = erk_get(e, &par[P_ALPHA]);
	return damper_tau_y_power(alpha, erk_get(e, &par[P_BETA]), E);
}

/*
 * The final mean velocity from U0, Q/(b h) or dpdx h^2/(12 eta): 1, 0 when
 * none is given (*U0 = 0), -1 with the record failed.
 */
static int
get_U0(struct erk *e, double h, double eta, double *U0)
{
	*U0 = 0;
	if (erk_have(&par[P_U0]))
		*U0 = erk_get(e, &par[P_U0]);
	else if (erk_have(&par[P_Q]))
		*U0 = erk_get(e, &par[P_Q]) / (erk_get(e, &par[P_B]) * h);
	else if (erk_have(&par[P_DPDX]))
		*U0 = erk_get(e, &par[P_DPDX]) * h * h / (12 * eta);
	else
		return 0;
	if (!erk_failed(e) && !(*U0 != 0)) {
		erk_fail(e, NULL, "the flow is zero: there is no transient");
		return -1;
	}
	return erk_failed(e) ? -1 : 1;
}

static void
series_record(struct erk *e)
{
	struct tr_start st;
	struct tr_series ser;
	double h, eta, rho, th, U0 = 0, tau_y = 0;
	int r;

	h = erk_get(e, &par[P_H]);
	eta = erk_get(e, &par[P_ETA]);
	rho = erk_get(e, &par[P_RHO]);
	if (bingham)
		tau_y = get_tau_y(e);
	get_U0(e, h, eta, &U0);
	if (erk_failed(e))
		return;
	th = tr_t_hat(rho, h, eta);
	/* the transient of -U0 is that of U0 mirrored */
	if (bingham)
		r = tr_start_bingham(tau_y, eta, h, fabs(U0), same_flow, &st);
	else
		r = tr_start_power(exponent, &st);
	if (r != TR_OK) {
		erk_fail(e, NULL, "start profile: %s", tr_strerror(r));
		return;
	}
	tr_series_init(&ser, &st);
	if (nptimes)
		put_profiles(e, &ser, th, h, U0);
	else if (history)
		put_history(e, &ser, th, U0);
	else
		put_times(e, &ser, th);
	tr_series_free(&ser);
}

static void
put_times(struct erk *e, struct tr_series *ser, double th)
{
	double tau;
	long K;
	size_t i;
	int r;

	erk_num(e, 0, th);
	for (i = 0; i < nfrac; i++) {
		r = tr_crossing(ser, fractions[i], accuracy, &tau, &K);
		if (r != TR_OK) {
			erk_fail(e, NULL, "t_%g: %s", fractions[i],
			    tr_strerror(r));
			return;
		}
		erk_num(e, i + 1, tau * th);
		if (verbose)
			warnx("line %ld: t_%g = %.6g t_hat, %ld series terms "
			    "(error <= %g U0)", erk_line(e), fractions[i], tau,
			    K, accuracy);
	}
}

/* one gnuplot block per time: y across the gap, u; each row after the
   record's own fields, so the blocks of several records tell apart */
static void
put_profiles(struct erk *e, struct tr_series *ser, double th, double h,
    double U0)
{
	static long blocks;
	double tau, s, y, u;
	long i, Kmax = 0;
	size_t j;

	for (j = 0; j < nptimes; j++) {
		tau = seconds ? ptimes[j] / th : ptimes[j];
		if (blocks++ > 0)
			erk_blank(e);
		for (i = 0; i <= points; i++) {
			/* the last point exactly on the wall */
			y = i == points ? h : h * ((double)i / (double)points);
			s = (double)(2 * i - points) / (double)points;
			if (series_u(e, ser, s, tau, &u, &Kmax) != 0)
				return;
			erk_num(e, 0, tau * th);
			erk_num(e, 1, tau);
			erk_num(e, 2, y);
			erk_num(e, 3, U0 * u);
			erk_record_row(e);
		}
	}
	series_said(e, "profiles", Kmax);
}

/*
 * u(s, tau) of the series, *Kmax the most terms so far; 0, or -1 with the
 * record failed.
 */
static int
series_u(struct erk *e, struct tr_series *ser, double s, double tau,
    double *u, long *Kmax)
{
	char b[NUM_BUFSZ];
	long K;
	int r;

	r = tr_series_u(ser, s, tau, accuracy, u, &K);
	if (r != TR_OK) {
		erk_fail(e, NULL, "t = %s t_hat: %s", num_str(tau, b),
		    tr_strerror(r));
		return -1;
	}
	if (K > *Kmax)
		*Kmax = K;
	return 0;
}

/* --verbose: how many terms the rows of a record took */
static void
series_said(struct erk *e, const char *what, long Kmax)
{
	char b[NUM_BUFSZ];

	if (verbose)
		warnx("line %ld: %s with up to %ld series terms (error <= %s "
		    "U0)", erk_line(e), what, Kmax, num_str(accuracy, b));
}

/* the centre velocity on a log grid of time, after the record's fields */
static void
put_history(struct erk *e, struct tr_series *ser, double th, double U0)
{
	static long blocks;
	double a = seconds ? tfrom / th : tfrom, b = seconds ? tto / th : tto;
	double tau, u;
	long j, J, Kmax = 0;

	J = lround((double)perdecade * log10(b / a));
	if (J < 1)
		J = 1;
	if (blocks++ > 0)
		erk_blank(e);
	for (j = 0; j <= J; j++) {
		tau = j == J ? b : a * pow(b / a, (double)j / (double)J);
		if (series_u(e, ser, 0, tau, &u, &Kmax) != 0)
			return;
		erk_num(e, 0, tau * th);
		erk_num(e, 1, tau);
		erk_num(e, 2, U0 * u);
		erk_num(e, 3, u / 1.5);
		erk_record_row(e);
	}
	series_said(e, "history", Kmax);
}

/*
 * The solver's constants from the first good record; later records must
 * repeat them (the grid spans the gap).  0, or -1 with the record failed.
 */
static int
solve_setup(struct erk *e, struct tr_fd *fd)
{
	double h, b, eta, rho;

	h = erk_get(e, &par[P_H]);
	b = erk_get(e, &par[P_B]);
	eta = erk_get(e, &par[P_ETA]);
	rho = erk_get(e, &par[P_RHO]);
	if (erk_failed(e))
		return -1;
	memset(fd, 0, sizeof(*fd));
	fd->h = h;
	fd->b = b;
	fd->eta = eta;
	fd->rho = rho;
	fd->law = law;
	fd->reg = reg;
	fd->n = grid;
	fd->tol = tol;
	if (tr_fd_init(fd) != TR_OK) {
		erk_fail(e, NULL, "solver set-up: %s", tr_strerror(TR_EDOMAIN));
		return -1;
	}
	return 0;
}

static void
solve_record(struct erk *e, struct tr_fd *fd, int *first)
{
	char b[NUM_BUFSZ];
	static const int fixed[] = { P_H, P_B, P_ETA, P_RHO };
	const double *was[] = { &fd->h, &fd->b, &fd->eta, &fd->rho };
	struct tr_drive d;
	char prev[NUM_BUFSZ], now[NUM_BUFSZ];
	double t, x, tau_y, v;
	int flow = erk_have(&par[P_Q]), r;
	size_t i;

	t = erk_get(e, &par[P_T]);
	x = erk_get(e, &par[flow ? P_Q : P_DPDX]);
	tau_y = get_tau_y(e);
	if (erk_failed(e))
		return;
	if (!(tau_y >= 0) || !isfinite(tau_y)) {
		erk_fail(e, NULL, "tau_y = alpha E^beta is not a finite "
		    "number >= 0");
		return;
	}
	if (*first) {
		if (solve_setup(e, fd) != 0)
			return;
		r = tr_fd_steady(fd, t, flow, x, tau_y);
		if (r != TR_OK) {
			tr_fd_free(fd);
			erk_fail(e, NULL, "steady start: %s", tr_strerror(r));
			return;
		}
		*first = 0;
	} else {
		for (i = 0; i < 4; i++) {
			v = erk_get(e, &par[fixed[i]]);
			if (!erk_failed(e) && v != *was[i]) {
				num_format(*was[i], prev);
				erk_fail(e, &par[fixed[i]], "changed within the "
				    "time history (was %s)", prev);
			}
		}
		if (erk_failed(e))
			return;
		if (!(t > fd->t)) {
			num_format(fd->t, prev);
			num_format(t, now);
			erk_fail(e, &par[P_T], "times must increase: %s after "
			    "%s", now, prev);
			return;
		}
		d.flow = flow;
		d.t1 = t;
		d.x1 = x;
		d.tau_y1 = tau_y;
		r = tr_fd_advance(fd, &d);
		if (r != TR_OK) {
			erk_fail(e, NULL, "at t = %s: %s", num_str(t, b),
			    tr_strerror(r));
			return;
		}
	}
	erk_num(e, 0, flow ? fd->dpdx : fd->Q);
}
