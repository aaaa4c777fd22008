/*
 * Unit tests of lib/damper.c.  Expected values come from PHYSICS.md's
 * stated numbers, closed forms worked by hand, and an independent
 * solution of the unequal-gap split written here from first principles
 * (shooting on the wall stress and numerical quadrature of the profile,
 * bisection on p'), which shares no code with lib/slit.c.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "damper.h"

#define PI	3.14159265358979323846

struct ref_gap {
	double U, tau_y, eta, h, b;
};

static double	ref_shear(double, double, double);
static void	ref_profile(const struct ref_gap *, double, double, double *,
		    double *);
static double	ref_Q(const struct ref_gap *, double, double *);
static double	ref_split(const struct damper *, double, double *, double *,
		    double *);
static uint64_t	ref_splitmix(uint64_t *);
static void	test_V(void);
static void	test_newtonian(void);
static void	test_equal_gaps(void);
static void	test_unequal(void);
static void	test_symmetry_and_rest(void);
static void	test_domain(void);
static void	test_loops_viscous(void);
static void	test_loops_coulomb(void);
static void	test_loops_ends(void);
static void	test_motions(void);
static void	test_random(void);
static int	read_mr_sine(const char *, double **, double **, double **,
		    size_t *);
static double	median(double *, size_t);
static int	cmp_double(const void *, const void *);
static void	test_mr_sine(void);

/* Bingham shear rate for stress tau, 1/s */
static double
ref_shear(double tau, double tau_y, double eta)
{
	if (tau > tau_y)
		return (tau - tau_y) / eta;
	if (tau < -tau_y)
		return (tau + tau_y) / eta;
	return 0;
}

#define NQ 2000		/* quadrature intervals across a gap */

/*
 * u(h) and the flow per width for stress tau0 on the wall y = 0 and
 * pressure gradient p: trapezoid for u (the shear rate is piecewise
 * linear), trapezoid again for the flow.
 */
static void
ref_profile(const struct ref_gap *g, double p, double tau0, double *uh,
    double *q)
{
	double dy = g->h / NQ, u = 0, qq = 0, ga, gb, un;
	int i;

	ga = ref_shear(tau0, g->tau_y, g->eta);
	for (i = 0; i < NQ; i++) {
		gb = ref_shear(tau0 - p * (i + 1) * dy, g->tau_y, g->eta);
		un = u + (ga + gb) / 2 * dy;
		qq += (u + un) / 2 * dy;
		u = un;
		ga = gb;
	}
	*uh = u;
	*q = qq;
}

/*
 * Q(p') by shooting: u(h) grows with tau0, so bisect tau0 for u(h) = U.
 * *tau_wh is the fluid's stress on the wall y = h along +x, p h - tau0.
 */
static double
ref_Q(const struct ref_gap *g, double p, double *tau_wh)
{
	double lo, hi, mid = 0, uh, q = 0, span;
	int k;

	span = fabs(p) * g->h + g->tau_y + g->eta * fabs(g->U) / g->h * 4 +
	    1;
	lo = -span - fabs(p) * g->h;
	hi = span + fabs(p) * g->h;
	for (k = 0; k < 60; k++) {
		mid = (lo + hi) / 2;
		ref_profile(g, p, mid, &uh, &q);
		if (uh < g->U)
			lo = mid;
		else
			hi = mid;
	}
	if (tau_wh)
		*tau_wh = p * g->h - mid;
	return g->b * q;
}

/* the split by bisection on p' for v > 0; returns p', fills Qi, Qo, tau_w */
static double
ref_split(const struct damper *d, double v, double *Qi, double *Qo,
    double *tau_w)
{
	struct ref_gap in = { 0, d->tau_y, d->eta, d->hi, d->b };
	struct ref_gap out = { v, d->tau_y, d->eta, d->ho, d->b };
	double W = d->plates * d->thick + (d->plates - 1) * d->hi + 2 * d->ho;
	double lo = 0, hi = 1, mid = 0, g;
	int k;

	/* grow hi until the gaps carry more than continuity asks */
	for (;;) {
		g = (d->plates - 1) * ref_Q(&in, hi, NULL) +
		    2 * ref_Q(&out, hi, NULL) - d->b * W * v;
		if (g > 0)
			break;
		lo = hi;
		hi *= 4;
	}
	for (k = 0; k < 34; k++) {
		mid = (lo + hi) / 2;
		g = (d->plates - 1) * ref_Q(&in, mid, NULL) +
		    2 * ref_Q(&out, mid, NULL) - d->b * W * v;
		if (g < 0)
			lo = mid;
		else
			hi = mid;
	}
	*Qi = ref_Q(&in, mid, NULL);
	*Qo = ref_Q(&out, mid, tau_w);
	return mid;
}

