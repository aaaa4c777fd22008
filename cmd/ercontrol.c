/*
 * ercontrol: a linear structure with ER/MR dampers under a ground-motion
 * record (t, ag), passive and semi-active control (CONTROL.md).  Appends
 * the response to each record, or with --summary writes one row per
 * quantity (peak, time of the peak, rms, ratio to a reference run) and
 * the energy balance.  The structure, the integrator and the laws are in
 * lib/structure.c, lib/care.c and lib/control.c.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "control.h"
#include "erk.h"
#include "hysfile.h"
#include "hysteresis.h"
#include "num.h"
#include "opt.h"
#include "structure.h"
#include "util.h"

enum { P_T, P_AG, NPAR };

static struct erk_param par[NPAR] = {
	PARAM("t", DIM_TIME, PAR_USED | PAR_REQUIRED | PAR_NOOPTION, 0,
	    "time, s"),
	PARAM("ag", DIM_ACCEL, PAR_USED | PAR_REQUIRED | PAR_NOOPTION, 0,
	    "ground acceleration, m/s^2"),
};

enum { OPT_PRESET = 512, OPT_MASS, OPT_STIFF, OPT_DAMPING, OPT_ZETA,
	OPT_STRUCTURE, OPT_DAMPER, OPT_CONTROL, OPT_REFERENCE, OPT_SUMMARY,
	OPT_TSCALE, OPT_STEP, OPT_SAMPLE, OPT_OBJECTIVE, OPT_SWEEP,
	OPT_LQR_ACC, OPT_LQR_QA, OPT_LQR_QD, OPT_LQR_QV, OPT_LQR_R,
	OPT_LYAP_QX, OPT_LYAP_QV, OPT_MHF_GAIN, OPT_CSKY, OPT_GENERATE,
	OPT_SEED, OPT_DURATION, OPT_RATE, OPT_KT_WG, OPT_KT_ZG, OPT_PGA,
	OPT_OBSERVER, OPT_KF_GAMMA };

static const struct option longopts[] = {
	{ "preset", required_argument, NULL, OPT_PRESET },
	{ "mass", required_argument, NULL, OPT_MASS },
	{ "stiffness", required_argument, NULL, OPT_STIFF },
	{ "damping", required_argument, NULL, OPT_DAMPING },
	{ "zeta", required_argument, NULL, OPT_ZETA },
	{ "structure", required_argument, NULL, OPT_STRUCTURE },
	{ "damper", required_argument, NULL, OPT_DAMPER },
	{ "control", required_argument, NULL, OPT_CONTROL },
	{ "reference", required_argument, NULL, OPT_REFERENCE },
	{ "summary", no_argument, NULL, OPT_SUMMARY },
	{ "time-scale", required_argument, NULL, OPT_TSCALE },
	{ "step", required_argument, NULL, OPT_STEP },
	{ "sample", required_argument, NULL, OPT_SAMPLE },
	{ "objective", required_argument, NULL, OPT_OBJECTIVE },
	{ "sweep", required_argument, NULL, OPT_SWEEP },
	{ "lqr-acc", required_argument, NULL, OPT_LQR_ACC },
	{ "lqr-qa", required_argument, NULL, OPT_LQR_QA },
	{ "lqr-qd", required_argument, NULL, OPT_LQR_QD },
	{ "lqr-qv", required_argument, NULL, OPT_LQR_QV },
	{ "lqr-r", required_argument, NULL, OPT_LQR_R },
	{ "lyap-qx", required_argument, NULL, OPT_LYAP_QX },
	{ "lyap-qv", required_argument, NULL, OPT_LYAP_QV },
	{ "mhf-gain", required_argument, NULL, OPT_MHF_GAIN },
	{ "c-sky", required_argument, NULL, OPT_CSKY },
	{ "generate", required_argument, NULL, OPT_GENERATE },
	{ "seed", required_argument, NULL, OPT_SEED },
	{ "duration", required_argument, NULL, OPT_DURATION },
	{ "rate", required_argument, NULL, OPT_RATE },
	{ "kt-wg", required_argument, NULL, OPT_KT_WG },
	{ "kt-zg", required_argument, NULL, OPT_KT_ZG },
	{ "pga", required_argument, NULL, OPT_PGA },
	{ "observer", no_argument, NULL, OPT_OBSERVER },
	{ "kf-gamma", required_argument, NULL, OPT_KF_GAMMA },
	{ NULL, 0, NULL, 0 }
};

static const char options_help[] =
"  --preset dyke1996     the 3-story model of Dyke et al. (1996) with its\n"
"                        MR damper (Spencer model) on story 1\n"
"  --mass LIST           floor masses, kg, from the ground floor up\n"
"  --stiffness LIST      story stiffnesses, N/m\n"
"  --damping LIST        story dampings, N s/m\n"
"  --zeta LIST           modal damping ratios (the last for the modes\n"
"                        beyond)\n"
"  --structure FILE      full M, C, K: rows 'M a b ...', 'C ...', 'K ...'\n"
"  --damper SPEC         story=I,MODEL[,key=value...]; MODEL viscous (c),\n"
"                        dyke1996, bouc-wen or spencer (alpha, c0, c1, k0,\n"
"                        k1, f0, gamma, beta, A, n, each NAME or NAME_1,\n"
"                        NAME_2 for its u and u^2 terms), bingham\n"
"                        (plates, thick, l, b, hi, ho, eta, alpha, beta,\n"
"                        v0: linear below |v| = v0, default 1 mm/s),\n"
"                        cheb=FILE (an erfit model f(x, v, E)), hys=FILE\n"
"                        (an erident hysteresis model); and vmax,\n"
"                        lag (the rate eta, 1/s); repeatable\n"
"  --control LAW         none, off, on, constant=V, sweep, clipped-optimal,\n"
"                        lyapunov, bang-bang, max-energy, mhf, skyhook,\n"
"                        inverse=FILE (an erfit inverse model, with the\n"
"                        LQR's wanted force) (default off)\n"
"  --reference LAW       --summary: the same run under LAW beside it\n"
"  --summary             one row per quantity: peak, t_peak, rms[, ratio]\n"
"  --time-scale S        multiply the record's time by S\n"
"  --step DT             the RK4 step, s (default from the structure, and\n"
"                        shorter where a damper is stiff)\n"
"  --sample DT           control sampling interval (default each record)\n"
"  --objective Q         sweep: minimise the peak of column Q (default\n"
"                        the largest peak drift, 'drift'; 'acc' the\n"
"                        largest peak absolute acceleration)\n"
"  --sweep N             sweep: N commands from 0 to vmax (default 21)\n"
"  --lqr-acc K, --lqr-qa Q, --lqr-qd Q, --lqr-qv Q, --lqr-r R\n"
"                        clipped-optimal's LQR weights: floor K's\n"
"                        absolute acceleration (default the top, weight\n"
"                        1), drifts, drift velocities, force (1e-12)\n"
"  --observer            clipped-optimal, inverse: the state from a Kalman\n"
"                        filter on the floors' absolute accelerations and\n"
"                        the damper forces, not the full state\n"
"  --kf-gamma G          the filter's ground-motion to sensor noise\n"
"                        intensity ratio (default 25)\n"
"  --lyap-qx Q, --lyap-qv Q  lyapunov's Q (default 1, 1)\n"
"  --mhf-gain G          mhf: g, N/m (default the story's stiffness)\n"
"  --c-sky C             skyhook: the sky damper, N s/m\n"
"  --generate kanai-tajimi  write a seeded synthetic record t, ag\n"
"  --seed N, --duration S, --rate HZ, --kt-wg W, --kt-zg Z, --pga A\n";

static struct structure st;
static int have_struct, preset;
static double masses[ST_MAXN], stiff[ST_MAXN], damps[ST_MAXN],
    zetas[ST_MAXN];
static int nmass, nstiff, ndamp, nzeta;
static const char *struct_path;
static struct st_damper dampers[ST_MAXD];
static struct cheb_model chebs[ST_MAXD];
static int ndampers;
static int law = CTL_OFF, reflaw = -1, summary;
static const char *inv_path;
static struct cheb_model invmodel;
static int inv_loaded;
static double law_v, ref_v;
static double tscale = 1, hstep, tsample;
static const char *objective = "drift";
static long nsweep = 21;
static int lqr_acc;
static double lqr_qa = 1, lqr_qd, lqr_qv, lqr_r = 1e-12;
static int observer;
static double kf_gamma = 25;
static double lyap_qx = 1, lyap_qv = 1, mhf_gain = NAN, csky = NAN;
static int generate;
static uint64_t seed = 1;
static double gen_dur = 20, gen_rate = 100, kt_wg = 15.6, kt_zg = 0.6,
    kt_pga = 3;

static int	opt(int, const char *);

static const struct erk_spec spec = {
	"ercontrol",
	"usage: ercontrol (--preset dyke1996 | --mass L --stiffness L\n"
	"           (--damping L | --zeta L) | --structure FILE)\n"
	"           [--damper SPEC]... [--control LAW] [--summary\n"
	"           [--reference LAW]] [options] < records\n"
	"       ercontrol --generate kanai-tajimi [--seed N] [options]",
	"Simulates a linear structure with dampers under the ground motion\n"
	"(t, ag) of the records, by RK4 with ag linear inside a record step,\n"
	"and appends x1..xn, v1..vn (relative to the ground), a1..an\n"
	"(absolute), d1..dn (story drifts), f1..fm, u1..um (lagged command),\n"
	"cmd1..cmdm (the law's command).",
	options_help, par, NPAR, longopts, NULL, opt
};

static double
num(const char *name, const char *arg)
{
	double x = erk_parse_option_number(name, arg);

	if (!isfinite(x))
		erk_usage("%s: not a finite number: '%s'", name, arg);
	return x;
}

static double
positive(const char *name, const char *arg)
{
	double x = num(name, arg);

	if (!(x > 0))
		erk_usage("%s: must be > 0: '%s'", name, arg);
	return x;
}

static int
list(const char *name, const char *arg, double *v, int nonneg)
{
	char *s = xstrdup(arg), *rest = s, *p;
	int n = 0;

	while ((p = opt_item(&rest, OPT_SKIP_EMPTY)) != NULL) {
		if (n == ST_MAXN)
			erk_usage("%s: at most %d values", name, ST_MAXN);
		v[n] = num(name, p);
		if (nonneg ? !(v[n] >= 0) : !(v[n] > 0))
			erk_usage("%s: each value must be %s: '%s'", name,
			    nonneg ? ">= 0" : "> 0", p);
		n++;
	}
	free(s);
	if (n == 0)
		erk_usage("%s: an empty list", name);
	return n;
}

static int
parse_law(const char *name, const char *arg, double *v)
{
	int l;

	if (strncmp(arg, "constant=", 9) == 0) {
		*v = num(name, arg + 9);
		if (*v < 0)
			erk_usage("%s: constant=V needs V >= 0", name);
		return CTL_CONSTANT;
	}
	if (strncmp(arg, "inverse=", 8) == 0) {
		if (inv_path && strcmp(inv_path, arg + 8) != 0)
			erk_usage("%s: one inverse model for the run", name);
		inv_path = arg + 8;
		return CTL_INVERSE;
	}
	if ((l = ctl_law_byname(arg)) < 0 || l == CTL_CONSTANT ||
	    l == CTL_INVERSE)
		erk_usage("%s: unknown law '%s' (none, off, on, constant=V, "
		    "sweep, clipped-optimal, lyapunov, bang-bang, max-energy, "
		    "mhf, skyhook, inverse=FILE)", name, arg);
	return l;
}

/* a hysteretic parameter key: NAME, NAME_1 or NAME_2 */
static int
hys_key(struct hys_model *m, const char *key, double x)
{
	int i, k = 0;
	size_t len = strlen(key);

	if (len > 2 && key[len - 2] == '_' && (key[len - 1] == '1' ||
	    key[len - 1] == '2')) {
		k = key[len - 1] - '0';
		len -= 2;
	}
	for (i = 0; i < HYS_NP; i++)
		if (strlen(hys_param_names[i]) == len &&
		    strncmp(hys_param_names[i], key, len) == 0) {
			m->p[i][k] = x;
			return 0;
		}
	return -1;
}

