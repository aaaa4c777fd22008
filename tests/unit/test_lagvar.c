/*
 * Unit tests of the first-order lag (lib/lag.c) and of the lagged
 * variables of the Chebyshev models (lib/lagvar.c).
 *
 * The expected values are closed forms of du_f/dt = -eta (u_f - u) written
 * here, not lag_step's formula: the convolution u_f(t) = e^(-eta t) u_f(0)
 * + integral of eta e^(-eta (t - s)) u(s) ds worked out for a step, a
 * sampled step (a ramp over the first interval, then constant), a ramp and
 * a sine; a sine sampled on a grid is linear between samples only to
 * O(h^2), so that one is checked to its sampling error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cheb.h"
#include "lag.h"
#include "lagvar.h"

static void	test_step(void);
static void	test_sampled_step(void);
static void	test_ramp(void);
static void	test_sine(void);
static void	test_restart(void);
static void	test_small_steps(void);
static void	test_bad_records(void);
static void	test_parse(void);
static void	test_items(void);
static void	test_model_file(void);

/* irregular sample times: steps of 0.5 .. 1.5 times h */
static double
next_time(double t, double h, int i)
{
	return t + h * (0.5 + (double)((i * 7919) % 101) / 100);
}

/* u = 1 from t = 0 on, u_f(0) = 0: u_f = 1 - e^(-eta t) */
static void
test_step(void)
{
	double eta = 37, t = 0, uf = 0, h = 1e-3, tn;
	int i, bad = 0;

	for (i = 0; i < 400; i++) {
		tn = next_time(t, h, i);
		uf = lag_step(uf, 1, 1, eta, tn - t);
		t = tn;
		if (fabs(uf - (1 - exp(-eta * t))) > 1e-14)
			bad++;
	}
	CHECK_MSG(bad == 0, "%d of 400 steps off the closed form", bad);
	CHECK_NEAR(uf, 1 - exp(-eta * t), 1e-15);
}

/*
 * Records (0, 0), (tau, 1), (t_k, 1)...: sampled, the step is a ramp over
 * [0, tau], then u = 1.  With u_f(0) = 0 (the first record's u):
 *	t <= tau: u_f = (t - (1 - e^(-eta t)) / eta) / tau
 *	t >= tau: u_f = 1 - (e^(-eta (t - tau)) - e^(-eta t)) / (eta tau)
 */
static void
test_sampled_step(void)
{
	struct lag l;
	double eta = 100, tau = 0.004, t, want, got, worst = 0;
	int i;

	lag_init(&l, eta);
	CHECK(lag_next(&l, 0, 0) == 0);
	got = lag_next(&l, tau, 1);
	want = (tau - (1 - exp(-eta * tau)) / eta) / tau;
	CHECK_NEAR(got, want, 1e-15);
	for (i = 0, t = tau; i < 300; i++) {
		t = next_time(t, 3e-4, i);
		got = lag_next(&l, t, 1);
		want = 1 - (exp(-eta * (t - tau)) - exp(-eta * t)) / (eta *
		    tau);
		if (fabs(got - want) > worst)
			worst = fabs(got - want);
	}
	CHECK_MSG(worst < 1e-14, "worst %g", worst);
	/* long after: 1 */
	CHECK_NEAR(lag_next(&l, t + 1, 1), 1, 1e-15);
}

/* u = a + b t from u_f(0) = a: u_f = a + b (t - (1 - e^(-eta t)) / eta) */
static void
test_ramp(void)
{
	struct lag l;
	double a = -0.7, b = 25, eta = 40, t = 0, want, got, worst = 0;
	int i;

	lag_init(&l, eta);
	CHECK(lag_next(&l, 0, a) == a);
	for (i = 0; i < 2000; i++) {
		t = next_time(t, 2e-4, i);
		got = lag_next(&l, t, a + b * t);
		want = a + b * (t - (1 - exp(-eta * t)) / eta);
		if (fabs(got - want) > worst)
			worst = fabs(got - want);
	}
	/* values up to 10: a few ulps */
	CHECK_MSG(worst < 1e-13, "worst %g", worst);
	/* the steady lag behind a ramp: b / eta */
	got = lag_next(&l, t + 1, a + b * (t + 1));
	CHECK_NEAR(a + b * (t + 1) - got, b / eta, 1e-12);
}

/*
 * u = sin(w t), u_f(0) = 0: u_f = (eta^2 sin w t - eta w cos w t
 * + eta w e^(-eta t)) / (eta^2 + w^2).  Sampled at h, the first-order
 * hold's error is at most about (w h)^2 / 8 of the amplitude.
 */
