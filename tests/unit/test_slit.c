/*
 * Unit tests of lib/roots.c and lib/slit.c (PHYSICS.md section 2).
 *
 * Expected values come from outside the code under test: closed forms and
 * limits derived here or quoted in PHYSICS.md ((3.16)-(3.20), (B.22),
 * (6.7), P = 1 - V), the Bingham law integrated here from the state's p'
 * and wall stress alone, composite Simpson quadrature of the returned
 * profile, and the approximation errors PHYSICS.md quotes.  Prints the
 * table of the errors of (3.21) and (3.22)/(B.34) to stdout.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "roots.h"
#include "slit.h"

#define PI	3.14159265358979323846

struct rec {
	struct slit sl;
	double Q;
};

static double	f_dottie(double, void *);
static double	f_cube2(double, void *);
static double	f_step(double, void *);
static double	f_nan(double, void *);
static double	f_square1(double, void *);
static double	f_count(double, void *);
static void	test_roots(void);
static double	literal_P_3_20(double);
static double	literal_T_B22(double);
static double	quintic_expanded(double, double, double);
static void	test_newtonian(void);
static void	test_cubic(void);
static void	test_T_of_P(void);
static void	test_quintic(void);
static void	test_other_types(void);
static double	shear_rate(const struct slit *, double, double, double,
		    double, double);
static void	bingham_integrate(const struct slit *, double, double, double *,
		    double *, double *, double *);
static double	bingham_tol(const struct slit *, const struct slit_state *);
static void	check_profile(const struct slit *, double,
		    const struct slit_state *, int);
static struct rec random_rec(void);
static void	check_record(const struct rec *, int);
static void	test_records(void);
static void	test_extremes(void);
static void	test_special(void);
static int	q_falls(struct slit *, double *, double (*)(int));
static double	eta_k(int);
static double	tau_y_k(int);
static void	test_inverses(void);
static void	test_approx_table(void);
static void	test_misc(void);

/* ---- roots ---- */

static double
f_dottie(double x, void *a)
{
	(void)a;
	return cos(x) - x;
}

static double
f_cube2(double x, void *a)
{
	(void)a;
	return x * x * x - 2;
}

static double
f_step(double x, void *a)
{
	(void)a;
	return x < 0.3 ? -1 : 1;
}

static double
f_nan(double x, void *a)
{
	(void)a;
	return x > 0.5 ? NAN : -1;
}

static double
f_square1(double x, void *a)
{
	(void)a;
	return x * x + 1;
}

static double
f_count(double x, void *a)
{
	++*(int *)a;
	return exp(x) - 10;
}

static void
test_roots(void)
{
	double x;
	int n = 0;

	/* the Dottie number, cos x = x: 0.739085133215160641655... */
	CHECK(root_brent(f_dottie, NULL, 0, 1, 0, 100, &x) == ROOT_OK);
	CHECK_NEAR(x, 0.73908513321516064166, 4e-16);
	CHECK(root_brent(f_cube2, NULL, 2, 0, 0, 100, &x) == ROOT_OK);
	CHECK_REL(x, cbrt(2), 4e-16);
	CHECK(root_brent(f_count, &n, 0, 5, 0, 100, &x) == ROOT_OK);
	CHECK_REL(x, log(10), 4e-16);
	CHECK_MSG(n < 15, "%d evaluations for exp(x) = 10", n);
	/* a tolerance in x is honoured */
	CHECK(root_brent(f_cube2, NULL, 0, 2, 1e-6, 100, &x) == ROOT_OK);
	CHECK(fabs(x - cbrt(2)) <= 1e-6);
	/* a discontinuity is found as a sign change */
	CHECK(root_brent(f_step, NULL, 0, 1, 0, 200, &x) == ROOT_OK);
	CHECK_NEAR(x, 0.3, 1e-15);
	CHECK(root_brent(f_square1, NULL, -1, 1, 0, 100, &x) ==
	    ROOT_NOBRACKET);
	CHECK(root_brent(f_dottie, NULL, 1, 2, 0, 100, &x) == ROOT_NOBRACKET);
	CHECK(root_brent_fab(f_dottie, NULL, 0, NAN, 1, -1, 0, 100, &x) ==
	    ROOT_NOBRACKET);
	CHECK(root_brent_fab(f_cube2, NULL, 1.5, 0, 3, 25, 0, 100, &x) ==
	    ROOT_OK && x == 1.5);
	CHECK(root_brent(f_dottie, NULL, 0, 1, 0, 1, &x) == ROOT_MAXITER);
	CHECK(root_brent(f_nan, NULL, 0, 0.4, 0, 100, &x) == ROOT_NOBRACKET);
	CHECK(root_brent_fab(f_nan, NULL, 0, -1, 1, 1, 0, 100, &x) ==
	    ROOT_NAN);
}

/* ---- the dimensionless closed forms, written out as in PHYSICS.md ---- */

/* (3.20)/(B.12), literally */
static double
literal_P_3_20(double T)
{
	double m = 1 + 3 * T;

	return m / 3 * (2 * cos(acos(1 - 54 * T * T * T / (m * m * m)) / 3) +
	    1);
}

/* (B.22), literally */
static double
literal_T_B22(double P)
{
	return P * cos(acos(1 / P - 1) / 3 + 4 * PI / 3);
}

/* (3.16) multiplied by 3 (P - 2T)^2, as PHYSICS.md writes it out */
static double
quintic_expanded(double P, double T, double V)
{
	double P2 = P * P, P3 = P2 * P, P4 = P3 * P, P5 = P4 * P;
	double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;

	return 3 * P5 - 21 * P4 * T + 3 * P4 * V - 3 * P4 + 48 * P3 * T2 -
	    12 * P3 * T * V + 12 * P3 * T - 24 * P2 * T3 + 12 * P2 * T2 * V -
	    12 * P2 * T2 + P2 * T * V * V - 48 * P * T4 + 48 * T5;
}