static void
load_cheb(const char *path, struct cheb_model *m)
{
	char err[256];
	FILE *fp;

	if ((fp = fopen(path, "r")) == NULL)
		die("%s: %s", path, strerror(errno));
	if (hys_file_is_model(fp))
		die("%s: a hysteretic model (erident hysteresis): give it as "
		    "hys=FILE", path);
	if (cheb_model_read(fp, m, err, sizeof(err)) != 0)
		die("%s: %s", path, err);
	fclose(fp);
}

/* a hysteretic model file of erident hysteresis; its control is the
 * damper's command */
static void
load_hys(const char *path, struct hys_model *m)
{
	char err[256], control[HYS_NAMESZ];
	FILE *fp;

	if ((fp = fopen(path, "r")) == NULL)
		die("%s: %s", path, strerror(errno));
	if (hys_model_read(fp, m, control, sizeof(control), err,
	    sizeof(err)) != 0)
		die("%s: %s", path, err);
	fclose(fp);
}

static void
parse_damper(const char *arg)
{
	struct st_damper *d;
	char *s, *rest, *p, *eq;
	int model = 0, k;
	double x;

	if (ndampers == ST_MAXD)
		erk_usage("--damper: at most %d dampers", ST_MAXD);
	d = &dampers[ndampers];
	memset(d, 0, sizeof(*d));
	d->story = -1;
	d->vmax = NAN;
	d->eta = NAN;
	d->cx = d->cv = d->ce = -1;
	rest = s = xstrdup(arg);
	while ((p = opt_item(&rest, OPT_SKIP_EMPTY)) != NULL) {
		eq = strchr(p, '=');
		if (strcmp(p, "viscous") == 0 || strcmp(p, "dyke1996") == 0 ||
		    strcmp(p, "bouc-wen") == 0 || strcmp(p, "spencer") == 0 ||
		    strcmp(p, "bingham") == 0 || strncmp(p, "cheb=", 5) == 0 ||
		    strncmp(p, "hys=", 4) == 0) {
			if (model)
				erk_usage("--damper: two models in '%s'", arg);
			model = 1;
			if (strcmp(p, "viscous") == 0)
				d->kind = SD_VISCOUS;
			else if (strcmp(p, "dyke1996") == 0) {
				d->kind = SD_HYS;
				hys_dyke1996(&d->hys);
				if (isnan(d->vmax))
					d->vmax = 2.25;
			} else if (strcmp(p, "bouc-wen") == 0 ||
			    strcmp(p, "spencer") == 0) {
				d->kind = SD_HYS;
				memset(&d->hys, 0, sizeof(d->hys));
				d->hys.kind = p[0] == 'b' ? HYS_BOUC_WEN :
				    HYS_SPENCER;
				d->hys.p[HP_N][0] = 2;
				d->hys.eta = INFINITY;
			} else if (strncmp(p, "hys=", 4) == 0) {
				d->kind = SD_HYS;
				load_hys(p + 4, &d->hys);
			} else if (strcmp(p, "bingham") == 0) {
				d->kind = SD_BINGHAM;
				d->dev.plates = 1;
			} else {
				d->kind = SD_CHEB;
				load_cheb(p + 5, &chebs[ndampers]);
				d->cheb = &chebs[ndampers];
			}
			continue;
		}
		if (eq == NULL)
			erk_usage("--damper: 'key=value' or a model, not '%s' in "
			    "'%s'", p, arg);
		*eq++ = '\0';
		if (strcmp(p, "story") == 0) {
			x = num("--damper story", eq);
			if (x != floor(x) || x < 1 || x > ST_MAXN)
				erk_usage("--damper: story=%s is not a story "
				    "(1 to %d)", eq, ST_MAXN);
			d->story = (int)x;
			continue;
		}
		x = num("--damper", eq);
		if (strcmp(p, "vmax") == 0) {
			if (!(x >= 0))
				erk_usage("--damper: vmax must be >= 0");
			d->vmax = x;
		} else if (strcmp(p, "lag") == 0) {
			if (!(x > 0))
				erk_usage("--damper: lag (a rate, 1/s) must be "
				    "> 0");
			d->eta = x;
		} else if (!model)
			erk_usage("--damper: the model comes before its "
			    "parameters in '%s'", arg);
		else if (d->kind == SD_VISCOUS && strcmp(p, "c") == 0)
			d->c = x;
		else if (d->kind == SD_HYS && hys_key(&d->hys, p, x) == 0)
			;
		else if (d->kind == SD_BINGHAM) {
			if (strcmp(p, "plates") == 0)
				d->dev.plates = (int)x;
			else if (strcmp(p, "thick") == 0)
				d->dev.thick = x;
			else if (strcmp(p, "l") == 0)
				d->dev.l = x;
			else if (strcmp(p, "b") == 0)
				d->dev.b = x;
			else if (strcmp(p, "hi") == 0)
				d->dev.hi = x;
			else if (strcmp(p, "ho") == 0)
				d->dev.ho = x;
			else if (strcmp(p, "eta") == 0)
				d->dev.eta = x;
			else if (strcmp(p, "alpha") == 0)
				d->alpha = x;
			else if (strcmp(p, "beta") == 0)
				d->beta = x;
			else if (strcmp(p, "v0") == 0 && x > 0)
				d->v0 = x;
			else
				erk_usage("--damper: bingham has no key '%s'",
				    p);
		} else
			erk_usage("--damper: the %s model has no key '%s'",
			    d->kind == SD_VISCOUS ? "viscous" : d->kind ==
			    SD_HYS ? "hysteretic" : "cheb", p);
	}
	free(s);
	if (!model)
		erk_usage("--damper: no model in '%s'", arg);
	if (d->story < 0)
		erk_usage("--damper: story=I is needed in '%s'", arg);
	if (isnan(d->vmax))
		d->vmax = d->kind == SD_VISCOUS ? 0 : 1;
	if (isnan(d->eta))
		d->eta = d->kind == SD_HYS && isfinite(d->hys.eta) ?
		    d->hys.eta : INFINITY;
	if (d->kind == SD_HYS)
		d->hys.eta = d->eta;
	if (d->kind == SD_BINGHAM) {
		if (damper_check(&d->dev) != DAMPER_OK || !(d->alpha >= 0) ||
		    !(d->beta > 0))
			erk_usage("--damper: bingham needs plates (odd), "
			    "thick, l, b, hi (if plates > 1), ho, eta > 0 and "
			    "alpha >= 0, beta > 0");
	}
	if (d->kind == SD_CHEB) {
		if (d->cheb->absvar >= 0)
			die("%s: an inverse model, not a forward model "
			    "f(x, v, E)", arg);
		for (k = 0; k < d->cheb->nvar; k++) {
			const char *nm = d->cheb->name[k];

			if (strcmp(nm, "x") == 0)
				d->cx = k;
			else if (strcmp(nm, "v") == 0)
				d->cv = k;
			else if (strcmp(nm, "E") == 0 || strcmp(nm, "I") ==
			    0 || strcmp(nm, "V") == 0 || strcmp(nm, "u") == 0)
				d->ce = k;
			else
				die("%s: variable %s is none of x, v and the "
				    "field (E, I, V or u)", arg, nm);
		}
		if (d->cv < 0)
			die("%s: the model has no velocity v", arg);
	}
	ndampers++;
}

