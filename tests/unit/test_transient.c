/*
 * Unit tests of lib/transient.c (PHYSICS.md section 4).
 *
 * Expected values come from outside the code under test: the coefficients
 * (3.41) by Gauss-Legendre quadrature of the start profiles written out
 * here (nodes computed here by Newton's method on the Legendre
 * polynomial), analytic limits (the slowest mode exp(-pi^2 t/t_hat) for
 * late crossings; the undisturbed centre accelerating at 12 U0/t_hat for
 * early ones; the Newtonian start has no transient; the prescribed-flow
 * decay rate 4 x1^2/t_hat with tan x1 = x1), the exact steady Bingham
 * solution of slit.h, and the finite-difference solver run on the linear
 * problem of the series.  Prints the table of pressure rise and fall
 * after the field switches on and off, for h = 0.5, 1, 2, 3 mm.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "slit.h"
#include "transient.h"

#define PI	3.14159265358979323846
#define NGL	10

struct prof {
	int kind;		/* 0 power, 1 plug */
	double n, a, c;
};

struct fdstart {
	double n, U0, h;
};

static double	gl_x[NGL], gl_w[NGL];

static void	gauss_legendre(void);
static double	prof_u(const struct prof *, double);
static double	quad_coef(const struct prof *, long);
static void	test_coefficients(void);
static void	test_series_sum(void);
static void	test_terms(void);
static void	test_limits(void);
static void	test_t_hat(void);
static void	test_bad_input(void);
static double	fd_power(double, void *);
static int	fd_make(struct tr_fd *, double, double, enum tr_law, long,
	    double);
static int	fd_advance_p(struct tr_fd *, double, double);
static void	test_fd_linear(void);
static void	test_fd_steady(void);
static void	test_fd_field_off(void);
static double	tan_root(void);
static void	test_rise_fall(void);

/* the 10-point Gauss-Legendre rule on [-1, 1] */
static void
gauss_legendre(void)
{
	double x, p0, p1, p2, dp;
	int i, j, it;

	for (i = 0; i < NGL; i++) {
		x = cos(PI * (i + 0.75) / (NGL + 0.5));
		for (it = 0; it < 100; it++) {
			p0 = 1;
			p1 = x;
			for (j = 2; j <= NGL; j++) {
				p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
				p0 = p1;
				p1 = p2;
			}
			dp = NGL * (x * p1 - p0) / (x * x - 1);
			x -= p1 / dp;
			if (fabs(p1 / dp) < 1e-17)
				break;
		}
		gl_x[i] = x;
		gl_w[i] = 2 / ((1 - x * x) * dp * dp);
	}
}

/* the start profiles, written out as in (3.28) and section 2 */
static double
prof_u(const struct prof *p, double s)
{
	double x = fabs(s), z;

	if (p->kind == 0)
		return (p->n + 1) / p->n * (1 - pow(x, p->n));
	if (x <= p->a)
		return p->c;
	z = (x - p->a) / (1 - p->a);
	return p->c * (1 - z * z);
}

/* (3.41) in s: D_k = 2 int_0^1 (u0 - 1.5 (1 - s^2)) cos(m s) ds, panels
 * aligned with the plug edge */
static double
quad_coef(const struct prof *p, long k)
{
	double m = (2 * k - 1) * PI / 2, sum = 0, lo, hi, x, e[3];
	int np = 1000, i, j, piece, npiece;

	e[0] = 0;
	npiece = 1;
	if (p->kind == 1 && p->a > 0) {
		e[1] = p->a;
		npiece = 2;
	}
	e[npiece] = 1;
	for (piece = 0; piece < npiece; piece++)
		for (i = 0; i < np; i++) {
			lo = e[piece] + (e[piece + 1] - e[piece]) * i / np;
			hi = e[piece] + (e[piece + 1] - e[piece]) * (i + 1) /
			    np;
			for (j = 0; j < NGL; j++) {
				x = (lo + hi) / 2 + (hi - lo) / 2 * gl_x[j];
				sum += (hi - lo) / 2 * gl_w[j] * (prof_u(p, x) -
				    1.5 * (1 - x * x)) * cos(m * x);
			}
		}
	return 2 * sum;
}

