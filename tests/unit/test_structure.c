/*
 * The structure and its integrator against independent results
 * (CONTROL.md section 5): closed forms of an SDOF, RK4's h^4, the exact
 * discrete-time solution by the matrix exponential, the Nigam-Jennings
 * recurrence under the El Centro records ($SHARED), the published
 * frequencies of Dyke et al. (1996), the energy balance.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "care.h"
#include "check.h"
#include "structure.h"

#include "dyke1996.h"

#define PI 3.14159265358979323846

static struct structure sdof;

static void
make_sdof(double m, double w, double zeta)
{
	double k = m * w * w, c = 2 * zeta * m * w;

	CHECK(st_shear(&sdof, 1, &m, &k, &c) == ST_OK);
}

/* peak |x| of a simulation along a record (t, ag) */
static double
sim_peak(const struct structure *s, const struct st_damper *d, int m,
    const double *t, const double *ag, size_t n, double h, int floor)
{
	struct st_sim sim;
	double peak = 0;
	size_t i;

	CHECK(st_sim_init(&sim, s, d, m, h, 0, 0, NULL, NULL) == ST_OK);
	st_sim_start(&sim, t[0], ag[0]);
	for (i = 1; i < n; i++) {
		if (st_sim_advance(&sim, t[i], ag[i]) != 0)
			break;
		peak = fmax(peak, fabs(sim.x[floor]));
	}
	CHECK(i == n);
	st_sim_free(&sim);
	return peak;
}

/*
 * Step response from rest under a constant ag = a0 (exactly linear, so no
 * interpolation error):
 *	x = -(a0/w^2) (1 - e^(-zw t) (cos wd t + zeta/sqrt(1-zeta^2) sin wd t))
 */
static double
step_exact(double w, double z, double a0, double t)
{
	double wd = w * sqrt(1 - z * z);

	return -(a0 / (w * w)) * (1 - exp(-z * w * t) * (cos(wd * t) +
	    z / sqrt(1 - z * z) * sin(wd * t)));
}

static double
step_error(double h)
{
	struct st_sim sim;
	double err = 0, w = 2 * PI, z = 0.05;
	int i;

	make_sdof(2, w, z);
	st_sim_init(&sim, &sdof, NULL, 0, h, 0, 0, NULL, NULL);
	st_sim_start(&sim, 0, 1);
	for (i = 1; i <= 75; i++) {
		double t = i * 0.04;

		st_sim_advance(&sim, t, 1);
		err = fmax(err, fabs(sim.x[0] - step_exact(w, z, 1, t)));
	}
	st_sim_free(&sim);
	return err;
}

static void
test_closed_forms(void)
{
	struct st_sim sim;
	double w = 2 * PI * 1.5, z = 0.02, Om = 2 * PI * 1.1, A = 0.7, e1,
	    e2, amp = 0, want, dt = 1e-3;
	int i;

	/* free vibration about the static offset of a step */
	e1 = step_error(0.001);
	CHECK_MSG(e1 < 1e-9 / (w * w), "step error %g", e1);
	/* RK4's error falls as h^4 */
	e1 = step_error(0.02);
	e2 = step_error(0.01);
	CHECK_MSG(e1 / e2 > 13 && e1 / e2 < 19, "h^4: ratio %g", e1 / e2);
	e1 = step_error(0.005);
	CHECK_MSG(e2 / e1 > 13 && e2 / e1 < 19, "h^4: ratio %g", e2 / e1);

	/* harmonic steady state of ag = A sin(Om t):
	   amplitude A / sqrt((w^2 - Om^2)^2 + (2 z w Om)^2) */
	make_sdof(1, w, z);
	st_sim_init(&sim, &sdof, NULL, 0, 0, 0, 0, NULL, NULL);
	st_sim_start(&sim, 0, 0);
	for (i = 1; i <= 110000; i++) {
		double t = i * dt;

		st_sim_advance(&sim, t, A * sin(Om * t));
		if (t > 100)
			amp = fmax(amp, fabs(sim.x[0]));
	}
	st_sim_free(&sim);
	want = A / sqrt(pow(w * w - Om * Om, 2) + pow(2 * z * w * Om, 2));
	CHECK_REL(amp, want, 2e-5);
}