/* Vigna's splitmix64, from its published definition */
static uint64_t
ref_splitmix(uint64_t *s)
{
	uint64_t z = (*s += UINT64_C(0x9e3779b97f4a7c15));

	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* (B.32) and PHYSICS.md's stated values */
static void
test_V(void)
{
	struct damper large = { 9, 4.76e-3, 0.356, 0.254, 0.78e-3, 0.78e-3,
	    0.01, 0 };
	struct damper small = { 1, 12.7e-3, 0.05, 0.15, 0.96e-3, 0.96e-3,
	    0.35, 0 };

	CHECK_NEAR(damper_V(&large), 0.077, 0.0005);
	CHECK_NEAR(damper_V(&large),
	    1 / (2 * (1 + 9 * 4.76 / (10 * 0.78))), 1e-15);
	CHECK_NEAR(damper_V(&small), 0.066, 0.0005);
	small.hi = small.ho = 2.38e-3;
	CHECK_NEAR(damper_V(&small), 0.136, 0.0005);
	/* (B.31) by hand: W = 12.7 + 4.76 mm, Q = b W U/2 */
	CHECK_NEAR(damper_Q_equal(&small, 0.1), 0.15 * 17.46e-3 * 0.1 / 2,
	    1e-15);
	CHECK_NEAR(damper_width(&large), 9 * 4.76e-3 + 10 * 0.78e-3, 1e-15);
	CHECK(damper_tau_y_power(15.5, 1.86, 0) == 0);
	CHECK_REL(damper_tau_y_power(15.5, 1.86, -2), 15.5 * pow(2, 1.86),
	    1e-15);
}

/*
 * (6.4), (6.5) by hand: N = 3, t = 10 mm, hi = 1 mm, ho = 2 mm, l = b =
 * 0.1 m, eta = 1 Pa s, v = 0.01 m/s.  W = 36 mm, p' = 12 eta v (W - ho)/
 * (2 hi^3 + 2 ho^3) = 680000/3 Pa/m, Qi = p' b hi^3/12 = 1.7/900 * 1e-3,
 * Qo = p' b ho^3/12 + b ho v/2, tau_w = p' ho/2 - eta v/ho = 665/3 Pa,
 * f = p' l W b - 2 tau_w l b = 81.6 - 13.3/3 = 463/6 N.
 */
static void
test_newtonian(void)
{
	struct damper d = { 3, 0.01, 0.1, 0.1, 0.001, 0.002, 1, 0 };
	struct damper_state s, t;
	double f, p;

	CHECK(damper_newtonian(&d, 0.01, &s) == DAMPER_OK);
	CHECK_REL(s.dpdx, 680000.0 / 3, 1e-14);
	CHECK_REL(s.Qi, 1.7e-3 / 900, 1e-14);
	CHECK_REL(s.Qo, 680000.0 / 3 * 0.1 * 8e-9 / 12 + 1e-6, 1e-14);
	CHECK_REL(s.tau_w, 665.0 / 3, 1e-14);
	CHECK_REL(s.f, 463.0 / 6, 1e-14);
	CHECK_REL(2 * s.Qi + 2 * s.Qo, 0.1 * 0.036 * 0.01, 1e-14);
	/* damper_split with tau_y = 0 is the same closed form */
	CHECK(damper_split(&d, 0.01, &t) == DAMPER_OK);
	CHECK_REL(t.f, 463.0 / 6, 1e-14);
	/* a vanishing yield stress goes through the root and lands there,
	   down to one far below the rounding of p' (a lagged field's decay
	   gives 1e-40 Pa) */
	{
		static const double tys[] = { 1e-9, 1e-14, 1e-20, 1e-40,
			1e-300 };
		size_t i;

		for (i = 0; i < sizeof(tys) / sizeof(tys[0]); i++) {
			d.tau_y = tys[i];
			CHECK_MSG(damper_split(&d, 0.01, &t) == DAMPER_OK,
			    "tau_y %g: no split", tys[i]);
			CHECK_REL(t.f, 463.0 / 6, 1e-9);
			CHECK_REL(t.Qi, s.Qi, 1e-9);
			CHECK(t.neval > 0);
		}
	}
	/* equal flows: Q = b W v/4 = 9e-6, p' = 12 eta Q/(b hi^3) (U = 0),
	 * f = 3 p' l (t + hi) b */
	d.tau_y = 0;
	CHECK(damper_force_equal(&d, 0.01, &f, &p) == DAMPER_OK);
	CHECK_REL(p, 12 * 9e-6 / (0.1 * 1e-9), 1e-14);
	CHECK_REL(f, 3 * 1.08e6 * 0.1 * 0.011 * 0.1, 1e-14);
	/* N = 1: (6.4) has no inner gap; p' = 12 eta v (t + ho)/(2 ho^3) */
	d.plates = 1;
	CHECK(damper_newtonian(&d, 0.01, &s) == DAMPER_OK);
	CHECK(isnan(s.Qi));
	CHECK_REL(s.dpdx, 12 * 0.01 * 0.012 / (2 * 8e-9), 1e-14);
	CHECK_REL(s.Qo, 0.1 * 0.014 * 0.01 / 2, 1e-14);
}

/*
 * hi = ho: for a Newtonian fluid f_equal - f_model is the wall-stress
 * term 2 tau_w l b exactly (algebra in damper.h's terms: both reduce to
 * N (t + h) l b p' plus l b (p' h - 2 tau_w) against 12 eta N (t + h) v
 * l/((N + 1) h^2)); with a yield stress the gap stays within it.
 */
static void
test_equal_gaps(void)
{
	static const int N[] = { 1, 3, 9, 15 };
	static const double h[] = { 0.5e-3, 0.78e-3, 2.38e-3 };
	static const double ty[] = { 0, 1, 30, 300, 3000 };
	struct damper d = { 9, 4.76e-3, 0.356, 0.254, 0, 0, 0.05, 0 };
	struct damper_state s;
	double fe, wall;
	size_t i, j, k;
	int ok = 1, okn = 1;

	for (i = 0; i < sizeof(N) / sizeof(N[0]); i++)
		for (j = 0; j < sizeof(h) / sizeof(h[0]); j++)
			for (k = 0; k < sizeof(ty) / sizeof(ty[0]); k++) {
				d.plates = N[i];
				d.hi = d.ho = h[j];
				d.tau_y = ty[k];
				if (damper_split(&d, 0.07, &s) != DAMPER_OK ||
				    damper_force_equal(&d, 0.07, &fe, NULL) !=
				    DAMPER_OK) {
					ok = 0;
					continue;
				}
				wall = 2 * s.tau_w * d.l * d.b;
				if (ty[k] == 0)
					okn &= CHECK_MSG(fabs(fe - s.f - wall)
					    <= 1e-12 * s.f, "N %d h %g: %g",
					    N[i], h[j], fe - s.f - wall);
				else
					ok &= CHECK_MSG(fe - s.f >= -1e-12 *
					    s.f && fe - s.f <= wall,
					    "N %d h %g ty %g: f %g fe %g wall "
					    "%g", N[i], h[j], ty[k], s.f, fe,
					    wall);
			}
	CHECK(ok && okn);
}

/* unequal gaps, and the Bingham split, against the reference solution */
static void
test_unequal(void)
{
	/* the large device with ho = 1.5 hi; the small one; a 5-plate one
	 * with outer gaps narrower than the inner */
	struct damper cases[] = {
		{ 9, 4.76e-3, 0.356, 0.254, 0.78e-3, 1.17e-3, 0.5, 100 },
		{ 9, 4.76e-3, 0.356, 0.254, 0.78e-3, 1.17e-3, 0.01, 100 },
		{ 5, 3e-3, 0.1, 0.1, 1.5e-3, 0.8e-3, 0.2, 2000 },
		{ 1, 12.7e-3, 0.05, 0.15, 0.96e-3, 0.96e-3, 0.35, 200 },
		{ 3, 5e-3, 0.2, 0.1, 1e-3, 2e-3, 0.1, 5 },
	};
	static const double vs[] = { 0.003, 0.1 };
	struct damper_state s;
	double p, qi, qo, tw, f;
	size_t i, j;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++)
		for (j = 0; j < 2; j++) {
			const struct damper *d = &cases[i];
			double W = damper_width(d);

			CHECK(damper_split(d, vs[j], &s) == DAMPER_OK);
			p = ref_split(d, vs[j], &qi, &qo, &tw);
			f = p * d->l * W * d->b - 2 * tw * d->l * d->b;
			CHECK_MSG(fabs(s.dpdx / p - 1) < 1e-5, "case %zu v %g: "
			    "p' %.10g, reference %.10g", i, vs[j], s.dpdx, p);
			CHECK_MSG(fabs(s.Qo / qo - 1) < 1e-5, "case %zu v %g: "
			    "Qo %.10g, reference %.10g", i, vs[j], s.Qo, qo);
			/* relative to the outer flow: a nearly blocked
			 * inner gap has thin sheared layers, where the
			 * reference's quadrature is least accurate */
			if (d->plates > 1)
				CHECK_MSG(fabs(s.Qi - qi) < 1e-5 * s.Qo,
				    "case %zu v %g: Qi %.10g, reference %.10g",
				    i, vs[j], s.Qi, qi);
			CHECK_MSG(fabs(s.f / f - 1) < 1e-5, "case %zu v %g: f "
			    "%.10g, reference %.10g", i, vs[j], s.f, f);
			CHECK(s.resid < 1e-12);
		}
}