static void
test_newtonian(void)
{
	static const double Vs[] = { -1000, -3, -0.5, 0, 0.3, 0.5, 0.6, 0.75,
	    1, 1.2, 1.5, 2, 1000 };
	struct slit_dimless d;
	struct slit_state st;
	struct slit sl;
	enum slit_type t;
	double Q, pN, vs;
	size_t i;
	int k;

	/* Couette-Poiseuille: P = 1 - V exactly, no plug */
	for (i = 0; i < sizeof(Vs) / sizeof(Vs[0]); i++) {
		CHECK(slit_P_of_TV(0, Vs[i], &d, &t) == SLIT_OK);
		CHECK_NEAR(d.P, 1 - Vs[i], 2e-16 * (1 + fabs(Vs[i])));
		CHECK(d.A == d.P);
		CHECK(t == SLIT_NO_PLUG);
		/* and the limit T -> 0 of the Bingham solution */
		CHECK(slit_P_of_TV(1e-10, Vs[i], &d, &t) == SLIT_OK);
		CHECK_NEAR(d.P, 1 - Vs[i], 1e-9 * (1 + fabs(Vs[i])));
	}
	/* physical units: p' = 12 eta (Q - b h U/2)/(b h^3), the stresses of
	 * u = U y/h + p' y (h - y)/(2 eta) */
	for (k = 0; k < 200; k++) {
		sl.h = 0.5e-3 + 2.5e-3 * check_urand();
		sl.b = 0.01 + 0.29 * check_urand();
		sl.eta = 0.01 + 2 * check_urand();
		sl.U = k % 4 == 0 ? 0 : 0.5 * (2 * check_urand() - 1);
		sl.tau_y = 0;
		Q = (k % 7 == 0 ? 0 : 1) * pow(10, -7 + 4 * check_urand()) *
		    (check_urand() < 0.5 ? -1 : 1);
		if (Q == 0 && sl.U == 0)
			continue;
		CHECK(slit_dpdx(&sl, Q, &st) == SLIT_OK);
		pN = 12 * sl.eta * (Q - sl.b * sl.h * sl.U / 2) /
		    (sl.b * sl.h * sl.h * sl.h);
		CHECK_REL(st.dpdx, pN, 1e-13);
		CHECK(st.type == SLIT_NO_PLUG);
		vs = sl.eta * sl.U / sl.h;
		CHECK(fabs(st.tau_w0 - (vs + pN * sl.h / 2)) <=
		    1e-13 * (fabs(vs) + fabs(pN) * sl.h));
		CHECK(fabs(st.tau_wh - (pN * sl.h / 2 - vs)) <=
		    1e-13 * (fabs(vs) + fabs(pN) * sl.h));
	}
}

static void
test_cubic(void)
{
	struct slit sl = { 0, 0, 1, 1, 12 };
	struct slit_state st;
	struct slit_dimless d;
	enum slit_type t;
	double T, A, P, r, sc;
	int i;

	for (i = 0; i <= 320; i++) {
		T = pow(10, -8 + 16.0 * i / 320);
		A = slit_A_cubic(T);
		P = slit_P_cubic(T);
		CHECK(P == 2 * T + A);
		/* (B.1) P^3 - (1 + 3T) P^2 + 4T^3 = (P-2T)^2 (P+T) - P^2 */
		r = A * A * (A + 3 * T) - (A + 2 * T) * (A + 2 * T);
		sc = (A + 2 * T) * (A + 2 * T);
		CHECK_MSG(fabs(r) <= 2e-15 * sc, "cubic residual %g at T %g",
		    r / sc, T);
		CHECK(A > 0 && 2 * T < P && P <= 1 + 3 * T);
		if (T >= 1e-3 && T <= 1e3)
			CHECK_REL(P, literal_P_3_20(T), 1e-12);
		/* the iteration on the quintic (V -> 0; V = 0 itself takes
		 * the closed form) and the general Brent route on the unit
		 * slit (P = p') agree with (3.20) */
		CHECK(slit_P_of_TV(T, 1e-200, &d, &t) == SLIT_OK);
		CHECK(t == SLIT_PLUG_DETACHED);
		CHECK_REL(d.P, P, 1e-15);
		CHECK_MSG(fabs(d.A / A - 1) <= 4e-15, "A %.17g vs cubic %.17g "
		    "at T %g", d.A, A, T);
		CHECK(slit_P_of_TV(T, 0, &d, &t) == SLIT_OK);
		CHECK(t == SLIT_PLUG_DETACHED && d.P == P && d.A == A);
		sl.tau_y = T;
		CHECK(slit_dpdx_brent(&sl, 1, &st) == SLIT_OK);
		CHECK_REL(st.dpdx, P, 1e-14);
	}
	/* the ends: P = 1 + 3T - 4T^3 + ... and A = (2/sqrt3) sqrt(T) + 4/9
	 * + O(T^-1/2) (from A^2 (A + 3T) = (A + 2T)^2) */
	CHECK_NEAR(slit_A_cubic(1e-8), 1 + 1e-8, 1e-16);
	CHECK_NEAR(slit_P_cubic(1e-5), 1 + 3e-5 - 4e-15, 3e-16);
	A = slit_A_cubic(1e8);
	CHECK(fabs(A - 2 / sqrt(3) * 1e4 - 4.0 / 9) < 1e-4);
	CHECK_NEAR(slit_A_cubic(0), 1, 2.3e-16);
	CHECK(isnan(slit_A_cubic(-1)));
}

static void
test_T_of_P(void)
{
	double T, P, t, r;
	int i;

	CHECK(slit_T_of_P(1) == 0);
	CHECK(isnan(slit_T_of_P(0.999)));
	CHECK(isnan(slit_T_of_P(NAN)));
	for (i = 0; i <= 320; i++) {
		T = pow(10, -8 + 16.0 * i / 320);
		P = slit_P_cubic(T);
		t = slit_T_of_P(P);
		/* P near 1 determines T only to about eps/3 absolute */
		CHECK_MSG(fabs(t - T) <= 1e-15 + 2e-15 * T, "T(P(%g)) = %.17g",
		    T, t);
		/* the cubic in t = T/P: 4t^3 - 3t + 1 - 1/P = 0 */
		r = 4 * pow(t / P, 3) - 3 * (t / P) + (P - 1) / P;
		CHECK(fabs(r) <= 1e-15);
	}
	for (i = 0; i <= 100; i++) {
		P = pow(10, 0.2 + 2.8 * i / 100);
		CHECK_REL(slit_T_of_P(P), literal_T_B22(P), 1e-12);
	}
}

