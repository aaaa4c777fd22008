/*
 * erflow: steady Bingham flow in a slit with a fixed and a sliding wall
 * (Gavin 1994, chapter III and appendix B; PHYSICS.md section 2).  Per
 * record: the pressure gradient for a flow (or the yield stress, flow rate
 * or viscosity for a measured pressure gradient), the dimensionless
 * variables, the profile type, the plug, the wall stresses and the
 * dissertation's design approximation beside the exact value.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "erk.h"
#include "slit.h"
#include "util.h"

enum { P_Q, P_U, P_TAU_Y, P_ETA, P_H, P_B, P_L, P_DPDX, P_T, P_V, NPAR };

static struct erk_param par[NPAR] = {
	PARAM("Q", DIM_FLOW, 0, 0, "flow rate through the gap"),
	PARAM("U", DIM_VELOCITY, 0, 0, "speed of the wall y = h (default 0)"),
	PARAM("tau_y", DIM_PRESSURE, PAR_NONNEG, 0, "yield stress"),
	PARAM("eta", DIM_VISCOSITY, PAR_POSITIVE, 0, "plastic viscosity"),
	PARAM("h", DIM_LENGTH, PAR_POSITIVE, 0, "gap"),
	PARAM("b", DIM_LENGTH, PAR_POSITIVE, 0, "width"),
	PARAM("l", DIM_LENGTH, PAR_POSITIVE, 0,
	    "length along the flow (optional: gives dp)"),
	PARAM("dpdx", DIM_PGRAD, 0, 0,
	    "measured pressure gradient -dp/dx (for --solve)"),
	PARAM("T", DIM_ONE, 0, 0, "dimensionless yield stress "
	    "(--dimensionless)"),
	PARAM("V", DIM_ONE, 0, 0, "dimensionless wall speed (--dimensionless, "
	    "default 0)"),
};

/* the result columns after the unknown, in order */
enum {
	O_X, O_DP, O_P, O_T, O_V, O_A, O_TYPE, O_Y1, O_Y2, O_TW0, O_TWH,
	O_PAPPROX, O_APPROXERR, NOUT
};
static const char *outnames[NOUT] = {
	"dpdx", "dp", "P", "T", "V", "A", "type", "y1", "y2", "tau_w0",
	"tau_wh", "P_approx", "approx_err"
};

enum { D_P, D_A, D_TYPE, D_PAPPROX, D_ERR, ND };
static const char *const dimnames[ND] = {
	"P", "A", "type", "P_approx", "approx_err"
};

enum { F_Y, F_U, F_TAU, F_GAMMA, NF };
static const char *const profnames[NF] = { "y", "u", "tau", "gamma" };

static const char *const unknowns[] = { "dpdx", "tau_y", "Q", "eta" };
enum { S_DPDX, S_TAU_Y, S_Q, S_ETA };
static int solve = S_DPDX, dimensionless;
static long profile;		/* points across the gap, 0: no profile */