static void
test_symmetry_and_rest(void)
{
	struct damper d = { 9, 4.76e-3, 0.356, 0.254, 0.78e-3, 1.17e-3, 0.01,
	    142.8 };
	struct damper_state a, b;
	double f;

	CHECK(damper_split(&d, 0.05, &a) == DAMPER_OK);
	CHECK(damper_split(&d, -0.05, &b) == DAMPER_OK);
	CHECK(b.f == -a.f && b.dpdx == -a.dpdx && b.Qi == -a.Qi &&
	    b.Qo == -a.Qo && b.tau_w == -a.tau_w);
	CHECK(a.f > 0 && a.Qi > 0 && a.Qo > a.Qi);
	/* the yield stress adds force: more than the field-off force */
	CHECK(damper_newtonian(&d, 0.05, &b) == DAMPER_OK);
	CHECK(a.f > b.f);
	/* at rest: force 0, p' not determined with a yield stress */
	CHECK(damper_split(&d, 0, &a) == DAMPER_STATIC);
	CHECK(a.f == 0 && isnan(a.dpdx) && a.Qo == 0);
	CHECK(damper_force_equal(&d, 0, &f, NULL) == DAMPER_STATIC && f == 0);
	d.tau_y = 0;
	CHECK(damper_split(&d, 0, &a) == DAMPER_STATIC);
	CHECK(a.f == 0 && a.dpdx == 0);
	/* a tiny velocity with a huge yield stress (T ~ 1e9): the inner
	 * gaps are blocked, the outer ones just yield; the flow is so steep
	 * in p' that the nearest double leaves a residual of ~1e-11 */
	d.tau_y = 1e4;
	CHECK(damper_split(&d, 1e-9, &a) == DAMPER_OK);
	CHECK(a.resid < 1e-10);
	CHECK(a.Qi == 0 && a.type_i == SLIT_NO_FLOW);
	CHECK(a.dpdx > 2 * d.tau_y / d.ho && a.dpdx < 2 * d.tau_y / d.hi);
}