static void
test_quintic(void)
{
	static const double Vs[] = { -1000, -10, -1, -0.1, 0, 0.05, 0.1, 0.25,
	    0.4, 0.49, 0.5, 0.51, 0.55, 0.6, 0.7, 0.74, 2, 5, 1000 };
	struct slit_dimless d;
	enum slit_type t;
	double T, V, P, A, r, sc, tw, Tw, m;
	size_t j;
	int i, ndet = 0;

	for (j = 0; j < sizeof(Vs) / sizeof(Vs[0]); j++)
		for (i = 0; i <= 160; i++) {
			T = pow(10, -8 + 16.0 * i / 160);
			V = Vs[j];
			CHECK(slit_P_of_TV(T, V, &d, &t) == SLIT_OK);
			if (V <= 0.5)
				CHECK_MSG(t == SLIT_PLUG_DETACHED, "type %s at "
				    "T %g V %g", slit_type_name(t), T, V);
			if (t != SLIT_PLUG_DETACHED)
				continue;
			ndet++;
			P = d.P;
			A = d.A;
			if (V > 1) {
				/*
				 * p' < 0: (3.16) holds for the flow seen from
				 * the sliding wall and mirrored, Q' = (2V-1) Q:
				 * P' = -P/(2V-1), T' = T/(2V-1), V' =
				 * V/(2V-1), A' = -(A + 4T)/(2V-1)
				 */
				m = 2 * V - 1;
				P = -P / m;
				A = -(A + 4 * T) / m;
				T /= m;
				V /= m;
			}
			/* (3.16) in A = P - 2T, from the A returned */
			r = A * A * (A + 3 * T) - P * P * (1 - V) +
			    T * V * V * P * P / (3 * A * A);
			sc = A * A * (A + 3 * T) + P * P * fabs(1 - V) +
			    T * V * V * P * P / (3 * A * A);
			/* (the mapping for V > 1 adds its own roundings) */
			CHECK_MSG(fabs(r) <= (Vs[j] > 1 ? 1e-14 : 1e-15) * sc,
			    "quintic %g at T %g V %g", r / sc, T, V);
			CHECK_REL(P - 2 * T, A, 1e-15 * P / A + 1e-15);
			/* the table's condition for a detached plug */
			CHECK(fabs(V) <= 3 * A * A / P * (1 + 1e-12));
			/* the multiplied-out form, where it does not cancel
			 * too badly */
			if (T >= 1e-2 && T <= 1e2 && fabs(V) <= 1) {
				sc = 3 * pow(P, 5) + 21 * pow(P, 4) * T +
				    48 * pow(P, 3) * T * T + 48 * pow(T, 5) +
				    3 * pow(P, 4) * (1 + fabs(V)) +
				    12 * P * P * P * T * (1 + fabs(V));
				CHECK_MSG(fabs(quintic_expanded(P, T, V)) <=
				    1e-12 * sc, "expanded quintic at T %g V %g",
				    T, V);
				CHECK(fabs(slit_quintic(P, T, V)) <=
				    1e-13 * P * P * (1 + fabs(V)));
			}
			if (Vs[j] > 1)
				continue;
			/* (6.7): stress on the sliding wall, dimensionless,
			 * T_w = P (1/2 - V/(6A)); unit slit: h = 1, b = 12,
			 * eta = 1, Q = 1 */
			{
				struct slit sl = { V / 6, T, 1, 1, 12 };
				struct slit_state st;

				CHECK(slit_dpdx(&sl, 1, &st) == SLIT_OK);
				tw = st.tau_wh;
				Tw = P * (0.5 - V / (6 * A));
				CHECK_MSG(fabs(tw - Tw) <= 1e-13 * (P + fabs(V)),
				    "T_w %.17g vs (6.7) %.17g at T %g V %g", tw,
				    Tw, T, V);
				CHECK(fabs(st.tau_w0 - P * (0.5 + V /
				    (6 * A))) <= 1e-13 * (P + fabs(V)));
			}
		}
	CHECK(ndet > 1500);
}

/*
 * The other types in closed form, derived here.  Plug on the moving wall
 * (Q > 0): the layer y1 below it carries u(y1) = p'y1^2/(2 eta) = U and
 * Q/b = p'y1^3/(3 eta) + U (h - y1) = U (h - y1/3), so y1/h = 3(2V-1)/(2V)
 * (needs 1/2 < V < 3/4) and P = V/(3 (y1/h)^2) = 4V^3/(27 (2V-1)^2)
 * (3.17); it holds while |tau(h)| <= tau_y: P (1 - y1/h) <= 2T.  Plug on
 * the fixed wall: the layer c above it has U = -p'c^2/(2 eta), Q/b =
 * cU/3, c/h = 3/(2V) (needs V > 3/2), P = -4V^3/27 (3.18), while
 * |tau(0)| <= tau_y: |P| (1 - c/h) <= 2T.  No plug: P = 1 - V (3.19),
 * which keeps the shear rate of one sign iff 3/4 <= V <= 3/2.
 */
static void
test_other_types(void)
{
	struct slit_dimless d;
	enum slit_type t, want;
	double T, V, PV, yh, lim, ch;
	int i, j;

	for (j = 0; j <= 400; j++) {
		V = j < 200 ? 0.5 + 0.25 * (j + 0.5) / 200 :
		    0.75 + 100 * pow((j - 199.5) / 200, 3);
		for (i = 0; i <= 64; i++) {
			T = pow(10, -4 + 10.0 * i / 64);
			CHECK(slit_P_of_TV(T, V, &d, &t) == SLIT_OK);
			if (V < 0.75) {
				PV = 4 * V * V * V / (27 * (2 * V - 1) *
				    (2 * V - 1));
				yh = 3 * (2 * V - 1) / (2 * V);
				lim = PV * (1 - yh);
				if (fabs(lim / (2 * T) - 1) < 1e-9)
					continue;
				want = lim <= 2 * T ?
				    SLIT_PLUG_AT_MOVING_WALL :
				    SLIT_PLUG_DETACHED;
				if (want == SLIT_PLUG_AT_MOVING_WALL)
					CHECK_REL(d.P, PV, 1e-15);
			} else if (V <= 1.5) {
				want = SLIT_NO_PLUG;
				CHECK_NEAR(d.P + V, 1, 4e-16 * V);
			} else {
				PV = -4 * V * V * V / 27;
				ch = 3 / (2 * V);
				lim = -PV * (1 - ch);
				if (fabs(lim / (2 * T) - 1) < 1e-9)
					continue;
				want = lim <= 2 * T ?
				    SLIT_PLUG_AT_FIXED_WALL :
				    SLIT_PLUG_DETACHED;
				if (want == SLIT_PLUG_AT_FIXED_WALL)
					CHECK_REL(d.P, PV, 1e-15);
			}
			CHECK_MSG(t == want, "T %g V %.17g: %s, want %s", T,
			    V, slit_type_name(t), slit_type_name(want));
		}
	}
}

/* ---- physical records ---- */

/*
 * Integrate the Bingham law from the state's p' and tau(0) alone.  With
 * tau = tau(0) - p'y the yield points are y = (tau(0) -+ tau_y)/p'; below
 * the lower one (y_lo) and above the upper one (y_hi) the law gives
 * gamma = p'(y_lo - y)/eta and p'(y_hi - y)/eta (either sign of p'), zero
 * between; with no yield point inside the gap gamma = (tau - tau_y sgn
 * tau)/eta throughout.  (Written from the yield points, not as
 * max(|tau| - tau_y, 0), whose rounding residue eps tau near a thin layer
 * would swamp it.)  Each piece is exact: trapezoid on the linear shear
 * rate, Simpson on the quadratic velocity.  Gives u(h) and Q, and the
 * sums of magnitudes to compare them against.
 */
static double
shear_rate(const struct slit *sl, double p, double t0, double ylo,
    double yhi, double y)
{
	double tau;

	if (ylo > 0 && y <= ylo)
		return p * (ylo - y) / sl->eta;
	if (yhi < sl->h && y >= yhi)
		return p * (yhi - y) / sl->eta;
	if (ylo > 0 || yhi < sl->h)
		return 0;
	tau = t0 - p * y;
	return copysign(fmax(fabs(tau) - sl->tau_y, 0), tau) / sl->eta;
}

