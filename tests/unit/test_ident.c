/*
 * Identification: the streamed least squares, the duct-flow estimates
 * (the dissertation's experiment of Appendix B.3, both methods, with a
 * table of their errors), Bingham fits and power laws, the Coulomb +
 * viscous device fit, and the real rheometer and damper records of
 * ../shared/data (tables printed).  Expected values are the generating
 * constants.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ident.h"
#include "slit.h"

#define PI	3.14159265358979323846
#define NB3	1000	/* records of the B.3 experiment */
#define WIN	20	/* records per window, as the dissertation */
#define NWIN	(NB3 / WIN)

static uint64_t rng_state;

static double	uniform(void);
static double	gauss(void);
static double	tau_truth(int, int);
static void	b3_records(struct duct_rec *, double *, int, double,
		    uint64_t);
static void	b3_row(const char *, int, double, int, int *, double *,
		    double *);
static void	test_lsq(void);
static void	test_duct_exactness(void);
static void	test_duct_cases(void);
static void	test_duct_table(void);
static void	cover_row(const char *, int, int, double *, double *,
		    double *, int *);
static void	test_duct_coverage(void);
static void	test_duct_data(void);
static void	test_power_law(void);
static void	test_power_status(void);
static void	test_bingham(void);
static void	test_device(void);
static int	read_csv(const char *, const char *const *, size_t,
		    double **, char ***, size_t *);
static void	test_rheometer_data(void);
static void	test_device_data(void);
static int	cmp_double(const void *, const void *);

/* splitmix64: a fixed stream on every machine */
static double
uniform(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}