static void
test_domain(void)
{
	struct damper d = { 9, 4.76e-3, 0.356, 0.254, 0.78e-3, 1.17e-3, 0.01,
	    100 };
	struct damper_state s;

	CHECK(damper_check(&d) == DAMPER_OK);
	d.plates = 4;
	CHECK(damper_split(&d, 0.1, &s) == DAMPER_EDOMAIN);
	d.plates = 0;
	CHECK(damper_check(&d) == DAMPER_EDOMAIN);
	d.plates = 9;
	d.hi = 0;
	CHECK(damper_check(&d) == DAMPER_EDOMAIN);
	d.plates = 1;	/* no inner gaps: hi is not used */
	CHECK(damper_check(&d) == DAMPER_OK);
	d.tau_y = -1;
	CHECK(damper_check(&d) == DAMPER_EDOMAIN);
	d.tau_y = 1;
	CHECK(damper_split(&d, NAN, &s) == DAMPER_EDOMAIN);
	d.eta = 0;
	CHECK(damper_check(&d) == DAMPER_EDOMAIN);
}

/* n samples per period of x = A sin(w t + ph) + off for ncyc periods */
static size_t
sine_record(double **t, double **x, double **v, size_t nper, double ncyc,
    double A, double Tp, double ph, double off)
{
	size_t n = (size_t)(nper * ncyc) + 1, i;
	double w = 2 * PI / Tp;

	*t = malloc(n * sizeof(double));
	*x = malloc(n * sizeof(double));
	*v = malloc(n * sizeof(double));
	for (i = 0; i < n; i++) {
		(*t)[i] = Tp * (double)i / (double)nper;
		(*x)[i] = A * sin(w * (*t)[i] + ph) + off;
		(*v)[i] = A * w * cos(w * (*t)[i] + ph);
	}
	return n;
}