static void
bingham_integrate(const struct slit *sl, double p, double t0, double *uh,
    double *Q, double *us, double *qs)
{
	double br[4], ylo, yhi, x, a, c, m, ga, gm, gc, ua, um, uc;
	double u = 0, q = 0, su = 0, sq = 0, ty = sl->tau_y, h = sl->h;
	int n = 0, i, k, K = 8;

	ylo = -INFINITY;
	yhi = INFINITY;
	if (p != 0) {
		ylo = (t0 - ty) / p;
		yhi = (t0 + ty) / p;
		if (ylo > yhi)
			x = ylo, ylo = yhi, yhi = x;
	}
	/* a plug spanning the gap, or none inside it */
	if (ylo <= 0 && yhi >= h && ty > 0 && fabs(t0) <= ty)
		ylo = -INFINITY, yhi = INFINITY;
	else if (yhi <= 0 || ylo >= h)
		ylo = -INFINITY, yhi = INFINITY;
	br[n++] = 0;
	if (ylo > 0 && ylo < h)
		br[n++] = ylo;
	if (yhi > 0 && yhi < h)
		br[n++] = yhi;
	br[n++] = h;
	for (i = 0; i + 1 < n; i++)
		for (k = 0; k < K; k++) {
			a = br[i] + (br[i + 1] - br[i]) * k / K;
			c = k + 1 == K ? br[i + 1] :
			    br[i] + (br[i + 1] - br[i]) * (k + 1) / K;
			m = 0.5 * (a + c);
			ga = shear_rate(sl, p, t0, ylo, yhi, a);
			gm = shear_rate(sl, p, t0, ylo, yhi, m);
			gc = shear_rate(sl, p, t0, ylo, yhi, c);
			ua = u;
			um = ua + (m - a) * (ga + gm) / 2;
			uc = ua + (c - a) * (ga + gc) / 2;
			su += (c - a) * (fabs(ga) + fabs(gc)) / 2;
			q += (c - a) * (ua + 4 * um + uc) / 6;
			sq += (c - a) * (fabs(ua) + 4 * fabs(um) + fabs(uc)) / 6;
			u = uc;
		}
	*uh = u;
	*Q = sl->b * q;
	*us = su;
	*qs = sl->b * sq;
}

/*
 * What the check above can resolve: tau(0) carries a sheared layer a only
 * in its digits below tau_y (tau(0) = tau_y + p'a), so the layer, and the
 * flow through it, is known to ~ eps (tau_y + |tau(0)|)/(|p'| a); without
 * a plug, tau - tau_y sgn(tau) = eta gamma likewise.
 */
static double
bingham_tol(const struct slit *sl, const struct slit_state *st)
{
	double a = sl->h, p = fabs(st->dpdx);

	if (st->type == SLIT_NO_PLUG)	/* tau - tau_y sgn = eta gamma */
		return 1e-10 + 16 * DBL_EPSILON * (sl->tau_y +
		    fabs(st->tau_w0)) / (sl->eta * fabs(sl->U) / sl->h +
		    p * sl->h / 2);
	if (p == 0)
		return 1e-10;
	if (st->y1 > 0)
		a = st->y1;
	if (st->h_minus_y2 > 0 && st->h_minus_y2 < a)
		a = st->h_minus_y2;
	return 1e-10 + 16 * DBL_EPSILON * (sl->tau_y + fabs(st->tau_w0)) /
	    (p * a);
}

/*
 * The profile of a solved flow against the physics: equilibrium (tau
 * linear with slope -p', tau(0) = tau_w0, tau(h) = -tau_wh), the Bingham
 * law, gamma = du/dy, the no-slip conditions, and the flow rate by
 * composite Simpson (nsimp panels, 0 to skip; u is only C^1, and the
 * jump p'/eta of u'' at each plug edge costs up to ~ (p'/eta) dy^3/12
 * per edge, dy = h/nsimp, so the bound is b (|p'|/eta) dy^3 beyond
 * rounding).
 */
static void
check_profile(const struct slit *sl, double Q, const struct slit_state *st,
    int nsimp)
{
	double h = sl->h, p = st->dpdx, ty = sl->tau_y, y, u, tau, g, u1, u2;
	double ts, gs, us, s, sa, dy, fd, w;
	int i, bad = 0;

	ts = ty + fabs(st->tau_w0) + fabs(p) * h;
	slit_profile_at(sl, st, 0, &u, &tau, &g);
	CHECK(u == 0);
	slit_profile_at(sl, st, h, &u, &tau, &g);
	us = fabs(sl->U) + fabs(p) * h * h / sl->eta;
	CHECK_MSG(fabs(u - sl->U) <= 1e-13 * us, "u(h) %.17g U %.17g", u,
	    sl->U);
	CHECK(fabs(tau + st->tau_wh) <= 1e-13 * ts);
	gs = us / h;
	for (i = 0; i <= 200; i++) {
		y = i == 200 ? h : h * i / 200;
		slit_profile_at(sl, st, y, &u, &tau, &g);
		if (fabs(tau - (st->tau_w0 - p * y)) > 1e-12 * ts)
			bad |= 1;
		if (g != 0) {
			if (fabs(tau - copysign(ty, g) - sl->eta * g) >
			    1e-12 * ts || fabs(tau) < ty * (1 - 1e-12))
				bad |= 2;
		} else if (fabs(tau) > ty + 1e-12 * ts)
			bad |= 4;
		/* du/dy by central differences, away from the plug edges
		 * (where gamma has a kink but stays continuous) */
		dy = h * 1e-5;
		if (y - dy >= 0 && y + dy <= h) {
			slit_profile_at(sl, st, y - dy, &u1, NULL, NULL);
			slit_profile_at(sl, st, y + dy, &u2, NULL, NULL);
			fd = (u2 - u1) / (2 * dy);
			if (fabs(fd - g) > 1e-5 * gs)
				bad |= 8;
		}
	}
	CHECK_MSG(bad == 0, "profile flags %d (type %s)", bad,
	    slit_type_name(st->type));
	if (nsimp > 0) {
		s = sa = 0;
		for (i = 0; i <= nsimp; i++) {
			slit_profile_at(sl, st, i == nsimp ? h : h * i / nsimp,
			    &u, NULL, NULL);
			w = i == 0 || i == nsimp ? 1 : i % 2 ? 4 : 2;
			s += w * u;
			sa += w * fabs(u);
		}
		s *= sl->b * h / (3 * nsimp);
		sa *= sl->b * h / (3 * nsimp);
		dy = h / nsimp;
		CHECK_MSG(fabs(s - Q) <= 1e-10 * sa + sl->b * fabs(p) /
		    sl->eta * dy * dy * dy, "Simpson Q %.17g vs "
		    "%.17g (scale %g) %s U %.17g ty %.17g eta %.17g h %.17g "
		    "b %.17g", s, Q, sa, slit_type_name(st->type), sl->U,
		    sl->tau_y, sl->eta, sl->h, sl->b);
	}
}

