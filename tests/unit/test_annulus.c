/*
 * Unit tests of lib/quad.c, lib/hb.c (the Herschel-Bulkley slit) and
 * lib/annulus.c (PHYSICS.md section 7).
 *
 * Expected values come from outside the code under test: the fixed-wall
 * Herschel-Bulkley slit closed form of PHYSICS.md (solved for p' here in
 * long double), slit.c's Bingham results for n = 1, the Newtonian annulus
 * closed form (with the sliding wall's Couette term ln(ro/r)/ln(ro/ri)),
 * Buckingham-Reiner for a pipe, the slit as the annulus thins, and an
 * independent integration of the shear rate from the state's p' and C
 * alone (tanh-sinh in long double between edges found here by
 * bisection), HB slits with a plug on a wall built from their solution,
 * the order in the gap of the annulus's first-order start, and a
 * review's 40-digit solutions.  Round trips of every inverse; the inputs
 * refused.  flow2.c's bracketed Newton on a function with a known root.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "annulus.h"
#include "check.h"
#include "flow2.h"
#include "hb.h"
#include "quad.h"
#include "slit.h"

#define PI	3.14159265358979323846
#define PIL	3.14159265358979323846264338327950288L

/* a flow rate, positive 4 times in 5, |Q| from 1e-7 to 10^(dec - 7) */
static double
rand_Q(int dec)
{
	double sign = check_urand() < 0.8 ? 1 : -1;

	return sign * pow(10, -7 + dec * check_urand());
}

/* a Herschel-Bulkley slit at random (its wall speed U left as it is) */
static void
rand_hb_slit(struct hb_slit *s)
{
	s->n = 0.2 + 1.8 * check_urand();
	s->K = 0.01 + 2 * check_urand();
	s->tau_y = check_urand() < 0.1 ? 0 : 10000 * check_urand();
	s->h = 0.0005 + 0.0025 * check_urand();
	s->b = 0.03 + 0.27 * check_urand();
}

/* ---- quad ---------------------------------------------------------- */

static void
test_quad(void)
{
	static const double cs[] = { 0, 0.5, 1, 5, -0.5, -0.9, 0.2 };
	double x[QUAD_MAXN], w[QUAD_MAXN], s, e, emax = 0;
	size_t ci;
	int m, j, i;

	for (ci = 0; ci < sizeof(cs) / sizeof(cs[0]); ci++)
		for (m = 1; m <= 16; m++) {
			CHECK(quad_gauss_jacobi(m, cs[ci], x, w) == 0);
			/* exact for x^j, j < 2m: 1/(c + j + 1) */
			for (j = 0; j < 2 * m && j < 24; j++) {
				s = 0;
				for (i = 0; i < m; i++)
					s += w[i] * pow(x[i], j);
				e = fabs(s * (cs[ci] + j + 1) - 1);
				if (e > emax)
					emax = e;
			}
			for (i = 1; i < m; i++)
				CHECK(x[i] > x[i - 1]);
		}
	CHECK_MSG(emax < 1e-14, "moments off by %g", emax);
	CHECK(quad_gauss_jacobi(0, 0.5, x, w) != 0);
	CHECK(quad_gauss_jacobi(4, -1, x, w) != 0);
	CHECK(quad_gauss_jacobi(QUAD_MAXN + 1, 0, x, w) != 0);
}

/* ---- the Herschel-Bulkley slit ------------------------------------- */

/* PHYSICS.md section 7: the fixed-wall flow rate, long double, by its
 * logarithm (no overflow of the powers for n far from 1) */
static long double
q_fixed(long double p, long double n, long double K, long double ty,
    long double h, long double b)
{
	long double H = h / 2, s0 = ty / p;

	if (s0 >= H)
		return 0;
	return expl(logl(b * 2 * (n / (n + 1))) + logl(p / K) / n +
	    logl(H - s0) * (n + 1) / n + logl(s0 + (H - s0) * (n + 1) /
	    (2 * n + 1)));
}

static void
test_hb_fixed(void)
{
	struct hb_slit s;
	struct hb_state st;
	long double lo, hi, m;
	double e, emax = 0, Q;
	int i, k, bad = 0;

	for (i = 0; i < 20000; i++) {
		rand_hb_slit(&s);
		s.U = 0;
		Q = pow(10, -7 + 4 * check_urand());
		if (hb_dpdx(&s, Q, &st) != SLIT_OK) {
			bad++;
			continue;
		}
		/* the closed form solved for p' by bisection */
		lo = 2 * s.tau_y / s.h;
		if (lo == 0)
			lo = st.dpdx / 4;
		hi = 2 * st.dpdx;
		while (q_fixed(hi, s.n, s.K, s.tau_y, s.h, s.b) < Q)
			hi *= 2;
		for (k = 0; k < 200; k++) {
			m = (lo + hi) / 2;
			if (q_fixed(m, s.n, s.K, s.tau_y, s.h, s.b) < Q)
				lo = m;
			else
				hi = m;
		}
		e = fabs(st.dpdx / (double)((lo + hi) / 2) - 1);
		if (e > emax)
			emax = e;
		CHECK(st.type == (s.tau_y > 0 ? SLIT_PLUG_DETACHED :
		    SLIT_NO_PLUG));
		/* symmetric: the same stress on both walls */
		CHECK_NEAR(st.tau_wh, st.tau_w0, 1e-12);
	}
	CHECK(bad == 0);
	CHECK_MSG(emax <= 1e-12, "p' off the closed form by %g", emax);
	printf("hb slit, fixed walls, n in [0.2, 2]: p' within %.2g of the "
	    "closed form\n", emax);
}

/*
 * The same closed form over the whole domain of n (0.001 to 1000), a
 * yield stress from 0 to far above the wall stress of the flow, and Q
 * made from a chosen p' in long double: p' back to 1e-13 (1 + n), the
 * conditioning of p' in Q being at most n (d ln Q/d ln p' >= 1/n).
 */
static void
test_hb_fixed_wide(void)
{
	static const double ns[] = { 0.001, 0.01, 0.05, 0.3, 3, 30, 1000 };
	struct hb_slit s;
	struct hb_state st;
	long double p, py;
	double e, emax = 0, Q;
	int i, j, bad = 0, n = 0;

	for (j = 0; j < (int)(sizeof(ns) / sizeof(ns[0])); j++)
		for (i = 0; i < 2000; i++) {
			rand_hb_slit(&s);
			s.U = 0;
			s.n = ns[j];
			s.tau_y = i % 5 == 0 ? 0 : pow(10, 4 * check_urand());
			py = 2 * (long double)s.tau_y / s.h;
			/* p' from 1e-9 above the yield to 1e4 times it */
			p = py + (py > 0 ? py : 1e3L) *
			    powl(10, -9 + 13 * check_urand());
			Q = (double)q_fixed(p, s.n, s.K, s.tau_y, s.h, s.b);
			/* (n far from 1 makes absurd flow rates of p') */
			if (!(Q > 1e-250 && Q < 1e250))
				continue;
			if (i % 2)
				Q = -Q, p = -p;
			n++;
			if (hb_dpdx(&s, Q, &st) != SLIT_OK) {
				bad++;
				continue;
			}
			e = fabs(st.dpdx / (double)p - 1) / (1 + s.n);
			if (e > emax)
				emax = e;
		}
	CHECK(bad == 0);
	CHECK_MSG(emax <= 1e-13, "p' off the closed form by %g (1 + n)",
	    emax);
	printf("hb slit, fixed walls, n in [0.001, 1000]: %d flows, p' within "
	    "%.2g (1 + n) of the closed form\n", n, emax);
}

/*
 * n = 1: the equations of hb.c are those of slit.c.  The flow Q2 that
 * hb_solve_Q() gives at slit.c's p' is off Q by what the two leave of
 * their conditions.  slit.c verifies its u(h) = U and its flow to 1e-12
 * of their terms; hb_solve_Q() solves u(h) = U for tau(0) (flow2.c's
 * flow2_solve_th()) to 0.5 eps of its terms s1 and of r1, the error
 * the rounding of the stresses themselves makes in it (flow2.h), and
 * that rounding makes an error of about eps r2 in its flow.  An error
 * dF1 in u(h) moves the flow at a fixed p' by k dF1, k = |dQ/dU| =
 * |J11/J01| (by hb.c's Jacobian, from the wall shear rates), so
 *   |Q2 - Q| <= 1e-12 (s2 + k s1) + 4 eps (r2 + k r1),
 * (4 eps: the stopping rule's 0.5, the bracket's 2 and the evaluation's
 * rounding), with the terms bounded from the wall shear rates g0, gh:
 * s1 = |U| + h (|g0| + |gh|), s2 = |Q| + b h^2 (|g0| + |gh|)/2.  Where
 * the stress exceeds tau_y by far less than its rounding (no plug, the
 * wall dragging the whole gap at a stress a fraction of a pascal above
 * tau_y) r, not s, sets the bound: there the error is about 1.4 eps r.
 * Over CHECK_SEED 0 to 32 the largest |Q2 - Q| was 0.041 of the bound
 * (at most 1.2e-11 of |Q| + |bhU/2|, where r sets it).
 */