/* f = c v gives c_eq = c; the trapezoid's error falls as dt^2 */
static void
test_loops_viscous(void)
{
	struct damper_cycle cyc[64];
	struct damper_cycles_info info;
	double *t, *x, *v, *f, err[2];
	size_t n, i, nc, k;
	int ok = 1;

	for (k = 0; k < 2; k++) {
		n = sine_record(&t, &x, &v, k ? 2000 : 1000, 5.5, 0.02, 2, 1,
		    0.3);
		f = malloc(n * sizeof(double));
		for (i = 0; i < n; i++)
			f[i] = 1500 * v[i];
		nc = damper_cycles(t, x, f, n, 0, cyc, 64, &info);
		CHECK(nc == 4);
		CHECK(info.head && info.tail && info.ncross == 5);
		CHECK_NEAR(info.mean, 0.3, 1e-3);
		err[k] = 0;
		for (i = 0; i < nc && i < 64; i++) {
			ok &= CHECK_REL(cyc[i].c_eq, 1500, 1e-4);
			ok &= CHECK_REL(cyc[i].period, 2, 1e-9);
			ok &= CHECK_REL(cyc[i].amp, 0.02, 1e-5);
			ok &= CHECK_REL(cyc[i].wd, PI * 1500 * PI * 0.02 * 0.02,
			    1e-4);
			ok &= CHECK_REL(cyc[i].f_max, 1500 * 0.02 * PI, 1e-5);
			ok &= CHECK_REL(cyc[i].f_min, -1500 * 0.02 * PI, 1e-5);
			if (fabs(cyc[i].c_eq / 1500 - 1) > err[k])
				err[k] = fabs(cyc[i].c_eq / 1500 - 1);
		}
		/* the crossings: x = mean at sin(w t + 1) = (mean - 0.3)/A */
		CHECK_NEAR(cyc[0].t_start, (2 * PI - 1 +
		    asin((info.mean - 0.3) / 0.02)) / PI, 1e-6);
		free(t);
		free(x);
		free(v);
		free(f);
	}
	CHECK(ok);
	CHECK_MSG(err[1] < err[0] / 3, "c_eq errors %g, %g", err[0], err[1]);
}

/* f = F sgn(v) gives WD = 4 F A; hysteresis in the crossing detector */
static void
test_loops_coulomb(void)
{
	struct damper_cycle cyc[64];
	double *t, *x, *v, *f;
	size_t n, i, nc, nnoisy;
	int ok = 1;

	n = sine_record(&t, &x, &v, 997, 6.3, 0.025, 1.7, -0.4, 0);
	f = malloc(n * sizeof(double));
	for (i = 0; i < n; i++)
		f[i] = v[i] > 0 ? 800 : v[i] < 0 ? -800 : 0;
	nc = damper_cycles(t, x, f, n, 0, cyc, 64, NULL);
	CHECK(nc == 5 || nc == 6);
	for (i = 0; i < nc; i++) {
		ok &= CHECK_REL(cyc[i].wd, 4 * 800 * 0.025, 1e-4);
		ok &= CHECK_REL(cyc[i].c_eq, 4 * 800 * 0.025 * 1.7 /
		    (2 * PI * PI * 0.025 * 0.025), 1e-4);
		ok &= CHECK(cyc[i].f_max == 800 && cyc[i].f_min == -800);
	}
	CHECK(ok);
	/* a +-1 mm ripple at 50x the frequency, steeper than the motion at
	 * its crossings: without hysteresis the crossings chatter, with
	 * 3 mm they do not */
	for (i = 0; i < n; i++)
		x[i] += 1e-3 * sin(2 * PI * 50 * t[i] / 1.7 * 1.013);
	nnoisy = damper_cycles(t, x, f, n, 0, cyc, 64, NULL);
	CHECK_MSG(nnoisy > nc, "%zu cycles with a ripple, %zu without",
	    nnoisy, nc);
	CHECK(damper_cycles(t, x, f, n, 3e-3, cyc, 64, NULL) == nc);
	/* a short ncap: the count is still right */
	CHECK(damper_cycles(t, x, f, n, 3e-3, cyc, 2, NULL) == nc);
	free(t);
	free(x);
	free(v);
	free(f);
}