static struct rec
random_rec(void)
{
	struct rec r;

	r.sl.h = 0.5e-3 + 2.5e-3 * check_urand();
	r.sl.b = 0.01 + 0.29 * check_urand();
	r.sl.eta = pow(10, -2 + log10(200) * check_urand());
	r.sl.U = 0.5 * (2 * check_urand() - 1);
	r.sl.tau_y = 1e4 * check_urand();
	r.Q = pow(10, -7 + 4 * check_urand()) * (check_urand() < 0.5 ? -1 : 1);
	if (check_urand() < 0.2)
		r.sl.tau_y *= pow(10, -8 * check_urand());
	if (check_urand() < 0.15)
		r.sl.U = 0;
	if (check_urand() < 0.05)
		r.Q = 0;
	if (r.Q == 0 && r.sl.U == 0)
		r.sl.U = 0.1;
	return r;
}

static void
check_record(const struct rec *r, int nsimp)
{
	const struct slit *sl = &r->sl;
	struct slit_state st, sb, sm, sw;
	struct slit_dimless d;
	struct slit ml, wl;
	double Q = r->Q, uh, qq, us, qs, S, h = sl->h, Qw, tol;

	CHECK(slit_dpdx(sl, Q, &st) == SLIT_OK);
	CHECK_MSG(slit_residual(sl, Q, &st) <= 1e-14, "residual %g",
	    slit_residual(sl, Q, &st));
	/* independent: the Bingham law from p' and tau(0) alone */
	bingham_integrate(sl, st.dpdx, st.tau_w0, &uh, &qq, &us, &qs);
	tol = bingham_tol(sl, &st);
	CHECK_MSG(fabs(uh - sl->U) <= tol * (us + fabs(sl->U)),
	    "u(h) %.17g U %.17g (%s)", uh, sl->U, slit_type_name(st.type));
	CHECK_MSG(fabs(qq - Q) <= tol * qs, "Q %.17g vs %.17g (%s)", qq,
	    Q, slit_type_name(st.type));
	check_profile(sl, Q, &st, nsimp);
	/* the sign of p' is that of Q - b h U/2 */
	S = sl->b * h * sl->U / 2;
	CHECK(st.dpdx == 0 || (st.dpdx > 0) == (Q > S));
	/* plug edges and the layer at the sliding wall */
	if (st.type != SLIT_NO_PLUG) {
		CHECK(0 <= st.y1 && st.y1 <= st.y2 && st.y2 <= h);
		CHECK(fabs(h - st.y2 - st.h_minus_y2) <= 4e-16 * h);
		CHECK((st.y1 == 0) == (st.type == SLIT_PLUG_AT_FIXED_WALL));
		CHECK((st.y2 == h) == (st.type == SLIT_PLUG_AT_MOVING_WALL));
	} else
		CHECK(isnan(st.y1) && isnan(st.y2));
	/* no rigid plug from wall to wall unless at rest */
	CHECK(st.type != SLIT_NO_FLOW);
	/* the general Brent route agrees */
	CHECK(slit_dpdx_brent(sl, Q, &sb) == SLIT_OK);
	CHECK_MSG(fabs(sb.dpdx - st.dpdx) <= 1e-8 * fabs(st.dpdx) ||
	    (sb.dpdx == 0 && st.dpdx == 0), "Brent %.17g fast %.17g",
	    sb.dpdx, st.dpdx);
	CHECK(sb.type == st.type);
	/* mirror x -> -x: (Q, U) -> (-Q, -U) flips p' and the stresses */
	ml = *sl;
	ml.U = -sl->U;
	CHECK(slit_dpdx(&ml, -Q, &sm) == SLIT_OK);
	CHECK(sm.dpdx == -st.dpdx && sm.type == st.type);
	CHECK(sm.tau_w0 == -st.tau_w0 && sm.tau_wh == -st.tau_wh);
	CHECK((sm.y1 == st.y1 && sm.y2 == st.y2) || st.type == SLIT_NO_PLUG);
	/* wall swap: seen from the sliding wall, (Q, U) -> (Q - b h U, -U)
	 * with the same p', the layers and wall stresses exchanged */
	wl = *sl;
	wl.U = -sl->U;
	Qw = Q - 2 * S;
	CHECK(slit_dpdx(&wl, Qw, &sw) == SLIT_OK);
	CHECK_MSG(fabs(sw.dpdx - st.dpdx) <= 1e-12 * fabs(st.dpdx),
	    "swap %.17g %.17g", sw.dpdx, st.dpdx);
	CHECK(fabs(sw.tau_w0 - st.tau_wh) <= 1e-12 * (fabs(st.tau_w0) +
	    fabs(st.tau_wh)));
	CHECK(fabs(sw.tau_wh - st.tau_w0) <= 1e-12 * (fabs(st.tau_w0) +
	    fabs(st.tau_wh)));
	if (st.type == SLIT_PLUG_AT_MOVING_WALL)
		CHECK(sw.type == SLIT_PLUG_AT_FIXED_WALL);
	else if (st.type == SLIT_PLUG_AT_FIXED_WALL)
		CHECK(sw.type == SLIT_PLUG_AT_MOVING_WALL);
	else
		CHECK(sw.type == st.type);
	if (st.type == SLIT_PLUG_DETACHED)
		CHECK(fabs(sw.y1 - st.h_minus_y2) <= 1e-12 * h &&
		    fabs(sw.h_minus_y2 - st.y1) <= 1e-12 * h);
	/* dimensionless values; A without the cancellation of P - 2T */
	if (Q != 0) {
		CHECK(slit_dimless(sl, Q, &st, &d) == SLIT_OK);
		CHECK_REL(d.P, st.dpdx * sl->b * h * h * h /
		    (12 * Q * sl->eta), 1e-15);
		CHECK_REL(d.V, sl->b * h * sl->U / (2 * Q), 1e-15);
		CHECK(fabs(d.A - (d.P - 2 * d.T)) <= 1e-14 * (fabs(d.P) +
		    2 * fabs(d.T)));
	} else
		CHECK(slit_dimless(sl, Q, &st, &d) == SLIT_EDOMAIN &&
		    isnan(d.P));
}

static void
test_records(void)
{
	struct rec r;
	int k;

	for (k = 0; k < 20000; k++) {
		r = random_rec();
		check_record(&r, k < 200 ? 200000 : 0);
	}
}

/*
 * Extreme dimensionless yield stress (T 1e-8..1e8) and wall speed (|V| up
 * to 1e3), on the unit slit h = 1, b = 12, eta = 1, Q = 1 (P = p',
 * T = tau_y, V = 6U).
 */