static void
test_hb_bingham(void)
{
	struct slit b;
	struct slit_state bs;
	struct hb_slit s;
	struct hb_state st;
	double Q, Q2, e, emax = 0, S, m, P, g, t0, J[2][2], k, bnd, f,
	    fmax = 0;
	int i, ntype[5] = { 0 };

	for (i = 0; i < 20000; i++) {
		b.h = 0.0005 + 0.0025 * check_urand();
		b.b = 0.03 + 0.27 * check_urand();
		b.eta = 0.01 + 2 * check_urand();
		b.tau_y = check_urand() < 0.1 ? 0 : 10000 * check_urand();
		b.U = check_urand() < 0.3 ? 0 : check_urand() - 0.5;
		Q = rand_Q(4);
		if (slit_dpdx(&b, Q, &bs) != SLIT_OK)
			continue;
		s.U = b.U;
		s.tau_y = b.tau_y;
		s.K = b.eta;
		s.n = 1;
		s.h = b.h;
		s.b = b.b;
		/* the flow of slit.c's p', found by hb.c from its own start */
		CHECK(hb_solve_Q(&s, bs.dpdx, &Q2, &st) == SLIT_OK);
		S = 0.5 * b.b * b.h * b.U;
		e = fabs(Q2 - Q) / (fabs(Q) + fabs(S));
		if (e > emax)
			emax = e;
		/* hb.c's Jacobian in the frame p' > 0 (fn(), pieces()) */
		m = bs.dpdx < 0 ? -1 : 1;
		P = fabs(bs.dpdx);
		t0 = fabs(st.tau_w0) + b.tau_y;
		g = fabs(st.gamma_w0) + fabs(st.gamma_wh);
		J[0][0] = (b.h * m * st.gamma_wh - m * b.U) / P;
		J[0][1] = (st.gamma_w0 - st.gamma_wh) * m / P;
		J[1][0] = (b.b * b.h * m * b.U - 2 * m * Q2) / P;
		J[1][1] = (b.h * m * st.gamma_w0 - m * b.U) * b.b / P;
		k = fabs(J[1][1] / J[0][1]);
		bnd = 1e-12 * (fabs(Q) + b.b * b.h * b.h * g / 2 + k *
		    (fabs(b.U) + b.h * g)) + 4 * DBL_EPSILON *
		    (fabs(J[1][0] * P) + fabs(J[1][1]) * t0 + k *
		    (fabs(J[0][0] * P) + fabs(J[0][1]) * t0));
		f = fabs(Q2 - Q) / bnd;
		if (!(f <= fmax))
			fmax = f;
		CHECK(st.type == bs.type);
		ntype[bs.type]++;
		if (st.type != SLIT_NO_FLOW && st.type != SLIT_NO_PLUG) {
			CHECK_NEAR(st.y1 / b.h, bs.y1 / b.h, 1e-9);
			CHECK_NEAR(st.y2 / b.h, bs.y2 / b.h, 1e-9);
		}
		/* and forward */
		CHECK(hb_dpdx(&s, Q, &st) == SLIT_OK);
		CHECK(st.type == bs.type);
	}
	CHECK_MSG(fmax <= 1, "Q off slit.c's by %g of the bound (%g of "
	    "|Q| + |bhU/2|)", fmax, emax);
	CHECK(ntype[1] > 0 && ntype[2] > 0 && ntype[3] > 0 && ntype[4] > 0);
	printf("hb slit, n = 1: Q within %.2g of slit.c's, %.2g of the bound "
	    "(types %d %d %d %d)\n", emax, fmax, ntype[1], ntype[2],
	    ntype[3], ntype[4]);
}

/*
 * A plug on a wall, built from its solution: the plug moves with the wall
 * it touches, so the sheared layer a (from the other wall) spans the wall
 * speed, U = (p'/K)^(1/n) a^(1/n+1)/(1/n+1), whatever tau_y; its flow is
 * b U a/(1/n+2) with the plug on the fixed wall (U < 0 for p' > 0), and
 * b U (h - a/(1/n+2)) on the sliding one (U > 0).  p' and a are drawn
 * (with the plug within the yield, p'(h - a) < 2 tau_y), U and Q made from
 * them in long double, the frame mirrored at random; hb_dpdx() must give
 * the p' and the type back.
 *
 * To the rounding of the data and of the stress: p' = K ((c+1)|U|/
 * a^(c+1))^n with a = (c+2) h q on the fixed wall, (c+2) h (1 - q) on the
 * sliding one, q = Q/(b h U), so d ln p' = kU d ln U + kQ d ln Q with
 * |kU| = 2n + 1, kQ = n + 1 (fixed) or |kU| = |n - (n+1) w|, kQ = (n+1) w,
 * w = q/(1 - q) = (c+2)h/a - 1 (sliding: up to 600, the cancellation of
 * 1 - q).  U and Q rounded to double (eps/2 each) and flow2_solve()'s
 * Newton run to its rounding floor (flow2.c's RES_DONE, 4e-16 of s + r,
 * s about twice the terms: 3.6 eps of U and of Q) give about 4 eps
 * (|kU| + kQ); and the rounding of tau(0) = tau_y + p'a (or p'(h - a) -
 * tau_y), eps (tau_y + p'a), moves the edge a by that over p', p' by
 * kt = (n+1)(tau_y + p'a)/(p'a) eps.  So p' within 8 eps (|kU| + kQ +
 * kt).  (The 1e-12 verification of hb_dpdx() bounds p' only to 1e-12
 * (|kU| + kQ + ...): this checks that the solver gets to its floor.)
 * Over CHECK_SEED 0 to 32 the largest error was 0.37 of the bound (at
 * most 1.3e-13, the sliding wall's w near 400).
 */
static void
test_hb_wall_plug(void)
{
	struct hb_slit s;
	struct hb_state st;
	long double c, a, P, U, Q, m;
	double emax = 0, e, w, kap, f, fmax = 0;
	int i, fixed, bad = 0;

	for (i = 0; i < 4000; i++) {
		rand_hb_slit(&s);
		s.n = 0.1 * pow(50, check_urand());
		s.tau_y = 10 + 10000 * check_urand();
		c = 1.0L / s.n;
		fixed = i % 2;
		a = s.h * (0.02 + 0.96 * check_urand());
		P = (0.01 + 0.98 * check_urand()) * 2 * s.tau_y / (s.h - a);
		U = powl(P / s.K, c) * powl(a, c + 1) / (c + 1);
		if (fixed) {
			U = -U;
			Q = s.b * U * a / (c + 2);
		} else
			Q = s.b * U * (s.h - a / (c + 2));
		m = check_urand() < 0.5 ? -1 : 1;
		s.U = (double)(m * U);
		if (hb_dpdx(&s, (double)(m * Q), &st) != SLIT_OK) {
			bad++;
			continue;
		}
		CHECK(st.type == (fixed ? SLIT_PLUG_AT_FIXED_WALL :
		    SLIT_PLUG_AT_MOVING_WALL));
		e = (double)fabsl(st.dpdx / (m * P) - 1);
		if (e > emax)
			emax = e;
		w = fixed ? 1 : (double)((c + 2) * s.h / a - 1);
		kap = (fixed ? 2 * s.n + 1 : fabs(s.n - (s.n + 1) * w)) +
		    (s.n + 1) * w + (s.n + 1) * (double)((s.tau_y + P * a) /
		    (P * a));
		f = e / (8 * DBL_EPSILON * kap);
		if (!(f <= fmax))
			fmax = f;
	}
	CHECK(bad == 0);
	CHECK_MSG(fmax <= 1, "p' off by %g of the bound (%g)", fmax, emax);
	printf("hb slit, a plug on a wall: p' within %.2g of its closed form, "
	    "%.2g of the bound\n", emax, fmax);
}