enum { OPT_SOLVE = 512, OPT_DIMLESS, OPT_PROFILE };
static const struct option longopts[] = {
	{ "solve", required_argument, NULL, OPT_SOLVE },
	{ "dimensionless", no_argument, NULL, OPT_DIMLESS },
	{ "profile", required_argument, NULL, OPT_PROFILE },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  --solve NAME          the unknown: dpdx (default), tau_y, Q or eta; the\n"
"                        others, a measured dpdx included, are given\n"
"  --dimensionless       read T and V (default 0), write P, A, type,\n"
"                        P_approx, approx_err\n"
"  --profile N           write N + 1 points across the gap per record\n"
"                        (columns y, u, tau, gamma), one gnuplot block each\n";

static int	opt(int, const char *);
static void	use_params(void);
static void	dimless_record(struct erk *);
static void	slit_record(struct erk *, int *);
static void	put_state(struct erk *, const struct slit *, double,
		    const struct slit_state *, double);
static void	put_profile(struct erk *, const struct slit *,
		    const struct slit_state *);
static void	solve_fail(struct erk *, int, int, const struct slit_state *,
		    double);

static const struct erk_spec spec = {
	"erflow",
	"usage: erflow [options] < records\n"
	"       erflow --solve dpdx|tau_y|Q|eta [options] < records\n"
	"       erflow --dimensionless [options] < records\n"
	"       erflow --profile N [options] < records",
	"Steady flow of a Bingham material (yield stress tau_y, viscosity eta)"
	"\nthrough a slit of gap h and width b whose wall y = h slides at U: "
	"the\npressure gradient for a flow rate Q, exact for every profile "
	"type, with\nthe dimensionless P, T, V, A, the plug edges, the wall "
	"stresses and the\ndesign approximation (3.21)/(3.22) beside it.  "
	"Results are appended to\neach record.",
	options_help, par, NPAR, longopts, NULL, opt
};

static int
opt(int c, const char *arg)
{
	size_t i;

	switch (c) {
	case OPT_SOLVE:
		for (i = 0; i < sizeof(unknowns) / sizeof(unknowns[0]); i++)
			if (strcmp(arg, unknowns[i]) == 0)
				break;
		if (i == sizeof(unknowns) / sizeof(unknowns[0]))
			erk_usage("--solve: one of dpdx, tau_y, Q, eta, not "
			    "'%s'", arg);
		solve = (int)i;
		return 0;
	case OPT_DIMLESS:
		dimensionless = 1;
		return 0;
	case OPT_PROFILE:
		if (erk_whole(arg, strlen(arg), 1, 10000000, &profile) != 0)
			erk_usage("--profile: a number of intervals from 1 "
			    "to 1e7, not '%s'", arg);
		return 0;
	}
	return -1;
}

/* Which quantities this run reads, and which it must have. */
static void
use_params(void)
{
	static const int slit_in[] = { P_Q, P_U, P_TAU_Y, P_ETA, P_H, P_B };
	size_t i;

	if (dimensionless) {
		if (solve != S_DPDX || profile)
			erk_usage("--dimensionless goes with neither --solve "
			    "nor --profile");
		par[P_T].flags |= PAR_USED | PAR_REQUIRED;
		par[P_V].flags |= PAR_USED;
		return;
	}
	for (i = 0; i < sizeof(slit_in) / sizeof(slit_in[0]); i++)
		par[slit_in[i]].flags |= PAR_USED | PAR_REQUIRED;
	par[P_U].flags &= ~PAR_REQUIRED;	/* default 0: fixed walls */
	par[P_L].flags |= PAR_USED;
	if (solve != S_DPDX) {
		par[P_DPDX].flags |= PAR_USED | PAR_REQUIRED;
		par[solve == S_TAU_Y ? P_TAU_Y : solve == S_Q ? P_Q : P_ETA]
		    .flags &= ~(PAR_USED | PAR_REQUIRED);
	}
}

int
main(int argc, char **argv)
{
	struct erk e;
	int warned = 0;

	erk_init(&e, &spec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	use_params();
	outnames[O_X] = unknowns[solve];
	if (!erk_open(&e))
		return erk_close(&e);
	if (!erk_have(&par[P_L]))
		outnames[O_DP] = NULL;
	if (dimensionless)
		erk_columns(&e, dimnames, ND);
	else if (profile)
		erk_columns(&e, profnames, NF);
	else
		erk_columns(&e, outnames, NOUT);
	while (erk_next(&e)) {
		if (profile && e.nrec > 1)
			erk_blank(&e);	/* a gnuplot block per record */
		if (dimensionless)
			dimless_record(&e);
		else
			slit_record(&e, &warned);
		erk_emit(&e);
	}
	return erk_close(&e);
}

static void
dimless_record(struct erk *e)
{
	struct slit_dimless d;
	enum slit_type type;
	double T, V, Pa;
	int r;

	T = erk_get(e, &par[P_T]);
	V = erk_get(e, &par[P_V]);
	if (erk_failed(e))
		return;
	r = slit_P_of_TV(T, V, &d, &type);
	if (r != SLIT_OK) {
		erk_fail(e, NULL, "%s", slit_strerror(r));
		return;
	}
	erk_num(e, D_P, d.P);
	erk_num(e, D_A, d.A);
	erk_str(e, D_TYPE, slit_type_name(type));
	if (slit_approx(T, V, &Pa) == 0) {
		erk_num(e, D_PAPPROX, Pa);
		erk_num(e, D_ERR, Pa / d.P - 1);
	}
}

static void
slit_record(struct erk *e, int *warned)
{
	struct slit s;
	struct slit_state st;
	double Q = 0, dpdx = 0, x = 0;
	int r = SLIT_OK;

	s.U = erk_get(e, &par[P_U]);
	s.h = erk_get(e, &par[P_H]);
	s.b = erk_get(e, &par[P_B]);
	s.tau_y = solve == S_TAU_Y ? 0 : erk_get(e, &par[P_TAU_Y]);
	s.eta = solve == S_ETA ? 1 : erk_get(e, &par[P_ETA]);
	if (solve != S_Q)
		Q = erk_get(e, &par[P_Q]);
	if (solve != S_DPDX)
		dpdx = erk_get(e, &par[P_DPDX]);
	if (erk_failed(e))
		return;
	if (!*warned && s.h > 0.1 * s.b) {
		warnx("line %ld: h/b = %g > 0.1: the slit model needs h << b "
		    "(said once)", erk_line(e), s.h / s.b);
		*warned = 1;
	}
	switch (solve) {
	case S_DPDX:
		r = slit_dpdx(&s, Q, &st);
		x = st.dpdx;
		break;
	case S_TAU_Y:
		r = slit_solve_tau_y(&s, Q, dpdx, &x, &st);
		s.tau_y = x;
		break;
	case S_Q:
		r = slit_solve_Q(&s, dpdx, &x, &st);
		/* a flow of rounding size against the wall's own b h U / 2
		   is zero (and leaves P, T, V, A undefined, not huge) */
		if (fabs(x) <= 1e-13 * fabs(s.b * s.h * s.U))
			x = 0;
		Q = x;
		break;
	case S_ETA:
		r = slit_solve_eta(&s, Q, dpdx, &x, &st);
		s.eta = x;
		break;
	}
	if (r != SLIT_OK) {
		solve_fail(e, solve, r, &st, x);
		return;
	}
	if (profile)
		put_profile(e, &s, &st);
	else
		put_state(e, &s, Q, &st, x);
}

/* Why an inverse has no answer, in the terms of the record. */
static void
solve_fail(struct erk *e, int what, int r, const struct slit_state *st,
    double least)
{
	const char *u = unknowns[what];

	switch (r) {
	case SLIT_ELOW:
		erk_fail(e, NULL, "no %s fits: dpdx is too small for this "
		    "flow", u);
		break;
	case SLIT_EHIGH:
		erk_fail(e, NULL, "no %s fits: dpdx is too large for this "
		    "flow", u);
		break;
	case SLIT_ENOTUNIQUE:
		if (what == S_TAU_Y && isfinite(least))
			erk_fail(e, NULL, "%s is not determined: dpdx does not "
			    "depend on it in this flow (%s); any %s >= %.6g "
			    "fits", u, slit_type_name(st->type), u, least);
		else
			erk_fail(e, NULL, "%s is not determined: dpdx does not "
			    "depend on it in this flow (%s)", u,
			    slit_type_name(st->type));
		break;
	default:
		erk_fail(e, NULL, "%s", slit_strerror(r));
	}
}

static void
put_state(struct erk *e, const struct slit *s, double Q,
    const struct slit_state *st, double x)
{
	struct slit_dimless d;
	double Pa;

	erk_num_or_empty(e, O_X, x);
	if (erk_have(&par[P_L]))
		erk_num_or_empty(e, O_DP, st->dpdx * erk_get(e, &par[P_L]));
	if (slit_dimless(s, Q, st, &d) == SLIT_OK) {
		erk_num_or_empty(e, O_P, d.P);
		erk_num(e, O_T, d.T + 0.0);	/* no "-0" for Q < 0 */
		erk_num(e, O_V, d.V + 0.0);
		erk_num_or_empty(e, O_A, d.A);
		if (slit_approx(d.T, d.V, &Pa) == 0) {
			erk_num(e, O_PAPPROX, Pa);
			erk_num(e, O_APPROXERR, Pa / d.P - 1);
		}
	}
	erk_str(e, O_TYPE, slit_type_name(st->type));
	erk_num_or_empty(e, O_Y1, st->y1);
	erk_num_or_empty(e, O_Y2, st->y2);
	erk_num_or_empty(e, O_TW0, st->tau_w0);
	erk_num_or_empty(e, O_TWH, st->tau_wh);
}

/* N + 1 points across the gap, each after the record's own fields. */
static void
put_profile(struct erk *e, const struct slit *s, const struct slit_state *st)
{
	double y, u, tau, gamma;
	long i;

	for (i = 0; i <= profile; i++) {
		/* the last point exactly on the wall, not i * (h / N) */
		y = i == profile ? s->h : s->h * ((double)i / (double)profile);
		slit_profile_at(s, st, y, &u, &tau, &gamma);
		erk_num(e, F_Y, y);
		erk_num(e, F_U, u);
		erk_num_or_empty(e, F_TAU, tau);
		erk_num_or_empty(e, F_GAMMA, gamma);
		erk_record_row(e);
	}
}