/* the options that set one number: > 0, or only finite */
static const struct numopt {
	int c;
	const char *name;
	double *to;
	int positive;
} numopts[] = {
	{ OPT_TSCALE, "--time-scale", &tscale, 1 },
	{ OPT_STEP, "--step", &hstep, 1 },
	{ OPT_SAMPLE, "--sample", &tsample, 1 },
	{ OPT_LQR_QA, "--lqr-qa", &lqr_qa, 0 },
	{ OPT_LQR_QD, "--lqr-qd", &lqr_qd, 0 },
	{ OPT_LQR_QV, "--lqr-qv", &lqr_qv, 0 },
	{ OPT_LQR_R, "--lqr-r", &lqr_r, 1 },
	{ OPT_LYAP_QX, "--lyap-qx", &lyap_qx, 1 },
	{ OPT_LYAP_QV, "--lyap-qv", &lyap_qv, 1 },
	{ OPT_MHF_GAIN, "--mhf-gain", &mhf_gain, 1 },
	{ OPT_KF_GAMMA, "--kf-gamma", &kf_gamma, 1 },
	{ OPT_CSKY, "--c-sky", &csky, 1 },
	{ OPT_DURATION, "--duration", &gen_dur, 1 },
	{ OPT_RATE, "--rate", &gen_rate, 1 },
	{ OPT_KT_WG, "--kt-wg", &kt_wg, 1 },
	{ OPT_KT_ZG, "--kt-zg", &kt_zg, 1 },
	{ OPT_PGA, "--pga", &kt_pga, 1 },
};