/* every type of the sliding-wall HB slit, verified and inverted */
static void
test_hb_sliding(void)
{
	struct hb_slit s, w;
	struct hb_state st, st2;
	double Q, x, u, tau, g, v, ur, emax = 0;
	int i, r, ntype[5] = { 0 }, rt = 0;

	for (i = 0; i < 20000; i++) {
		rand_hb_slit(&s);
		s.U = check_urand() < 0.3 ? 0 : check_urand() - 0.5;
		Q = rand_Q(4);
		r = hb_dpdx(&s, Q, &st);
		CHECK(r == SLIT_OK);
		if (r != SLIT_OK)
			continue;
		ntype[st.type]++;
		CHECK(hb_residual(&s, Q, &st) <= 1e-12);
		/* the walls: u(0) = 0, u(h) = U; the law at y = h/3 */
		hb_profile_at(&s, &st, 0, &u, &tau, &g);
		CHECK(u == 0);
		CHECK_NEAR(tau, st.tau_w0, 1e-12);
		hb_profile_at(&s, &st, s.h, &u, &tau, &g);
		CHECK_NEAR(u, s.U, 1e-9 * (fabs(s.U) + 1e-3));
		hb_profile_at(&s, &st, s.h / 3, &u, &tau, &g);
		v = fabs(tau) - s.tau_y;
		if (v > 0)
			CHECK_NEAR(fabs(g), pow(v / s.K, 1 / s.n),
			    1e-12 * fabs(g));
		else
			CHECK(g == 0);
		if (i % 4)
			continue;
		/* round trips: Q, tau_y, K from the forward p' */
		CHECK(hb_solve_Q(&s, st.dpdx, &x, &st2) == SLIT_OK);
		ur = fabs(x - Q) / (fabs(Q) + fabs(0.5 * s.b * s.h * s.U));
		CHECK_MSG(ur <= 1e-8, "Q round trip %g", ur);
		w = s;
		r = hb_solve_tau_y(&w, Q, st.dpdx, &x, &st2);
		if (r == SLIT_OK && s.tau_y > 0) {
			ur = fabs(x / s.tau_y - 1);
			if (ur > emax)
				emax = ur;
			rt++;
		} else
			CHECK_MSG(r == SLIT_ENOTUNIQUE || (r == SLIT_OK &&
			    x < 1e-6), "r %d x %g: U %.17g ty %.17g K %.17g n "
			    "%.17g h %.17g b %.17g Q %.17g type %d", r, x, s.U,
			    s.tau_y, s.K, s.n, s.h, s.b, Q, st.type);
		r = hb_solve_K(&w, Q, st.dpdx, &x, &st2);
		CHECK(r == SLIT_OK || r == SLIT_ENOTUNIQUE);
		if (r == SLIT_OK)
			CHECK_NEAR(x / s.K, 1, 1e-7);
	}
	CHECK(ntype[1] && ntype[2] && ntype[3] && ntype[4]);
	CHECK_MSG(emax <= 1e-6, "tau_y round trip %g", emax);
	printf("hb slit, sliding wall: types %d %d %d %d; tau_y back within "
	    "%.2g (%d)\n", ntype[1], ntype[2], ntype[3], ntype[4], emax, rt);
}

/* ---- the annulus ---------------------------------------------------- */

/* the Newtonian annulus, long double (the closed form cancels) */
static long double
q_newton(long double p, long double eta, long double ri, long double ro,
    long double U)
{
	long double L = logl(ro / ri), A2 = (ro - ri) * (ro + ri);

	return PIL * p / (8 * eta) * (powl(ro, 4) - powl(ri, 4) - A2 * A2 /
	    L) + PIL * U * (A2 / (2 * L) - ri * ri);
}

static void
test_newtonian(void)
{
	static struct annulus a;
	struct annulus_state st;
	long double Qc, dQ;
	double Q, e, emax = 0;
	int i;

	for (i = 0; i < 4000; i++) {
		a.ro = 0.005 + 0.05 * check_urand();
		a.ri = a.ro * (0.01 + 0.98 * check_urand());
		a.K = 0.01 + 2 * check_urand();
		a.n = 1;
		a.tau_y = 0;
		a.U = check_urand() < 0.5 ? 0 : check_urand() - 0.5;
		Q = rand_Q(4);
		CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
		CHECK(st.type == SLIT_NO_PLUG);
		Qc = q_newton(st.dpdx, a.K, a.ri, a.ro, a.U);
		/* relative to the two parts of the flow */
		dQ = fabsl(q_newton(st.dpdx, a.K, a.ri, a.ro, 0)) +
		    fabsl(q_newton(0, a.K, a.ri, a.ro, a.U));
		e = (double)(fabsl(Qc - Q) / dQ);
		if (e > emax)
			emax = e;
	}
	CHECK_MSG(emax <= 1e-12, "Newtonian annulus off by %g", emax);
	printf("annulus, Newtonian: within %.2g of the closed form\n", emax);
}

/* ri -> 0: Buckingham-Reiner; the difference falls like 1/ln(ro/ri) */
static void
test_buckingham(void)
{
	static struct annulus a;
	struct annulus_state st;
	double R = 0.01, Q = 1e-5, ph, QB, d, dprev = INFINITY;
	int k;

	a.ro = R;
	a.K = 0.1;
	a.n = 1;
	a.tau_y = 500;
	a.U = 0;
	for (k = 2; k <= 12; k++) {
		a.ri = R * pow(10, -k);
		CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
		ph = 2 * a.tau_y / (st.dpdx * R);
		QB = PI * pow(R, 4) * st.dpdx / (8 * a.K) * (1 - 4 * ph / 3 +
		    pow(ph, 4) / 3);
		d = fabs(Q / QB - 1);
		CHECK_MSG(d < dprev, "ri = %g: %g, not below %g", a.ri, d,
		    dprev);
		dprev = d;
	}
	CHECK(dprev < 0.005);
	/* and with no yield stress, the Newtonian pipe's own limit */
	a.tau_y = 0;
	a.ri = R * 1e-9;
	CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
	CHECK_NEAR(Q / (PI * pow(R, 4) * st.dpdx / (8 * a.K)), 1 - 1 /
	    log(R / a.ri), 2e-3);
	printf("annulus, ri -> 0: Buckingham-Reiner within %.2g at ri/ro = "
	    "1e-12\n", dprev);
}

/*
 * (ro - ri)/ri -> 0: the slit with h = ro - ri, b = pi (ri + ro).  The
 * error falls steadily once the curvature's share of the stress is small
 * beside the stress above the yield (with a sliding wall and a large
 * yield stress only then: the annulus's Couette flow has a plug, the
 * slit's has none).
 */
static void
test_thin(void)
{
	static struct annulus a;
	struct annulus_state st;
	struct hb_slit hs;
	struct hb_state hst;
	double e = 0, eprev, q;
	int k, f;

	for (f = 0; f < 4; f++) {
		a.ro = 0.01;
		a.K = f == 0 ? 0.1 : 2;
		a.n = f == 0 ? 1 : f == 1 ? 0.4 : f == 2 ? 1.6 : 0.7;
		a.tau_y = f == 2 ? 0 : 3000;
		a.U = f == 1 ? 0.02 : f == 3 ? -0.01 : 0;
		eprev = INFINITY;
		for (k = 1; k <= 12; k++) {
			a.ri = a.ro * (1 - 0.5 * pow(2, -k));
			q = 2e-6 * (a.ro - a.ri) / 5e-4;
			CHECK(annulus_dpdx(&a, q, &st) == SLIT_OK);
			annulus_slit(&a, &hs);
			CHECK(hb_dpdx(&hs, q, &hst) == SLIT_OK);
			e = fabs(hst.dpdx / st.dpdx - 1);
			if (k > 4)
				CHECK_MSG(e < eprev, "fluid %d, (ro-ri)/ri = "
				    "%g: %g", f, (a.ro - a.ri) / a.ri, e);
			eprev = e;
		}
		CHECK_MSG(e < 1e-3, "fluid %d: %g", f, e);
	}
}

/*
 * annulus_start(): the slit's solution corrected to first order in the
 * gap leaves errors of second order, in p' and in the mid-gap stress
 * sm = p' rm/2 - C/rm, measured against the solution in units of the
 * larger wall stress: four halvings of (ro - ri)/rm from 1/64 divide them
 * by more than 40 (a first-order error would fall by 16, as the slit's own
 * p' does with a sliding wall, whose drag flow is of first order).  Every
 * type, sliding wall or not, n below and above 1.
 */
static void
test_start(void)
{
	static const double fl[][5] = {	/* n, K, tau_y, U, Q at h = 0.5 mm */
		{ 1, 0.1, 3000, 0, 2e-6 }, { 0.4, 2, 3000, 0.02, 2e-6 },
		{ 1.6, 2, 0, 0, 2e-6 }, { 0.7, 2, 3000, -0.01, 2e-6 },
		{ 0.6, 1, 2000, 0.3, 2e-7 }, { 0.6, 1, 2000, 0.3, 2e-5 },
		{ 2, 0.5, 500, 0.1, 1e-6 }, { 0.6, 1, 2000, 0.05, -3e-6 },
		{ 1, 1, 5000, 0.2, 3e-7 }, { 0.5, 1, 0, 0.3, 1e-6 },
		{ 1.5, 1, 100, -0.5, 5e-7 }, { 0.8, 1, 300, 0.05, 1.1e-6 },
		{ 0.8, 1, 3000, 0.2, 1.57e-6 }, { 0.8, 1, 3000, 0.05, 2.36e-7 }
	};
	static struct annulus a;
	struct annulus_state st;
	double p0, C0, ps, q, h, rm, ts, e[11], es[11];
	int f, k, ntype[5] = { 0 };

	for (f = 0; f < (int)(sizeof(fl) / sizeof(fl[0])); f++) {
		a.n = fl[f][0];
		a.K = fl[f][1];
		a.tau_y = fl[f][2];
		a.U = fl[f][3];
		a.ro = 0.01;
		for (k = 6; k <= 10; k += 4) {
			a.ri = a.ro * (1 - 0.5 * pow(2, -k));
			h = a.ro - a.ri;
			rm = 0.5 * (a.ri + a.ro);
			q = fl[f][4] * h / 5e-4 * rm / a.ro;
			CHECK(annulus_dpdx(&a, q, &st) == SLIT_OK);
			CHECK(annulus_start(&a, q, &p0, &C0, &ps) == SLIT_OK);
			ntype[st.type]++;
			ts = fmax(fabs(st.tau_wi), fabs(st.tau_wo));
			e[k] = fmax(fabs(p0 - st.dpdx) * h, fabs((p0 * rm / 2 -
			    C0 / rm) - (st.dpdx * rm / 2 - st.C / rm))) / ts;
			es[k] = fabs(ps - st.dpdx) * h / ts;
		}
		CHECK_MSG(e[10] <= e[6] / 40 + 1e-13, "fluid %d: %g after %g",
		    f, e[10], e[6]);
		if (a.U != 0)
			CHECK_MSG(es[10] >= es[6] / 20 &&
			    e[10] <= 1e-3 * es[10], "fluid %d: the slit's %g "
			    "after %g", f, es[10], es[6]);
	}
	CHECK(ntype[1] && ntype[2] && ntype[3] && ntype[4]);
}