static void
test_coefficients(void)
{
	static const long ns[] = { 1, 3, 20, 50, 1000 };
	static const long ks[] = { 1, 2, 7, 40, 300 };
	static const double as[] = { 0.3, 0.9 };
	struct tr_start st;
	struct prof p;
	size_t i, j;
	int sf;

	for (i = 0; i < sizeof(ns) / sizeof(ns[0]); i++) {
		CHECK(tr_start_power(ns[i], &st) == TR_OK);
		p.kind = 0;
		p.n = (double)ns[i];
		for (j = 0; j < sizeof(ks) / sizeof(ks[0]); j++)
			CHECK_MSG(fabs(tr_coef(&st, ks[j]) - quad_coef(&p,
			    ks[j])) < 1e-12, "n %ld k %ld: %.17g vs %.17g",
			    ns[i], ks[j], tr_coef(&st, ks[j]),
			    quad_coef(&p, ks[j]));
	}
	/* n = 2 is the Newtonian parabola itself: nothing to relax */
	tr_start_power(2, &st);
	for (j = 1; j < 2000; j += 37)
		CHECK(fabs(tr_coef(&st, (long)j)) < 1e-15);
	for (i = 0; i < 2; i++)
		for (sf = 0; sf < 2; sf++) {
			CHECK(tr_start_plug(as[i], 1 - as[i], sf, &st) ==
			    TR_OK);
			p.kind = 1;
			p.a = as[i];
			/* same flow: mean c (a + 2(1 - a)/3) = 1; same p':
			 * the shear layers have the parabola's curvature */
			p.c = sf ? 3 / (2 + as[i]) : 1.5 * (1 - as[i]) *
			    (1 - as[i]);
			for (j = 0; j < sizeof(ks) / sizeof(ks[0]); j++)
				CHECK_MSG(fabs(tr_coef(&st, ks[j]) -
				    quad_coef(&p, ks[j])) < 1e-12,
				    "plug a %g same_flow %d k %ld", as[i], sf,
				    ks[j]);
			CHECK_NEAR(tr_start_u(&st, 0.5 * (1 + as[i])),
			    prof_u(&p, 0.5 * (1 + as[i])), 1e-14);
		}
}

/* the whole sum against one built from the quadrature coefficients */
static void
test_series_sum(void)
{
	static const double taus[] = { 0.002, 0.01, 0.1, 0.5 };
	static const double ss[] = { 0, 0.3, -0.7, 0.95 };
	struct tr_start st;
	struct tr_series ser;
	struct prof p = { 0, 50, 0, 0 };
	double D[60], u, want, m;
	long k, K;
	size_t i, j;

	/* 60 terms: e^(-119^2 pi^2 0.002) < 1e-120 */
	for (k = 1; k <= 60; k++)
		D[k - 1] = quad_coef(&p, k);
	tr_start_power(50, &st);
	tr_series_init(&ser, &st);
	for (i = 0; i < sizeof(taus) / sizeof(taus[0]); i++)
		for (j = 0; j < sizeof(ss) / sizeof(ss[0]); j++) {
			want = 1.5 * (1 - ss[j] * ss[j]);
			for (k = 60; k >= 1; k--) {
				m = (2 * k - 1) * PI / 2;
				want += D[k - 1] * exp(-(2 * k - 1) * (2 * k -
				    1) * PI * PI * taus[i]) * cos(m * ss[j]);
			}
			CHECK(tr_series_u(&ser, ss[j], taus[i], 1e-13, &u, &K)
			    == TR_OK);
			CHECK_MSG(fabs(u - want) < 1e-11, "tau %g s %g: %.17g "
			    "vs %.17g (%ld terms)", taus[i], ss[j], u, want, K);
		}
	/* t = 0 is the start profile; the walls stay at rest */
	CHECK(tr_series_u(&ser, 0.5, 0, 1e-12, &u, &K) == TR_OK);
	CHECK_NEAR(u, prof_u(&p, 0.5), 1e-15);
	CHECK(tr_series_u(&ser, 1, 0.01, 1e-12, &u, &K) == TR_OK && u == 0);
	/* late: the parabola */
	CHECK(tr_series_u(&ser, 0.4, 5, 1e-12, &u, &K) == TR_OK);
	CHECK_NEAR(u, 1.5 * (1 - 0.16), 1e-12);
	tr_series_free(&ser);
}