static int
opt(int c, const char *arg)
{
	static const char *const presets[] = { "dyke1996" };
	static const char *const generators[] = { "kanai-tajimi" };
	/* the lists OPT_MASS to OPT_ZETA; the last two may hold zeros */
	static const char *const list_names[] = { "--mass", "--stiffness",
	    "--damping", "--zeta" };
	static double *const list_to[] = { masses, stiff, damps, zetas };
	static int *const list_n[] = { &nmass, &nstiff, &ndamp, &nzeta };
	size_t i;
	int k;

	for (i = 0; i < LEN(numopts); i++)
		if (numopts[i].c == c) {
			*numopts[i].to = numopts[i].positive ?
			    positive(numopts[i].name, arg) :
			    num(numopts[i].name, arg);
			return 0;
		}
	switch (c) {
	case OPT_PRESET:
		preset = 1 + erk_keyword("--preset", arg, presets, LEN(presets),
		    NULL);
		return 0;
	case OPT_MASS:
	case OPT_STIFF:
	case OPT_DAMPING:
	case OPT_ZETA:
		k = c - OPT_MASS;
		*list_n[k] = list(list_names[k], arg, list_to[k], k >= 2);
		return 0;
	case OPT_STRUCTURE:
		struct_path = arg;
		return 0;
	case OPT_DAMPER:
		parse_damper(arg);
		return 0;
	case OPT_CONTROL:
		law = parse_law("--control", arg, &law_v);
		return 0;
	case OPT_REFERENCE:
		reflaw = parse_law("--reference", arg, &ref_v);
		if (reflaw == CTL_SWEEP)
			erk_usage("--reference: sweep is not a reference");
		return 0;
	case OPT_SUMMARY:
		summary = 1;
		return 0;
	case OPT_OBJECTIVE:
		objective = arg;
		return 0;
	case OPT_SWEEP:
		nsweep = erk_parse_option_count("--sweep", arg, 2, 10000);
		return 0;
	case OPT_LQR_ACC:
		lqr_acc = (int)erk_parse_option_count("--lqr-acc", arg, 0,
		    ST_MAXN);
		return 0;
	case OPT_OBSERVER:
		observer = 1;
		return 0;
	case OPT_GENERATE:
		generate = 1 + erk_keyword("--generate", arg, generators,
		    LEN(generators), NULL);
		return 0;
	case OPT_SEED:
		seed = (uint64_t)erk_parse_option_count("--seed", arg, 0,
		    2147483647L);
		return 0;
	}
	return -1;
}

/*
 * --structure FILE: '#' comments, blank lines, and rows "M a b ...",
 * "C ...", "K ..." (n of each, in order, n numbers each).
 */