static void
test_extremes(void)
{
	struct slit_state st;
	struct slit_dimless d;
	struct slit sl;
	enum slit_type t;
	double T, V, uh, qq, us, qs, tol;
	int i, j, nt[5] = { 0 };

	for (j = 0; j <= 60; j++) {
		V = j == 30 ? 0 : copysign(pow(10, -3 + 6 * fabs(j - 30.0) /
		    30), j - 30.0);
		if (j % 5 == 1)
			V = 0.5 + (j - 30) * 1e-9;
		for (i = 0; i <= 64; i++) {
			T = pow(10, -8 + 16.0 * i / 64);
			sl.h = 1;
			sl.b = 12;
			sl.eta = 1;
			sl.tau_y = T;
			sl.U = V / 6;
			CHECK(slit_dpdx(&sl, 1, &st) == SLIT_OK);
			nt[st.type]++;
			CHECK_MSG(slit_residual(&sl, 1, &st) <= 1e-14,
			    "residual %g at T %g V %g",
			    slit_residual(&sl, 1, &st), T, V);
			bingham_integrate(&sl, st.dpdx, st.tau_w0, &uh, &qq,
			    &us, &qs);
			tol = bingham_tol(&sl, &st);
			CHECK_MSG(fabs(uh - sl.U) <= tol * (us + fabs(sl.U))
			    && fabs(qq - 1) <= tol * qs, "Bingham check at "
			    "T %g V %g: u(h) %.17g, Q %.17g", T, V, uh, qq);
			if (i % 4 == 0)
				check_profile(&sl, 1, &st, 0);
			CHECK(slit_P_of_TV(T, V, &d, &t) == SLIT_OK);
			CHECK(t == st.type);
			CHECK_REL(d.P, st.dpdx, 1e-15);
			/* the mirror image, T < 0 (Q < 0) */
			CHECK(slit_P_of_TV(-T, V, &d, &t) == SLIT_OK);
			CHECK(t == st.type);
			CHECK_REL(d.P, st.dpdx, 1e-15);
			CHECK(fabs(d.A - (d.P + 2 * T)) <= 4e-15 *
			    (fabs(d.P) + 2 * T));
		}
	}
	for (i = 1; i < 5; i++)
		CHECK_MSG(nt[i] > 20, "%d of type %s", nt[i],
		    slit_type_name(i));
}

static void
test_special(void)
{
	struct slit sl = { 0, 1000, 0.5, 1e-3, 0.1 };
	struct slit_state st;
	double Q, pmin;
	int k;

	/* Q = U = 0: at rest, p' not determined */
	CHECK(slit_dpdx(&sl, 0, &st) == SLIT_OK);
	CHECK(st.type == SLIT_NO_FLOW && isnan(st.dpdx) && isnan(st.tau_w0));
	CHECK(st.y1 == 0 && st.y2 == sl.h);
	CHECK(slit_residual(&sl, 0, &st) == 0);
	sl.tau_y = 0;
	CHECK(slit_dpdx(&sl, 0, &st) == SLIT_OK);
	CHECK(st.type == SLIT_NO_FLOW && st.dpdx == 0 && st.tau_w0 == 0);
	/* any |p'| <= 2 tau_y/h holds the plug: no flow, stress unknown */
	sl.tau_y = 1000;
	CHECK(slit_state_at(&sl, 1.9e6, &st, &Q) == SLIT_OK);
	CHECK(st.type == SLIT_NO_FLOW && Q == 0 && isnan(st.tau_w0));
	CHECK(slit_state_at(&sl, -2e6, &st, &Q) == SLIT_OK);
	CHECK(st.type == SLIT_NO_FLOW && Q == 0);
	CHECK(slit_state_at(&sl, 2.1e6, &st, &Q) == SLIT_OK);
	CHECK(st.type == SLIT_PLUG_DETACHED && Q > 0);
	/* Q = 0 with the wall moving: the drag is pushed back, the plug is
	 * detached, and p' exceeds the Newtonian -6 eta U/h^2 in size */
	for (k = 0; k < 20; k++) {
		sl.U = (k % 2 ? 1 : -1) * 0.01 * (k + 1);
		sl.tau_y = k * 500.0;
		CHECK(slit_dpdx(&sl, 0, &st) == SLIT_OK);
		CHECK(st.type == (k ? SLIT_PLUG_DETACHED : SLIT_NO_PLUG));
		CHECK((st.dpdx < 0) == (sl.U > 0));
		CHECK(fabs(st.dpdx) >= 6 * sl.eta * fabs(sl.U) /
		    (sl.h * sl.h) * (1 - 1e-15));
		check_profile(&sl, 0, &st, 200000);
	}
	/* Q < 0 with U > 0: V < 0, detached, pushed backwards */
	sl.U = 0.2;
	sl.tau_y = 2000;
	CHECK(slit_dpdx(&sl, -1e-5, &st) == SLIT_OK);
	CHECK(st.type == SLIT_PLUG_DETACHED && st.dpdx < 0);
	check_profile(&sl, -1e-5, &st, 200000);
	/* huge T: the plug fills the gap but for layers ~ h/sqrt(T) */
	sl.U = 0;
	sl.tau_y = 1e4;
	Q = 1e4 * sl.b * sl.h * sl.h / (12 * sl.eta * 1e8);	/* T = 1e8 */
	CHECK(slit_dpdx(&sl, Q, &st) == SLIT_OK);
	pmin = 2 * sl.tau_y / sl.h;
	CHECK(st.dpdx > pmin && st.dpdx < pmin * (1 + 1e-4));
	CHECK_REL(st.dpdx_excess, slit_A_cubic(1e8) * 12 * Q * sl.eta /
	    (sl.b * sl.h * sl.h * sl.h), 1e-14);
	CHECK_REL(st.y1, st.h_minus_y2, 1e-12);
	CHECK(st.y1 / sl.h > 0.1 / sqrt(1e8) && st.y1 / sl.h < 10 / sqrt(1e8));
	check_profile(&sl, Q, &st, 200000);
}

/* Q at p' = 3e6 never rises as *q, a field of *w, takes the values
 * value(k), k = 0 .. 60 */
static int
q_falls(struct slit *w, double *q, double (*value)(int))
{
	struct slit_state st;
	double Q, prev = INFINITY;
	int k, ok = 1;

	for (k = 0; k <= 60; k++) {
		*q = value(k);
		slit_state_at(w, 3e6, &st, &Q);
		if (!(Q <= prev))
			ok = 0;
		prev = Q;
	}
	return ok;
}

static double
eta_k(int k)
{
	return pow(10, -4 + 8.0 * k / 60);
}

static double
tau_y_k(int k)
{
	return 2e3 * k;
}