/* the term count keeps the tail below eps */
static void
test_terms(void)
{
	static const double taus[] = { 1e-6, 1e-4, 0.003, 0.05, 1 };
	struct tr_start st;
	struct tr_series ser;
	double u1, u2, o;
	long K, k;
	size_t i;

	tr_start_power(1000, &st);
	tr_series_init(&ser, &st);
	for (i = 0; i < sizeof(taus) / sizeof(taus[0]); i++) {
		K = tr_terms(taus[i], 1e-12);
		CHECK(K >= 0);
		CHECK(tr_terms(taus[i], 1e-6) <= K);
		CHECK(tr_terms(taus[i] * 4, 1e-12) <= K);
		tr_series_u(&ser, 0, taus[i], 1e-12, &u1, NULL);
		/* the next 2000 terms, summed here */
		u2 = u1;
		for (k = K + 1; k <= K + 2000; k++) {
			o = (double)(2 * k - 1);
			u2 += tr_series_coef(&ser, k) * exp(-o * o * PI * PI *
			    taus[i]);
		}
		CHECK_MSG(fabs(u2 - u1) <= 1e-12, "tau %g: tail %g with %ld "
		    "terms", taus[i], u2 - u1, K);
	}
	CHECK(tr_terms(0, 1e-12) == -1);
	CHECK(tr_terms(1e-14, 1e-12) == -1);	/* beyond TR_MAXTERMS */
	tr_series_free(&ser);
}

/* crossing times against analytic limits */
static void
test_limits(void)
{
	static const long ns[] = { 20, 50, 100, 200, 500, 1000 };
	struct tr_start st;
	struct tr_series ser;
	struct prof p = { 0, 0, 0, 0 };
	double tau, tau99, want, D1;
	long K;
	size_t i;

	printf("crossing times of the centre velocity, in t_hat "
	    "(power start, n):\n  n      t_0.707      t_0.99\n");
	for (i = 0; i < sizeof(ns) / sizeof(ns[0]); i++) {
		tr_start_power(ns[i], &st);
		tr_series_init(&ser, &st);
		p.n = (double)ns[i];
		/* late: only the slowest mode is left, 1.5 - u = -D1 e^(-pi^2
		 * tau) (the next one is e^(-8 pi^2 tau) ~ 1e-10 smaller) */
		D1 = quad_coef(&p, 1);
		want = log(-D1 / (1.5 * 0.01)) / (PI * PI);
		CHECK(tr_crossing(&ser, 0.99, 1e-13, &tau99, &K) == TR_OK);
		CHECK_MSG(fabs(tau99 / want - 1) < 1e-8, "n %ld: t_0.99 %.12g, "
		    "slowest mode %.12g", ns[i], tau99, want);
		/*
		 * Early: the centre of a blunt profile is unsheared, so it
		 * accelerates at 12 U0/t_hat until the walls' diffusion
		 * arrives (~exp(-1/(16 tau)) later): 1e-7 of t_0.707 for
		 * n = 20 and 50 (tau < 0.004), 2e-5 at tau = 0.005.
		 */
		want = (1.5 * 0.707 - (p.n + 1) / p.n) / 12;
		CHECK(tr_crossing(&ser, 0.707, 1e-13, &tau, &K) == TR_OK);
		CHECK_MSG(fabs(tau / want - 1) < (ns[i] <= 50 ? 1e-6 : 4e-5),
		    "n %ld: t_0.707 %.12g, free acceleration %.12g", ns[i], tau,
		    want);
		printf("  %-5ld  %.6f     %.6f\n", ns[i], tau, tau99);
		tr_series_free(&ser);
	}
	/* a start at or above the fraction: crossed at t = 0 */
	tr_start_power(2, &st);
	tr_series_init(&ser, &st);
	CHECK(tr_crossing(&ser, 0.99, 1e-12, &tau, &K) == TR_OK && tau == 0);
	tr_series_free(&ser);
	/* from rest (a plug spanning the gap): u_c = 12 tau early on */
	CHECK(tr_start_plug(1, 0, 0, &st) == TR_OK);
	tr_series_init(&ser, &st);
	CHECK(tr_crossing(&ser, 0.01, 1e-13, &tau, &K) == TR_OK);
	CHECK_REL(tau, 1.5 * 0.01 / 12, 1e-10);
	tr_series_free(&ser);
	/* the Bingham start from the slit solver: the plug of T */
	CHECK(tr_start_bingham(1000, 0.1, 1e-3, 1e-5 / (0.1 * 1e-3), 1, &st) ==
	    TR_OK);
	{
		struct slit sl = { 0, 1000, 0.1, 1e-3, 0.1 };
		struct slit_state ss;

		slit_dpdx(&sl, 1e-5, &ss);
		CHECK_NEAR(st.a, (ss.y2 - ss.y1) / 1e-3, 1e-13);
		/* the plug's speed is the profile's at the centre */
		CHECK_NEAR(st.c * 0.1, 0, 1);
		{
			double uc;

			slit_profile_at(&sl, &ss, 0.5e-3, &uc, NULL, NULL);
			CHECK_REL(st.c * 0.1, uc, 1e-12);
		}
	}
	/* under the same p' the plug is 2 tau_y/p' wide */
	CHECK(tr_start_bingham(1000, 0.1, 1e-3, 10, 0, &st) == TR_OK);
	CHECK_REL(st.a, 2 * 1000 / (12 * 0.1 * 10 / 1e-6) / 1e-3, 1e-12);
	/* and a p' below 2 tau_y/h holds the fluid at rest */
	CHECK(tr_start_bingham(1000, 0.1, 1e-3, 1, 0, &st) == TR_OK);
	CHECK(st.a == 1 && st.c == 0 && st.mean == 0);
}

