/*
 * Dense algebra and the control laws: the matrix exponential, Lyapunov
 * and Riccati solutions against closed forms; the laws' invariants along
 * a simulation (commands in [0, vmax], bang-bang laws only 0 or vmax,
 * clipped-optimal on only where (fc - f) f > 0).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "care.h"
#include "check.h"
#include "control.h"
#include "structure.h"

#include "dyke1996.h"

static void
test_expm(void)
{
	/* exp([[0, w], [-w, 0]] t) = [[cos, sin], [-sin, cos]] */
	double a[4] = { 0, 7.5, -7.5, 0 }, e[4], b[9], eb[9], inv[4];
	double d[4] = { 2, 1, 1, 3 };

	CHECK(mat_expm(a, e, 2) == 0);
	CHECK_NEAR(e[0], cos(7.5), 1e-13);
	CHECK_NEAR(e[1], sin(7.5), 1e-13);
	CHECK_NEAR(e[2], -sin(7.5), 1e-13);
	/* a Jordan block: exp([[l, 1, 0], [0, l, 1], [0, 0, l]]) =
	   e^l [[1, 1, 1/2], [0, 1, 1], [0, 0, 1]] */
	memset(b, 0, sizeof(b));
	b[0] = b[4] = b[8] = -0.3;
	b[1] = b[5] = 1;
	CHECK(mat_expm(b, eb, 3) == 0);
	CHECK_NEAR(eb[2], 0.5 * exp(-0.3), 1e-15);
	CHECK_NEAR(eb[1], exp(-0.3), 1e-15);
	CHECK_NEAR(eb[3], 0, 1e-15);
	CHECK(mat_inv(d, inv, 2, NULL) == 0);
	CHECK_NEAR(inv[0], 0.6, 1e-15);
	CHECK_NEAR(inv[1], -0.2, 1e-15);
	d[3] = 0.5;
	CHECK(mat_inv(d, inv, 2, NULL) == -1);	/* singular */
}

static void
test_lyap(void)
{
	/* scalar: p = q / (-2 a) */
	double a = -3, q = 2, p, r, A[4] = { 0, 1, -4, -0.4 }, Q[4] = { 1, 0,
		0, 1 }, P[4];

	CHECK(lyap_solve(&a, &q, &p, 1, &r) == 0);
	CHECK_NEAR(p, 1.0 / 3, 1e-15);
	/* an oscillator, w^2 = 4, 2 z w = 0.4: the closed form
	   p11 = (c^2 + k + k^2)/(2 c k), p12 = 1/(2k), p22 = (1 + k)/(2 c k)
	   for x'' + c x' + k x = 0, Q = I */
	CHECK(lyap_solve(A, Q, P, 2, &r) == 0);
	CHECK_NEAR(P[0], (0.16 + 4 + 16) / (2 * 0.4 * 4), 1e-12);
	CHECK_NEAR(P[1], 1.0 / 8, 1e-12);
	CHECK_NEAR(P[3], 5 / (2 * 0.4 * 4), 1e-12);
	CHECK(r < 1e-13);
	A[3] = 0.1;		/* unstable: no solution */
	CHECK(lyap_solve(A, Q, P, 2, &r) != 0 || r > 1e-6 ||
	    !(P[0] > 0));
}