/* ---- independent integration of the annulus profile -------------- */

static long double Pt, Ct, TYt, Kt, Nt, ROt;

static long double
tau_t(long double r)
{
	return -Pt * r / 2 + Ct / r;
}

static int
sgn_t(long double r)
{
	long double t = tau_t(r);

	return fabsl(t) <= TYt ? 0 : t > 0 ? 1 : -1;
}

static long double
gam_t(long double r)
{
	long double t = tau_t(r), e = fabsl(t) - TYt, F;

	if (e <= 0)
		return 0;
	F = powl(e / Kt, 1 / Nt);
	return t > 0 ? F : -F;
}

/* tanh-sinh, step 1/32, k from -TS_K to TS_K: node k on [a, b], *x and
 * its weight *w; 0 where it rounds onto an end */
#define TS_K	192
static int
ts_node(int k, long double a, long double b, long double *x,
    long double *w)
{
	long double h = 1.0L / 32, t = k * h, u = PIL / 2 * sinhl(t);

	*x = (a + b) / 2 + (b - a) / 2 * tanhl(u);
	*w = PIL / 2 * coshl(t) / (coshl(u) * coshl(u)) * (b - a) / 2 * h;
	return *x > a && *x < b;
}

/* tanh-sinh over [a, b]: integrals of gamma, (ro^2 - r^2) gamma, |gamma| */
static void
tanh_sinh(long double a, long double b, long double *I0, long double *J,
    long double *S)
{
	long double w, r, g;
	int k;

	for (k = -TS_K; k <= TS_K; k++) {
		if (!ts_node(k, a, b, &r, &w))
			continue;
		g = gam_t(r);
		*I0 += w * g;
		*J += w * g * (ROt * ROt - r * r);
		*S += w * fabsl(g);
	}
}

/* where sgn_t changes in [lo, hi], by 100 halvings: the midpoint moves
 * to the low end where sgn_t is s (at_lo) or is not s (!at_lo) */
static long double
bisect_t(long double lo, long double hi, int s, int at_lo)
{
	long double m;
	int q;

	for (q = 0; q < 100; q++) {
		m = (lo + hi) / 2;
		if ((sgn_t(m) == s) == at_lo)
			lo = m;
		else
			hi = m;
	}
	return (lo + hi) / 2;
}

/* u(ro) - 0 and Q from p' and C alone */
static void
integrate(const struct annulus *a, long double p, long double C,
    long double *uro, long double *Q, long double *S)
{
	long double bp[16], lo, hi, l2, h2, m1, m2, z, r1, I0 = 0, J = 0;
	int nb = 0, M = 1000, j, q, prev, cur;

	Pt = p;
	Ct = C;
	TYt = a->tau_y;
	Kt = a->K;
	Nt = a->n;
	ROt = a->ro;
	*S = 0;
	bp[nb++] = a->ri;
	prev = sgn_t(a->ri);
	for (j = 1; j <= M; j++) {
		r1 = a->ri + (a->ro - (long double)a->ri) * j / M;
		cur = sgn_t(r1);
		if (cur != prev && nb < 12) {
			lo = a->ri + (a->ro - (long double)a->ri) * (j - 1) / M;
			hi = r1;
			if (prev * cur == -1) {
				/* a plug inside the cell: split at the least
				 * |tau| */
				l2 = lo;
				h2 = hi;
				for (q = 0; q < 200; q++) {
					m1 = l2 + (h2 - l2) / 3;
					m2 = h2 - (h2 - l2) / 3;
					if (fabsl(tau_t(m1)) < fabsl(tau_t(m2)))
						h2 = m2;
					else
						l2 = m1;
				}
				z = (l2 + h2) / 2;
				bp[nb++] = bisect_t(lo, z, prev, 1);
				lo = z;
			}
			bp[nb++] = bisect_t(lo, hi, cur, 0);
		}
		prev = cur;
	}
	/* the least |tau| where p' and C have opposite signs (|tau| = |p'|r/2
	 * + |C|/r, least at r^2 = 2|C/p'|): a shear rate that nearly
	 * vanishes there, with no plug, is a near singularity between the
	 * breakpoints above */
	if (p * C < 0 && nb < 15) {
		z = sqrtl(-2 * C / p);
		if (z > bp[0] && z < a->ro) {
			for (j = 0; j < nb && bp[j] < z; j++)
				;
			memmove(bp + j + 1, bp + j, (size_t)(nb - j) *
			    sizeof(bp[0]));
			bp[j] = z;
			nb++;
		}
	}
	bp[nb++] = a->ro;
	/* pieces far longer than their distance from the axis (the 1/r of
	 * the stress) in geometric steps */
	for (j = 0; j + 1 < nb; j++)
		for (lo = bp[j]; lo < bp[j + 1]; lo = hi) {
			hi = 4 * lo < bp[j + 1] ? 4 * lo : bp[j + 1];
			tanh_sinh(lo, hi, &I0, &J, S);
		}
	*uro = a->U + I0;
	*Q = PIL * (((long double)a->ro - a->ri) * ((long double)a->ro +
	    a->ri) * a->U + J);
}

/*
 * Random annuli of every type against integrate(): the Herschel-Bulkley
 * fluid, a fifth of them Bingham (mode 0); then with half of them at the
 * extremes, near a change of type (a thin sheared layer or a thin plug)
 * or in a thin or a thick annulus: Herschel-Bulkley (mode 1), and the
 * Bingham fluid alone (mode 2), whose integrals annulus.c takes in closed
 * form; last nearly plastic fluids, n 0.05 to 0.1, most dragged by a
 * sliding wall (mode 3), where p' can be 1e3 times the slit's and the
 * nested route's first step once landed 1e6 times beyond it.
 */
/* an annulus's fluid, geometry and wall speed */
static void
ann_set(struct annulus *a, double n, double ri, double ro, double K,
    double tau_y, double U)
{
	a->n = n;
	a->ri = ri;
	a->ro = ro;
	a->K = K;
	a->tau_y = tau_y;
	a->U = U;
}

/*
 * The rounding scale r of an integral I at the state st (annulus.c's
 * fn()): |dI/dp' p'| + |dI/dC C| from I at p'(1 + 1e-9) and C(1 + 1e-9),
 * and the bound on tau_y's term (0 where p' C = 0: not measured).
 */
static double
round_scale(const struct annulus *a, const struct annulus_state *st,
    long double I, long double Ip, long double IC)
{
	double dp = (double)(fabsl(Ip - I) * 1e9L),
	    dc = (double)(fabsl(IC - I) * 1e9L);

	return dp + dc + (st->dpdx * st->C != 0 ? a->tau_y * sqrt(2 * dp *
	    dc / fabs(st->dpdx * st->C)) : 0);
}

/*
 * One annulus of test_independent() against integrate(); emax[0] the
 * largest relative residual, emax[1] the largest fraction of its bound.
 * annulus_dpdx() verifies u(ro) = 0 and the flow (flow2.h) to 1e-12 of
 * s + FLOW2_ROUND r: s1 = |U| + the integral of |gamma| (S here), s2 =
 * |Q| + pi ((ro^2 - ri^2) |U| + the integral of (ro^2 - r^2) |gamma|),
 * at most pi (ro^2 - ri^2) (|U| + S), and r the rounding of the stress,
 * |dI/dp' p'| + |dI/dC C| + tau_y sqrt(2 |dI/dp'| |dI/dC|) (annulus.c's
 * fn()), measured here by integrating again at p'(1 + 1e-9) and
 * C (1 + 1e-9).  So eu <= 1e-12 + 64 eps r1/(|U| + S), and eq, against
 * the bound of s2, <= 1e-12 + 64 eps r2/s2.  That is erflow(1) BUGS's
 * limits: a drag flow is fixed only to 1e-12 of the drag (s2), and a
 * sheared layer within a fraction of a pascal of the yield at n near 0.05
 * (r) to far less than that.  Over CHECK_SEED 0 to 32 the largest
 * residual was 0.64 of its bound (mode 3; 0.13, 0.47, 0.033 in modes 0
 * to 2).
 */