/* t_hat = rho h^2/eta */
static void
test_t_hat(void)
{
	double t = tr_t_hat(1000, 1e-3, 0.1);

	CHECK_REL(t, 0.01, 1e-15);
	CHECK_REL(tr_t_hat(1000, 2e-3, 0.1), 4 * t, 1e-15);
	CHECK_REL(tr_t_hat(1000, 3e-3, 0.1), 9 * t, 1e-15);
	CHECK_REL(tr_t_hat(2000, 1e-3, 0.1), 2 * t, 1e-15);
	CHECK_REL(tr_t_hat(1000, 1e-3, 0.05), 2 * t, 1e-15);
}

static void
test_bad_input(void)
{
	struct tr_start st;
	struct tr_series ser;
	struct tr_fd fd;
	struct tr_drive d = { 1, 0, 1e-5, 0 };
	double x;

	CHECK(isnan(tr_t_hat(0, 1e-3, 0.1)));
	CHECK(isnan(tr_t_hat(-1, 1e-3, 0.1)));
	CHECK(isnan(tr_t_hat(1000, 1e-3, NAN)));
	CHECK(tr_start_power(0, &st) == TR_EDOMAIN);
	CHECK(tr_start_plug(1.2, -0.2, 0, &st) == TR_EDOMAIN);
	CHECK(tr_start_plug(1, 0, 1, &st) == TR_EDOMAIN);
	CHECK(tr_start_bingham(-1, 0.1, 1e-3, 1, 0, &st) == TR_EDOMAIN);
	CHECK(tr_start_bingham(1, 0.1, 1e-3, 0, 0, &st) == TR_EDOMAIN);
	tr_start_power(50, &st);
	tr_series_init(&ser, &st);
	CHECK(tr_crossing(&ser, 0, 1e-12, &x, NULL) == TR_EDOMAIN);
	CHECK(tr_crossing(&ser, 1, 1e-12, &x, NULL) == TR_EDOMAIN);
	CHECK(tr_crossing(&ser, 1.5, 1e-12, &x, NULL) == TR_EDOMAIN);
	CHECK(tr_crossing(&ser, NAN, 1e-12, &x, NULL) == TR_EDOMAIN);
	CHECK(tr_series_u(&ser, 0, -1, 1e-12, &x, NULL) == TR_EDOMAIN);
	CHECK(tr_series_u(&ser, 1.5, 0.1, 1e-12, &x, NULL) == TR_EDOMAIN);
	CHECK(tr_series_u(&ser, 0, 1e-14, 1e-12, &x, NULL) == TR_ETERMS);
	CHECK(isnan(tr_coef(&st, 0)));
	tr_series_free(&ser);
	CHECK(fd_make(&fd, 1e-3, 0, TR_BIVISCOUS, 100, 1e-5) == TR_EDOMAIN);
	fd.rho = 1000;
	fd.reg = 1;
	CHECK(tr_fd_init(&fd) == TR_EDOMAIN);
	fd.reg = 1e-5;
	CHECK(tr_fd_init(&fd) == TR_OK);
	CHECK(tr_fd_steady(&fd, 0, 1, 1e-5, -1) == TR_EDOMAIN);
	CHECK(tr_fd_steady(&fd, 0, 1, 1e-5, 0) == TR_OK);
	d.t1 = 0;		/* not after the state's time */
	CHECK(tr_fd_advance(&fd, &d) == TR_EDOMAIN);
	d.t1 = -1;
	CHECK(tr_fd_advance(&fd, &d) == TR_EDOMAIN);
	tr_fd_free(&fd);
}