static void
read_structure(const char *path)
{
	FILE *fp;
	char line[8192], *p, *end;
	int row[3] = { 0, 0, 0 }, n = 0, lineno = 0, k, j;
	double *mat;

	if ((fp = fopen(path, "r")) == NULL)
		die("%s: %s", path, strerror(errno));
	memset(&st, 0, sizeof(st));
	while (fgets(line, sizeof(line), fp)) {
		lineno++;
		p = line;
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '#' || *p == '\n' || *p == '\r' || *p == '\0')
			continue;
		k = *p == 'M' ? 0 : *p == 'C' ? 1 : *p == 'K' ? 2 : -1;
		if (k < 0 || (p[1] != ' ' && p[1] != '\t'))
			die("%s:%d:%d: a row starts with M, C or K", path,
			    lineno, (int)(p - line) + 1);
		mat = k == 0 ? st.M : k == 1 ? st.C : st.K;
		p++;
		for (j = 0;; j++) {
			double x;

			while (*p == ' ' || *p == '\t')
				p++;
			if (*p == '\n' || *p == '\r' || *p == '\0')
				break;
			errno = 0;
			x = strtod(p, &end);
			if (end == p || !isfinite(x) || (*end != ' ' && *end !=
			    '\t' && *end != '\n' && *end != '\r' && *end !=
			    '\0'))
				die("%s:%d:%d: not a number", path, lineno,
				    (int)(p - line) + 1);
			if (n == 0 && row[0] == 0 && k == 0 && j >= ST_MAXN)
				die("%s:%d:%d: more than %d columns", path,
				    lineno, (int)(p - line) + 1, ST_MAXN);
			if (n > 0 && j >= n)
				die("%s:%d:%d: more than %d numbers in the row",
				    path, lineno, (int)(p - line) + 1, n);
			if (row[k] >= (n > 0 ? n : ST_MAXN))
				die("%s:%d:1: more than %d %c rows", path,
				    lineno, n, "MCK"[k]);
			mat[row[k] * (n > 0 ? n : ST_MAXN) + j] = x;
			p = end;
		}
		if (n == 0) {
			if (k != 0)
				die("%s:%d:1: the first row must be an M row",
				    path, lineno);
			n = j;
			/* move the first row into place */
		} else if (j != n)
			die("%s:%d:1: %d numbers, the first row had %d", path,
			    lineno, j, n);
		row[k]++;
	}
	fclose(fp);
	for (k = 0; k < 3; k++)
		if (row[k] != n || n == 0)
			die("%s: %d %c rows, not %d (the number of columns)",
			    path, row[k], "MCK"[k], n);
	st.n = n;
	if ((k = st_check(&st)) != ST_OK)
		die("%s: %s", path, st_strerror(k));
}

static void
build_structure(void)
{
	int e, i;

	if (preset) {
		static const double m[3] = { 98.3, 98.3, 98.3 };
		static const double K[9] = { 12.0e5, -6.84e5, 0, -6.84e5,
			13.7e5, -6.84e5, 0, -6.84e5, 6.84e5 };
		static const double C[9] = { 175, -50, 0, -50, 100, -50, 0,
			-50, 50 };

		if (nmass || nstiff || ndamp || nzeta || struct_path)
			erk_usage("--preset excludes --mass, --stiffness, "
			    "--damping, --zeta and --structure");
		memset(&st, 0, sizeof(st));
		st.n = 3;
		for (i = 0; i < 3; i++)
			st.M[i * 3 + i] = m[i];
		memcpy(st.K, K, sizeof(K));
		memcpy(st.C, C, sizeof(C));
		if (ndampers == 0) {
			parse_damper("story=1,dyke1996");
		}
	} else if (struct_path) {
		if (nmass || nstiff || ndamp || nzeta)
			erk_usage("--structure excludes --mass, --stiffness, "
			    "--damping and --zeta");
		read_structure(struct_path);
	} else {
		if (nmass == 0 || nstiff == 0)
			erk_usage("a structure is needed: --preset, --structure "
			    "or --mass and --stiffness");
		if (nstiff != nmass)
			erk_usage("--stiffness: %d values for %d floors", nstiff,
			    nmass);
		if (ndamp && ndamp != nmass)
			erk_usage("--damping: %d values for %d floors", ndamp,
			    nmass);
		if (ndamp && nzeta)
			erk_usage("--damping and --zeta exclude each other");
		if (nzeta > nmass)
			erk_usage("--zeta: %d ratios for %d modes", nzeta, nmass);
		if ((e = st_shear(&st, nmass, masses, stiff, ndamp ? damps :
		    NULL)) != ST_OK)
			die("the structure: %s", st_strerror(e));
		if (nzeta && (e = st_modal_damping(&st, zetas, nzeta)) != ST_OK)
			die("the structure: %s", st_strerror(e));
	}
	if ((e = st_check(&st)) != ST_OK)
		die("the structure: %s", st_strerror(e));
	for (i = 0; i < ndampers; i++)
		if (dampers[i].story > st.n)
			erk_usage("--damper: story %d does not exist (the "
			    "structure has %d)", dampers[i].story, st.n);
	have_struct = 1;
}

/* one run: a simulation, its law and its peaks */
#define NQMAX	(4 * ST_MAXN + 3 * ST_MAXD)
struct run {
	struct st_sim sim;
	struct ctl ctl;
	int law;
	double v;
	double peak[NQMAX], tpeak[NQMAX], ss[NQMAX];
	double rmax, trmax;		/* the largest |energy residual| */
	long nrec;
	double t0, tl;
};

static char qnames[NQMAX][16];
static int nq, nqd;			/* quantities; of which per damper */

static void
name_quantities(int n, int m)
{
	static const char *const fl[] = { "x", "v", "a", "d" };
	static const char *const dm[] = { "f", "u", "cmd" };
	int i, k;

	nq = 0;
	for (k = 0; k < 4; k++)
		for (i = 0; i < n; i++)
			snprintf(qnames[nq++], sizeof(qnames[0]), "%s%d", fl[k],
			    i + 1);
	nqd = nq;
	for (k = 0; k < 3; k++)
		for (i = 0; i < m; i++)
			snprintf(qnames[nq++], sizeof(qnames[0]), "%s%d", dm[k],
			    i + 1);
}