static void
independent_one(struct annulus *a, double Q, int *ntype, double *emax)
{
	struct annulus_state st;
	long double uro, Qi, S, u2, Q2, S2, u3, Q3;
	double eu, eq, tol, kap, u, tau, g, s2;
	int r;

	r = annulus_dpdx(a, Q, &st);
	CHECK(r == SLIT_OK);
	if (r != SLIT_OK)
		return;
	ntype[st.type]++;
	integrate(a, st.dpdx, st.C, &uro, &Qi, &S);
	/* the conditioning: how much the rounding of p' and C alone
	 * moves the integrals */
	integrate(a, st.dpdx * (1 + 1e-9L), st.C, &u2, &Q2, &S2);
	integrate(a, st.dpdx, st.C * (1 + 1e-9L), &u3, &Q3, &S2);
	kap = round_scale(a, &st, uro, u2, u3);
	tol = 1e-12 + 64 * DBL_EPSILON * kap / (fabs(a->U) + (double)S);
	eu = (double)(fabsl(uro) / (fabs(a->U) + S));
	CHECK_MSG(eu <= tol, "u(ro) %g, %g of the bound, type %d, n %g", eu,
	    eu / tol, st.type, a->n);
	if (eu / tol > emax[1])
		emax[1] = eu / tol;
	kap = round_scale(a, &st, Qi, Q2, Q3);
	s2 = fabs(Q) + PI * (a->ro - a->ri) * (a->ro + a->ri) * (fabs(a->U) +
	    (double)S);
	tol = 1e-12 + 64 * DBL_EPSILON * kap / s2;
	eq = (double)(fabsl(Qi - Q) / s2);
	CHECK_MSG(eq <= tol, "Q %g, %g of the bound, type %d, n %g", eq,
	    eq / tol, st.type, a->n);
	if (eq / tol > emax[1])
		emax[1] = eq / tol;
	if (eu > emax[0])
		emax[0] = eu;
	if (eq > emax[0])
		emax[0] = eq;
	/* the profile of the library against the walls and the law */
	annulus_profile_at(a, &st, a->ri, &u, &tau, &g);
	CHECK_NEAR(u, a->U, 1e-12);
	CHECK_NEAR(tau, st.tau_wi, 1e-12);
	annulus_profile_at(a, &st, a->ro, &u, &tau, &g);
	CHECK(fabs(u) <= 1e-9 * (fabs(a->U) + (double)S / (a->ro - a->ri)
	    * (a->ro - a->ri)));
	CHECK_NEAR(-tau, st.tau_wo, 1e-12);
	/* the law, to the rounding of |tau| - tau_y */
	Pt = st.dpdx;
	Ct = st.C;
	annulus_profile_at(a, &st, 0.7 * a->ri + 0.3 * a->ro, &u, &tau,
	    &g);
	kap = fabs(tau) - a->tau_y > 0 ? (fabs(0.5 * st.dpdx * (0.7 *
	    a->ri + 0.3 * a->ro)) + fabs(st.C / (0.7 * a->ri + 0.3 *
	    a->ro)) + a->tau_y) / (fabs(tau) - a->tau_y) / a->n : 0;
	CHECK_NEAR(g, (double)gam_t(0.7 * a->ri + 0.3 * a->ro),
	    (1e-13 + 8 * DBL_EPSILON * kap) * fabs(g));
}

static void
test_independent(int mode)
{
	/* the least common types, a plug on the sliding wall (pmw) and one
	 * on the fixed wall (pfw; the draws of modes 1 and 3 missed it for
	 * 7 of CHECK_SEED 1 to 32), at least once in each set however the
	 * draws fall: HB, Bingham, nearly plastic */
	static const double pfw[3][7] = {	/* Q, U, tau_y, K, ri, ro, n */
		{ 6.6772678976629502e-06, 0.10073311406403392,
		    3377.5706245589722, 0.46360065282464902,
		    0.0095187801140674769, 0.015920123876544214,
		    1.9516147155656562 },
		{ 4.489733442933628e-06, 0.12845063530985001,
		    4538.2206422535937, 0.58484703683725958,
		    0.017713894740624334, 0.019469329852994911, 1 },
		{ 1.6298963598789961e-07, 0.0095439786775198283,
		    732.31871310469205, 0.50845380427957276,
		    0.041372736176457231, 0.043747603747797702,
		    0.086827712855069836 },
	};
	static const double pmw[3][7] = {	/* Q, U, tau_y, K, ri, ro, n */
		{ 3.5518669224966839e-05, 0.11502482269658933,
		    3691.0002649254166, 0.77897150593296227,
		    0.043761032326518658, 0.045376422293659499,
		    1.6010276374411898 },
		{ -8.6660591873652886e-05, -0.2047622114162716,
		    4637.1695234613353, 0.37084329912478259,
		    0.003758039595683208, 0.012476570670249206, 1 },
		{ 1.5086637140754518e-05, 0.075749289158614966,
		    4972.8585057765522, 1.0890370242106902,
		    0.020721125869366516, 0.022206404156613353,
		    0.089136777417332308 },
	};
	static struct annulus a;
	const double *t;
	double Q, emax[2] = { 0, 0 };
	int i, j, ntype[5] = { 0 };

	for (i = 0; i < (mode == 2 ? 1000 : mode == 3 ? 300 : 400); i++) {
		a.ro = 0.005 + 0.05 * check_urand();
		a.ri = a.ro * (0.05 + 0.94 * check_urand());
		a.K = 0.01 + 2 * check_urand();
		a.n = mode == 2 || (mode < 3 && i % 5 == 0) ? 1 : mode == 3 ?
		    0.05 + 0.05 * check_urand() : 0.2 + 1.8 * check_urand();
		a.tau_y = check_urand() < 0.15 ? 0 : 5000 * check_urand();
		a.U = check_urand() < (mode == 3 ? 0 : 0.3) ? 0 :
		    (check_urand() - 0.5) * (check_urand() < 0.5 ? 0.02 : 0.4);
		if (mode == 3)
			/* a sliding wall, or fixed walls for every third */
			a.U = i % 3 == 2 ? 0 : a.U != 0 ? a.U : 0.1;
		Q = rand_Q(4);
		if ((mode == 1 || mode == 2) && i % 2 == 0) {
			/* the extremes: a tiny flow (a thin sheared layer
			 * beside a wide plug), a huge one (a thin plug), a
			 * thin or a thick annulus */
			if (i % 8 == 0)
				Q *= 1e-6;
			else if (i % 8 == 2)
				Q *= 1e4;
			else if (i % 8 == 4)
				a.ri = a.ro * (1 - 1e-3 * check_urand());
			else
				a.ri = a.ro * 1e-4 * (0.01 + check_urand());
		}
		independent_one(&a, Q, ntype, emax);
	}
	i = mode == 2 ? 1 : mode == 3 ? 2 : 0;
	for (j = 0; j < 2; j++) {
		t = j ? pfw[i] : pmw[i];
		ann_set(&a, t[6], t[4], t[5], t[3], t[2], t[1]);
		independent_one(&a, t[0], ntype, emax);
	}
	CHECK(ntype[1] && ntype[2] && ntype[3] && (mode == 3 ||
	    ntype[4]));
	printf("annulus, %s, independent integration: largest relative "
	    "residual %.2g, %.2g of its bound (types %d %d %d %d)\n",
	    mode == 0 ? "Herschel-Bulkley and Bingham" : mode == 1 ?
	    "Herschel-Bulkley at the extremes" : mode == 2 ? "Bingham at the "
	    "extremes" : "n 0.05 to 0.1", emax[0], emax[1], ntype[1],
	    ntype[2], ntype[3], ntype[4]);
}

/* ---- the slit near the yield, against an independent integration -- */

static long double Ps, T0s, TYs, Ks, Ns;

static long double
gam_s(long double y)
{
	long double t = T0s - Ps * y, e = fabsl(t) - TYs, F;

	if (e <= 0)
		return 0;
	F = powl(e / Ks, 1 / Ns);
	return t > 0 ? F : -F;
}

/* u(h) and Q/b, and the integral of |gamma|, by tanh-sinh in y over the
 * pieces between the yield surfaces of the stress t0 - p'y */
static void
slit_integrate(long double p, long double t0, const struct hb_slit *s,
    long double *uh, long double *q, long double *S)
{
	long double bp[4], w, y, g, tmp;
	int nb = 0, j, k;

	Ps = p;
	T0s = t0;
	TYs = s->tau_y;
	Ks = s->K;
	Ns = s->n;
	bp[nb++] = 0;
	if (p != 0)
		for (j = -1; j <= 1; j += 2) {
			y = (t0 + j * (long double)s->tau_y) / p;
			if (y > 0 && y < s->h)
				bp[nb++] = y;
		}
	if (nb == 3 && bp[1] > bp[2]) {
		tmp = bp[1];
		bp[1] = bp[2];
		bp[2] = tmp;
	}
	bp[nb++] = s->h;
	*uh = *q = *S = 0;
	for (j = 0; j + 1 < nb; j++)
		for (k = -TS_K; k <= TS_K; k++) {
			if (!ts_node(k, bp[j], bp[j + 1], &y, &w))
				continue;
			g = gam_s(y);
			*uh += w * g;
			*q += w * g * (s->h - y);
			*S += w * fabsl(g);
		}
}