/* the finite-difference solver for gap h, density rho, the law, n cells
 * and tolerance tol (b = 0.1 m, eta = 0.1 Pa s, reg = 1e-5), initialised */
static int
fd_make(struct tr_fd *fd, double h, double rho, enum tr_law law, long n,
    double tol)
{
	memset(fd, 0, sizeof(*fd));
	fd->h = h;
	fd->b = 0.1;
	fd->eta = 0.1;
	fd->rho = rho;
	fd->law = law;
	fd->reg = 1e-5;
	fd->n = n;
	fd->tol = tol;
	return tr_fd_init(fd);
}

/* advance to time t at the constant pressure gradient p, tau_y = 0 */
static int
fd_advance_p(struct tr_fd *fd, double t, double p)
{
	struct tr_drive d = { 0, t, p, 0 };

	return tr_fd_advance(fd, &d);
}

static double
fd_power(double y, void *arg)
{
	const struct fdstart *f = arg;
	double s = 2 * y / f->h - 1;

	return f->U0 * (f->n + 1) / f->n * (1 - pow(fabs(s), f->n));
}

/* the finite-difference solution of the series' linear problem */
static void
test_fd_linear(void)
{
	static const double taus[] = { 0.003, 0.01, 0.05, 0.2, 0.5 };
	struct fdstart f = { 50, 0.2, 1e-3 };
	struct tr_start st;
	struct tr_series ser;
	struct tr_fd fd;
	double th, p, us, y;
	long i;
	size_t j;

	CHECK(fd_make(&fd, f.h, 1000, TR_BIVISCOUS, 400, 1e-6) == TR_OK);
	th = tr_t_hat(fd.rho, fd.h, fd.eta);
	p = 12 * fd.eta * f.U0 / (f.h * f.h);
	tr_fd_set(&fd, 0, fd_power, &f, p, 0);
	tr_start_power(50, &st);
	tr_series_init(&ser, &st);
	for (j = 0; j < sizeof(taus) / sizeof(taus[0]); j++) {
		CHECK(fd_advance_p(&fd, taus[j] * th, p) == TR_OK);
		/* the whole profile, at every 40th node */
		for (i = 0; i <= fd.n; i += 40) {
			y = fd.h / 2 * (double)i / (double)fd.n;
			tr_series_u(&ser, 2 * y / fd.h - 1, taus[j], 1e-12, &us,
			    NULL);
			CHECK_MSG(fabs(fd.u[i] / f.U0 - us) < 2e-4, "tau %g y "
			    "%g: fd %.9g series %.9g", taus[j], y, fd.u[i] /
			    f.U0, us);
		}
	}
	tr_series_free(&ser);
	tr_fd_free(&fd);
}

/* a steady record: erflow's exact p' (or Q) to 1e-3, both laws */
static void
test_fd_steady(void)
{
	static const double hs[] = { 0.5e-3, 1e-3, 2e-3, 3e-3, 5e-3 };
	static const double Qs[] = { 1e-6, 1e-5, 1e-4 };
	struct slit sl;
	struct slit_state ss;
	struct tr_fd fd;
	double p;
	size_t i, j;
	int law;

	for (law = 0; law < 2; law++)
		for (i = 0; i < sizeof(hs) / sizeof(hs[0]); i++)
			for (j = 0; j < sizeof(Qs) / sizeof(Qs[0]); j++) {
				fd_make(&fd, hs[i], 100, law, 400, 1e-5);
				sl.U = 0;
				sl.tau_y = 1000;
				sl.eta = 0.1;
				sl.h = hs[i];
				sl.b = 0.1;
				slit_dpdx(&sl, Qs[j], &ss);
				CHECK(tr_fd_steady(&fd, 0, 1, Qs[j], 1000) ==
				    TR_OK);
				CHECK_MSG(fabs(fd.dpdx / ss.dpdx - 1) < 1e-3,
				    "law %d h %g Q %g: %.9g vs %.9g", law,
				    hs[i], Qs[j], fd.dpdx, ss.dpdx);
				/*
				 * The inverse, p' given: Q is far more
				 * sensitive to p' than p' to Q at large T,
				 * so judge it in p' too: the exact p' for
				 * the Q found.
				 */
				p = ss.dpdx;
				CHECK(tr_fd_steady(&fd, 0, 0, p, 1000) ==
				    TR_OK);
				slit_dpdx(&sl, fd.Q, &ss);
				CHECK_MSG(fabs(ss.dpdx / p - 1) < 1e-3, "law %d "
				    "h %g: Q %.9g, p' %.9g vs %.9g", law, hs[i],
				    fd.Q, ss.dpdx, p);
				tr_fd_free(&fd);
			}
}