/* K phi = w^2 M phi for two floors of unit mass and stiffness:
 * w^2 = (3 -+ sqrt 5)/2 */
static void
test_modes(void)
{
	struct structure s;
	double m[2] = { 1, 1 }, k[2] = { 1, 1 }, w[3], phi[9], zeta[1] =
	    { 0.05 }, pc[9], t[9];
	static const double K[9] = { 12.0e5, -6.84e5, 0, -6.84e5, 13.7e5,
		-6.84e5, 0, -6.84e5, 6.84e5 };
	int i, j;

	CHECK(st_shear(&s, 2, m, k, NULL) == ST_OK);
	CHECK(s.K[0] == 2 && s.K[1] == -1 && s.K[2] == -1 && s.K[3] == 1);
	CHECK(st_modes(&s, w, phi) == ST_OK);
	CHECK_NEAR(w[0] * w[0], (3 - sqrt(5)) / 2, 1e-14);
	CHECK_NEAR(w[1] * w[1], (3 + sqrt(5)) / 2, 1e-14);
	/* Dyke et al. (1996): 5.46, 15.8, 23.6 Hz (three digits) */
	memset(&s, 0, sizeof(s));
	s.n = 3;
	for (i = 0; i < 3; i++)
		s.M[i * 3 + i] = 98.3;
	memcpy(s.K, K, sizeof(K));
	CHECK(st_modes(&s, w, phi) == ST_OK);
	CHECK_NEAR(w[0] / (2 * PI), 5.46, 0.005 / 5.46);
	CHECK_NEAR(w[1] / (2 * PI), 15.8, 0.05 / 15.8);
	CHECK_NEAR(w[2] / (2 * PI), 23.6, 0.05 / 23.6);
	/* modal damping: phi^T C phi = diag(2 zeta w) */
	CHECK(st_modal_damping(&s, zeta, 1) == ST_OK);
	mat_mul(s.C, phi, t, 3, 3, 3);
	mat_transpose(phi, pc, 3, 3);
	{
		double r[9];

		mat_mul(pc, t, r, 3, 3, 3);
		for (i = 0; i < 3; i++)
			for (j = 0; j < 3; j++)
				CHECK_NEAR(r[i * 3 + j], i == j ? 2 * 0.05 *
				    w[i] : 0, 1e-10 * 2 * w[2]);
	}
	/* a structure that is not positive definite is refused */
	k[1] = -1;
	CHECK(st_shear(&s, 2, m, k, NULL) == ST_ESTIFF);
	k[1] = 1;
	m[0] = 0;
	CHECK(st_shear(&s, 2, m, k, NULL) == ST_EMASS);
}

/* a seeded piecewise-linear record */
static void
record(double *t, double *ag, size_t n, double dt)
{
	unsigned long s = 12345;
	size_t i;

	for (i = 0; i < n; i++) {
		s = s * 6364136223846793005UL + 1442695040888963407UL;
		t[i] = (double)i * dt;
		ag[i] = 3 * ((double)(s >> 11) * 0x1p-53 - 0.5) *
		    sin(PI * (double)i / (double)n);
	}
}

/*
 * 3 stories with a viscous damper on story 2 against the exact solution of
 * the same linear system with ag linear in each step: z(t + dt) from the
 * exponential of the augmented matrix [[A, E, 0], [0, 0, 1], [0, 0, 0]] dt
 * (state z, ag, ag').
 */
