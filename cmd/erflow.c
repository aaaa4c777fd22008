/*
 * erflow: steady flow of a yield-stress fluid in a slit with a fixed and
 * a sliding wall (Gavin 1994, chapter III and appendix B; PHYSICS.md
 * section 2) or in a concentric annulus whose inner wall slides (PHYSICS.md
 * section 7), for a Bingham or a Herschel-Bulkley fluid.  Per record: the
 * pressure gradient for a flow (or the yield stress, flow rate, viscosity
 * or consistency for a measured pressure gradient), the profile type, the
 * plug, the wall stresses, and beside the exact value the approximations
 * a designer makes: the dissertation's (3.21)/(3.22) for the Bingham slit,
 * the slit for the annulus, the Bingham fluid for a Herschel-Bulkley one.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "annulus.h"
#include "damper.h"
#include "erk.h"
#include "hb.h"
#include "num.h"
#include "opt.h"
#include "slit.h"
#include "util.h"

enum {
	P_Q, P_U, P_TAU_Y, P_ETA, P_H, P_B, P_L, P_DPDX, P_T, P_V, P_RI, P_RO,
	P_K, P_N, P_ALPHA, P_BETA, P_E, NPAR
};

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
	PARAM("ri", DIM_LENGTH, PAR_POSITIVE, 0, "inner radius (--geometry "
	    "annulus)"),
	PARAM("ro", DIM_LENGTH, PAR_POSITIVE, 0, "outer radius (--geometry "
	    "annulus)"),
	PARAM("K", DIM_CONSISTENCY, PAR_POSITIVE, 0, "consistency (--fluid "
	    "herschel-bulkley)"),
	PARAM("n", DIM_ONE, PAR_POSITIVE, 0, "flow index (--fluid "
	    "herschel-bulkley)"),
	PARAM("alpha", DIM_PRESSURE, PAR_NONNEG, 0, "tau_y = alpha |E|^beta "
	    "(instead of tau_y)"),
	PARAM("beta", DIM_ONE, PAR_POSITIVE, 0, "exponent of the power law"),
	PARAM("E", DIM_FIELD, 0, 0, "field, or coil current (--map E=I "
	    "--unit E=A)"),
};

/* the result columns after the unknown, in order */
enum {
	O_X, O_DP, O_P, O_T, O_V, O_A, O_TYPE, O_Y1, O_Y2, O_TW0, O_TWH,
	O_PAPPROX, O_APPROXERR, O_TAUY, NOUT
};
static const char *outnames[NOUT] = {
	"dpdx", "dp", "P", "T", "V", "A", "type", "y1", "y2", "tau_w0",
	"tau_wh", "P_approx", "approx_err", NULL
};

/* the other cases: the same meaning, the same name */
enum {
	H_X, H_DP, H_TYPE, H_Y1, H_Y2, H_TW0, H_TWH, H_SLIT, H_SLITERR, H_GW,
	H_BING, H_BINGERR, H_TAUY, NH
};
static const char *hbnames[NH] = {
	"dpdx", "dp", "type", "y1", "y2", "tau_w0", "tau_wh", NULL, NULL,
	"gamma_w", "dpdx_bingham", "bingham_err", NULL
};
static const char *annames[NH] = {
	"dpdx", "dp", "type", "r1", "r2", "tau_wi", "tau_wo", "dpdx_slit",
	"slit_err", "gamma_w", "dpdx_bingham", "bingham_err", NULL
};

enum { D_P, D_A, D_TYPE, D_PAPPROX, D_ERR, ND };
static const char *const dimnames[ND] = {
	"P", "A", "type", "P_approx", "approx_err"
};

enum { F_Y, F_U, F_TAU, F_GAMMA, NF };
static const char *profnames[NF] = { "y", "u", "tau", "gamma" };

static const char *const unknowns[] = { "dpdx", "tau_y", "Q", "eta", "K" };
enum { S_DPDX, S_TAU_Y, S_Q, S_ETA, S_K };
static int solve = S_DPDX, dimensionless;
static long profile;		/* points across the gap, 0: no profile */

static const char *const geometries[] = { "slit", "annulus" };
static const char *const fluids[] = { "bingham", "herschel-bulkley" };
enum { G_SLIT, G_ANNULUS };
enum { FL_BINGHAM, FL_HB };
static int geometry = G_SLIT, fluid = FL_BINGHAM;
static int power_law;		/* tau_y = alpha |E|^beta */