/* the field off at constant pressure: the series from the Bingham start */
static void
test_fd_field_off(void)
{
	static const double taus[] = { 0.002, 0.01, 0.05, 0.2, 0.6 };
	static const double U0s[] = { 0.1, 1, 10 };	/* a = 1 (at rest),
							   0.17, 0.017 */
	struct tr_start st;
	struct tr_series ser;
	struct tr_fd fd;
	double th, p, us;
	size_t i, j;

	for (i = 0; i < sizeof(U0s) / sizeof(U0s[0]); i++) {
		fd_make(&fd, 1e-3, 100,
		    i == 1 ? TR_PAPANASTASIOU : TR_BIVISCOUS, 400, 1e-5);
		th = tr_t_hat(fd.rho, fd.h, fd.eta);
		p = 12 * fd.eta * U0s[i] / (fd.h * fd.h);
		CHECK(tr_fd_steady(&fd, 0, 0, p, 1000) == TR_OK);
		CHECK(tr_start_bingham(1000, fd.eta, fd.h, U0s[i], 0, &st) ==
		    TR_OK);
		tr_series_init(&ser, &st);
		fd.tau_y = 0;		/* switched off at t = 0 */
		for (j = 0; j < sizeof(taus) / sizeof(taus[0]); j++) {
			CHECK(fd_advance_p(&fd, taus[j] * th, p) == TR_OK);
			tr_series_u(&ser, 0, taus[j], 1e-12, &us, NULL);
			CHECK_MSG(fabs(fd.u[fd.n] / U0s[i] - us) < 1e-4, "U0 %g "
			    "tau %g: fd %.9g series %.9g", U0s[i], taus[j],
			    fd.u[fd.n] / U0s[i], us);
		}
		tr_series_free(&ser);
		tr_fd_free(&fd);
	}
}

/* the first positive root of tan x = x, in (pi, 3 pi/2) */
static double
tan_root(void)
{
	double x = 4.49;
	int i;

	for (i = 0; i < 50; i++)
		x -= (tan(x) - x) / (1 / (cos(x) * cos(x)) - 1);
	return x;
}

/*
 * The field switched on, then off, at constant flow Q = 1e-5 m^3/s
 * (tau_y = 1 kPa, eta = 0.1 Pa s, rho = 100 kg/m^3, b = 0.1 m; Figure
 * 3.8's fluid).  Checks: the steady ends match the exact solution; p'
 * jumps by 2 tau_y/h at once each way (the wall stress gains or loses
 * tau_y while the profile cannot change); after the switch-off the fluid
 * is Newtonian under a flow constraint, whose slowest mode decays at
 * 4 x1^2/t_hat, tan x1 = x1.  Prints the times to 50% and 90% of the
 * part of each change that is not instantaneous.
 */