static void
test_loops_ends(void)
{
	struct damper_cycle cyc[4];
	struct damper_cycles_info info;
	double t[] = { 0, 1, 2, 3, 4, 5, 6, 7, 8 };
	double x[] = { -1, 0, 1, 0, -1, 0, 1, 0, -1 };
	double f[] = { 0, 1, 0, -1, 0, 1, 0, -1, 0 };

	/* mean -1/9: crossings at t = 8/9 and 4 + 8/9, one cycle */
	CHECK(damper_cycles(t, x, f, 9, 0, cyc, 4, &info) == 1);
	CHECK_NEAR(info.t_first, 8.0 / 9, 1e-15);
	CHECK_NEAR(info.t_last, 4 + 8.0 / 9, 1e-15);
	CHECK_NEAR(cyc[0].period, 4, 1e-14);
	CHECK_NEAR(cyc[0].amp, 1, 1e-15);
	/* f linear in x between samples: the area of the diamond (0, 1),
	 * (1, 0), (0, -1), (-1, 0), clockwise in (x, f), is 2; the crossing
	 * lies on its edge */
	CHECK_NEAR(cyc[0].wd, 2, 1e-14);
	CHECK(damper_cycles(t, x, f, 1, 0, cyc, 4, &info) == 0);
	CHECK(info.ncross == 0 && isnan(info.t_first) && !info.head);
	CHECK(damper_cycles(t, x, f, 0, 0, cyc, 4, NULL) == 0);
}

static void
test_motions(void)
{
	struct damper_motion m = { MOTION_SINE, 200, 2, 0.05, 10, 0, 1.3, 1 };
	double t, x, v, E, tp, xp, vp, Ep, tn, xn, vn, En;
	long i, n;
	int ok = 1;

	CHECK(damper_motion_count(&m) == 2001);
	CHECK(damper_motion_at(&m, 500, &t, &x, &v, &E) == 0);
	CHECK(t == 2.5 && E == 1.3);
	/* t = 2.5 s is a quarter past a period: x = amp (2.5/10) */
	CHECK_NEAR(x, 0.05 * 0.25, 1e-15);
	/* v against a central difference of x */
	for (i = 1; i < 2000; i += 37) {
		damper_motion_at(&m, i - 1, &tp, &xp, &vp, &Ep);
		damper_motion_at(&m, i, &t, &x, &v, &E);
		damper_motion_at(&m, i + 1, &tn, &xn, &vn, &En);
		ok &= CHECK_NEAR(v, (xn - xp) / (tn - tp), 2e-4 * 0.16);
	}
	m.kind = MOTION_TRIANGLE;
	n = damper_motion_count(&m);
	for (i = 0; i < n; i++) {
		damper_motion_at(&m, i, &t, &x, &v, &E);
		ok &= CHECK(fabs(x) <= 0.05 + 1e-15);
		ok &= CHECK(fabs(v) == 4 * 0.05 / 2);
		ok &= CHECK(E == (x > 0 ? 1.3 : 0));
	}
	damper_motion_at(&m, 100, &t, &x, &v, &E);	/* t = 0.5: the top */
	CHECK_NEAR(x, 0.05, 1e-15);
	damper_motion_at(&m, 300, &t, &x, &v, &E);	/* t = 1.5: the bottom */
	CHECK_NEAR(x, -0.05, 1e-15);
	CHECK(ok);
	m.rate = 0;
	CHECK(damper_motion_at(&m, 1, &t, &x, &v, &E) == -1);
}