enum { OPT_SOLVE = 512, OPT_DIMLESS, OPT_PROFILE, OPT_GEOMETRY, OPT_FLUID };
static const struct option longopts[] = {
	{ "solve", required_argument, NULL, OPT_SOLVE },
	{ "dimensionless", no_argument, NULL, OPT_DIMLESS },
	{ "profile", required_argument, NULL, OPT_PROFILE },
	{ "geometry", required_argument, NULL, OPT_GEOMETRY },
	{ "fluid", required_argument, NULL, OPT_FLUID },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  --solve NAME          the unknown: dpdx (default), tau_y, Q, eta (Bingham)\n"
"                        or K (Herschel-Bulkley); the others, a measured\n"
"                        dpdx included, are given\n"
"  --geometry slit|annulus\n"
"                        slit (default): gap h, width b, the wall y = h\n"
"                        slides at U; annulus: radii ri < ro, the inner wall\n"
"                        slides at U; appends dpdx_slit, slit_err\n"
"  --fluid bingham|herschel-bulkley\n"
"                        bingham (default): tau_y, eta; herschel-bulkley:\n"
"                        tau_y, K, n; appends gamma_w, dpdx_bingham,\n"
"                        bingham_err\n"
"  --dimensionless       read T and V (default 0), write P, A, type,\n"
"                        P_approx, approx_err\n"
"  --profile N           write N + 1 points across the gap per record\n"
"                        (columns y or r, u, tau, gamma), one gnuplot block\n"
"                        each\n";

/* a record's quantities (get_record) */
struct flowrec {
	double Q, dpdx, U, tau_y;
	double visc;		/* eta, or K */
	double n;		/* 1 for the Bingham fluid */
	double g1, g2;		/* h and b, or ri and ro */
};

/* the profile of a solved flow at x: u, tau, gamma (put_profile) */
typedef void profile_fn(const void *, const void *, double, double *,
    double *, double *);

static int	opt(int, const char *);
static void	use_params(void);
static void	check_params(struct erk *);
static double	get_tau_y(struct erk *);
static void	dimless_record(struct erk *);
static int	get_record(struct erk *, int *, struct flowrec *);
static void	rec_hb_slit(const struct flowrec *, struct hb_slit *);
static void	slit_record(struct erk *, int *);
static void	hb_record(struct erk *, int *);
static void	annulus_record(struct erk *);
static double	no_rounding_flow(double, double);
static int	solved(struct erk *, int, enum slit_type, double, double,
		    double, profile_fn *, const void *, const void *);
static void	fail_type(struct erk *, int, int, enum slit_type, double);
static double	bingham_slit(const struct hb_slit *, double, double);
static double	bingham_annulus(const struct annulus *, double, double);
static double	wall_rate(double, double);
static void	put_pair(struct erk *, size_t, double, double);
static void	put_bingham(struct erk *, double, double, double);
static void	put_flow(struct erk *, size_t, double, double, enum slit_type,
		    double, double, double, double);
static void	put_state(struct erk *, const struct slit *, double,
		    const struct slit_state *, double);
static void	put_profile(struct erk *, double, double, profile_fn *,
		    const void *, const void *);
static profile_fn slit_point, hb_point, annulus_point;

static const struct erk_spec spec = {
	"erflow",
	"usage: erflow [--geometry slit|annulus] [--fluid bingham|"
	"herschel-bulkley]\n"
	"              [options] < records\n"
	"       erflow --solve dpdx|tau_y|Q|eta|K [options] < records\n"
	"       erflow --dimensionless [options] < records\n"
	"       erflow --profile N [options] < records",
	"Steady flow of a Bingham material (yield stress tau_y, viscosity eta)"
	"\nthrough a slit of gap h and width b whose wall y = h slides at U: "
	"the\npressure gradient for a flow rate Q, exact for every profile "
	"type, with\nthe dimensionless P, T, V, A, the plug edges, the wall "
	"stresses and the\ndesign approximation (3.21)/(3.22) beside it.  "
	"With --geometry annulus\nthe concentric annulus ri < r < ro (inner "
	"wall at U) and the slit\napproximation's dpdx_slit beside the exact "
	"value; with --fluid\nherschel-bulkley (tau_y, K, n) the Bingham fluid "
	"of the same wall\nshear rate beside it.  tau_y may be alpha |E|^beta.  "
	"Results are\nappended to each record.",
	options_help, par, NPAR, longopts, NULL, opt
};

static int
opt(int c, const char *arg)
{
	switch (c) {
	case OPT_SOLVE:
		solve = erk_keyword("--solve", arg, unknowns, LEN(unknowns),
		    "one of dpdx, tau_y, Q, eta, K");
		return 0;
	case OPT_GEOMETRY:
		geometry = erk_keyword("--geometry", arg, geometries,
		    LEN(geometries), NULL);
		return 0;
	case OPT_FLUID:
		fluid = erk_keyword("--fluid", arg, fluids, LEN(fluids), NULL);
		return 0;
	case OPT_DIMLESS:
		dimensionless = 1;
		return 0;
	case OPT_PROFILE:
		profile = erk_option_whole("--profile", arg, 1, 10000000,
		    "a number of intervals from 1 to 1e7");
		return 0;
	}
	return -1;
}

/* Which quantities this run reads, and which it must have. */
static void
use_params(void)
{
	static const int slit_in[] = { P_Q, P_U, P_TAU_Y, P_ETA, P_H, P_B };
	static const int mine[] = { P_RI, P_RO, P_K, P_N, P_ALPHA, P_BETA,
	    P_E };
	size_t i;

	/* what belongs to the other geometry or fluid, said plainly */
	if (geometry == G_ANNULUS && (par[P_H].optset || par[P_B].optset))
		erk_usage("--h and --b are the slit's: --geometry annulus "
		    "takes --ri and --ro");
	if (geometry == G_SLIT && (par[P_RI].optset || par[P_RO].optset))
		erk_usage("--ri and --ro are the annulus's: add --geometry "
		    "annulus, or give --h and --b");
	if (fluid == FL_HB && par[P_ETA].optset)
		erk_usage("--eta is the Bingham viscosity: --fluid "
		    "herschel-bulkley takes --K and --n");
	if (fluid == FL_BINGHAM && (par[P_K].optset || par[P_N].optset))
		erk_usage("--K and --n are parameters of --fluid "
		    "herschel-bulkley; the Bingham fluid takes --eta");
	if (fluid == FL_HB && solve == S_ETA)
		erk_usage("--solve eta is for the Bingham fluid: the "
		    "Herschel-Bulkley consistency is --solve K");
	if (fluid == FL_BINGHAM && solve == S_K)
		erk_usage("--solve K is for --fluid herschel-bulkley: the "
		    "Bingham viscosity is --solve eta");
	if (par[P_TAU_Y].optset && (par[P_ALPHA].optset ||
	    par[P_BETA].optset || par[P_E].optset))
		erk_usage("tau_y and the power law (alpha, beta, E) exclude "
		    "each other");
	if (dimensionless) {
		if (solve != S_DPDX || profile)
			erk_usage("--dimensionless goes with neither --solve "
			    "nor --profile");
		if (geometry != G_SLIT || fluid != FL_BINGHAM)
			erk_usage("--dimensionless is the Bingham slit's (T, "
			    "V): not with --geometry annulus or --fluid "
			    "herschel-bulkley");
		par[P_T].flags |= PAR_USED | PAR_REQUIRED;
		par[P_V].flags |= PAR_USED;
		return;
	}
	for (i = 0; i < sizeof(slit_in) / sizeof(slit_in[0]); i++)
		par[slit_in[i]].flags |= PAR_USED | PAR_REQUIRED;
	for (i = 0; i < sizeof(mine) / sizeof(mine[0]); i++)
		par[mine[i]].flags |= PAR_USED;
	par[P_U].flags &= ~PAR_REQUIRED;	/* default 0: fixed walls */
	par[P_L].flags |= PAR_USED;
	if (geometry == G_ANNULUS) {
		par[P_H].flags &= ~(PAR_USED | PAR_REQUIRED);
		par[P_B].flags &= ~(PAR_USED | PAR_REQUIRED);
		par[P_RI].flags |= PAR_REQUIRED;
		par[P_RO].flags |= PAR_REQUIRED;
	} else {
		par[P_RI].flags &= ~PAR_USED;
		par[P_RO].flags &= ~PAR_USED;
	}
	if (fluid == FL_HB) {
		par[P_ETA].flags &= ~(PAR_USED | PAR_REQUIRED);
		par[P_K].flags |= PAR_REQUIRED;
		par[P_N].flags |= PAR_REQUIRED;
	} else {
		par[P_K].flags &= ~PAR_USED;
		par[P_N].flags &= ~PAR_USED;
	}
	/*
	 * tau_y, or alpha, beta and E: checked after the header (either may
	 * be columns), so the quantities after tau_y in the table are
	 * checked there too, in the same order and words as erk's
	 */
	par[P_TAU_Y].flags &= ~PAR_REQUIRED;
	par[P_ETA].flags &= ~PAR_REQUIRED;
	par[P_H].flags &= ~PAR_REQUIRED;
	par[P_B].flags &= ~PAR_REQUIRED;
	par[P_RI].flags &= ~PAR_REQUIRED;
	par[P_RO].flags &= ~PAR_REQUIRED;
	par[P_K].flags &= ~PAR_REQUIRED;
	par[P_N].flags &= ~PAR_REQUIRED;
	if (solve != S_DPDX) {
		par[P_DPDX].flags |= PAR_USED;	/* required: check_params */
		par[solve == S_TAU_Y ? P_TAU_Y : solve == S_Q ? P_Q :
		    solve == S_ETA ? P_ETA : P_K].flags &= ~(PAR_USED |
		    PAR_REQUIRED);
		if (solve == S_TAU_Y) {
			par[P_ALPHA].flags &= ~PAR_USED;
			par[P_BETA].flags &= ~PAR_USED;
			par[P_E].flags &= ~PAR_USED;
		}
	}
}

/* a column that only the other fluid or geometry reads: said once */
static void
unused_column(const struct erk *e, const struct erk_param *p,
    const char *what)
{
	size_t i, j;

	for (i = 0; i < e->nnames; i++) {
		if (strcmp(e->names[i], p->name) != 0)
			continue;
		for (j = 0; j < NPAR; j++)
			if ((par[j].flags & PAR_USED) && par[j].col == (int)i)
				return;		/* read as something else */
		warnx("column %s is not read: %s", p->name, what);
		return;
	}
}

/* The quantities whose absence erk does not judge (see use_params). */
static void
check_params(struct erk *e)
{
	static const int later[] = { P_ETA, P_H, P_B, P_DPDX, P_RI, P_RO, P_K,
	    P_N };
	size_t i;
	int need_ty = par[P_TAU_Y].flags & PAR_USED;

	if (need_ty && erk_have(&par[P_TAU_Y])) {
		if (erk_have(&par[P_ALPHA]) || erk_have(&par[P_BETA]) ||
		    erk_have(&par[P_E]))
			erk_usage("tau_y and the power law (alpha, beta, E) "
			    "exclude each other");
	} else if (need_ty) {
		if (!erk_have(&par[P_ALPHA]) || !erk_have(&par[P_BETA]) ||
		    !erk_have(&par[P_E])) {
			if (!erk_have(&par[P_ALPHA]) &&
			    !erk_have(&par[P_BETA]) && !erk_have(&par[P_E]))
				erk_missing(e, "tau_y", "missing column tau_y "
				    "(or option --tau_y)");
			erk_missing(e, "tau_y,alpha,beta,E", "missing column "
			    "tau_y (or option --tau_y), or alpha, beta and E "
			    "for tau_y = alpha |E|^beta");
		}
		power_law = 1;
	}
	for (i = 0; i < sizeof(later) / sizeof(later[0]); i++) {
		struct erk_param *p = &par[later[i]];

		if ((p->flags & PAR_USED) && !erk_have(p))
			erk_missing(e, p->colname, "missing column %s (or "
			    "option --%s)", p->colname, p->name);
	}
	if (fluid == FL_BINGHAM) {
		unused_column(e, &par[P_K], "K and n are read by --fluid "
		    "herschel-bulkley");
		unused_column(e, &par[P_N], "K and n are read by --fluid "
		    "herschel-bulkley");
	} else
		unused_column(e, &par[P_ETA], "--fluid herschel-bulkley reads "
		    "K and n");
	if (geometry == G_SLIT) {
		unused_column(e, &par[P_RI], "ri and ro are read by --geometry "
		    "annulus");
		unused_column(e, &par[P_RO], "ri and ro are read by --geometry "
		    "annulus");
	} else {
		unused_column(e, &par[P_H], "--geometry annulus reads ri and "
		    "ro");
		unused_column(e, &par[P_B], "--geometry annulus reads ri and "
		    "ro");
	}
}

/* tau_y of the record: its column or option, or alpha |E|^beta */
static double
get_tau_y(struct erk *e)
{
	double t;

	if (!power_law)
		return erk_get(e, &par[P_TAU_Y]);
	t = damper_tau_y_power(erk_get(e, &par[P_ALPHA]),
	    erk_get(e, &par[P_BETA]), erk_get(e, &par[P_E]));
	if (!erk_failed(e) && !isfinite(t))
		erk_fail(e, &par[P_E], "alpha |E|^beta is not finite");
	return t;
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
	outnames[O_X] = hbnames[H_X] = annames[H_X] = unknowns[solve];
	if (!erk_open(&e))
		return erk_close(&e);
	if (!dimensionless)
		check_params(&e);
	if (!erk_have(&par[P_L]))
		outnames[O_DP] = hbnames[H_DP] = annames[H_DP] = NULL;
	if (power_law)
		outnames[O_TAUY] = hbnames[H_TAUY] = annames[H_TAUY] = "tau_y";
	if (fluid == FL_BINGHAM)
		annames[H_GW] = annames[H_BING] = annames[H_BINGERR] = NULL;
	if (geometry == G_ANNULUS)
		profnames[F_Y] = "r";
	if (dimensionless)
		erk_columns(&e, dimnames, ND);
	else if (profile)
		erk_columns(&e, profnames, NF);
	else if (geometry == G_ANNULUS)
		erk_columns(&e, annames, NH);
	else if (fluid == FL_HB)
		erk_columns(&e, hbnames, NH);
	else
		erk_columns(&e, outnames, NOUT);
	while (erk_next(&e)) {
		if (profile && e.nrec > 1)
			erk_blank(&e);	/* a gnuplot block per record */
		if (dimensionless)
			dimless_record(&e);
		else if (geometry == G_ANNULUS)
			annulus_record(&e);
		else if (fluid == FL_HB)
			hb_record(&e, &warned);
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

/*
 * The record's quantities for this geometry and fluid, the unknown at a
 * neutral value (0, or 1 for eta and K); h and b, or ri and ro, in g1 and
 * g2; n = 1 for the Bingham fluid.  0, or -1 with the record failed.
 */
static int
get_record(struct erk *e, int *warned, struct flowrec *r)
{
	int ann = geometry == G_ANNULUS;
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ];

	r->U = erk_get(e, &par[P_U]);
	r->g1 = erk_get(e, &par[ann ? P_RI : P_H]);
	r->g2 = erk_get(e, &par[ann ? P_RO : P_B]);
	r->tau_y = solve == S_TAU_Y ? 0 : get_tau_y(e);
	if (fluid == FL_HB) {
		r->visc = solve == S_K ? 1 : erk_get(e, &par[P_K]);
		r->n = erk_get(e, &par[P_N]);
	} else {
		r->visc = solve == S_ETA ? 1 : erk_get(e, &par[P_ETA]);
		r->n = 1;
	}
	r->Q = solve != S_Q ? erk_get(e, &par[P_Q]) : 0;
	r->dpdx = solve != S_DPDX ? erk_get(e, &par[P_DPDX]) : 0;
	if (erk_failed(e))
		return -1;
	if (ann && !(r->g1 < r->g2)) {
		erk_fail(e, &par[P_RI], "the inner radius must be below the "
		    "outer: ri = %s, ro = %s", num_str(r->g1, b1),
		    num_str(r->g2, b2));
		return -1;
	}
	if (!(r->n >= 1e-3 && r->n <= 1e3)) {
		erk_fail(e, &par[P_N], "flow index out of range [0.001, 1000]: "
		    "%s", num_str(r->n, b1));
		return -1;
	}
	if (ann && !(r->n >= ANN_NMIN)) {
		erk_fail(e, &par[P_N], "flow index below %g in an annulus "
		    "(a nearly plastic fluid; the slit takes it): %s", ANN_NMIN,
		    num_str(r->n, b1));
		return -1;
	}
	if (!ann && !*warned && r->g1 > 0.1 * r->g2) {
		warnx("line %ld: h/b = %s > 0.1: the slit model needs h << b "
		    "(said once)", erk_line(e), num_str(r->g1 / r->g2, b1));
		*warned = 1;
	}
	return 0;
}

/* the record's slit, as a Herschel-Bulkley one (n = 1: Bingham) */
static void
rec_hb_slit(const struct flowrec *in, struct hb_slit *s)
{
	s->U = in->U;
	s->h = in->g1;
	s->b = in->g2;
	s->tau_y = in->tau_y;
	s->K = in->visc;
	s->n = in->n;
}

static void
slit_record(struct erk *e, int *warned)
{
	struct flowrec in;
	struct hb_slit hs;
	struct slit s;
	struct slit_state st;
	double Q, x = 0;
	int r = SLIT_OK;

	if (get_record(e, warned, &in) != 0)
		return;
	rec_hb_slit(&in, &hs);
	hb_bingham_slit(&hs, in.visc, &s);
	Q = in.Q;
	switch (solve) {
	case S_DPDX:
		r = slit_dpdx(&s, Q, &st);
		x = st.dpdx;
		break;
	case S_TAU_Y:
		r = slit_solve_tau_y(&s, Q, in.dpdx, &x, &st);
		s.tau_y = x;
		break;
	case S_Q:
		r = slit_state_at(&s, in.dpdx, &st, &x);
		x = no_rounding_flow(x, s.b * s.h * s.U);
		Q = x;
		break;
	case S_ETA:
		r = slit_solve_eta(&s, Q, in.dpdx, &x, &st);
		s.eta = x;
		break;
	}
	if (!solved(e, r, st.type, x, 0, s.h, slit_point, &s, &st))
		return;
	put_state(e, &s, Q, &st, x);
	if (power_law)
		erk_num(e, O_TAUY, s.tau_y);
}

/*
 * After the solve: why it has no answer, or the profile from lo to hi;
 * 1 when the result columns are still to be written.
 */
static int
solved(struct erk *e, int r, enum slit_type type, double least, double lo,
    double hi, profile_fn *at, const void *arg, const void *st)
{
	if (r != SLIT_OK) {
		fail_type(e, solve, r, type, least);
		return 0;
	}
	if (profile) {
		put_profile(e, lo, hi, at, arg, st);
		return 0;
	}
	return 1;
}

/*
 * A flow rate of rounding size against the wall's own flow (b h U/2, or
 * the annulus's) is zero, and leaves P, T, V, A undefined, not huge.
 */
static double
no_rounding_flow(double Q, double wall)
{
	return fabs(Q) <= 1e-13 * fabs(wall) ? 0 : Q;
}

static void
put_state(struct erk *e, const struct slit *s, double Q,
    const struct slit_state *st, double x)
{
	struct slit_dimless d;
	double Pa;

	put_flow(e, O_TYPE, x, st->dpdx, st->type, st->y1, st->y2,
	    st->tau_w0, st->tau_wh);
	if (slit_dimless(s, Q, st, &d) == SLIT_OK) {
		erk_num_or_empty(e, O_P, d.P);
		erk_num(e, O_T, num_no_minus0(d.T));	/* no "-0" for Q < 0 */
		erk_num(e, O_V, num_no_minus0(d.V));
		erk_num_or_empty(e, O_A, d.A);
		if (slit_approx(d.T, d.V, &Pa) == 0) {
			erk_num(e, O_PAPPROX, Pa);
			erk_num(e, O_APPROXERR, Pa / d.P - 1);
		}
	}
}

/*
 * The unknown x, dp (with l), then from column t on: the type, the plug
 * edges and the wall stresses.
 */
static void
put_flow(struct erk *e, size_t t, double x, double dpdx, enum slit_type type,
    double y1, double y2, double tw0, double twh)
{
	erk_num_or_empty(e, O_X, x);
	if (erk_have(&par[P_L]))
		erk_num_or_empty(e, O_DP, dpdx * erk_get(e, &par[P_L]));
	erk_str(e, t, slit_type_name(type));
	erk_num_or_empty(e, t + 1, y1);
	erk_num_or_empty(e, t + 2, y2);
	erk_num_or_empty(e, t + 3, tw0);
	erk_num_or_empty(e, t + 4, twh);
}

/*
 * N + 1 points from lo to hi (both walls exactly), each after the
 * record's own fields: at(arg, st, x, &u, &tau, &gamma) gives the profile.
 */
static void
put_profile(struct erk *e, double lo, double hi, profile_fn *at,
    const void *arg, const void *st)
{
	double x, u, tau, gamma;
	long i;

	for (i = 0; i <= profile; i++) {
		/* the last point exactly on the wall, not i * (h / N) */
		x = i == profile ? hi : lo + (hi - lo) * ((double)i /
		    (double)profile);
		at(arg, st, x, &u, &tau, &gamma);
		erk_num(e, F_Y, x);
		erk_num(e, F_U, u);
		erk_num_or_empty(e, F_TAU, tau);
		erk_num_or_empty(e, F_GAMMA, gamma);
		erk_record_row(e);
	}
}

static void
slit_point(const void *s, const void *st, double y, double *u, double *tau,
    double *gamma)
{
	slit_profile_at(s, st, y, u, tau, gamma);
}

static void
hb_point(const void *s, const void *st, double y, double *u, double *tau,
    double *gamma)
{
	hb_profile_at(s, st, y, u, tau, gamma);
}

static void
annulus_point(const void *a, const void *st, double r, double *u,
    double *tau, double *gamma)
{
	/* the struct keeps its quadrature rules: not const inside */
	annulus_profile_at((struct annulus *)a, st, r, u, tau, gamma);
}

/* Why an inverse has no answer, in the terms of the record. */
static void
fail_type(struct erk *e, int what, int r, enum slit_type type, double least)
{
	const char *u = unknowns[what];

	if (r == SLIT_ENOTUNIQUE && geometry == G_ANNULUS &&
	    type != SLIT_NO_FLOW)
		erk_fail(e, NULL, "%s is not unique: more than one value fits "
		    "this flow (the least is %.6g)", u, least);
	else if (r == SLIT_ENOTUNIQUE) {
		if (what == S_TAU_Y && isfinite(least))
			erk_fail(e, NULL, "%s is not determined: dpdx does not "
			    "depend on it in this flow (%s); any %s >= %.6g "
			    "fits", u, slit_type_name(type), u, least);
		else
			erk_fail(e, NULL, "%s is not determined: dpdx does not "
			    "depend on it in this flow (%s)", u,
			    slit_type_name(type));
	} else if (r == SLIT_ELOW)
		erk_fail(e, NULL, "no %s fits: dpdx is too small for this "
		    "flow", u);
	else if (r == SLIT_EHIGH)
		erk_fail(e, NULL, "no %s fits: dpdx is too large for this "
		    "flow", u);
	else
		erk_fail(e, NULL, "%s", slit_strerror(r));
}

/*
 * The Bingham idealisation: the pressure gradient of the Bingham fluid
 * with the same yield stress whose line meets the flow curve at the
 * flow's largest wall shear rate gw (viscosity K gw^(n-1)); NAN when
 * there is no shear.
 */
static double
bingham_slit(const struct hb_slit *h, double Q, double gw)
{
	struct slit s;
	struct slit_state st;

	hb_bingham_slit(h, hb_eta_equiv(h->K, h->n, gw), &s);
	if (!(s.eta > 0 && isfinite(s.eta)) ||
	    slit_dpdx(&s, Q, &st) != SLIT_OK)
		return NAN;
	return st.dpdx;
}

static double
bingham_annulus(const struct annulus *a, double Q, double gw)
{
	static struct annulus b;	/* keeps its quadrature rules */
	struct annulus_state st;

	b.U = a->U;
	b.tau_y = a->tau_y;
	b.K = hb_eta_equiv(a->K, a->n, gw);
	b.n = 1;
	b.ri = a->ri;
	b.ro = a->ro;
	if (!(b.K > 0 && isfinite(b.K)) || annulus_dpdx(&b, Q, &st) != SLIT_OK)
		return NAN;
	return st.dpdx;
}

/* the larger |du/dy| of the two walls */
static double
wall_rate(double g0, double g1)
{
	g0 = fabs(g0);
	g1 = fabs(g1);
	return g0 > g1 ? g0 : g1;
}

/* a result and its relative error against the exact x */
static void
put_pair(struct erk *e, size_t i, double approx, double x)
{
	erk_num_or_empty(e, i, approx);
	if (isfinite(approx) && x != 0 && isfinite(x))
		erk_num(e, i + 1, approx / x - 1);
}

static void
hb_record(struct erk *e, int *warned)
{
	struct flowrec in;
	struct hb_slit s;
	struct hb_state st;
	double Q, x = 0, least = NAN, gw;
	int r = SLIT_OK;

	if (get_record(e, warned, &in) != 0)
		return;
	rec_hb_slit(&in, &s);
	Q = in.Q;
	switch (solve) {
	case S_DPDX:
		r = hb_dpdx(&s, Q, &st);
		x = st.dpdx;
		break;
	case S_TAU_Y:
		r = hb_solve_tau_y(&s, Q, in.dpdx, &x, &st);
		least = x;
		s.tau_y = x;
		break;
	case S_Q:
		r = hb_solve_Q(&s, in.dpdx, &x, &st);
		x = no_rounding_flow(x, s.b * s.h * s.U);
		Q = x;
		break;
	case S_K:
		r = hb_solve_K(&s, Q, in.dpdx, &x, &st);
		s.K = x;
		break;
	}
	if (!solved(e, r, st.type, least, 0, s.h, hb_point, &s, &st))
		return;
	put_flow(e, H_TYPE, x, st.dpdx, st.type, st.y1, st.y2, st.tau_w0,
	    st.tau_wh);
	if (st.type != SLIT_NO_FLOW) {
		gw = wall_rate(st.gamma_w0, st.gamma_wh);
		put_bingham(e, gw, bingham_slit(&s, Q, gw), st.dpdx);
	}
	if (power_law)
		erk_num(e, H_TAUY, s.tau_y);
}

/* gamma_w, and the Bingham idealisation's p' and its error */
static void
put_bingham(struct erk *e, double gw, double pb, double dpdx)
{
	erk_num(e, H_GW, gw);
	put_pair(e, H_BING, pb, dpdx);
}

static void
annulus_record(struct erk *e)
{
	static struct annulus a;	/* keeps its quadrature rules */
	struct flowrec in;
	struct annulus_state st;
	struct hb_slit hs;
	struct hb_state hst;
	struct slit bs;
	struct slit_state bst;
	double Q, x = 0, ps = NAN, gw;
	int ret = SLIT_OK;

	if (get_record(e, NULL, &in) != 0)
		return;
	a.U = in.U;
	a.ri = in.g1;
	a.ro = in.g2;
	a.tau_y = in.tau_y;
	a.K = in.visc;
	a.n = in.n;
	Q = in.Q;
	switch (solve) {
	case S_DPDX:
		ret = annulus_dpdx_slit(&a, Q, &st, &ps);
		x = st.dpdx;
		break;
	case S_TAU_Y:
		ret = annulus_solve_tau_y(&a, Q, in.dpdx, &x, &st);
		a.tau_y = x;
		break;
	case S_Q:
		ret = annulus_solve_Q(&a, in.dpdx, &x, &st);
		x = no_rounding_flow(x, 3.14159265358979323846 * (a.ro - a.ri) *
		    (a.ro + a.ri) * a.U);
		Q = x;
		break;
	case S_ETA:
	case S_K:
		ret = annulus_solve_K(&a, Q, in.dpdx, &x, &st);
		a.K = x;
		break;
	}
	if (!solved(e, ret, st.type, x, a.ri, a.ro, annulus_point, &a, &st))
		return;
	if (solve != S_DPDX) {
		/* the slit approximation of the same flow */
		annulus_slit(&a, &hs);
		if (fluid == FL_BINGHAM) {
			hb_bingham_slit(&hs, hs.K, &bs);
			if (slit_dpdx(&bs, Q, &bst) == SLIT_OK)
				ps = bst.dpdx;
		} else if (hb_dpdx(&hs, Q, &hst) == SLIT_OK)
			ps = hst.dpdx;
	}
	put_flow(e, H_TYPE, x, st.dpdx, st.type, st.r1, st.r2, st.tau_wi,
	    st.tau_wo);
	if (st.type != SLIT_NO_FLOW)
		put_pair(e, H_SLIT, ps, st.dpdx);
	if (fluid == FL_HB && st.type != SLIT_NO_FLOW) {
		gw = wall_rate(st.gamma_wi, st.gamma_wo);
		put_bingham(e, gw, bingham_annulus(&a, Q, gw), st.dpdx);
	}
	if (power_law)
		erk_num(e, H_TAUY, a.tau_y);
}