/*
 * Sliding-wall slits whose stress is within a hair of the yield over
 * much of the gap (a tiny p', a small U), n from 0.05 to 30: the flow is
 * then fixed by a stress excess of a few roundings of the stress itself,
 * and the solution must satisfy the two conditions, integrated
 * independently, within 1e-12 of their terms or 128 roundings of the
 * stress (twice the library's claim, FLOW2_ROUND; the sensitivity to a
 * rounding of tau(0) and of p' by this test's own differences), and a
 * sliding wall never gives a plug across the gap.  The old scale took
 * 1e-12 of that sensitivity instead: an n = 3 flow whose velocity
 * condition was 47 % off passed, and one here came out as no flow.  For
 * n > 1 the bound is as loose as the library's estimate (the slope of
 * the flow curve, unbounded at the yield; erflow(1) BUGS): it lets an
 * n = 30 flow 0.79 off through here, so the cases at the end are checked
 * against an independent solution instead.
 */
static void
test_hb_near_yield(void)
{
	static const double ns[] = { 0.05, 0.5, 3, 30 };
	struct hb_slit s;
	struct hb_state st;
	long double uh, q, S, S2, u2, q2, u3, q3, d0, dp;
	double Q, eu, eq, ku, kq, emax = 0;
	int i, j, r, bad = 0;

	for (j = 0; j < 4; j++)
		for (i = 0; i < 300; i++) {
			s.n = ns[j];
			Q = (check_urand() < 0.8 ? 1 : -1) * pow(10, -9 + 6 *
			    check_urand());
			s.U = (check_urand() - 0.5) * pow(10, -3 + 3 *
			    check_urand());
			s.tau_y = check_urand() < 0.2 ? 0 : pow(10, -1 + 5 *
			    check_urand());
			s.K = pow(10, -2 + 3 * check_urand());
			s.h = pow(10, -4 + 2 * check_urand());
			s.b = 0.1;
			if (i == 0 && j == 2) {
				/* the 47 % of the old scale */
				Q = 1.36335e-08;
				s.U = 1.91857e-05;
				s.tau_y = 5538.94;
				s.K = 0.05248;
				s.h = 0.00927578;
			}
			r = hb_dpdx(&s, Q, &st);
			if (r != SLIT_OK) {
				bad++;
				continue;
			}
			/* a wall that slides shears the fluid: never a
			 * plug across the gap */
			CHECK_MSG(st.type != SLIT_NO_FLOW, "no flow at U %g "
			    "(n %g, tau_y %.17g, Q %.17g)", s.U, s.n, s.tau_y,
			    Q);
			if (st.type == SLIT_NO_FLOW)
				continue;
			slit_integrate(st.dpdx, st.tau_w0, &s, &uh, &q, &S);
			d0 = 1e-15L * (fabs(st.tau_w0) + s.tau_y);
			dp = 1e-15L * fabs(st.dpdx);
			slit_integrate(st.dpdx, st.tau_w0 + d0, &s, &u2, &q2, &S2);
			slit_integrate(st.dpdx + dp, st.tau_w0, &s, &u3, &q3, &S2);
			/* the change that one rounding makes, over 1e-15 */
			ku = (double)((fabsl(u2 - uh) + fabsl(u3 - uh)) *
			    (DBL_EPSILON / 1e-15L));
			kq = (double)((fabsl(q2 - q) + fabsl(q3 - q)) * s.b *
			    (DBL_EPSILON / 1e-15L));
			eu = (double)fabsl(uh - s.U);
			eq = (double)fabsl(s.b * q - Q);
			CHECK_MSG(eu <= 1e-12 * (fabs(s.U) + (double)S) + 128 *
			    ku, "u(h) off by %g of U %g (n %g, U %.17g, tau_y "
			    "%.17g, K %.17g, h %.17g, Q %.17g)", eu, s.U, s.n,
			    s.U, s.tau_y, s.K, s.h, Q);
			CHECK_MSG(eq <= 1e-12 * (fabs(Q) + 0.5 * s.b * s.h *
			    fabs(s.U) + s.b * (double)S * s.h) + 128 * kq,
			    "Q off by %g of %g (n %g)", eq, Q, s.n);
			eu /= fabs(s.U) + (double)S;
			if (eu > emax)
				emax = eu;
		}
	/* (a few flows at n = 30 may find no solution: refused, not
	 * wrong) */
	CHECK(bad <= 12);
	/*
	 * A review's cases, against p' solved at 40 digits (mpmath's
	 * findroot on the profile integrated by quadrature; for the tiny
	 * fixed-wall flow, the closed form): a sliding wall at n = 30 that
	 * came out as no flow, one whose start (a Bingham viscosity of
	 * 1e175) led nowhere, and a flow of 1.6e-222 m^3/s, p' the yield's
	 * to every digit, that came out at half of it.  (p'h of the first
	 * is 3e-6 Pa against a stress of 1.47 Pa: p' is fixed to 1e-10 at
	 * best, and to 64 roundings 1e-7.)
	 */
	{
		static const double c[3][8] = {
			{ 1.447859035688402e-08, 0.00041395423040540018,
			    1.4685560877777102, 3.4504473263073279, 30,
			    0.002660701745458482, -0.0011539838231609397,
			    1e-7 },
			{ 2.3583094364600341e-09, -0.00038916556395498408,
			    1.2878219597648763, 5.8264969519749226, 30,
			    0.0045273907995007565, 640.72872319171524, 1e-12 },
			{ -1.6073495673386072e-222, 0, 0.033913502109776131,
			    320.81869256747314, 0.1, 0.0052371956895828379,
			    -12.951015818344367, 1e-14 },
		};

		for (i = 0; i < 3; i++) {
			s.U = c[i][1];
			s.tau_y = c[i][2];
			s.K = c[i][3];
			s.n = c[i][4];
			s.h = c[i][5];
			s.b = i == 2 ? 0.027880087150456447 : 0.1;
			CHECK(hb_dpdx(&s, c[i][0], &st) == SLIT_OK);
			CHECK_NEAR(st.dpdx / c[i][6], 1, c[i][7]);
		}
	}
	printf("hb slit near the yield, n 0.05 to 30, independent integration: "
	    "u(h) within %.2g of its terms, %d not solved\n", emax, bad);
}

/*
 * Thick annuli of nearly plastic fluids with fixed walls, where the
 * residual's scale, tau_y sqrt(2 |dI/dp'| |dI/dC|), overflowed and made
 * every residual 0: p' = 1e12 was accepted (the flow of the solution
 * against the independent integration).
 */
static void
test_scale_overflow(void)
{
	static const double cases[][7] = {	/* Q, U, tau_y, K, n, ri, ro */
		{ 0.000993424, 0, 4141.71, 1.463, 0.05583, 0.0011072,
		  0.0108612 },
		{ 7.68431e-05, 0, 4809.56, 0.1516, 0.05808, 0.00118954,
		  0.0133535 },
		{ 1.96618e-07, 0, 4406.69, 1.158, 0.05547, 0.00374748,
		  0.044771 },
	};
	static struct annulus a;
	struct annulus_state st;
	long double uro, Qi, S;
	size_t i;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		ann_set(&a, cases[i][4], cases[i][5],
	    cases[i][6], cases[i][3],
	    cases[i][2], cases[i][1]);
		if (annulus_dpdx(&a, cases[i][0], &st) != SLIT_OK) {
			CHECK_MSG(0, "case %zu: no solution", i);
			continue;
		}
		integrate(&a, st.dpdx, st.C, &uro, &Qi, &S);
		CHECK_MSG(fabsl(Qi / cases[i][0] - 1) < 1e-9 && fabsl(uro) <
		    1e-9L * S, "case %zu: p' %g, Q %Lg of %g, u(ro) %Lg",
		    i, st.dpdx, Qi, cases[i][0], uro);
	}
}

/*
 * An inverse's value fits when the forward solve with it gives the same
 * p' back.  With a sliding wall two yield stresses (or consistencies) can
 * fit one (Q, p'): then SLIT_ENOTUNIQUE and the least of them.
 */
static int
fits(struct annulus *w, double Q, double dpdx)
{
	struct annulus_state st;

	return annulus_dpdx(w, Q, &st) == SLIT_OK && fabs(st.dpdx / dpdx -
	    1) <= 1e-6;
}

/* an inverse's answer x for the true value want: within 1e-6 of it, or
 * not unique (only with a sliding wall, U != 0), counted in *nmult */
static void
check_solved(int r, double x, double want, const char *what, double U,
    int *nmult)
{
	if (r == SLIT_OK)
		CHECK_MSG(fabs(x / want - 1) < 1e-6, "%s %g for %g", what, x,
		    want);
	else {
		CHECK(r == SLIT_ENOTUNIQUE && U != 0);
		(*nmult)++;
	}
}