/* the quantities of a run's current state, in the order of qnames */
static int
values(const struct run *r, double *q)
{
	const struct st_sim *s = &r->sim;
	int n = s->n, m = s->m, i, k = 0;

	for (i = 0; i < n; i++)
		q[k++] = s->x[i];
	for (i = 0; i < n; i++)
		q[k++] = s->v[i];
	for (i = 0; i < n; i++)
		q[k++] = s->a[i];
	for (i = 0; i < n; i++)
		q[k++] = s->dr[i];
	for (i = 0; i < m; i++)
		q[k++] = s->f[i];
	for (i = 0; i < m; i++)
		q[k++] = s->uf[i];
	for (i = 0; i < m; i++)
		q[k++] = s->cmd[i];
	return k;
}

static void
run_init(struct run *r, int l, double v)
{
	int e, m = l == CTL_NONE ? 0 : ndampers;

	memset(r, 0, sizeof(*r));
	r->law = l;
	r->v = v;
	if ((e = st_sim_init(&r->sim, &st, dampers, m, hstep, hstep == 0,
	    tsample, ctl_command, &r->ctl)) != ST_OK)
		die("the structure: %s", st_strerror(e));
	ctl_init(&r->ctl, l, &r->sim);
	r->ctl.v = v;
	if (l == CTL_INVERSE) {
		const char *bad;

		if (!inv_loaded) {
			load_cheb(inv_path, &invmodel);
			inv_loaded = 1;
		}
		if (invmodel.absvar < 0)
			die("%s: not an inverse model E(x, v, |f|) (erfit "
			    "--inverse)", inv_path);
		if (ctl_inverse_model(&r->ctl, &invmodel, &bad) != 0)
			die("%s: variable %s is none of x, v and the force",
			    inv_path, bad);
	}
	if (l == CTL_CLIPPED || l == CTL_INVERSE) {
		if (m == 0)
			erk_usage("%s needs a damper", ctl_law_names[l]);
		if (ctl_lqr(&r->ctl, &r->sim, lqr_acc ? lqr_acc : st.n,
		    lqr_qa, lqr_qd, lqr_qv, lqr_r) != 0)
			die("clipped-optimal: the Riccati equation has no "
			    "stabilising solution for these weights");
		if (observer && ctl_kalman(&r->ctl, &r->sim, kf_gamma) != 0)
			die("--observer: the filter's Riccati equation has no "
			    "stabilising solution");
	}
	if (l == CTL_LYAPUNOV && ctl_lyapunov(&r->ctl, &r->sim, lyap_qx,
	    lyap_qv) != 0)
		die("lyapunov: the Lyapunov equation could not be solved (is "
		    "the structure damped?)");
	if (l == CTL_MHF && !isnan(mhf_gain)) {
		int j;

		for (j = 0; j < m; j++)
			r->ctl.gain[j] = mhf_gain;
	}
	if (l == CTL_SKYHOOK) {
		if (isnan(csky))
			erk_usage("skyhook needs --c-sky");
		r->ctl.csky = csky;
	}
}

static void
run_track(struct run *r)
{
	double q[NQMAX], res;
	const struct st_sim *s = &r->sim;
	int k, nv = values(r, q);

	for (k = 0; k < nv; k++) {
		if (fabs(q[k]) > r->peak[k] || r->nrec == 0) {
			r->peak[k] = fabs(q[k]);
			r->tpeak[k] = s->t;
		}
		r->ss[k] += q[k] * q[k];
	}
	res = s->e_in - s->e_kin - s->e_strain - s->e_damp - s->e_dev;
	if (fabs(res) > r->rmax || r->nrec == 0) {
		r->rmax = fabs(res);
		r->trmax = s->t;
	}
	if (r->nrec == 0)
		r->t0 = s->t;
	r->tl = s->t;
	r->nrec++;
}

/* start or advance a run at a record; -1 when it failed */
static int
run_step(struct run *r, double t, double ag)
{
	if (!r->sim.started)
		st_sim_start(&r->sim, t, ag);
	else if (st_sim_advance(&r->sim, t, ag) != 0)
		return -1;
	run_track(r);
	return 0;
}

static int
objective_index(void)
{
	int k;

	if (strcmp(objective, "drift") == 0 || strcmp(objective, "acc") == 0)
		return -1;
	for (k = 0; k < nq; k++)
		if (strcmp(qnames[k], objective) == 0)
			return k;
	erk_usage("--objective: '%s' is none of drift, acc and the columns "
	    "x1.., v1.., a1.., d1.., f1..", objective);
	return -1;
}

static double
objective_value(const struct run *r, int k)
{
	double best = 0;
	int i, n = r->sim.n;

	if (k >= 0)
		return r->peak[k];
	for (i = 0; i < n; i++)
		best = fmax(best, r->peak[(objective[0] == 'a' ? 2 : 3) * n +
		    i]);
	return best;
}

/* a summary row that is not a response: name, value (a count or a number),
 * its time when it has one, and empty rms and ratio */
static void
info_row(struct erk *e, const char *name, double x, int count, double t,
    int ref)
{
	erk_str(e, 0, name);
	if (count)
		erk_count(e, 1, x);
	else
		erk_num(e, 1, x);
	if (isnan(t))
		erk_str(e, 2, "");
	else
		erk_num(e, 2, t);
	erk_str(e, 3, "");
	if (ref)
		erk_str(e, 4, "");
	erk_row(e);
}