static void
test_exact_discrete(void)
{
	struct structure s;
	struct st_damper d;
	struct st_sim sim;
	double m[3] = { 1000, 900, 800 }, k[3] = { 2e6, 1.6e6, 1.2e6 },
	    c[3] = { 2000, 1500, 1000 }, dt = 0.005;
	double A[36], Ag[64], Phi[64], z[8], zn[8], t[400], ag[400];
	double err = 0, peak = 0;
	size_t i, j, l, n = 400;

	CHECK(st_shear(&s, 3, m, k, c) == ST_OK);
	memset(&d, 0, sizeof(d));
	d.kind = SD_VISCOUS;
	d.story = 2;
	d.c = 30000;
	d.vmax = 0;
	d.eta = INFINITY;
	record(t, ag, n, dt);
	CHECK(st_sim_init(&sim, &s, &d, 1, dt / 64, 0, 0, NULL, NULL) ==
	    ST_OK);
	/* A of structure + damper: the damper is part of C */
	{
		struct structure s2 = s;

		s2.C[1 * 3 + 1] += d.c;
		s2.C[0 * 3 + 0] += d.c;
		s2.C[0 * 3 + 1] -= d.c;
		s2.C[1 * 3 + 0] -= d.c;
		struct st_sim tmp;

		CHECK(st_sim_init(&tmp, &s2, NULL, 0, 0, 0, 0, NULL, NULL) ==
		    ST_OK);
		st_state_space(&tmp, A, NULL, NULL, NULL);
		st_sim_free(&tmp);
	}
	memset(Ag, 0, sizeof(Ag));
	for (i = 0; i < 6; i++)
		for (j = 0; j < 6; j++)
			Ag[i * 8 + j] = A[i * 6 + j] * dt;
	for (i = 3; i < 6; i++)
		Ag[i * 8 + 6] = -dt;	/* E ag: -1 on each acceleration */
	Ag[6 * 8 + 7] = dt;
	CHECK(mat_expm(Ag, Phi, 8) == 0);
	memset(z, 0, sizeof(z));
	st_sim_start(&sim, t[0], ag[0]);
	for (l = 1; l < n; l++) {
		z[6] = ag[l - 1];
		z[7] = (ag[l] - ag[l - 1]) / dt;
		for (i = 0; i < 8; i++) {
			zn[i] = 0;
			for (j = 0; j < 8; j++)
				zn[i] += Phi[i * 8 + j] * z[j];
		}
		memcpy(z, zn, sizeof(z));
		st_sim_advance(&sim, t[l], ag[l]);
		for (i = 0; i < 3; i++) {
			err = fmax(err, fabs(sim.x[i] - z[i]));
			peak = fmax(peak, fabs(z[i]));
		}
	}
	st_sim_free(&sim);
	CHECK_MSG(err <= 1e-8 * peak, "exact discrete: max error %g, peak %g"
	    " (relative %g)", err, peak, err / peak);
}

/*
 * Nigam and Jennings (1969): the exact solution of
 * x'' + 2 z w x' + w^2 x = -ag for ag linear over each step, as the
 * homogeneous solution plus the particular one alpha + beta tau.
 */
static double
nj_peak(const double *ag, size_t n, double dt, double w, double z)
{
	double x = 0, v = 0, peak = 0, wd = w * sqrt(1 - z * z);
	double ex = exp(-z * w * dt), cs = cos(wd * dt), sn = sin(wd * dt);
	size_t i;

	for (i = 1; i < n; i++) {
		double s = (ag[i] - ag[i - 1]) / dt, beta = -s / (w * w);
		double alpha = (-ag[i - 1] - 2 * z * w * beta) / (w * w);
		double c1 = x - alpha, c2 = (v - beta + z * w * c1) / wd;

		x = alpha + beta * dt + ex * (c1 * cs + c2 * sn);
		v = beta + ex * ((-z * w * c1 + wd * c2) * cs +
		    (-z * w * c2 - wd * c1) * sn);
		peak = fmax(peak, fabs(x));
	}
	return peak;
}

static size_t
read_record(const char *path, double **t, double **ag)
{
	FILE *fp = fopen(path, "r");
	char line[256];
	size_t n = 0, cap = 0;

	*t = *ag = NULL;
	if (fp == NULL)
		return 0;
	while (fgets(line, sizeof(line), fp)) {
		double a, b;

		if (sscanf(line, "%lf,%lf", &a, &b) != 2)
			continue;
		if (n == cap) {
			cap = cap ? 2 * cap : 4096;
			*t = realloc(*t, cap * sizeof(**t));
			*ag = realloc(*ag, cap * sizeof(**ag));
		}
		(*t)[n] = a;
		(*ag)[n++] = b;
	}
	fclose(fp);
	return n;
}