/* the spline passes through knots made from splitmix64 */
static void
test_random(void)
{
	struct damper_motion m = { MOTION_RANDOM, 100, 0, 0.02, 20, 5, 0,
	    1234567 };
	uint64_t s = 1234567, z, key;
	double t, x, v, E, tp, xp, vp, tn, xn, vn, u, y;
	long i, k;
	int j, ok = 1;

	/* the reference generator's published first outputs for 1234567 */
	CHECK(ref_splitmix(&s) == UINT64_C(6457827717110365317));
	CHECK(ref_splitmix(&s) == UINT64_C(3203168211198807973));
	/* knots every 1/(2 fmax) = 0.1 s = 10 samples; k <= 1 is 0 */
	damper_motion_at(&m, 0, &t, &x, &v, &E);
	CHECK(x == 0 && v == 0 && E == 0);
	damper_motion_at(&m, 10, &t, &x, &v, &E);
	CHECK(x == 0);
	for (k = 2; k < 40; k += 7) {
		/* knot k: the mean of four uniforms, each the first output
		 * of splitmix64 seeded with (first output for the seed) xor
		 * (4 k + j), less the generator's own increment */
		for (u = 0, j = 0; j < 4; j++) {
			s = 1234567;
			key = ref_splitmix(&s) ^ ((uint64_t)k * 4 + (uint64_t)j);
			s = key - UINT64_C(0x9e3779b97f4a7c15);
			z = ref_splitmix(&s);
			u += (double)(z >> 11) / 9007199254740992.0;
		}
		y = 0.02 * (u - 2) / 2;
		damper_motion_at(&m, 10 * k, &t, &x, &v, &E);
		/* exact but for t/dt rounding next to the knot */
		ok &= CHECK_MSG(fabs(x - y) <= 1e-16, "knot %ld: %.17g, want "
		    "%.17g", k, x, y);
	}
	/* smooth: v is the derivative of x (central differences at 10 kHz:
	 * x''' ~ 60 m/s^3 gives errors ~ 1e-6 m/s) */
	m.rate = 10000;
	for (i = 1; i < 200000; i += 1301) {
		damper_motion_at(&m, i - 1, &tp, &xp, &vp, &E);
		damper_motion_at(&m, i, &t, &x, &v, &E);
		damper_motion_at(&m, i + 1, &tn, &xn, &vn, &E);
		ok &= CHECK_NEAR(v, (xn - xp) / (tn - tp), 1e-5);
		ok &= CHECK(fabs(x) < 0.02 * 1.3);
	}
	CHECK(ok);
}

/* t, x, f of a mr-sine file (columns t,x,v,f,I); 0 or -1 */
static int
read_mr_sine(const char *path, double **t, double **x, double **f,
    size_t *n)
{
	FILE *fp = fopen(path, "r");
	char line[512];
	size_t cap = 0;
	double a, b, c, d, e;

	if (fp == NULL)
		return -1;
	*n = 0;
	*t = *x = *f = NULL;
	if (fgets(line, sizeof(line), fp) == NULL) {
		fclose(fp);
		return -1;
	}
	while (fgets(line, sizeof(line), fp)) {
		if (sscanf(line, "%lf,%lf,%lf,%lf,%lf", &a, &b, &c, &d, &e) !=
		    5)
			continue;
		if (*n == cap) {
			cap = cap ? 2 * cap : 4096;
			*t = realloc(*t, cap * sizeof(double));
			*x = realloc(*x, cap * sizeof(double));
			*f = realloc(*f, cap * sizeof(double));
		}
		(*t)[*n] = a;
		(*x)[*n] = b;
		(*f)[*n] = d;
		(*n)++;
	}
	fclose(fp);
	return 0;
}

static int
cmp_double(const void *a, const void *b)
{
	double u = *(const double *)a, v = *(const double *)b;

	return u < v ? -1 : u > v;
}

static double
median(double *a, size_t n)
{
	qsort(a, n, sizeof(*a), cmp_double);
	return n % 2 ? a[n / 2] : (a[n / 2 - 1] + a[n / 2]) / 2;
}

/*
 * The real MR damper records (../shared/data/mr-sine, SOURCE.md): c_eq
 * against amplitude and current, printed as a table.  A yield force F
 * gives c_eq = c + 4 F/(pi w A), so at a fixed current c_eq falls as the
 * velocity amplitude w A grows (the records change the period with the
 * amplitude, so w A stands for Figure 6.25's A at a fixed period), and
 * it grows with the current.
 */