static void
test_sine(void)
{
	struct lag l;
	double eta = 100, w = 2 * 3.14159265358979 * 10, h = 1e-4, t, got;
	double want, worst = 0, zoh = 0, worstzoh = 0, up = 0;
	int i;

	lag_init(&l, eta);
	lag_next(&l, 0, 0);
	for (i = 1; i <= 5000; i++) {
		t = i * h;
		got = lag_next(&l, t, sin(w * t));
		want = (eta * eta * sin(w * t) - eta * w * cos(w * t) + eta *
		    w * exp(-eta * t)) / (eta * eta + w * w);
		if (fabs(got - want) > worst)
			worst = fabs(got - want);
		/* a zero-order hold: u held at the step's start */
		zoh = lag_step(zoh, up, up, eta, h);
		up = sin(w * t);
		if (fabs(zoh - want) > worstzoh)
			worstzoh = fabs(zoh - want);
	}
	CHECK_MSG(worst < (w * h) * (w * h) / 8, "worst %g", worst);
	/* the zero-order hold is off by O(h), the exact hold by O(h^2) */
	CHECK_MSG(worst < worstzoh / 100, "foh %g, zoh %g", worst, worstzoh);
}

/* Time not increasing starts the lag again: u_f = u there. */
static void
test_restart(void)
{
	struct lag l;
	double uf;

	lag_init(&l, 50);
	CHECK(lag_next(&l, 0, 0) == 0);
	uf = lag_next(&l, 0.01, 0);
	CHECK(uf == 0);
	uf = lag_next(&l, 0.02, 2);
	CHECK(uf > 0 && uf < 2);
	/* a second test joined on: its t starts at 0 again */
	CHECK(lag_next(&l, 0, 1.5) == 1.5);
	/* the same time twice is a restart too */
	CHECK(lag_next(&l, 0.01, 1.5) == 1.5);
	CHECK(lag_next(&l, 0.01, -3) == -3);
	/* then on from there: constant u stays */
	CHECK(lag_next(&l, 0.02, -3) == -3);
	/* backwards in time */
	CHECK(lag_next(&l, 0.015, 7) == 7);
}

/*
 * eta h tiny: the result to the rounding of u (an absolute error of an
 * ulp of u, not of the small change of u_f, which is not needed: u_f is
 * a value of u's scale).
 */
static void
test_small_steps(void)
{
	double eta = 1e-3, h = 1e-6, x = eta * h, got, want;

	/* from uf = u0 = 0 along a ramp to 1 over h: u_f = 1 - phi with
	   phi = (1 - e^-x) / x, 1 - phi = x / 2 - x^2 / 6 + ... */
	got = lag_step(0, 0, 1, eta, h);
	want = x / 2 - x * x / 6 + x * x * x / 24;
	CHECK_NEAR(got, want, 2e-16);
	/* and a decay alone: uf e^-x */
	CHECK_NEAR(lag_step(2, 0, 0, eta, h), 2 * (1 - x + x * x / 2), 2e-16);
	/* no time passes: no change */
	CHECK(lag_step(0.25, 0, 1, 100, 0) == 0.25);
}

/* lagvar_next leaves a bad record out: the state is the one before it */
static void
test_bad_records(void)
{
	struct lagvar a, b;
	char err[200];
	double x, y;

	CHECK(lagvar_parse("lag(u,80)", 0, &a, err, sizeof(err)) == 1);
	b = a;
	lagvar_next(&a, 0, 0);
	lagvar_next(&b, 0, 0);
	CHECK(isnan(lagvar_next(&a, 0.001, NAN)));
	CHECK(isnan(lagvar_next(&a, NAN, 1)));
	/* a went from (0, 0) straight to (0.002, 1), as b without them */
	x = lagvar_next(&a, 0.002, 1);
	y = lagvar_next(&b, 0.002, 1);
	CHECK(x == y);
	CHECK_NEAR(x, (0.002 - (1 - exp(-0.16)) / 80) / 0.002, 1e-14);
}