static void
test_spectra(void)
{
	static const char *const files[] = { "elcentro-1940-ns-0.01s.csv",
		"elcentro-1940-ns-0.02s.csv" };
	static const double periods[] = { 0.1, 0.2, 0.3, 0.5, 0.75, 1, 1.5, 2,
		3 };
	static const double zetas[] = { 0.02, 0.05 };
	const char *shared = getenv("SHARED");
	char path[1024];
	double *t, *ag, worst = 0;
	size_t f, p, q, n;

	for (f = 0; f < 2; f++) {
		snprintf(path, sizeof(path), "%s/data/ground-motion/%s",
		    shared ? shared : "../shared", files[f]);
		if ((n = read_record(path, &t, &ag)) < 100) {
			printf("skip: %s is missing (spectra)\n", path);
			continue;
		}
		for (p = 0; p < sizeof(periods) / sizeof(periods[0]); p++)
			for (q = 0; q < 2; q++) {
				double w = 2 * PI / periods[p], want, got;

				make_sdof(1, w, zetas[q]);
				want = nj_peak(ag, n, t[1] - t[0], w,
				    zetas[q]);
				got = sim_peak(&sdof, NULL, 0, t, ag, n, 0, 0);
				worst = fmax(worst, fabs(got / want - 1));
				CHECK_MSG(fabs(got / want - 1) < 0.005,
				    "%s T %g zeta %g: %g, Nigam-Jennings %g",
				    files[f], periods[p], zetas[q], got, want);
			}
		/* Chopra, Dynamics of Structures, Fig. 6.4.1 (zeta 2%):
		   D = 2.67, 5.97, 7.47 in at Tn = 0.5, 1, 2 s */
		if (f == 1) {
			static const double tn[3] = { 0.5, 1, 2 };
			static const double din[3] = { 2.67, 5.97, 7.47 };

			for (p = 0; p < 3; p++) {
				double w = 2 * PI / tn[p], got;

				make_sdof(1, w, 0.02);
				got = sim_peak(&sdof, NULL, 0, t, ag, n, 0, 0);
				CHECK_MSG(fabs(got / (din[p] * 0.0254) - 1) <
				    0.02, "Chopra Tn %g: %g m, published %g m",
				    tn[p], got, din[p] * 0.0254);
			}
		}
		free(t);
		free(ag);
	}
	printf("spectra: worst relative difference from Nigam-Jennings "
	    "%.2e\n", worst);
}

/* the energy balance of a damped 3-story structure with a hysteretic
 * damper: residual small, the device dissipates */
static void
test_energy(void)
{
	struct structure s;
	struct st_damper d;
	struct st_sim sim;
	double m[3] = { 98.3, 98.3, 98.3 }, k[3] = { 5.16e5, 6.86e5, 6.84e5 },
	    c[3] = { 125, 50, 50 }, t[400], ag[400];
	size_t i;
	double res, scale = 0;

	CHECK(st_shear(&s, 3, m, k, c) == ST_OK);
	dyke1996_damper(&d);
	record(t, ag, 400, 0.005);
	CHECK(st_sim_init(&sim, &s, &d, 1, 0, 1, 0, NULL, NULL) == ST_OK);
	st_sim_start(&sim, t[0], ag[0]);
	for (i = 1; i < 400; i++) {
		CHECK(st_sim_advance(&sim, t[i], ag[i]) == 0);
		scale = fmax(scale, sim.e_in);
		CHECK(sim.e_dev >= -1e-9 * scale);
	}
	res = sim.e_in - sim.e_kin - sim.e_strain - sim.e_damp - sim.e_dev;
	CHECK_MSG(fabs(res) < 1e-5 * scale, "energy residual %g of %g", res,
	    scale);
	CHECK(sim.e_dev > 0 && sim.e_damp > 0);
	st_sim_free(&sim);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_closed_forms();
	test_modes();
	test_exact_discrete();
	test_energy();
	test_spectra();
	return check_report(argv[0]);
}