static void
test_inverses(void)
{
	struct slit_state st, si;
	struct rec r;
	struct slit w;
	double Q, x, pN, T, Ts;
	int k, e, n0 = 0, n1 = 0;

	for (k = 0; k < 10000; k++) {
		r = random_rec();
		if (k % 3 == 0)
			r.sl.U = 0;
		if (r.Q == 0 && r.sl.U == 0)
			r.Q = 1e-5;
		CHECK(slit_dpdx(&r.sl, r.Q, &st) == SLIT_OK);
		/* Q from p' */
		CHECK(slit_state_at(&r.sl, st.dpdx, &si, &Q) == SLIT_OK);
		CHECK_MSG(fabs(Q - r.Q) <= 1e-11 * (fabs(r.Q) + r.sl.b *
		    r.sl.h * fabs(r.sl.U)), "Q %.17g from p', want %.17g", Q,
		    r.Q);
		CHECK(si.type == st.type);
		/* eta from Q and p' */
		e = slit_solve_eta(&r.sl, r.Q, st.dpdx, &x, &si);
		CHECK_MSG(e == SLIT_OK, "eta inverse: %s", slit_strerror(e));
		if (e == SLIT_OK)
			CHECK_REL(x, r.sl.eta, 1e-9);
		/* tau_y from Q and p': only the detached plug depends on it */
		e = slit_solve_tau_y(&r.sl, r.Q, st.dpdx, &x, &si);
		if (st.type != SLIT_PLUG_DETACHED) {
			CHECK_MSG(e == SLIT_ENOTUNIQUE && x <= r.sl.tau_y *
			    (1 + 1e-9), "tau_y inverse on %s: %s, %g",
			    slit_type_name(st.type), slit_strerror(e), x);
			continue;
		}
		CHECK_MSG(e == SLIT_OK, "tau_y inverse: %s", slit_strerror(e));
		if (e != SLIT_OK)
			continue;
		r.sl.U == 0 ? n0++ : n1++;
		/* backward: the yield stress found reproduces p' */
		w = r.sl;
		w.tau_y = x;
		CHECK(slit_dpdx(&w, r.Q, &si) == SLIT_OK);
		CHECK_REL(si.dpdx, st.dpdx, 1e-12);
		/* forward: to the accuracy p' determines it; with
		 * T = tau_y/Ts, dT ~ eps (1 + T) for the cubic */
		Ts = 12 * fabs(r.Q) * r.sl.eta / (r.sl.b * r.sl.h * r.sl.h);
		if (r.sl.U == 0 && r.Q != 0)
			CHECK_MSG(fabs(x - r.sl.tau_y) <= 1e-12 * (Ts +
			    r.sl.tau_y), "tau_y %.17g want %.17g", x,
			    r.sl.tau_y);
	}
	CHECK(n0 > 2000 && n1 > 2000);

	/* the closed form (B.22) against Brent at U = 0: a tiny U */
	w.h = 1e-3;
	w.b = 0.1;
	w.eta = 0.2;
	w.U = 0;
	w.tau_y = 800;
	Q = 2e-5;
	CHECK(slit_dpdx(&w, Q, &st) == SLIT_OK);
	CHECK(slit_solve_tau_y(&w, Q, st.dpdx, &x, &si) == SLIT_OK);
	CHECK_REL(x, 800, 1e-13);
	w.U = 1e-12;
	CHECK(slit_solve_tau_y(&w, Q, st.dpdx, &x, &si) == SLIT_OK);
	CHECK_REL(x, 800, 1e-6);

	/* nothing fits */
	w.U = 0;
	pN = 12 * w.eta * Q / (w.b * w.h * w.h * w.h);
	CHECK(slit_solve_tau_y(&w, Q, 0.9 * pN, &x, &si) == SLIT_ELOW);
	CHECK(isnan(x));
	CHECK(slit_solve_tau_y(&w, Q, -pN, &x, &si) == SLIT_ELOW);
	/* pushing against the flow is too low, whatever its size */
	CHECK(slit_solve_tau_y(&w, -Q, pN, &x, &si) == SLIT_ELOW);
	CHECK(slit_solve_tau_y(&w, Q, pN, &x, &si) == SLIT_OK && x == 0);
	CHECK(slit_solve_tau_y(&w, 0, 1e5, &x, &si) == SLIT_ENOTUNIQUE);
	CHECK_REL(x, 1e5 * w.h / 2, 1e-15);
	/* plug on the moving wall: p' capped by (3.17), V = 0.6 */
	w.U = 0.6 * 2 * Q / (w.b * w.h);
	w.tau_y = 5000;
	CHECK(slit_dpdx(&w, Q, &st) == SLIT_OK);
	CHECK(st.type == SLIT_PLUG_AT_MOVING_WALL);
	CHECK_REL(st.dpdx, 4 * 0.216 / (27 * 0.04) * pN, 1e-13);
	CHECK(slit_solve_tau_y(&w, Q, st.dpdx * 1.01, &x, &si) ==
	    SLIT_EHIGH);
	CHECK(slit_solve_tau_y(&w, Q, st.dpdx, &x, &si) == SLIT_ENOTUNIQUE);
	CHECK(x < 5000 && x > 0);
	CHECK(slit_solve_tau_y(&w, Q, st.dpdx * 0.99, &x, &si) == SLIT_OK);
	CHECK(x < 5000 && si.type == SLIT_PLUG_DETACHED);
	/* no plug (V = 1: Couette, p' = 0): any tau_y, or none */
	w.U = 2 * Q / (w.b * w.h);
	CHECK(slit_solve_tau_y(&w, Q, 0, &x, &si) == SLIT_ENOTUNIQUE);
	CHECK(slit_solve_tau_y(&w, Q, 10, &x, &si) == SLIT_EHIGH);
	CHECK(slit_solve_tau_y(&w, Q, -10, &x, &si) == SLIT_ELOW);

	/* eta: a yield stress that blocks the gap, |p'| <= 2 tau_y/h */
	w.U = 0;
	w.tau_y = 1000;
	CHECK(slit_solve_eta(&w, Q, 1.5e6, &x, &si) == SLIT_ELOW);
	CHECK(slit_solve_eta(&w, 0, 1.5e6, &x, &si) == SLIT_ENOTUNIQUE);
	CHECK(slit_solve_eta(&w, -Q, 3e6, &x, &si) == SLIT_ELOW);
	CHECK(slit_solve_eta(&w, Q, 3e6, &x, &si) == SLIT_OK && x > 0);
	w.eta = x;
	CHECK(slit_dpdx(&w, Q, &st) == SLIT_OK);
	CHECK_REL(st.dpdx, 3e6, 1e-13);
	/* Q(eta) at fixed p' falls (what the bracket search relies on) */
	w.U = 0.3;
	CHECK(q_falls(&w, &w.eta, eta_k));
	/* ... and Q(tau_y) too */
	w.eta = 0.2;
	CHECK(q_falls(&w, &w.tau_y, tau_y_k));
	/* T from P at U = 0 is (B.22) */
	w.U = 0;
	w.tau_y = 0;
	T = slit_T_of_P(4) * 12 * Q * w.eta / (w.b * w.h * w.h);
	CHECK(slit_solve_tau_y(&w, Q, 4 * pN, &x, &si) == SLIT_OK);
	CHECK_REL(x, T, 1e-14);
}

/*
 * The design formulas against the exact P over 0.01 <= T <= 1000 and
 * 0 <= V <= 1/2, and PHYSICS.md's numbers: (3.21) peaks at 2.2% near
 * T = 20; (B.34) within 2.6% for V <= 0.25 and 5.8% near T = 3, V = 1/2.
 */