static void
test_parse(void)
{
	static const char *bad[] = { "lag(u,0)", "lag(u,-1)", "lag(u,)",
		"lag(,100)", "lag(u)", "lag(u,100", "lag(u,100)x",
		"lag(u,1,2)", "lag(u,inf)", "lag(u,nan)", "lag(u,abc)",
		"lag(u v,100)", "lag(lag(u,1),2)", "lag(u,cv)" };
	struct lagvar lv;
	char err[200], buf[CHEB_NAMESZ];
	size_t i;

	CHECK(lagvar_parse("u", 1, &lv, err, sizeof(err)) == 0);
	CHECK(lagvar_parse("lagu", 1, &lv, err, sizeof(err)) == 0);
	CHECK(lagvar_parse("lag(u,100)", 0, &lv, err, sizeof(err)) == 1);
	CHECK(strcmp(lv.col, "u") == 0 && lv.rate == 100);
	CHECK(lagvar_parse("lag(I_coil,2.5e2)", 0, &lv, err,
	    sizeof(err)) == 1);
	CHECK(strcmp(lv.col, "I_coil") == 0 && lv.rate == 250);
	CHECK(lagvar_parse("lag(u,cv)", 1, &lv, err, sizeof(err)) == 1);
	CHECK(lv.rate == LAGVAR_CV);
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		err[0] = '\0';
		CHECK_MSG(lagvar_parse(bad[i], 0, &lv, err, sizeof(err)) == -1
		    && strstr(err, bad[i]) == err, "%s: %s", bad[i], err);
	}
	CHECK(lagvar_parse("lag(u,0)", 0, &lv, err, sizeof(err)) == -1);
	CHECK(strstr(err, "rate must be a number > 0") != NULL);
	/* names made for a rate read back as that rate */
	lagvar_name(buf, sizeof(buf), "u", 0.1);
	CHECK(strcmp(buf, "lag(u,0.1)") == 0);
	CHECK(lagvar_parse(buf, 0, &lv, err, sizeof(err)) == 1 &&
	    lv.rate == 0.1);
	lagvar_name(buf, sizeof(buf), "u", 1.0 / 3);
	CHECK(lagvar_parse(buf, 0, &lv, err, sizeof(err)) == 1 &&
	    lv.rate == 1.0 / 3);
	CHECK(lagvar_name(buf, 8, "u", 100) == 10);
}

static void
test_items(void)
{
	const char *s = "x,v,lag(u,100),E";

	CHECK(lagvar_item(s) == 1);
	CHECK(lagvar_item(s + 4) == 10);
	CHECK(lagvar_item(s + 15) == 1);
	CHECK(lagvar_item("lag(u,100)=0:3,x=1:2") == 14);
	CHECK(lagvar_item("") == 0);
	CHECK(lagvar_item(",a") == 0);
}

/* A model with a lagged variable writes and reads back as the same. */
static void
test_model_file(void)
{
	static const char bad[] = "# erfit model 1\n# target f\n"
	    "# variables x lag(u,-1)\n# absolute -\n# lower 0 0\n"
	    "# upper 1 1\n# degree 0 0\n# method lsq\n0 0 1\n";
	struct cheb_model m, m2;
	char err[256], *text = NULL;
	size_t len = 0, k;
	FILE *f;

	cheb_model_init(&m);
	m.nvar = 2;
	strcpy(m.name[0], "x");
	strcpy(m.name[1], "lag(u,100)");
	strcpy(m.target, "f");
	m.lo[0] = -1, m.hi[0] = 1, m.lo[1] = 0, m.hi[1] = 2.5;
	m.deg[0] = 1, m.deg[1] = 2;
	m.ncoef = cheb_ncoef(2, m.deg);
	m.c = malloc(m.ncoef * sizeof(double));
	for (k = 0; k < m.ncoef; k++)
		m.c[k] = 1.0 / (k + 3);
	f = open_memstream(&text, &len);
	CHECK(cheb_model_write(f, &m) == 0);
	fclose(f);
	CHECK(strstr(text, "# variables x lag(u,100)\n") != NULL);
	CHECK(strstr(text, "# lag lag(u,100): du_f/dt = -100 (u_f - u)") !=
	    NULL);
	CHECK(cheb_model_parse(text, len, &m2, err, sizeof(err)) == 0);
	CHECK(m2.nvar == 2 && strcmp(m2.name[1], "lag(u,100)") == 0);
	CHECK(m2.ncoef == m.ncoef && memcmp(m2.c, m.c, m.ncoef *
	    sizeof(double)) == 0);
	CHECK(m2.lo[1] == 0 && m2.hi[1] == 2.5);
	cheb_model_free(&m2);
	/* a malformed lag in a model file names its line */
	CHECK(cheb_model_parse(bad, sizeof(bad) - 1, &m2, err,
	    sizeof(err)) == -1);
	CHECK_MSG(strncmp(err, "line 3: variables: lag(u,-1): the rate",
	    38) == 0, "%s", err);
	cheb_model_free(&m2);
	cheb_model_free(&m);
	free(text);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_step();
	test_sampled_step();
	test_ramp();
	test_sine();
	test_restart();
	test_small_steps();
	test_bad_records();
	test_parse();
	test_items();
	test_model_file();
	return check_report(argv[0]);
}