/* Box-Muller */
static double
gauss(void)
{
	double u = uniform(), v = uniform();

	return sqrt(-2 * log(u)) * cos(2 * PI * v);
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

static void
test_lsq(void)
{
	struct ident_lsq l, a, b;
	double c[2], x[2], ssr, sst;
	int i;

	/* y = 3 - 2 x exactly, in two pieces that merge */
	ident_lsq_init(&l, 2);
	ident_lsq_init(&a, 2);
	ident_lsq_init(&b, 2);
	for (i = 0; i < 10; i++) {
		x[0] = 1;
		x[1] = i;
		ident_lsq_add(&l, x, 3 - 2.0 * i);
		ident_lsq_add(i < 4 ? &a : &b, x, 3 - 2.0 * i);
	}
	CHECK(ident_lsq_solve(&l, c, &ssr, &sst) == IDENT_OK);
	CHECK_NEAR(c[0], 3, 1e-13);
	CHECK_NEAR(c[1], -2, 1e-13);
	CHECK(ssr < 1e-20);
	CHECK_NEAR(sst, 4 * 82.5, 1e-12);	/* 4 sum (i - 4.5)^2 */
	ident_lsq_merge(&a, &b);
	CHECK(ident_lsq_solve(&a, c, NULL, NULL) == IDENT_OK);
	CHECK_NEAR(c[1], -2, 1e-13);
	/* collinear columns, and too few rows */
	ident_lsq_init(&l, 2);
	for (i = 0; i < 5; i++) {
		x[0] = i;
		x[1] = 2 * i;
		ident_lsq_add(&l, x, i);
	}
	CHECK(ident_lsq_solve(&l, c, NULL, NULL) == IDENT_ESINGULAR);
	ident_lsq_init(&l, 3);
	ident_lsq_add(&l, (double[]){ 1, 2, 3 }, 1);
	CHECK(ident_lsq_solve(&l, c, NULL, NULL) == IDENT_ETOOFEW);
}

/*
 * The yield stress of record i (1..1000): ramped linearly from 1 kPa at
 * i = 1 to 0 at i = 1000, or (stair) the ramp's value at the middle of
 * each window of 20, constant within it.
 */
static double
tau_truth(int i, int stair)
{
	double k = i - 1;

	if (stair)
		k = (double)((i - 1) / WIN * WIN) + (WIN - 1) / 2.0;
	return 1000 * (1 - k / (NB3 - 1));
}

/*
 * Appendix B.3: U = 0.1 sin(2 pi i/100) m/s, eta = 0.5 Pa s, h = 1 mm,
 * b = 0.1 m, Q = b h U/(2 V) with V = 0.1, p' exact; then Gaussian noise
 * of standard deviation noise times each signal's rms on U, Q and p'.
 */
static void
b3_records(struct duct_rec *r, double *tau, int stair, double noise,
    uint64_t seed)
{
	struct slit s = { 0, 0, 0.5, 1e-3, 0.1 };
	struct slit_state st;
	double ru = 0, rq = 0, rp = 0;
	int i;

	for (i = 1; i <= NB3; i++) {
		struct duct_rec *x = &r[i - 1];

		x->h = s.h;
		x->b = s.b;
		x->U = s.U = 0.1 * sin(2 * PI * i / 100);
		x->Q = s.b * s.h * x->U / (2 * 0.1);
		s.tau_y = tau[i - 1] = tau_truth(i, stair);
		if (slit_dpdx(&s, x->Q, &st) != SLIT_OK)
			CHECK(!"slit_dpdx");
		x->dpdx = st.dpdx;
		ru += x->U * x->U;
		rq += x->Q * x->Q;
		rp += x->dpdx * x->dpdx;
	}
	rng_state = seed;
	ru = noise * sqrt(ru / NB3);
	rq = noise * sqrt(rq / NB3);
	rp = noise * sqrt(rp / NB3);
	for (i = 0; noise > 0 && i < NB3; i++) {
		r[i].U += ru * gauss();
		r[i].Q += rq * gauss();
		r[i].dpdx += rp * gauss();
	}
}

/*
 * Every window of the experiment by one method: the number identified
 * (*nok, both estimates), and over those the median and largest
 * relative errors of tau_y and eta against the window's mean truth
 * (err[0..3]) and the share of windows whose errors are within three
 * standard errors (cover[0..1]).  One line of the table.
 */
static void
b3_row(const char *label, int method, double noise, int stair, int *nok,
    double *err, double *cover)
{
	static struct duct_rec r[NB3];
	static double tau[NB3];
	double et[NWIN], ee[NWIN], t;
	struct duct_fit f;
	int w, k, n = 0, ct = 0, ce = 0, nhid = 0;

	b3_records(r, tau, stair, noise, 20260101);
	for (w = 0; w < NWIN; w++) {
		duct_fit(r + WIN * w, WIN, method, &f);
		nhid += f.status == DUCT_YIELD_HIDDEN;
		if (f.status != DUCT_OK)
			continue;
		for (k = 0, t = 0; k < WIN; k++)
			t += tau[WIN * w + k];
		t /= WIN;
		et[n] = fabs(f.tau_y / t - 1);
		ee[n] = fabs(f.eta / 0.5 - 1);
		ct += fabs(f.tau_y - t) <= 3 * f.se_tau_y;
		ce += fabs(f.eta - 0.5) <= 3 * f.se_eta;
		n++;
	}
	*nok = n;
	cover[0] = n ? (double)ct / n : 0;
	cover[1] = n ? (double)ce / n : 0;
	qsort(et, (size_t)n, sizeof(double), cmp_double);
	qsort(ee, (size_t)n, sizeof(double), cmp_double);
	err[0] = n ? et[n / 2] : NAN;
	err[1] = n ? et[n - 1] : NAN;
	err[2] = n ? ee[n / 2] : NAN;
	err[3] = n ? ee[n - 1] : NAN;
	printf("%-6s %-6s %4.0f%%  %2d/%d %2d  %8.2g %8.2g  %8.2g %8.2g"
	    "  %4.0f%% %4.0f%%\n", label, stair ? "stair" : "ramp",
	    100 * noise, n, NWIN, nhid, err[0], err[1], err[2], err[3],
	    100 * cover[0], 100 * cover[1]);
}

/*
 * The exactness test: with tau_y constant in each window and no noise,
 * the exact method recovers both parameters to 1e-6 wherever it says
 * they are identified, and says so in most windows.
 */
static void
test_duct_exactness(void)
{
	static struct duct_rec r[NB3];
	static double tau[NB3];
	struct duct_fit f;
	int w, nok = 0;

	b3_records(r, tau, 1, 0, 1);
	for (w = 0; w < NWIN; w++) {
		duct_fit(r + WIN * w, WIN, DUCT_EXACT, &f);
		if (f.status != DUCT_OK)
			continue;
		nok++;
		CHECK_MSG(fabs(f.tau_y / tau[WIN * w] - 1) <= 1e-6 &&
		    fabs(f.eta / 0.5 - 1) <= 1e-6, "window %d: tau_y %.17g "
		    "(%.17g), eta %.17g", w, f.tau_y, tau[WIN * w], f.eta);
		CHECK(f.se_tau_y <= 1e-6 * f.tau_y && f.se_eta <= 1e-6 * 0.5);
	}
	CHECK_MSG(nok >= NWIN * 9 / 10, "%d of %d windows identified", nok,
	    NWIN);
}

/* the windows that must say why there is no estimate */
static void
test_duct_cases(void)
{
	struct duct_rec r[WIN];
	struct slit s = { 0, 0, 0.5, 1e-3, 0.1 };
	struct slit_state st;
	struct duct_fit f;
	int i, m;

	/* at rest: no flow, whatever the pressure */
	for (i = 0; i < WIN; i++) {
		r[i] = (struct duct_rec){ 0, 0, 1e5 * i, 1e-3, 0.1 };
	}
	CHECK(duct_fit(r, WIN, DUCT_EXACT, &f) == DUCT_NO_FLOW);
	CHECK(isnan(f.tau_y) && isnan(f.eta) && isnan(f.rms));
	CHECK(duct_fit(r, WIN, DUCT_GAVIN, &f) == DUCT_NO_FLOW);
	/* one flow state repeated: eta and tau_y trade off exactly */
	s.tau_y = 300;
	s.U = 0.05;
	slit_dpdx(&s, 2.5e-5, &st);
	for (i = 0; i < WIN; i++)
		r[i] = (struct duct_rec){ 0.05, 2.5e-5, st.dpdx, 1e-3, 0.1 };
	for (m = 0; m < 2; m++) {
		CHECK(duct_fit(r, WIN, m, &f) == DUCT_ONE_RATE);
		CHECK(isnan(f.tau_y) && isnan(f.eta));
	}
	/* Newtonian (tau_y = 0), several rates: eta exact, yield hidden */
	s.tau_y = 0;
	for (i = 0; i < WIN; i++) {
		s.U = 0.1 * sin(2 * PI * (i + 1) / 100);
		slit_dpdx(&s, s.b * s.h * s.U / 0.2, &st);
		r[i] = (struct duct_rec){ s.U, s.b * s.h * s.U / 0.2, st.dpdx,
		    s.h, s.b };
	}
	CHECK(duct_fit(r, WIN, DUCT_EXACT, &f) == DUCT_YIELD_HIDDEN);
	CHECK_REL(f.eta, 0.5, 1e-9);
	CHECK(isnan(f.tau_y));
	/* a yield stress 1e-12 of the viscous stress: invisible */
	s.tau_y = 1e-9;
	for (i = 0; i < WIN; i++) {
		s.U = r[i].U;
		slit_dpdx(&s, r[i].Q, &st);
		r[i].dpdx = st.dpdx;
	}
	CHECK(duct_fit(r, WIN, DUCT_EXACT, &f) == DUCT_YIELD_HIDDEN);
	CHECK_REL(f.eta, 0.5, 1e-9);
	/* a plain Poiseuille window with U = 0 at several flows */
	s.tau_y = 2000;
	s.U = 0;
	for (i = 0; i < WIN; i++) {
		double Q = 1e-6 * (i + 1) * (i % 2 ? 1 : -1);

		slit_dpdx(&s, Q, &st);
		r[i] = (struct duct_rec){ 0, Q, st.dpdx, s.h, s.b };
	}
	CHECK(duct_fit(r, WIN, DUCT_EXACT, &f) == DUCT_OK);
	CHECK_REL(f.tau_y, 2000, 1e-9);
	CHECK_REL(f.eta, 0.5, 1e-9);
	/* the dissertation's method, at U = 0 where (B.34) is (3.21): its
	   2.2% error in P at T ~ 2..30, where eta and tau_y are strongly
	   correlated, becomes about 3% in tau_y and 11% in eta */
	CHECK(duct_fit(r, WIN, DUCT_GAVIN, &f) == DUCT_OK);
	CHECK(fabs(f.tau_y / 2000 - 1) < 0.05 && fabs(f.eta / 0.5 - 1) < 0.15);
}

/*
 * The table of the dissertation's experiment.  Bounds: with exact data
 * and a staircase the exact method is exact (above); with the ramp its
 * error is the ramp's within a window (up to 20 Pa of change); (B.34)
 * errs by up to 2.6% in P at V = 0.1, which the fit turns into errors of
 * several percent in eta.  With 1% noise on p' over 20 records the
 * scatter of eta is of the order of 1%/sqrt(20) amplified by the
 * correlation of the two unknowns; errors in U and Q near flow reversal
 * can put a record on the wrong branch of the yield stress, which is why
 * the worst windows are far worse than the median.
 */
static void
test_duct_table(void)
{
	double e[4], cov[2];
	int n;

	printf("Appendix B.3: 1000 records, windows of %d; relative errors "
	    "against the window's mean truth\n", WIN);
	printf("method tau_y  noise  ok  hid  med|dtau| max|dtau|  med|deta| "
	    "max|deta|  in 3se: tau eta\n");
	b3_row("exact", DUCT_EXACT, 0, 0, &n, e, cov);
	CHECK(n >= 45 && e[2] < 0.05 && e[0] < 0.05);
	b3_row("gavin", DUCT_GAVIN, 0, 0, &n, e, cov);
	CHECK(n >= 40 && e[2] < 0.1);
	b3_row("exact", DUCT_EXACT, 0.01, 0, &n, e, cov);
	CHECK(n >= 40 && e[2] < 0.05 && e[0] < 0.1);
	b3_row("gavin", DUCT_GAVIN, 0.01, 0, &n, e, cov);
	CHECK(n >= 30);
	b3_row("exact", DUCT_EXACT, 0, 1, &n, e, cov);
	CHECK(n >= 45 && e[1] < 1e-6 && e[3] < 1e-6);
	b3_row("gavin", DUCT_GAVIN, 0, 1, &n, e, cov);
	CHECK(n >= 40 && e[2] < 0.1);
	b3_row("exact", DUCT_EXACT, 0.01, 1, &n, e, cov);
	/* without the ramp the standard errors mean what they say */
	CHECK(n >= 40 && e[2] < 0.05 && cov[1] >= 0.7);
	b3_row("gavin", DUCT_GAVIN, 0.01, 1, &n, e, cov);
	CHECK(n >= 30);
}

/*
 * Are the standard errors honest?  Seeded noisy records of the B.3
 * experiment (1% noise on U, Q and p'), 10 seeds of 50 windows: the
 * share of the windows called ok whose truth is within 2 standard errors
 * of the estimate.  The estimate minus the truth over its standard error
 * has about Student's t distribution of n - p degrees of freedom, within
 * 2 of 0 with probability 0.939 for 18 (exact: 20 records, 2 unknowns)
 * and 0.938 for 17 (drift: 3 unknowns); 500 windows give a standard
 * deviation of 1.1% about that.  The exact method's truth is tau_y held
 * constant in each window (the staircase), the drift method's the ramp
 * at the middle of the window.  Then the windows that hold a flow
 * reversal (U = 0 at i = 50, 100, ...), where the noise in Q and U puts
 * a record on the wrong branch of the yield stress: before such records
 * were left out, the exact method put tau_y 35% low there, "ok".
 */
static void
cover_row(const char *label, int method, int stair, double *ct, double *ce,
    double *medrev, int *nok)
{
	static struct duct_rec r[NB3];
	static double tau[NB3];
	double t, rev[NWIN * 10];
	struct duct_fit f;
	int sd, w, k, n = 0, nt = 0, ne = 0, nrev = 0, hasrev;

	for (sd = 0; sd < 10; sd++) {
		b3_records(r, tau, stair, 0.01, 7919 * (uint64_t)sd + 11);
		for (w = 0; w < NWIN; w++) {
			duct_fit(r + WIN * w, WIN, method, &f);
			if (f.status != DUCT_OK)
				continue;
			for (k = 0, t = 0, hasrev = 0; k < WIN; k++) {
				t += tau[WIN * w + k];
				hasrev |= (WIN * w + k + 1) % 50 == 0;
			}
			t /= WIN;
			n++;
			nt += fabs(f.tau_y - t) <= 2 * f.se_tau_y;
			ne += fabs(f.eta - 0.5) <= 2 * f.se_eta;
			if (hasrev)
				rev[nrev++] = fabs(f.tau_y / t - 1);
		}
	}
	qsort(rev, (size_t)nrev, sizeof(double), cmp_double);
	*nok = n;
	*ct = n ? (double)nt / n : 0;
	*ce = n ? (double)ne / n : 0;
	*medrev = nrev ? rev[nrev / 2] : NAN;
	printf("%-6s %-6s %4d ok   in 2 se: tau_y %5.1f%%, eta %5.1f%%   "
	    "reversal windows: median |dtau| %.3f\n", label,
	    stair ? "stair" : "ramp", n, 100 * *ct, 100 * *ce, *medrev);
}

static void
test_duct_coverage(void)
{
	double ct, ce, mr;
	int n;

	printf("B.3, 1%% noise, 10 seeds x %d windows of %d: truth within 2 "
	    "standard errors (expected 94%%)\n", NWIN, WIN);
	cover_row("exact", DUCT_EXACT, 1, &ct, &ce, &mr, &n);
	CHECK_MSG(n >= 450 && ct >= 0.91 && ct <= 0.97 && ce >= 0.91 &&
	    ce <= 0.97, "%d ok, coverage %g %g", n, ct, ce);
	CHECK_MSG(mr < 0.05, "reversal windows: median error %g", mr);
	cover_row("drift", DUCT_DRIFT, 0, &ct, &ce, &mr, &n);
	CHECK_MSG(n >= 400 && ct >= 0.90 && ct <= 0.97 && ce >= 0.90 &&
	    ce <= 0.97, "%d ok, coverage %g %g", n, ct, ce);
	CHECK_MSG(mr < 0.1, "reversal windows: median error %g", mr);
	/* tau_y ramped within the window is not the exact method's model:
	   it takes the change for viscosity, by more than its standard
	   errors say (erident(1) sends such records to drift) */
	cover_row("exact", DUCT_EXACT, 0, &ct, &ce, &mr, &n);
	CHECK_MSG(ct < 0.85, "exact on the ramp: coverage %g", ct);
}

/*
 * The project's data/duct-ramp-noisy.csv (scripts/make-data.sh; the tau_y
 * column is the truth), windows of 20: the window 41-60, across the
 * reversal at i = 50, was 575 Pa "ok" against 950 (se 170); 16 of the 48
 * ok windows were more than 20% off.  With the drift method the truth is
 * within 2 se in about 94% of the ok windows.
 */
static void
test_duct_data(void)
{
	static struct duct_rec r[NB3];
	static double tau[NB3];
	const char *path = "data/duct-ramp-noisy.csv";
	char line[512];
	FILE *fp = fopen(path, "r");
	struct duct_fit f;
	double t, x[5];
	int n = 0, w, k, m, nok, nbig, ncov;
	char *p, *end;

	if (!CHECK_MSG(fp != NULL, "cannot read %s (run from the top "
	    "directory)", path))
		return;
	while (fgets(line, sizeof(line), fp) && n < NB3) {
		if (line[0] == '#' || line[0] == 'i')
			continue;
		for (k = 0, p = line; k < 5; k++, p = end + 1) {
			x[k] = strtod(p, &end);
			if (end == p)
				break;
		}
		if (!CHECK(k == 5))
			break;
		r[n] = (struct duct_rec){ x[1], x[2], x[4], 1e-3, 0.1 };
		tau[n++] = x[3];
	}
	fclose(fp);
	CHECK(n == NB3);
	for (m = 0; m < 2; m++) {
		nok = nbig = ncov = 0;
		for (w = 0; w < n / WIN; w++) {
			duct_fit(r + WIN * w, WIN, m ? DUCT_DRIFT : DUCT_EXACT,
			    &f);
			if (f.status != DUCT_OK)
				continue;
			for (k = 0, t = 0; k < WIN; k++)
				t += tau[WIN * w + k];
			t /= WIN;
			nok++;
			nbig += fabs(f.tau_y / t - 1) > 0.2;
			ncov += fabs(f.tau_y - t) <= 2 * f.se_tau_y;
			if (w == 2 && m == 0)
				CHECK_MSG(fabs(f.tau_y / t - 1) < 0.05,
				    "window 41-60: %g against %g", f.tau_y, t);
		}
		printf("%s: %s, %d windows ok, %d more than 20%% off, %d "
		    "within 2 se\n", path, m ? "drift" : "exact", nok, nbig,
		    ncov);
		if (m == 0)
			CHECK_MSG(nok >= 45 && nbig <= 6, "exact: %d ok, %d off",
			    nok, nbig);
		else
			CHECK_MSG(nok >= 40 && ncov >= 0.9 * nok, "drift: %d "
			    "ok, %d covered", nok, ncov);
	}
}

static void
test_power_law(void)
{
	static const double alpha[2] = { 73.9, 15.5 }, beta[2] = { 1.27, 1.86 };
	double E[9], tau[9];
	struct power_fit f;
	int k, i;

	for (k = 0; k < 2; k++) {
		for (i = 0; i < 9; i++) {
			E[i] = 0.5 * i;		/* 0 to 4 kV/mm */
			tau[i] = alpha[k] * pow(E[i], beta[k]);
		}
		CHECK(power_law_fit(E, tau, 9, &f) == IDENT_OK);
		CHECK_REL(f.alpha, alpha[k], 1e-10);
		CHECK_REL(f.beta, beta[k], 1e-10);
		CHECK(f.n == 8);		/* E = 0 left out */
		CHECK_NEAR(f.r2, 1, 1e-12);
		CHECK(f.se_alpha < 1e-8 * alpha[k]);
		/* a multiplicative error: the fit stays near, the errors
		   cover it */
		for (i = 1; i < 9; i++)
			tau[i] *= 1 + 0.02 * (i % 2 ? 1 : -1);
		CHECK(power_law_fit(E, tau, 9, &f) == IDENT_OK);
		CHECK(fabs(f.alpha / alpha[k] - 1) < 0.05);
		CHECK(fabs(f.beta - beta[k]) < 0.05);
		CHECK(f.se_beta > 0 && f.se_beta < 0.05 && f.r2 < 1);
	}
	/* two points: exact, no standard errors; one point: too few */
	E[0] = 1;
	E[1] = 2;
	tau[0] = 10;
	tau[1] = 40;
	CHECK(power_law_fit(E, tau, 2, &f) == IDENT_OK);
	CHECK_REL(f.beta, 2, 1e-12);
	CHECK(isnan(f.se_beta));
	/* ... which checks nothing: not ok */
	CHECK(power_law_judge(&f) == POWER_TOO_FEW);
	CHECK(power_law_fit(E, tau, 1, &f) == IDENT_ETOOFEW);
	E[1] = 0;
	CHECK(power_law_fit(E, tau, 2, &f) == IDENT_ETOOFEW);
	test_power_status();
}

/*
 * The status of a power law: the exact law is ok; a yield stress that
 * does not change with the field (noise about 2 Pa, as sam.33 of the
 * real curves) has no exponent; a clear trend under scatter larger than
 * the trend explains little of the spread.
 */
static void
test_power_status(void)
{
	double E[40], tau[40];
	struct power_fit f;
	int i, k, nflat = 0;

	for (i = 0; i < 8; i++) {
		E[i] = 0.5 * (i + 1);
		tau[i] = 73.9 * pow(E[i], 1.27);
	}
	CHECK(power_law_fit(E, tau, 8, &f) == IDENT_OK);
	CHECK(power_law_judge(&f) == POWER_OK);
	CHECK(strcmp(power_status_name(POWER_OK), "ok") == 0);
	/* flat: 400 seeds, 4 levels each; beta / se has about Student's t
	   distribution of 2 degrees of freedom, so it is within 2 of 0 with
	   probability 2/sqrt(6) = 0.8165: 327 of 400, sd 7.7 */
	for (k = 0; k < 400; k++) {
		rng_state = 1000 + (uint64_t)k;
		for (i = 0; i < 4; i++) {
			E[i] = 200.0 * (i + 1);
			tau[i] = 2 + 0.2 * gauss();
		}
		if (power_law_fit(E, tau, 4, &f) == IDENT_OK &&
		    power_law_judge(&f) == POWER_NO_TREND)
			nflat++;
	}
	printf("power law of a flat tau_y(E), 4 levels: no-trend in %d of 400 "
	    "(expected 327)\n", nflat);
	CHECK_MSG(nflat >= 300 && nflat <= 354, "%d of 400 flat laws without "
	    "a trend", nflat);
	CHECK(strcmp(power_status_name(POWER_NO_TREND), "no-trend") == 0);
	/* tau = E over E = 1..40 under scatter of sd 20: r2 about 133 /
	   (133 + 400) = 0.25, yet the slope is many se from 0 */
	rng_state = 7;
	for (i = 0; i < 40; i++) {
		E[i] = i + 1;
		tau[i] = E[i] + 20 * gauss();
	}
	CHECK(power_law_fit(E, tau, 40, &f) == IDENT_OK);
	CHECK_MSG(f.r2 < POWER_R2_MIN && fabs(f.beta) > 2 * f.se_beta,
	    "r2 %g, beta %g, se %g", f.r2, f.beta, f.se_beta);
	CHECK(power_law_judge(&f) == POWER_POOR_FIT);
}

static void
test_bingham(void)
{
	struct bingham_acc a;
	struct bingham_fit f;
	double g;
	int i;

	/* stress = 120 sgn + 0.8 rate over 0.01..100 /s, both directions */
	bingham_init(&a, 1, 50);
	for (i = -40; i <= 40; i++) {
		g = i == 0 ? 0 : (i > 0 ? 1 : -1) * 0.01 * pow(10, abs(i) / 10.0);
		bingham_add(&a, g, (g > 0 ? 120 : g < 0 ? -120 : 55) + 0.8 * g);
	}
	CHECK(bingham_fit(&a, 0, &f) == IDENT_OK);
	CHECK_NEAR(f.tau_y, 120, 1e-11);
	CHECK_NEAR(f.eta, 0.8, 1e-12);
	CHECK_NEAR(f.r2, 1, 1e-12);
	CHECK(f.n == 2 * 17);	/* 1 <= |rate| <= 50: 0.01 * 10^(2..3.6) */
	/* the mean definition over a range: 120 + 0.8 * mean |rate| */
	bingham_init(&a, 0.0048, 0.48);
	bingham_add(&a, 0.01, 120 + 0.008);
	bingham_add(&a, 0.1, 120 + 0.08);
	bingham_add(&a, 1, 1000);	/* outside */
	CHECK(bingham_fit(&a, 1, &f) == IDENT_OK);
	CHECK_NEAR(f.tau_y, 120.044, 1e-12);
	CHECK(f.n == 2 && isnan(f.eta));
	CHECK(bingham_fit(&a, 0, &f) == IDENT_ETOOFEW);
}

static void
test_device(void)
{
	struct ident_lsq l;
	struct device_fit f;
	double v;
	int i;

	/* f = 450 sgn(v) + 1800 v - 12 over a sine of 0.2 m/s */
	ident_lsq_init(&l, 3);
	for (i = 0; i < 400; i++) {
		v = 0.2 * sin(2 * PI * (i + 0.5) / 100);
		device_add(&l, v, 450 * (v > 0 ? 1 : -1) + 1800 * v - 12);
	}
	CHECK(device_fit(&l, &f) == IDENT_OK);
	CHECK_NEAR(f.fy, 450, 1e-10);
	CHECK_NEAR(f.c, 1800, 1e-10);
	CHECK_NEAR(f.f_offset, -12, 1e-10);
	CHECK_NEAR(f.r2, 1, 1e-12);
	CHECK(f.n == 400);
	/* one direction only: sgn(v) and 1 are the same column */
	ident_lsq_init(&l, 3);
	for (i = 1; i < 50; i++)
		device_add(&l, 0.001 * i, 100 + 0.1 * i);
	CHECK(device_fit(&l, &f) == IDENT_ESINGULAR);
}

/*
 * Columns want[0..nw) of a plain CSV file (no quotes), as numbers in
 * *num (nw per row) and, for the last wanted column, its text in *txt.
 */
static int
read_csv(const char *path, const char *const *want, size_t nw, double **num,
    char ***txt, size_t *nrow)
{
	FILE *fp = fopen(path, "r");
	char line[4096], *tok, *save;
	int col[8];
	size_t i, k, n = 0, cap = 0;

	if (fp == NULL || fgets(line, sizeof(line), fp) == NULL)
		return -1;
	line[strcspn(line, "\r\n")] = '\0';
	for (i = 0; i < nw; i++)
		col[i] = -1;
	for (k = 0, tok = strtok_r(line, ",", &save); tok;
	    tok = strtok_r(NULL, ",", &save), k++)
		for (i = 0; i < nw; i++)
			if (strcmp(tok, want[i]) == 0)
				col[i] = (int)k;
	*num = NULL;
	*txt = NULL;
	while (fgets(line, sizeof(line), fp)) {
		line[strcspn(line, "\r\n")] = '\0';
		if (n == cap) {
			cap = cap ? 2 * cap : 1024;
			*num = realloc(*num, cap * nw * sizeof(double));
			*txt = realloc(*txt, cap * sizeof(char *));
		}
		(*txt)[n] = NULL;
		for (k = 0, tok = strtok_r(line, ",", &save); tok;
		    tok = strtok_r(NULL, ",", &save), k++)
			for (i = 0; i < nw; i++)
				if ((int)k == col[i]) {
					(*num)[n * nw + i] = strtod(tok, NULL);
					if (i == nw - 1)
						(*txt)[n] = strdup(tok);
				}
		n++;
	}
	fclose(fp);
	*nrow = n;
	return 0;
}

/*
 * The real flow curves: a Bingham line per sample and field over 0.1..100
 * /s (the post-yield branch of each curve, where the line holds), then
 * the power law per sample.  The yield stress grows with the field for
 * the samples that have one.
 */
static void
test_rheometer_data(void)
{
	static const char *const want[] = { "field", "rate", "stress",
	    "sample" };
	const char *shared = getenv("SHARED");
	char path[1024], **lab;
	double *num, E[5], ty[5];
	size_t n, i, j, k, ns = 0, nfit = 0, nmono = 0;
	struct bingham_acc a;
	struct bingham_fit f;
	struct power_fit pf;

	if (shared == NULL) {
		printf("rheometer data: SHARED not set, skipped\n");
		return;
	}
	snprintf(path, sizeof(path), "%s/data/mr-rheometer/flowcurves.csv",
	    shared);
	if (!CHECK_MSG(read_csv(path, want, 4, &num, &lab, &n) == 0,
	    "cannot read %s", path))
		return;
	printf("flowcurves.csv: Bingham tau_y (Pa) over 0.1..100 /s per field "
	    "level; power law over the non-zero levels\n");
	printf("%-7s %7s %7s %7s %7s %7s %9s %6s %6s\n", "sample", "0", "200",
	    "400", "600", "800", "alpha", "beta", "r2");
	for (i = 0; i < n; i = j) {
		for (j = i; j < n && strcmp(lab[j], lab[i]) == 0; j++)
			;
		ns++;
		printf("%-7s", lab[i]);
		for (k = 0; k < 5; k++) {
			size_t q;

			bingham_init(&a, 0.1, 100);
			for (q = i; q < j; q++)
				if (num[q * 4] == 200.0 * k)
					bingham_add(&a, num[q * 4 + 1],
					    num[q * 4 + 2]);
			E[k] = 200.0 * k;
			ty[k] = NAN;
			if (bingham_fit(&a, 0, &f) == IDENT_OK) {
				ty[k] = f.tau_y;
				nfit++;
			}
			printf(" %7.1f", ty[k]);
		}
		if (power_law_fit(E, ty, 5, &pf) == IDENT_OK) {
			printf(" %9.3g %6.2f %6.3f %s", pf.alpha, pf.beta,
			    pf.r2, power_status_name(power_law_judge(&pf)));
			/* sam.33's intercepts are noise about zero: no
			   exponent; every other sample has one */
			CHECK_MSG((power_law_judge(&pf) == POWER_NO_TREND) ==
			    (strcmp(lab[i], "sam.33") == 0), "%s: %s", lab[i],
			    power_status_name(power_law_judge(&pf)));
		}
		printf("\n");
		for (k = 1; k < 5 && (isnan(ty[k]) || ty[k] > ty[k - 1]); k++)
			;
		nmono += k == 5;
	}
	CHECK(ns == 10);
	/* sam.32 has no record above 0.1 /s at level 800 */
	CHECK(nfit == 49);
	/* sam.33, a 1000 cP oil with 2% particles, has hardly any yield
	   stress: its intercepts are noise about zero */
	CHECK_MSG(nmono >= 9, "%zu samples with tau_y growing with field",
	    nmono);
	for (i = 0; i < n; i++)
		free(lab[i]);
	free(lab);
	free(num);
}

/*
 * The real damper (mr-sine): f = fy sgn(v) + c v + f0 per current over
 * all six motions, |v| > 0.02 m/s (out of the pre-yield loop).  fy grows
 * with the current.
 */
static void
test_device_data(void)
{
	static const char *const motion[] = { "2mm-5Hz", "5mm-3Hz",
	    "10mm-1Hz", "25mm-0.5Hz", "25mm-0.25Hz", "25mm-0.1Hz" };
	static const char *const cur[] = { "0", "0.25", "0.5", "0.75", "1" };
	static const char *const want[] = { "v", "f", "I" };
	const char *shared = getenv("SHARED");
	struct ident_lsq l;
	struct device_fit f;
	double *num, fy[5];
	char path[1024], **lab;
	size_t i, j, k, n;

	if (shared == NULL) {
		printf("mr-sine: SHARED not set, skipped\n");
		return;
	}
	printf("mr-sine: f = fy sgn(v) + c v + f_offset, |v| > 0.02 m/s\n");
	printf("%5s %9s %9s %9s %6s %7s\n", "I", "fy", "c", "f_offset",
	    "r2", "n");
	for (j = 0; j < 5; j++) {
		ident_lsq_init(&l, 3);
		for (i = 0; i < 6; i++) {
			snprintf(path, sizeof(path), "%s/data/mr-sine/sine-%s-"
			    "%sA.csv", shared, motion[i], cur[j]);
			if (!CHECK_MSG(read_csv(path, want, 3, &num, &lab,
			    &n) == 0, "cannot read %s", path))
				return;
			for (k = 0; k < n; k++) {
				if (fabs(num[k * 3]) > 0.02)
					device_add(&l, num[k * 3],
					    num[k * 3 + 1]);
				free(lab[k]);
			}
			free(lab);
			free(num);
		}
		CHECK(device_fit(&l, &f) == IDENT_OK);
		fy[j] = f.fy;
		printf("%5s %9.0f %9.0f %9.1f %6.3f %7ld\n", cur[j], f.fy, f.c,
		    f.f_offset, f.r2, f.n);
		if (j > 0)
			CHECK_MSG(fy[j] > fy[j - 1], "fy %g at %s A, %g before",
			    fy[j], cur[j], fy[j - 1]);
	}
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_lsq();
	test_duct_exactness();
	test_duct_cases();
	test_duct_table();
	test_duct_coverage();
	test_duct_data();
	test_power_law();
	test_bingham();
	test_device();
	test_rheometer_data();
	test_device_data();
	return check_report(argv[0]);
}