static void
write_summary(struct erk *e, struct run *r, struct run *ref)
{
	static const char *const cols[] = { "quantity", "peak", "t_peak",
		"rms", "ratio" };
	static const char *const en[] = { "E_input", "E_kinetic", "E_strain",
		"E_damping", "E_device", "E_residual" };
	const struct st_sim *s = &r->sim;
	double ev[6], er[6], w[ST_MAXN];
	int k, nv = nqd + 3 * s->m, i;
	char nm[32];

	erk_columns(e, cols, ref ? 5 : 4);
	for (k = 0; k < nv; k++) {
		erk_str(e, 0, qnames[k]);
		erk_num(e, 1, r->peak[k]);
		erk_num(e, 2, r->tpeak[k]);
		erk_num(e, 3, sqrt(r->ss[k] / (double)r->nrec));
		if (ref) {
			int have = k < nqd || ref->sim.m == s->m;

			if (have && ref->peak[k] > 0)
				erk_num(e, 4, r->peak[k] / ref->peak[k]);
			else
				erk_str(e, 4, "");
		}
		erk_row(e);
	}
	ev[0] = s->e_in;
	ev[1] = s->e_kin;
	ev[2] = s->e_strain;
	ev[3] = s->e_damp;
	ev[4] = s->e_dev;
	ev[5] = ev[0] - ev[1] - ev[2] - ev[3] - ev[4];
	if (ref) {
		er[0] = ref->sim.e_in;
		er[1] = ref->sim.e_kin;
		er[2] = ref->sim.e_strain;
		er[3] = ref->sim.e_damp;
		er[4] = ref->sim.e_dev;
		er[5] = er[0] - er[1] - er[2] - er[3] - er[4];
	}
	/* the energies at the end of the record */
	for (k = 0; k < 6; k++) {
		erk_str(e, 0, en[k]);
		erk_num(e, 1, ev[k]);
		erk_num(e, 2, r->tl);
		erk_str(e, 3, "");
		if (ref) {
			if (k < 5 && er[k] != 0)
				erk_num(e, 4, ev[k] / er[k]);
			else
				erk_str(e, 4, "");
		}
		erk_row(e);
	}
	info_row(e, "E_residual_max", r->rmax, 0, r->trmax, ref != NULL);
	/* how the run was made */
	(void)st_modes(&st, w, NULL);
	for (i = 0; i < st.n; i++) {
		snprintf(nm, sizeof(nm), "freq%d", i + 1);
		info_row(e, nm, w[i] / (2 * 3.14159265358979323846), 0, NAN,
		    ref != NULL);
	}
	info_row(e, "rk4_steps", (double)s->nsub, 1, NAN, ref != NULL);
	info_row(e, "h_min", s->hmin, 0, NAN, ref != NULL);
	info_row(e, "h_max", s->hmax, 0, NAN, ref != NULL);
	if (r->law == CTL_INVERSE) {
		static const char *const cn[3] = { "inverse_wrong_way",
			"inverse_at_0", "inverse_at_vmax" };

		for (i = 0; i < 3; i++) {
			info_row(e, cn[i], (double)r->ctl.nclamp[i], 1, NAN,
			    ref != NULL);
		}
	}
	if (r->law == CTL_CLIPPED || r->law == CTL_LYAPUNOV ||
	    r->law == CTL_INVERSE) {
		info_row(e, r->law == CTL_LYAPUNOV ? "lyapunov_residual" :
		    "care_residual", r->ctl.resid, 0, NAN, ref != NULL);
		if (r->ctl.observer) {
			info_row(e, "kalman_residual", r->ctl.kresid, 0, NAN,
			    ref != NULL);
		}
	}
	for (i = 0; i < s->m; i++)
		if (dampers[i].kind == SD_CHEB) {
			snprintf(nm, sizeof(nm), "outside%d", i + 1);
			info_row(e, nm, (double)s->nout[i], 1, NAN,
			    ref != NULL);
		}
}

/* the records, kept for a sweep */
static double *rt, *rag;
static size_t nr, rcap;

static void
sweep(struct erk *e)
{
	static const char *const cols[] = { "cmd", "objective", "best" };
	struct run *r = xmalloc(sizeof(*r));
	double vmax = 0, *obj = xmalloc((size_t)nsweep * sizeof(*obj));
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ];
	long i, best = 0;
	size_t k;
	int j, oi = objective_index();

	for (j = 0; j < ndampers; j++)
		vmax = fmax(vmax, dampers[j].vmax);
	for (i = 0; i < nsweep; i++) {
		double v = vmax * (double)i / (double)(nsweep - 1);

		run_init(r, CTL_CONSTANT, v);
		for (k = 0; k < nr; k++)
			if (run_step(r, rt[k], rag[k]) != 0)
				die("sweep: the simulation blew up at t = %s "
				    "with command %s", num_str(rt[k], b1),
				    num_str(v, b2));
		obj[i] = objective_value(r, oi);
		if (obj[i] < obj[best])
			best = i;
		st_sim_free(&r->sim);
	}
	erk_columns(e, cols, 3);
	for (i = 0; i < nsweep; i++) {
		erk_num(e, 0, vmax * (double)i / (double)(nsweep - 1));
		erk_num(e, 1, obj[i]);
		erk_count(e, 2, i == best);
		erk_row(e);
	}
	free(obj);
	free(r);
}