static void
test_care(void)
{
	/* scalar: x = (a r + sqrt(a^2 r^2 + b^2 q r)) / b^2 */
	double a = 0.5, b = 2, q = 3, r = 0.7, x, g, res;
	/* the double integrator, Q = I, R = 1: X = [[sqrt 3, 1], [1, sqrt 3]],
	   G = [1, sqrt 3] */
	double A[4] = { 0, 1, 0, 0 }, B[2] = { 0, 1 }, Q[4] = { 1, 0, 0, 1 },
	    R = 1, X[4], G[2], N[2] = { 0.2, 0.1 };

	CHECK(care_solve(&a, &b, &q, &r, NULL, 1, 1, &x, &g, &res) == 0);
	CHECK_NEAR(x, (a * r + sqrt(a * a * r * r + b * b * q * r)) / (b * b),
	    1e-14);
	CHECK_NEAR(g, b * x / r, 1e-14);
	CHECK(res < 1e-14);
	CHECK(care_solve(A, B, Q, &R, NULL, 2, 1, X, G, &res) == 0);
	CHECK_NEAR(X[0], sqrt(3), 1e-13);
	CHECK_NEAR(X[1], 1, 1e-13);
	CHECK_NEAR(X[3], sqrt(3), 1e-13);
	CHECK_NEAR(G[0], 1, 1e-13);
	CHECK_NEAR(G[1], sqrt(3), 1e-13);
	CHECK(res < 1e-14);
	/* a cross term N is the same as the shifted problem A - B R^-1 N^T,
	   Q - N R^-1 N^T: check the gain's optimality by the residual */
	CHECK(care_solve(A, B, Q, &R, N, 2, 1, X, G, &res) == 0);
	CHECK(res < 1e-13);
	/* cheap control: the double integrator with R = rho has x12 =
	   sqrt(rho), x22 = sqrt(rho (1 + 2 x12)), x11 = x12 x22 / rho; the
	   sign iteration meets the noise of an ill-conditioned Hamiltonian
	   before its change falls to 1e-12 (it used to fail below 1e-12) */
	{
		static const double rhos[] = { 1e-8, 1e-13, 1e-16 };
		size_t i;

		for (i = 0; i < sizeof(rhos) / sizeof(rhos[0]); i++) {
			double rho = rhos[i], x12 = sqrt(rho), x22 = sqrt(rho *
			    (1 + 2 * x12)), x11 = x12 * x22 / rho;

			CHECK_MSG(care_solve(A, B, Q, &rho, NULL, 2, 1, X, G,
			    &res) == 0, "rho %g: no solution", rho);
			CHECK_MSG(fabs(X[0] / x11 - 1) < 1e-9 && fabs(X[1] /
			    x12 - 1) < 1e-9 && fabs(X[3] / x22 - 1) < 1e-9,
			    "rho %g: X %g %g %g, closed form %g %g %g", rho,
			    X[0], X[1], X[3], x11, x12, x22);
			CHECK_MSG(res < 1e-12, "rho %g: residual %g", rho, res);
		}
	}
	/* scalar with a cross term n: x solves 2 a x - (b x + n)^2 / r
	   + q = 0 */
	{
		double n1 = 0.3, xx, gg;

		CHECK(care_solve(&a, &b, &q, &r, &n1, 1, 1, &xx, &gg, &res) ==
		    0);
		CHECK_NEAR(2 * a * xx - (b * xx + n1) * (b * xx + n1) / r + q,
		    0, 1e-13);
		CHECK(a - b * gg < 0);	/* stabilising */
	}
}

/* the laws along a simulation of the Dyke et al. (1996) model */
static struct structure st;
static struct st_damper dmp;

static void
dyke(void)
{
	static const double K[9] = { 12.0e5, -6.84e5, 0, -6.84e5, 13.7e5,
		-6.84e5, 0, -6.84e5, 6.84e5 };
	static const double C[9] = { 175, -50, 0, -50, 100, -50, 0, -50, 50 };
	int i;

	memset(&st, 0, sizeof(st));
	st.n = 3;
	for (i = 0; i < 3; i++)
		st.M[i * 3 + i] = 98.3;
	memcpy(st.K, K, sizeof(K));
	memcpy(st.C, C, sizeof(C));
	dyke1996_damper(&dmp);
}