static void
test_mr_sine(void)
{
	static const char *const motion[] = { "2mm-5Hz", "5mm-3Hz",
	    "10mm-1Hz", "25mm-0.5Hz", "25mm-0.25Hz", "25mm-0.1Hz" };
	static const char *const cur[] = { "0", "0.25", "0.5", "0.75", "1" };
	enum { NM = 6, NI = 5 };
	const char *shared = getenv("SHARED");
	struct damper_cycle *cyc;
	double *t = NULL, *x = NULL, *f = NULL, wa[NM][NI], ceq[NM][NI];
	double amp[NM][NI], c1[NM][NI], *tmp, *tmpa;
	char path[1024];
	size_t n = 0, nc, i, j, k, ord[NM];
	int ok = 1;

	if (shared == NULL) {
		printf("test_mr_sine: SHARED not set, skipped\n");
		return;
	}
	for (i = 0; i < NM; i++)
		for (j = 0; j < NI; j++) {
			snprintf(path, sizeof(path), "%s/data/mr-sine/sine-%s-"
			    "%sA.csv", shared, motion[i], cur[j]);
			if (!CHECK_MSG(read_mr_sine(path, &t, &x, &f, &n) == 0,
			    "cannot read %s", path))
				return;
			cyc = malloc((n / 2 + 1) * sizeof(*cyc));
			nc = damper_cycles(t, x, f, n, 0, cyc, n / 2 + 1, NULL);
			CHECK(nc >= 4);
			tmp = malloc((nc + 1) * sizeof(double));
			tmpa = malloc((nc + 1) * sizeof(double));
			for (k = 0; k < nc; k++)
				tmp[k] = 2 * PI * cyc[k].amp / cyc[k].period;
			wa[i][j] = median(tmp, nc);
			for (k = 0; k < nc; k++) {
				tmp[k] = cyc[k].c_eq;
				tmpa[k] = cyc[k].amp;
			}
			c1[i][j] = cyc[0].c_eq;
			ceq[i][j] = median(tmp, nc);
			amp[i][j] = median(tmpa, nc);
			free(tmp);
			free(tmpa);
			free(cyc);
			free(t);
			free(x);
			free(f);
		}
	printf("mr-sine: median c_eq (N s/m) of the complete cycles; A (mm), "
	    "w A (m/s)\n%-12s %6s %6s", "motion", "A", "w A");
	for (j = 0; j < NI; j++)
		printf(" %7s A", cur[j]);
	printf("\n");
	for (i = 0; i < NM; i++) {
		printf("%-12s %6.2f %6.3f", motion[i], amp[i][0] * 1e3,
		    wa[i][0]);
		for (j = 0; j < NI; j++)
			printf(" %9.0f", ceq[i][j]);
		printf("\n");
	}
	printf("%-26s", "2mm-5Hz, its first cycle");
	for (j = 0; j < NI; j++)
		printf(" %9.0f", c1[0][j]);
	printf("  (ramp-in: a smaller A)\n");
	/* order the motions by w A at each current, then c_eq must fall */
	for (j = 0; j < NI; j++) {
		for (i = 0; i < NM; i++)
			ord[i] = i;
		for (i = 0; i < NM; i++)
			for (k = i + 1; k < NM; k++)
				if (wa[ord[k]][j] < wa[ord[i]][j]) {
					size_t s = ord[i];

					ord[i] = ord[k];
					ord[k] = s;
				}
		for (i = 1; i < NM; i++)
			ok &= CHECK_MSG(ceq[ord[i]][j] < ceq[ord[i - 1]][j],
			    "I = %s A: c_eq %g at w A %g, %g at %g", cur[j],
			    ceq[ord[i]][j], wa[ord[i]][j], ceq[ord[i - 1]][j],
			    wa[ord[i - 1]][j]);
	}
	for (i = 0; i < NM; i++)
		for (j = 1; j < NI; j++)
			ok &= CHECK_MSG(ceq[i][j] > ceq[i][j - 1], "%s: c_eq "
			    "%g at %s A, %g at %s A", motion[i], ceq[i][j],
			    cur[j], ceq[i][j - 1], cur[j - 1]);
	CHECK(ok);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_V();
	test_newtonian();
	test_equal_gaps();
	test_unequal();
	test_symmetry_and_rest();
	test_domain();
	test_loops_viscous();
	test_loops_coulomb();
	test_loops_ends();
	test_motions();
	test_random();
	test_mr_sine();
	return check_report(argv[0]);
}