/* --generate kanai-tajimi */
static uint64_t
splitmix(uint64_t *s)
{
	uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static double
gauss(uint64_t *s)
{
	double u1 = ((double)(splitmix(s) >> 11) + 0.5) * 0x1p-53;
	double u2 = ((double)(splitmix(s) >> 11) + 0.5) * 0x1p-53;

	return sqrt(-2 * log(u1)) * cos(2 * 3.14159265358979323846 * u2);
}

/*
 * White noise w through the Kanai-Tajimi filter: the ground's absolute
 * acceleration ag = -(2 zg wg y' + wg^2 y), y'' + 2 zg wg y' + wg^2 y = -w
 * (Kanai 1957, Tajimi 1960), times the envelope of Amin and Ang (rise to
 * 2 s, hold, decay after 0.4 of the duration), scaled to the peak --pga.
 * The filter is integrated by RK4 at 10 sub-steps of the record step with
 * the noise held over each step.
 */
/* the filter's output along the record, before scaling: twice the same
 * seeded sequence, once for the peak and once to write it */
static double
kt_pass(struct erk *e, double peak)
{
	uint64_t s = seed;
	long n = (long)floor(gen_dur * gen_rate + 0.5) + 1, i, l;
	double dt = 1 / gen_rate, y = 0, yd = 0, a, top = 0;
	double w2 = kt_wg * kt_wg, c2 = 2 * kt_zg * kt_wg, hs = dt / 10;

	for (i = 0; i < n; i++) {
		double t = (double)i * dt, env, w;

		env = t < 2 ? (t / 2) * (t / 2) : t < 0.4 * gen_dur ? 1 :
		    exp(-0.5 * (t - 0.4 * gen_dur) / (0.1 * gen_dur + 1e-9));
		a = env * -(c2 * yd + w2 * y);
		top = fmax(top, fabs(a));
		if (e) {
			erk_num(e, 0, t);
			erk_num(e, 1, peak > 0 ? a * kt_pga / peak : 0);
			erk_row(e);
		}
		w = gauss(&s) / sqrt(dt);
		for (l = 0; l < 10; l++) {
			double k1y = yd, k1v = -w - c2 * yd - w2 * y;
			double k2y = yd + hs / 2 * k1v, k2v = -w - c2 * k2y -
			    w2 * (y + hs / 2 * k1y);
			double k3y = yd + hs / 2 * k2v, k3v = -w - c2 * k3y -
			    w2 * (y + hs / 2 * k2y);
			double k4y = yd + hs * k3v, k4v = -w - c2 * k4y - w2 *
			    (y + hs * k3y);

			y += hs / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
			yd += hs / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
		}
	}
	return top;
}

static void
run_generate(struct erk *e)
{
	static const char *const cols[] = { "t", "ag" };
	double peak;

	if (!(gen_dur * gen_rate <= 1e8))
		erk_usage("--duration times --rate: more than 1e8 records");
	peak = kt_pass(NULL, 0);
	erk_no_input(e);
	erk_columns(e, cols, 2);
	(void)kt_pass(e, peak);
}

static void
failed(struct erk *e, const struct st_sim *s, const char *what, double t)
{
	char b[NUM_BUFSZ];

	if (s->failed == 2)
		die("line %ld: %smore than 1e6 RK4 steps in one record step at "
		    "t = %s (--step too short, or a damper too stiff)",
		    erk_line(e), what, num_str(t / tscale, b));
	die("line %ld: %sthe simulation blew up (not finite) at t = %s",
	    erk_line(e), what, num_str(t / tscale, b));
}

int
main(int argc, char **argv)
{
	struct erk e;
	struct run *r, *ref = NULL;
	const char *outnames[NQMAX];
	double q[NQMAX], t, ag, tprev = -INFINITY;
	char b1[NUM_BUFSZ], b2[NUM_BUFSZ];
	int k, nv;

	progname = "ercontrol";
	erk_init(&e, &spec, argc, argv);
	if (e.argi < argc)
		erk_usage("unexpected argument '%s'", argv[e.argi]);
	if (generate) {
		run_generate(&e);
		return erk_close(&e);
	}
	build_structure();
	if (law != CTL_NONE && ndampers == 0)
		erk_usage("--control %s needs a --damper", ctl_law_names[law]);
	if (observer && law != CTL_CLIPPED && law != CTL_INVERSE)
		erk_usage("--observer goes with clipped-optimal and inverse");
	if (reflaw >= 0 && !summary)
		erk_usage("--reference goes with --summary");
	if (reflaw != CTL_NONE && reflaw >= 0 && ndampers == 0)
		erk_usage("--reference %s needs a --damper",
		    ctl_law_names[reflaw]);
	r = xmalloc(sizeof(*r));
	name_quantities(st.n, law == CTL_NONE ? 0 : ndampers);
	if (law == CTL_SWEEP)
		(void)objective_index();
	else
		run_init(r, law, law_v);
	if (reflaw >= 0) {
		ref = xmalloc(sizeof(*ref));
		run_init(ref, reflaw, ref_v);
	}
	e.readonly = summary || law == CTL_SWEEP;
	if (!erk_open(&e))
		die("no records: a ground motion (t, ag) is needed");
	nv = law == CTL_SWEEP ? 0 : values(r, q);
	for (k = 0; k < nv; k++)
		outnames[k] = qnames[k];
	if (!e.readonly)
		erk_columns(&e, outnames, (size_t)nv);
	while (erk_next(&e)) {
		t = erk_get(&e, &par[P_T]) * tscale;
		ag = erk_get(&e, &par[P_AG]);
		if (!erk_failed(&e) && !(t > tprev))
			erk_fail(&e, &par[P_T], "time does not increase (%s "
			    "after %s)", num_str(t / tscale, b1),
			    num_str(tprev / tscale, b2));
		if (!erk_failed(&e)) {
			tprev = t;
			if (law == CTL_SWEEP) {
				if (nr == rcap) {
					rcap = grow(rcap, nr + 1, 1024);
					rt = xrealloc(rt, rcap * sizeof(*rt));
					rag = xrealloc(rag, rcap * sizeof(*rag));
				}
				rt[nr] = t;
				rag[nr++] = ag;
			} else {
				if (run_step(r, t, ag) != 0)
					failed(&e, &r->sim, "", t);
				if (ref && run_step(ref, t, ag) != 0)
					failed(&e, &ref->sim, "the reference "
					    "run: ", t);
				if (!summary) {
					values(r, q);
					for (k = 0; k < nv; k++)
						erk_num(&e, (size_t)k, q[k]);
				}
			}
		}
		if (!e.readonly)
			erk_emit(&e);
	}
	if (law == CTL_SWEEP) {
		if (nr < 2)
			die("sweep: at least two records are needed");
		sweep(&e);
	} else if (summary) {
		if (r->nrec < 2)
			die("--summary: at least two records are needed");
		write_summary(&e, r, ref);
	}
	if (law != CTL_SWEEP) {
		for (k = 0; k < r->sim.m; k++)
			if (r->sim.nout[k] > 0)
				warnx("damper %d: %ld steps outside its model's "
				    "box (taken at the box)", k + 1,
				    r->sim.nout[k]);
		st_sim_free(&r->sim);
	}
	if (ref) {
		st_sim_free(&ref->sim);
		free(ref);
	}
	free(r);
	free(rt);
	free(rag);
	return erk_close(&e);
}