static void
test_approx_table(void)
{
	static const double Ts[] = { 0.01, 0.1, 0.3, 1, 2, 3, 5, 10, 20, 50,
	    100, 1000 };
	struct slit_dimless d;
	enum slit_type t;
	double V, T, Pa, e, me, mT, m25 = 0;
	int i, j;

	printf("Relative error of the design formulas, P_approx/P - 1 (%%)\n");
	printf("%6s", "T \\ V");
	for (j = 0; j <= 10; j++)
		printf(" %7.2f", 0.05 * j);
	printf("\n");
	for (i = 0; i < (int)(sizeof(Ts) / sizeof(Ts[0])); i++) {
		printf("%6g", Ts[i]);
		for (j = 0; j <= 10; j++) {
			slit_P_of_TV(Ts[i], 0.05 * j, &d, &t);
			slit_approx(Ts[i], 0.05 * j, &Pa);
			printf(" %+7.3f", 100 * (Pa / d.P - 1));
		}
		printf("\n");
	}
	printf("%6s", "max");
	for (j = 0; j <= 10; j++) {
		V = 0.05 * j;
		me = mT = 0;
		for (i = 0; i <= 5000; i++) {
			T = pow(10, -2 + 5.0 * i / 5000);
			CHECK(slit_P_of_TV(T, V, &d, &t) == SLIT_OK);
			CHECK(slit_approx(T, V, &Pa) == 0);
			e = fabs(Pa / d.P - 1);
			if (e > me)
				me = e, mT = T;
		}
		printf(" %7.3f", 100 * me);
		if (j == 0) {
			CHECK_MSG(me > 0.0215 && me < 0.0225 && mT > 15 &&
			    mT < 25, "(3.21): max %g at T %g", me, mT);
			/* the dissertation's claim of +-2% is exceeded */
			CHECK(me > 0.02);
		}
		if (j > 0 && V <= 0.25 && me > m25)
			m25 = me;
		if (j == 10)
			CHECK_MSG(me > 0.0575 && me < 0.0585 && mT > 2.5 &&
			    mT < 4, "(B.34): max %g at T %g", me, mT);
	}
	printf("  (over 0.01 <= T <= 1000)\n");
	CHECK_MSG(m25 > 0.0255 && m25 < 0.0265, "(B.34) V <= 0.25: %g", m25);
	printf("(3.21) at V = 0, (3.22)/(B.34) for V > 0\n");
}

static void
test_misc(void)
{
	struct slit sl = { 0.1, 100, 0.1, 1e-3, 0.1 }, bad;
	struct slit_state st;
	struct slit_dimless d;
	enum slit_type t;
	double x, u, tau, g;

	CHECK(slit_check(&sl) == SLIT_OK);
	bad = sl, bad.h = 0;
	CHECK(slit_check(&bad) == SLIT_EDOMAIN);
	CHECK(slit_dpdx(&bad, 1e-5, &st) == SLIT_EDOMAIN);
	bad = sl, bad.b = -1;
	CHECK(slit_dpdx(&bad, 1e-5, &st) == SLIT_EDOMAIN);
	bad = sl, bad.eta = 0;
	CHECK(slit_state_at(&bad, 1e5, &st, &x) == SLIT_EDOMAIN);
	bad = sl, bad.tau_y = -1;
	CHECK(slit_dpdx(&bad, 1e-5, &st) == SLIT_EDOMAIN);
	bad = sl, bad.U = NAN;
	CHECK(slit_dpdx(&bad, 1e-5, &st) == SLIT_EDOMAIN);
	CHECK(slit_dpdx(&sl, INFINITY, &st) == SLIT_EDOMAIN);
	CHECK(slit_solve_tau_y(&sl, NAN, 1e5, &x, &st) == SLIT_EDOMAIN);
	CHECK(slit_solve_eta(&sl, 1e-5, INFINITY, &x, &st) == SLIT_EDOMAIN);
	CHECK(slit_P_of_TV(NAN, 0, &d, &t) == SLIT_EDOMAIN);
	/* the inverses ignore the unknown's own field */
	bad = sl, bad.tau_y = NAN;
	CHECK(slit_dpdx(&sl, 1e-5, &st) == SLIT_OK);
	CHECK(slit_solve_tau_y(&bad, 1e-5, st.dpdx, &x, &st) == SLIT_OK);
	CHECK_REL(x, 100, 1e-9);
	slit_profile_at(&sl, &st, -1e-9, &u, &tau, &g);
	CHECK(isnan(u) && isnan(tau) && isnan(g));
	slit_profile_at(&sl, &st, 2e-3, &u, NULL, NULL);
	CHECK(isnan(u));
	CHECK(strcmp(slit_type_name(SLIT_PLUG_DETACHED), "plug-detached") ==
	    0);
	CHECK(strcmp(slit_type_name(SLIT_PLUG_AT_MOVING_WALL),
	    "plug-at-moving-wall") == 0);
	CHECK(strcmp(slit_type_name(SLIT_PLUG_AT_FIXED_WALL),
	    "plug-at-fixed-wall") == 0);
	CHECK(strcmp(slit_type_name(SLIT_NO_PLUG), "no-plug") == 0);
	CHECK(strcmp(slit_type_name(SLIT_NO_FLOW), "no-flow") == 0);
	CHECK(slit_strerror(SLIT_ELOW) != NULL &&
	    slit_strerror(SLIT_ENOCONV) != NULL);
	/* which approximation applies */
	CHECK(slit_approx(3, 0, &x) == 0 && x == slit_P_approx(3));
	CHECK(slit_approx(-3, 0, &x) == 0 && x == slit_P_approx(3));
	CHECK(slit_approx(3, 0.5, &x) == 0 && x == slit_P_approx_V(3, 0.5));
	CHECK(slit_approx(3, 0.51, &x) == -1 && isnan(x));
	CHECK(slit_approx(3, -0.1, &x) == -1 && isnan(x));
	CHECK(slit_P_approx_V(7, 0) == slit_P_approx(7));
	CHECK_NEAR(slit_P_approx(1), 1 + 2.07 + 1 / 1.4, 1e-15);
	/* the quintic function is (3.16) as written */
	CHECK_NEAR(slit_quintic(3, 0.5, 0.2), 27 - 2.5 * 9 + 0.5 + 9 * 0.2 +
	    0.5 * 0.04 * 9 / (3 * 4), 1e-13);
}

/*
 * Each test starts its own random stream (the seeds are where one
 * stream stood when the tests ran in one sequence, so their cases are
 * those they were written against), so that adding, removing or
 * reordering tests changes no other test's cases.
 */
int
main(int argc, char **argv)
{
	(void)argc;
	check_seed(0x9e3779b97f4a7c15ULL);
	test_roots();
	check_seed(0x9e3779b97f4a7c15ULL);
	test_newtonian();
	check_seed(0x31a5178164b2134fULL);
	test_cubic();
	check_seed(0x31a5178164b2134fULL);
	test_T_of_P();
	check_seed(0x31a5178164b2134fULL);
	test_quintic();
	check_seed(0x31a5178164b2134fULL);
	test_other_types();
	check_seed(0x31a5178164b2134fULL);
	test_records();
	check_seed(0x8966acd6c166e7ffULL);
	test_extremes();
	check_seed(0x8966acd6c166e7ffULL);
	test_special();
	check_seed(0x8966acd6c166e7ffULL);
	test_inverses();
	check_seed(0x65a3313cbf1613d5ULL);
	test_approx_table();
	check_seed(0x65a3313cbf1613d5ULL);
	test_misc();
	return check_report(argv[0]);
}