static void
test_laws(void)
{
	static const int laws[] = { CTL_OFF, CTL_ON, CTL_CLIPPED, CTL_LYAPUNOV,
		CTL_BANGBANG, CTL_MAXENERGY, CTL_MHF, CTL_SKYHOOK };
	struct st_sim sim;
	struct ctl c;
	size_t l;
	int i, k, bad, nonbinary, on;

	dyke();
	for (l = 0; l < sizeof(laws) / sizeof(laws[0]); l++) {
		CHECK(st_sim_init(&sim, &st, &dmp, 1, 0, 1, 0, ctl_command,
		    &c) == ST_OK);
		ctl_init(&c, laws[l], &sim);
		if (laws[l] == CTL_CLIPPED) {
			/* cheaper control than the default 1e-12 (which the
			   sign iteration's old stop could not reach): the
			   equation solved, and the gain grows as R falls */
			static const double rs[] = { 1e-10, 1e-13, 1e-14,
				1e-16 };
			double gn, last = 0;
			size_t j;

			for (j = 0; j < sizeof(rs) / sizeof(rs[0]); j++) {
				CHECK_MSG(ctl_lqr(&c, &sim, 3, 1, 0, 0, rs[j]) ==
				    0, "LQR R %g: no solution", rs[j]);
				CHECK_MSG(c.resid < 1e-12, "LQR R %g: residual "
				    "%g", rs[j], c.resid);
				for (gn = 0, k = 0; k < 6; k++)
					gn += c.g[k] * c.g[k];
				CHECK_MSG(gn > last, "LQR R %g: |G|^2 %g not "
				    "above %g", rs[j], gn, last);
				last = gn;
			}
			CHECK(ctl_lqr(&c, &sim, 3, 1, 0, 0, 1e-12) == 0);
			CHECK(c.resid < 1e-9);
		}
		if (laws[l] == CTL_LYAPUNOV) {
			CHECK(ctl_lyapunov(&c, &sim, 1, 1) == 0);
			CHECK_MSG(c.resid < 1e-9, "lyapunov residual %g",
			    c.resid);
		}
		c.csky = 2000;
		st_sim_start(&sim, 0, 0);
		bad = nonbinary = on = 0;
		for (i = 1; i <= 2000; i++) {
			double t = i * 0.002, ag = 3 * sin(30 * t) *
			    sin(3.14159 * t / 4), want = -1, fc = 0, f;

			/* what the law must say at this sampling instant */
			f = sim.f[0];
			if (laws[l] == CTL_CLIPPED) {
				for (k = 0; k < 3; k++)
					fc -= c.g[k] * sim.x[k] + c.g[3 + k] *
					    sim.v[k];
				want = (fc - f) * f > 0 ? 2.25 : 0;
			} else if (laws[l] == CTL_MAXENERGY)
				want = f * sim.ddr[0] > 0 ? 2.25 : 0;
			else if (laws[l] == CTL_BANGBANG)
				want = (sim.v[0] + sim.vg) * f > 0 ? 2.25 : 0;
			if (st_sim_advance(&sim, t, ag) != 0)
				break;
			if (!(sim.cmd[0] >= 0 && sim.cmd[0] <= 2.25) ||
			    !(sim.uf[0] >= -1e-12 && sim.uf[0] <= 2.25 + 1e-12))
				bad++;
			if (sim.cmd[0] != 0 && sim.cmd[0] != 2.25)
				nonbinary++;
			if (want >= 0 && sim.cmd[0] != want)
				bad++;
			on += sim.cmd[0] > 0;
		}
		CHECK_MSG(i == 2001, "law %s blew up", ctl_law_names[laws[l]]);
		CHECK_MSG(bad == 0, "law %s: %d bad commands",
		    ctl_law_names[laws[l]], bad);
		CHECK_MSG(nonbinary == 0, "law %s: commands not 0 or vmax",
		    ctl_law_names[laws[l]]);
		/* semi-active laws switch */
		if (laws[l] != CTL_OFF && laws[l] != CTL_ON)
			CHECK_MSG(on > 10 && on < 1990, "law %s: on %d of "
			    "2000", ctl_law_names[laws[l]], on);
		CHECK(c.nviol == 0);
		CHECK(sim.e_dev > 0);
		st_sim_free(&sim);
	}
}

/* the observer: its estimate of x follows the true state (within 5 %: f
 * and a are held over each 2 ms sample, a 0.3 rad step of the 23.6 Hz
 * mode, so the estimate is not exact even without noise), and the
 * clipped law acts on the estimate */
static void
test_observer(void)
{
	struct st_sim sim;
	struct ctl c;
	double err = 0, peak = 0, zh[6], xprev[3];
	int i, k, bad = 0;

	dyke();
	CHECK(st_sim_init(&sim, &st, &dmp, 1, 0, 1, 0, ctl_command, &c) ==
	    ST_OK);
	ctl_init(&c, CTL_CLIPPED, &sim);
	CHECK(ctl_lqr(&c, &sim, 3, 1, 0, 0, 1e-12) == 0);
	CHECK(ctl_kalman(&c, &sim, 25) == 0);
	CHECK_MSG(c.kresid < 1e-12, "Kalman residual %g", c.kresid);
	st_sim_start(&sim, 0, 0);
	for (i = 1; i <= 3000; i++) {
		double t = i * 0.002, ag = 3 * sin(30 * t) *
		    sin(3.14159 * t / 6), fc = 0, f = sim.f[0];

		memcpy(xprev, sim.x, sizeof(xprev));
		if (st_sim_advance(&sim, t, ag) != 0)
			break;
		/* the law saw the estimate at the previous instant: zh
		   now holds it (updated at the start of the call) */
		memcpy(zh, c.zh, sizeof(zh));
		for (k = 0; k < 3; k++)
			fc -= c.g[k] * zh[k] + c.g[3 + k] * zh[3 + k];
		if (sim.cmd[0] != ((fc - f) * f > 0 ? 2.25 : 0))
			bad++;
		if (t > 1)
			for (k = 0; k < 3; k++) {
				peak = fmax(peak, fabs(xprev[k]));
				err = fmax(err, fabs(zh[k] - xprev[k]));
			}
	}
	CHECK(i == 3001);
	printf("observer: largest error %.3g of the peak %.3g\n", err, peak);
	CHECK_MSG(err < 0.05 * peak, "observer error %g of peak %g", err,
	    peak);
	CHECK_MSG(bad == 0, "clipped with observer: %d commands off", bad);
	st_sim_free(&sim);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_expm();
	test_lyap();
	test_care();
	test_laws();
	test_observer();
	return check_report(argv[0]);
}