static void
test_roundtrips(void)
{
	static struct annulus a, w;
	struct annulus_state st, st2;
	double Q, x, d, emax = 0;
	int i, r, nt = 0, nk = 0, nmult = 0;

	for (i = 0; i < 600; i++) {
		a.ro = 0.005 + 0.05 * check_urand();
		a.ri = a.ro * (0.3 + 0.69 * check_urand());
		a.K = 0.01 + 2 * check_urand();
		a.n = i % 3 == 0 ? 1 : 0.3 + 1.5 * check_urand();
		a.tau_y = check_urand() < 0.1 ? 0 : 5000 * check_urand();
		a.U = check_urand() < 0.4 ? 0 : (check_urand() - 0.5) * 0.05;
		Q = rand_Q(3);
		CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
		CHECK(annulus_solve_Q(&a, st.dpdx, &x, &st2) == SLIT_OK);
		d = fabs(x - Q) / (fabs(Q) + PI * (a.ro - a.ri) * (a.ro +
		    a.ri) * fabs(a.U));
		CHECK_MSG(d <= 1e-8, "Q back %g", d);
		if (d > emax)
			emax = d;
		CHECK(st2.type == st.type);
		if (a.tau_y > 100) {
			w = a;
			r = annulus_solve_tau_y(&w, Q, st.dpdx, &x, &st2);
			check_solved(r, x, a.tau_y, "tau_y", a.U, &nmult);
			w.tau_y = x;
			CHECK(fits(&w, Q, st.dpdx));
			nt++;
		}
		w = a;
		r = annulus_solve_K(&w, Q, st.dpdx, &x, &st2);
		check_solved(r, x, a.K, "K", a.U, &nmult);
		w.K = x;
		CHECK(fits(&w, Q, st.dpdx));
		nk++;
	}
	/*
	 * n = 0.32 with a sliding wall: below K ~ 1e-8 the flow at a fixed
	 * p' is the rounding's (shear rates of 1e40 /s), and it crossed Q
	 * at K = 2.7e-15; only the true K fits
	 */
	ann_set(&a, 0.32254104953533524, 0.048659093032469916,
	    0.053638353169868584, 1.342587111218591,
	    4766.8393768064461, 0.021534025939536669);
	Q = 4.1223064551637425e-07;
	CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
	w = a;
	CHECK(annulus_solve_K(&w, Q, st.dpdx, &x, &st2) == SLIT_OK);
	CHECK_NEAR(x, a.K, 1e-9);
	/*
	 * Q(K) - Q at this p' rises above zero only for K in about
	 * (0.97, 1.8), between two points of the scan's grid (factors of
	 * 4): both roots are found, the least is the true one.  And tau_y
	 * likewise between two points of its grid (factors of 2).
	 */
	ann_set(&a, 0.35481058664378273, 0.027893046673645956,
	    0.051473431981389144, 0.96871502391934161,
	    725.87295469170101, -0.021338798732654565);
	Q = -2.0508976459639834e-05;
	CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
	w = a;
	CHECK(annulus_solve_K(&w, Q, st.dpdx, &x, &st2) == SLIT_ENOTUNIQUE);
	CHECK_NEAR(x, a.K, 1e-9);
	ann_set(&a, 1.4248104697208899, 0.022658955569752972,
	    0.026972466177294249, 1.1759837044617085,
	    712.52334197634991, 0.020064469866950287);
	Q = 7.5794376746334251e-07;
	CHECK(annulus_dpdx(&a, Q, &st) == SLIT_OK);
	w = a;
	r = annulus_solve_tau_y(&w, Q, st.dpdx, &x, &st2);
	CHECK(r == SLIT_OK || r == SLIT_ENOTUNIQUE);
	w.tau_y = x;
	CHECK(fits(&w, Q, st.dpdx));
	/* the fixed walls: always one value */
	a.U = 0;
	a.ri = 0.009;
	a.ro = 0.01;
	a.n = 0.6;
	a.K = 1.5;
	a.tau_y = 2000;
	CHECK(annulus_dpdx(&a, 2e-6, &st) == SLIT_OK);
	w = a;
	CHECK(annulus_solve_tau_y(&w, 2e-6, st.dpdx, &x, &st2) == SLIT_OK);
	CHECK_NEAR(x / a.tau_y, 1, 1e-9);
	w = a;
	CHECK(annulus_solve_K(&w, 2e-6, st.dpdx, &x, &st2) == SLIT_OK);
	CHECK_NEAR(x / a.K, 1, 1e-9);
	printf("annulus, round trips: Q within %.2g; tau_y %d, K %d (%d with "
	    "more than one value)\n", emax, nt, nk, nmult);
}

static void
test_refused(void)
{
	static struct annulus a;
	struct annulus_state st;
	struct hb_slit s = { 0, 10, 1, 0.5, 1e-3, 0.05 };
	struct hb_state hst;

	a.ri = 0.01;
	a.ro = 0.01;
	a.K = 1;
	a.n = 1;
	CHECK(annulus_dpdx(&a, 1e-6, &st) == SLIT_EDOMAIN);
	a.ro = 0.005;
	CHECK(annulus_check(&a) == SLIT_EDOMAIN);
	a.ro = 0.02;
	CHECK(annulus_check(&a) == SLIT_OK);
	a.n = 0;
	CHECK(annulus_dpdx(&a, 1e-6, &st) == SLIT_EDOMAIN);
	a.n = -1;
	CHECK(annulus_check(&a) == SLIT_EDOMAIN);
	a.n = 0.9999 * ANN_NMIN;	/* a nearly plastic fluid */
	CHECK(annulus_check(&a) == SLIT_EDOMAIN);
	a.n = ANN_NMIN;
	CHECK(annulus_check(&a) == SLIT_OK);
	a.n = 1;
	a.K = 0;
	CHECK(annulus_check(&a) == SLIT_EDOMAIN);
	a.K = 1;
	a.tau_y = -1;
	CHECK(annulus_check(&a) == SLIT_EDOMAIN);
	a.tau_y = NAN;
	CHECK(annulus_check(&a) == SLIT_EDOMAIN);
	CHECK(hb_dpdx(&s, 1e-6, &hst) == SLIT_OK);
	s.n = 0;
	CHECK(hb_dpdx(&s, 1e-6, &hst) == SLIT_EDOMAIN);
	s.n = 0.5;
	s.K = -1;
	CHECK(hb_check(&s) == SLIT_EDOMAIN);
	s.K = 1;
	CHECK(hb_dpdx(&s, INFINITY, &hst) == SLIT_EDOMAIN);
	/* no flow */
	a.tau_y = 100;
	a.U = 0;
	CHECK(annulus_dpdx(&a, 0, &st) == SLIT_OK);
	CHECK(st.type == SLIT_NO_FLOW && isnan(st.dpdx));
	a.tau_y = 0;
	CHECK(annulus_dpdx(&a, 0, &st) == SLIT_OK);
	CHECK(st.type == SLIT_NO_FLOW && st.dpdx == 0);
}

static void
test_misc(void)
{
	double x;

	/* hb_e1, hb_e2, hb_tb against their definitions at moderate x */
	for (x = 0.01; x <= 1; x += 0.07) {
		CHECK_NEAR(hb_e1(2.5, x), 1 - pow(1 - x, 2.5), 1e-14);
		CHECK_NEAR(hb_e2(2.5, x), 2.5 * x - (1 - pow(1 - x, 2.5)),
		    1e-12);
		CHECK_NEAR(hb_tb(0.5, x), (1 - pow(1 - x, 1.5)) / 1.5 -
		    (1 - pow(1 - x, 2.5)) / 2.5, 1e-12);
	}
	/* small x: the leading terms */
	CHECK_REL(hb_e2(3, 1e-9), 3 * 1e-18, 1e-8);
	CHECK_REL(hb_tb(2, 1e-9), 0.5e-18, 1e-8);
	CHECK(hb_eta_equiv(2, 1, 0) == 2);
	CHECK_NEAR(hb_eta_equiv(2, 0.5, 100), 0.2, 1e-15);
	CHECK(isnan(hb_eta_equiv(2, 0.5, 0)));
}

/* F1 = th^17 - 2^17, the shape of a nearly plastic fluid's velocity
 * condition (n = 1/17) seen from far off, for flow2_solve_th() */
static int
f_pow17(double p, double th, struct flow2_eval *ev, void *arg)
{
	double t16 = pow(th, 16), r17 = pow(2, 17);

	(void)p;
	(void)arg;
	memset(ev, 0, sizeof(*ev));
	ev->F1 = t16 * th - r17;
	ev->s1 = fabs(t16 * th) + r17;
	ev->J[0][1] = 17 * t16;
	return 0;
}