static void
test_rise_fall(void)
{
	static const double hs[] = { 0.5e-3, 1e-3, 2e-3, 3e-3 };
	const double Q = 1e-5, tau_y = 1000, rate = 4 * tan_root() *
	    tan_root();
	struct slit sl = { 0, tau_y, 0.1, 0, 0.1 };
	struct slit_state ss;
	struct tr_fd fd;
	struct tr_drive d = { 1, 0, Q, 0 };
	double th, pN, pB, pj, from, to, t, tp, ep, e, t50[2], t90[2];
	double jump[2], pa = 0, ta = 0, pb = 0, tb = 0, slope;
	size_t i;
	int k;

	printf("field switched on, then off, at Q = 1e-5 m^3/s, tau_y = 1 kPa,"
	    " eta = 0.1 Pa s,\nrho = 100 kg/m^3, b = 0.1 m: p' jumps by "
	    "2 tau_y/h at once (jump: its share of the\nchange), then the rest of "
	    "it takes t50, t90 to 50%%, 90%%\n");
	printf("                          rise: t50        t90              "
	    "fall: t50        t90\n"
	    "h/mm  t_hat/ms  P      jump  ms      t_hat    ms      t_hat    "
	    "ms      t_hat    ms      t_hat\n");
	for (i = 0; i < sizeof(hs) / sizeof(hs[0]); i++) {
		fd_make(&fd, hs[i], 100, TR_BIVISCOUS, 200, 1e-5);
		th = tr_t_hat(fd.rho, fd.h, fd.eta);
		sl.h = hs[i];
		slit_dpdx(&sl, Q, &ss);
		pB = ss.dpdx;
		pN = 12 * fd.eta * Q / (fd.b * pow(fd.h, 3));
		CHECK(tr_fd_steady(&fd, 0, 1, Q, 0) == TR_OK);
		CHECK_REL(fd.dpdx, pN, 1e-4);
		for (k = 0; k < 2; k++) {
			/* k = 0: on, from pN to pB; k = 1: off */
			fd.tau_y = k == 0 ? tau_y : 0;
			from = k == 0 ? pN : pB;
			to = k == 0 ? pB : pN;
			pj = from + (k == 0 ? 2 : -2) * tau_y / fd.h;
			t50[k] = t90[k] = NAN;
			tp = 0;
			ep = 1;
			for (t = 1e-7 * th; t < 3 * th; t *= 1.05) {
				d.t1 = (k == 0 ? 0 : 3 * th) + t;
				d.tau_y1 = fd.tau_y;
				CHECK(tr_fd_advance(&fd, &d) == TR_OK);
				if (tp == 0)
					jump[k] = fd.dpdx;
				/* what is left of the slow part */
				e = (fd.dpdx - to) / (pj - to);
				if (isnan(t50[k]) && e <= 0.5)
					t50[k] = tp + (t - tp) * (ep - 0.5) /
					    (ep - e);
				if (isnan(t90[k]) && e <= 0.1)
					t90[k] = tp + (t - tp) * (ep - 0.1) /
					    (ep - e);
				if (k == 1 && t <= 0.05 * th) {
					pa = fd.dpdx - pN;
					ta = t;
				}
				if (k == 1 && t <= 0.1 * th) {
					pb = fd.dpdx - pN;
					tb = t;
				}
				tp = t;
				ep = e;
			}
			/*
			 * At 1e-7 t_hat the wall's half cell (the grid's
			 * momentum balance starts at dy/2) has not settled:
			 * the jump is 2 tau_y/(h - dy) there, O(dy/h) off.
			 */
			CHECK_MSG(fabs(jump[k] - pj) < 0.02 * fabs(to - pj) +
			    2.0 / (double)fd.n * 2 * tau_y / fd.h, "h %g k %d: "
			    "jump to %.9g, want %.9g", hs[i], k, jump[k], pj);
			CHECK_REL(fd.dpdx, to, 1e-3);
			if (k == 0) {
				/* settle to the switch-off */
				d.t1 = 3 * th;
				CHECK(tr_fd_advance(&fd, &d) == TR_OK);
				CHECK_REL(fd.dpdx, pB, 1e-3);
			}
		}
		slope = log(pa / pb) / (tb - ta) * th;
		CHECK_MSG(fabs(slope / rate - 1) < 0.02, "h %g: decay %g/t_hat, "
		    "want %g", hs[i], slope, rate);
		CHECK(t50[0] < t90[0] && t50[1] < t90[1]);
		printf("%-4g  %-8.4g  %-5.1f  %.3f %-7.3g %-7.2g  %-7.3g %-7.2g"
		    "  %-7.3g %-7.2g  %-7.3g %.2g\n", hs[i] * 1e3, th * 1e3,
		    pB / pN, 2 * tau_y / fd.h / (pB - pN), t50[0] * 1e3,
		    t50[0] / th, t90[0] * 1e3, t90[0] / th, t50[1] * 1e3,
		    t50[1] / th, t90[1] * 1e3, t90[1] / th);
		tr_fd_free(&fd);
	}
	printf("(p' after the switch-off decays as exp(-%.2f t/t_hat), the "
	    "prescribed-flow mode)\n", rate);
}

int
main(int argc, char **argv)
{
	(void)argc;
	gauss_legendre();
	test_coefficients();
	test_series_sum();
	test_terms();
	test_limits();
	test_t_hat();
	test_bad_input();
	test_fd_linear();
	test_fd_steady();
	test_fd_field_off();
	test_rise_fall();
	return check_report(argv[0]);
}