/*
 * flow2_solve_th() from far off a steep root: Newton from the steep side
 * closes only 1/17 of the distance a step, so from 1e17 it needs 630
 * steps.  It once ran its 400 and returned the last point, F1 = 1e99
 * times the root's scale, as the root (so the annulus's --solve Q gave
 * Q = -2.8e72 m^3/s for a flow of 4.5e-12, and --solve K took that for
 * a root); the bisections it now takes find th = 2 to the rounding.
 */
static void
test_flow2_crawl(void)
{
	struct flow2_eval ev;
	double th0[] = { -1e17, -7000, 1e17, 1.9, 1e-300 }, th;
	size_t i;

	for (i = 0; i < sizeof(th0) / sizeof(th0[0]); i++) {
		CHECK(flow2_solve_th(f_pow17, NULL, 0, th0[i], 1, &th, &ev) ==
		    FLOW2_OK);
		CHECK_MSG(fabs(th - 2) <= 4 * DBL_EPSILON, "from %g: th %.17g, "
		    "F1 %g", th0[i], th, ev.F1);
	}
}

/*
 * Flows where the first-order start is no start (a review's cases): a
 * sheared layer just over the yield beside a curvature correction of
 * order stress times h/rm (A, and B, a nearly plastic Bingham fluid, as
 * the Bingham comparison makes one), and thick annuli whose corrected
 * mid-gap stress reaches the inner wall times rm/ri (D, E).  Before the
 * guard A and B came out 0.36 % and 0.05 % off, D and E unsolved.  The
 * expected values are the review's 40-digit mpmath solutions of the
 * profile; E's is a solve at all, to the residual.
 */
static void
test_start_guard(void)
{
	static const double c[][8] = {	/* Q, U, tau_y, K, ri, ro, n, dpdx */
		{ 2.6766243435680633e-15, 0.000113061205893988,
		  14483.296621153628, 0.032758451263914176,
		  0.0093591384010155571, 0.0099980868012253532,
		  0.056518357654236656, -6824003.61842 },
		{ 6.5505188636688394e-09, 6.5434631743742049,
		  2812.5924015895794, 2.0760391681935137e-12,
		  0.069390614729397726, 0.070490160873119351, 1,
		  -532073.15487 },
		{ -1.2103366908732651e-11, -1.5455427044612595,
		  19318.633773638801, 0.0034737222896193483,
		  1.0610358915677755e-09, 3.2525255491703265e-05,
		  0.085223086127216768, -1187878409.8584576 },
		{ 8.3570094789677547e-09, 0.00013438413659357454,
		  21517.750492169904, 0.019035979033006648,
		  4.9441307835256455e-05, 0.66291802965048163,
		  0.061937028534397434, NAN }
	};
	/* A and B are ill-conditioned: a few 1e-8 of p' is what the
	 * residual's 1e-12 fixes */
	static const double tol[] = { 1e-8, 1e-7, 1e-12, 0 };
	static struct annulus a;
	struct annulus_state st;
	int i;

	for (i = 0; i < 4; i++) {
		ann_set(&a, c[i][6], c[i][4], c[i][5], c[i][3], c[i][2],
		    c[i][1]);
		a.rules.c = 0;
		CHECK_MSG(annulus_dpdx(&a, c[i][0], &st) == SLIT_OK, "case %d",
		    i);
		CHECK(annulus_residual(&a, c[i][0], &st) <= 1e-12);
		if (!isnan(c[i][7]))
			CHECK_MSG(fabs(st.dpdx / c[i][7] - 1) <= tol[i],
			    "case %d: %.17g", i, st.dpdx);
	}
}

/*
 * A review's two inverse cases.  A power-law fluid dragged by the inner
 * wall, whose K the scan took through a point with C = -0 and tau_y = 0:
 * the branch point was 0/0 there, every panel split to the depth, and
 * --solve K never returned (K from a 30-digit mpmath integration of the
 * profile).  And fixed walls that hold the material, |p'|(ro - ri)/2 <=
 * tau_y, whose flow came out as 4.7e-52 m^3/s, a plug on a wall, and
 * whose K with Q = 0 as "too large" rather than not determined; then
 * held and flowing annuli at random either side of that force balance.
 */
static void
test_inverse_review(void)
{
	static struct annulus a;
	struct annulus_state st;
	double x, m;
	int i, r, held;

	ann_set(&a, 0.7291015412771662, 0.005, 0.015, 1, 0,
	    0.0052607489612600256);
	r = annulus_solve_K(&a, -0.010945551896743714689,
	    -462527.6670764413, &x, &st);
	CHECK(r == SLIT_OK);
	CHECK_NEAR(x / 2.539952650105126, 1, 1e-9);

	ann_set(&a, 0.3329338285089828, 0.019, 0.028999999999999998,
	    0.27602921402500236, 3841.2037082466404, 0);
	CHECK(annulus_solve_Q(&a, 720682.7869704295, &x, &st) == SLIT_OK);
	CHECK(x == 0 && st.type == SLIT_NO_FLOW);
	CHECK(annulus_solve_K(&a, 0, 720682.7869704295, &x, &st) ==
	    SLIT_ENOTUNIQUE);

	for (i = 0; i < 400; i++) {
		a.ro = 0.005 + 0.05 * check_urand();
		a.ri = a.ro * (0.05 + 0.94 * check_urand());
		a.K = 0.01 + 2 * check_urand();
		a.n = 0.2 + 1.8 * check_urand();
		a.tau_y = 10 + 5000 * check_urand();
		/* |p'| from 0.5 to 0.999999 of the holding limit, or 1.01 to
		 * 2 times it */
		held = i % 2 == 0;
		m = held ? 0.5 + 0.499999 * check_urand() : 1.01 +
		    check_urand();
		m *= (check_urand() < 0.5 ? -1 : 1) * 2 * a.tau_y / (a.ro -
		    a.ri);
		r = annulus_solve_Q(&a, m, &x, &st);
		CHECK(r == SLIT_OK);
		if (held)
			CHECK_MSG(x == 0 && st.type == SLIT_NO_FLOW, "held: Q "
			    "%g, type %d", x, st.type);
		else
			CHECK_MSG(x != 0 && (x > 0) == (m > 0) && st.type !=
			    SLIT_NO_FLOW, "flowing: Q %g, type %d", x,
			    st.type);
	}
	/*
	 * And a slit of other random draws (CHECK_SEED): dragged by its
	 * wall with a plug on it, whose flow moves with tau_y by less than
	 * 1e-12, tau_y came back as 0, unique, from a flow made at 6511.6 Pa
	 * (any tau_y fits to the tolerance: not determined, from 0).
	 */
	{
		struct hb_slit hs = { 0.085257590056461607, 6511.6039574106799,
		    0.94584980377189698, 0.24025606828509252,
		    0.0017692257483655381, 0.23138410901981782 };
		struct hb_state hst;
		double Q = 2.9267482173125082e-05;

		CHECK(hb_dpdx(&hs, Q, &hst) == SLIT_OK);
		r = hb_solve_tau_y(&hs, Q, hst.dpdx, &x, &hst);
		CHECK_MSG(r == SLIT_ENOTUNIQUE || (r == SLIT_OK && fabs(x /
		    6511.6039574106799 - 1) <= 1e-6), "r %d tau_y %g", r, x);
	}
	printf("annulus, the review's inverses: K of a power law dragged, "
	    "held annuli at random; a slit's tau_y not determined\n");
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
	check_seed(0x2545f4914f6cdd1dULL);
	test_quad();
	check_seed(0x2545f4914f6cdd1dULL);
	test_misc();
	test_flow2_crawl();
	check_seed(0x2545f4914f6cdd1dULL);
	test_hb_fixed();
	check_seed(0x564113b9fa341606ULL);
	test_hb_bingham();
	check_seed(0xb2287be6cc9f7f56ULL);
	test_hb_sliding();
	check_seed(0x6326e6cf012017e2ULL);
	test_newtonian();
	check_seed(0xdc1ff2d9f9f281cbULL);
	test_buckingham();
	check_seed(0xdc1ff2d9f9f281cbULL);
	test_thin();
	check_seed(0xdc1ff2d9f9f281cbULL);
	test_start();
	check_seed(0xdc1ff2d9f9f281cbULL);
	test_independent(0);
	check_seed(0xa5b3febc3ae8be8eULL);
	test_roundtrips();
	check_seed(0x9d0651cba694fea9ULL);
	test_refused();
	check_seed(0x9d0651cba694fea9ULL);
	test_independent(1);
	check_seed(0xabe6b176d623dd17ULL);
	test_independent(2);
	check_seed(0x8c57b291daaf3680ULL);
	test_independent(3);
	check_seed(0x658d993d3d7f8c22ULL);
	test_scale_overflow();
	check_seed(0x658d993d3d7f8c22ULL);
	test_hb_fixed_wide();
	check_seed(0x4bfde24ab0a61316ULL);
	test_hb_near_yield();
	check_seed(0xb85f07e79675c989ULL);
	test_hb_wall_plug();
	check_seed(0xd6476480b1a53a22ULL);
	test_start_guard();
	check_seed(0x6a09e667f3bcc909ULL);
	test_inverse_review();
	return check_report(argv[0]);
}
