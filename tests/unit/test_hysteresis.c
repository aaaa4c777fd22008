/*
 * The hysteretic models, the control's lag, the fits and the model file,
 * against closed forms, an independent fine-step integration written
 * here, and records made by a known model with noise.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hysfile.h"
#include "hysfit.h"
#include "hysteresis.h"
#include "lag.h"
#include "linalg.h"

#define PI 3.14159265358979323846

static void
test_lag(void)
{
	struct lag l;
	double eta = 37, t, uf, want, d_uf, d_eta, hp, hm, h = 1e-5;
	int i;

	/* a step from 0 to 1 at t = 0 (held): 1 - e^(-eta t) */
	lag_init(&l, eta);
	(void)lag_next(&l, 0, 0);
	for (i = 1; i <= 200; i++) {
		t = i * 0.001;
		uf = lag_next(&l, t, 1);
		/* the input is linear between samples: from 0 at t = 0 to 1
		 * at 1 ms, then held; the closed form of that input */
		if (i == 1)
			want = 1 - (1 - exp(-eta * t)) / (eta * t);
		else {
			double t1 = 0.001, w1 = 1 - (1 - exp(-eta * t1)) /
			    (eta * t1);

			want = 1 + (w1 - 1) * exp(-eta * (t - t1));
		}
		CHECK_NEAR(uf, want, 1e-14);
	}
	/* a ramp u = s t from u_f(0) = 0: s (t - (1 - e^(-eta t)) / eta) */
	lag_init(&l, eta);
	for (i = 0; i <= 300; i++) {
		t = i * 0.0007;
		uf = lag_next(&l, t, 2.5 * t);
		want = 2.5 * (t - (1 - exp(-eta * t)) / eta);
		CHECK_NEAR(uf, want, 1e-14);
	}
	/* restart where time goes back: u_f = u again */
	CHECK(lag_next(&l, 0.05, 7) == 7);
	/* no lag */
	CHECK(lag_step(0.3, 0.1, 0.9, INFINITY, 0.01) == 0.9);
	/* the derivative by eta against central differences, small and
	 * large eta h */
	for (i = 0; i < 4; i++) {
		double e = i == 0 ? 1e-2 : i == 1 ? 3 : i == 2 ? 100 : 5000;

		(void)lag_step_deriv(0.2, 0.7, 1.3, e, 0.001, &d_uf, &d_eta);
		hp = lag_step(0.2, 0.7, 1.3, e * (1 + h), 0.001);
		hm = lag_step(0.2, 0.7, 1.3, e * (1 - h), 0.001);
		CHECK_NEAR(d_eta * e, (hp - hm) / (2 * h), 1e-7);
		CHECK_REL(d_uf, exp(-e * 0.001), 1e-15);
	}
}

/* the offset f0 and the evolution of z: A, beta, gamma, n (field-free) */
static void
set_z(struct hys_model *m, double f0, double A, double beta, double gamma,
    double n)
{
	m->p[HP_F0][0] = f0;
	m->p[HP_A][0] = A;
	m->p[HP_BETA][0] = beta;
	m->p[HP_GAMMA][0] = gamma;
	m->p[HP_N][0] = n;
}

/* A normalised Bouc-Wen model, n = 1: on a stroke where v > 0 and z >= 0,
 * z' = v (A - (gamma + beta) z), so z = A/(gamma+beta) (1 - e^(-(gamma +
 * beta) (x - x0))) whatever the speed. */
static void
test_bouc_wen_closed_form(void)
{
	struct hys_model m;
	struct hys_run r;
	struct hys_par q;
	double t, x, v, a = 0.02, f, z, gb;
	int i;

	memset(&m, 0, sizeof m);
	m.kind = HYS_BOUC_WEN;
	m.p[HP_ALPHA][0] = 800;
	m.p[HP_C0][0] = 1500;
	m.p[HP_K0][0] = 300;
	set_z(&m, 5, 400, 150, 250, 1);
	m.eta = INFINITY;
	gb = 400;
	hys_run_init(&r, &m);
	/* x = a t^2 (v = 2 a t is linear in t: the sub-steps see it
	 * exactly), t in [0, 1] */
	for (i = 0; i <= 1000; i++) {
		t = i * 0.001;
		x = a * t * t;
		v = 2 * a * t;
		f = hys_run_next(&r, t, x, v, 0);
		z = 400 / gb * (1 - exp(-gb * x));
		CHECK_NEAR(r.s[0], z, 1e-10);
		CHECK_NEAR(f, 1500 * v + 300 * x + 800 * z + 5, 1e-8);
	}
	hys_at(&m, 0, &q);
	CHECK(q.n == 1 && q.A == 400);
}

/*
 * Spencer's model (Dyke et al. 1996) on a sinusoid, against a fine-step
 * RK4 of the equations written out here, with x and v given exactly
 * (the library sees them only at the records, linear in between).
 */
struct ref {
	double alpha, c0, c1, k0, k1, gamma, beta, A, n;
};

static void
ref_rates(const struct ref *p, double x, double v, const double *s,
    double *ds)
{
	double ydot = (p->alpha * s[0] + p->c0 * v + p->k0 * (x - s[1])) /
	    (p->c0 + p->c1), w = v - ydot, z = s[0];

	ds[0] = -p->gamma * fabs(w) * z * pow(fabs(z), p->n - 1) -
	    p->beta * w * pow(fabs(z), p->n) + p->A * w;
	ds[1] = ydot;
}

static void
test_spencer_reference(void)
{
	struct hys_model m;
	struct hys_run r;
	struct ref p;
	double amp = 0.01, w = 2 * PI * 2.5, s[2] = { 0, 0 }, k[4][2], st[2];
	double t = 0, h = 2e-6, V = 1.2, maxerr = 0, fpk = 0, f, fref, x, v;
	int i, j, rec, c;

	hys_dyke1996(&m);
	m.eta = INFINITY;
	p.alpha = 14000 + 69500 * V;
	p.c0 = 2100 + 350 * V;
	p.c1 = 28300 + 295 * V;
	p.k0 = 4690;
	p.k1 = 500;
	p.gamma = p.beta = 3.63e6;
	p.A = 301;
	p.n = 2;
	hys_run_init(&r, &m);
	(void)hys_run_next(&r, 0, 0, amp * w, V);
	for (rec = 1; rec <= 800; rec++) {
		/* 0.5 ms records: 500 fine steps between them */
		for (i = 0; i < 250; i++) {
			static const double cc[4] = { 0, 0.5, 0.5, 1 };

			for (c = 0; c < 4; c++) {
				double tc = t + cc[c] * h;

				for (j = 0; j < 2; j++)
					st[j] = c == 0 ? s[j] : s[j] + cc[c] *
					    h * k[c - 1][j];
				ref_rates(&p, amp * sin(w * tc), amp * w *
				    cos(w * tc), st, k[c]);
			}
			for (j = 0; j < 2; j++)
				s[j] += h / 6 * (k[0][j] + 2 * k[1][j] +
				    2 * k[2][j] + k[3][j]);
			t += h;
		}
		t = rec * 5e-4;
		x = amp * sin(w * t);
		v = amp * w * cos(w * t);
		f = hys_run_next(&r, t, x, v, V);
		{
			double ds[2];

			ref_rates(&p, x, v, s, ds);
			fref = p.c1 * ds[1] + p.k1 * x;
		}
		maxerr = fmax(maxerr, fabs(f - fref));
		fpk = fmax(fpk, fabs(fref));
	}
	/* the records' linear x and v between samples cost O(h^2) */
	CHECK_MSG(maxerr < 2e-3 * fpk, "max |f - f_ref| %g of %g", maxerr,
	    fpk);
	CHECK_MSG(fpk > 500 && fpk < 3000, "peak %g N", fpk);
	CHECK(r.nsub >= 800);
}

/* the state starts again where time goes back: a test joined to itself
 * gives the same forces twice */
static void
test_restart(void)
{
	struct hys_model m;
	struct hys_run r;
	double f1[300], f, t;
	int i, pass;

	hys_dyke1996(&m);
	hys_run_init(&r, &m);
	for (pass = 0; pass < 2; pass++)
		for (i = 0; i < 300; i++) {
			t = i * 0.001;
			f = hys_run_next(&r, t, 0.01 * sin(15 * t), 0.15 *
			    cos(15 * t), i < 150 ? 0 : 2);
			if (pass == 0)
				f1[i] = f;
			else
				CHECK(f == f1[i]);
		}
}

/* records from a known model, with noise: the fit finds it again */
static double
gauss(unsigned long *seed)
{
	double u1, u2;

	*seed = *seed * 6364136223846793005UL + 1442695040888963407UL;
	u1 = ((*seed >> 11) + 0.5) / 9007199254740992.0;
	*seed = *seed * 6364136223846793005UL + 1442695040888963407UL;
	u2 = ((*seed >> 11) + 0.5) / 9007199254740992.0;
	return sqrt(-2 * log(u1)) * cos(2 * PI * u2);
}

static void
make_records(const struct hys_model *m, size_t *n, double **t, double **x,
    double **v, double **u, double **f, double noise, unsigned long seed)
{
	static const double amp[3] = { 0.004, 0.01, 0.02 };
	static const double freq[3] = { 3, 1.5, 0.8 };
	static const double cur[3] = { 0, 0.5, 1 };
	struct hys_run r;
	size_t k = 0, cap = 3 * 3 * 1000;
	int a, c, i;

	*t = malloc(cap * sizeof(double));
	*x = malloc(cap * sizeof(double));
	*v = malloc(cap * sizeof(double));
	*u = malloc(cap * sizeof(double));
	*f = malloc(cap * sizeof(double));
	hys_run_init(&r, m);
	for (a = 0; a < 3; a++)
		for (c = 0; c < 3; c++)
			for (i = 0; i < 1000; i++) {
				double tt = i * 0.002, w = 2 * PI * freq[a];

				(*t)[k] = tt;
				(*x)[k] = amp[a] * sin(w * tt);
				(*v)[k] = amp[a] * w * cos(w * tt);
				(*u)[k] = cur[c];
				(*f)[k] = hys_run_next(&r, tt, (*x)[k], (*v)[k],
				    cur[c]) + noise * gauss(&seed);
				k++;
			}
	*n = k;
}

/*
 * The fit's standard errors come from its J^T J, whose J the sensitivity
 * equations give; the same from a Jacobian by central differences of the
 * simulated forces: equal when the sensitivities are exact.
 */
static void
check_se_by_differences(const struct hys_fit *F, const struct hys_data *d)
{
	int idx[32][2], np = 0, j, k, a, b;
	size_t i, n = d->n;
	double *J, *fp, *fm, M[32 * 32] = { 0 }, s2, col[32];

	for (j = 0; j < HYS_NP; j++)
		for (k = 0; k < 3; k++)
			if (F->free[j][k] && j != HP_GAMMA &&
			    !isnan(F->se[j][k])) {
				idx[np][0] = j;
				idx[np][1] = k;
				np++;
			}
	J = calloc(n * (size_t)np, sizeof *J);
	fp = malloc(n * sizeof *fp);
	fm = malloc(n * sizeof *fm);
	for (a = 0; a < np; a++) {
		struct hys_model mp = F->m, mm = F->m;
		double h = 1e-6 * fmax(fabs(F->m.p[idx[a][0]][idx[a][1]]), 1e-3);

		mp.p[idx[a][0]][idx[a][1]] += h;
		mm.p[idx[a][0]][idx[a][1]] -= h;
		for (k = 0; k < 3; k++) {
			mp.p[HP_GAMMA][k] = mp.p[HP_A][k] - mp.p[HP_BETA][k];
			mm.p[HP_GAMMA][k] = mm.p[HP_A][k] - mm.p[HP_BETA][k];
		}
		(void)hys_simulate(&mp, d, fp, NULL, NULL, NULL);
		(void)hys_simulate(&mm, d, fm, NULL, NULL, NULL);
		for (i = 0; i < n; i++)
			J[i * (size_t)np + (size_t)a] = (fp[i] - fm[i]) / (2 * h);
	}
	for (i = 0; i < n; i++)
		for (a = 0; a < np; a++)
			for (b = 0; b <= a; b++)
				M[a * np + b] += J[i * (size_t)np + (size_t)a] *
				    J[i * (size_t)np + (size_t)b];
	CHECK(linalg_chol(M, (size_t)np) == 0);
	s2 = F->ssr / (double)(n - (size_t)np);
	for (a = 0; a < np; a++) {
		memset(col, 0, sizeof col);
		col[a] = 1;
		linalg_chol_solve(M, (size_t)np, col);
		CHECK_REL(F->se[idx[a][0]][idx[a][1]], sqrt(s2 * col[a]), 1e-5);
	}
	CHECK(np >= 8);
	free(J);
	free(fp);
	free(fm);
}

static int within2, within3, ndet;
static double worst;

static void
test_fit_recovers(int kind, unsigned long seed)
{
	struct hys_model m;
	struct hys_fit F;
	struct hys_data d;
	double *t, *x, *v, *u, *f, ssr, sff;
	char err[256];
	size_t n;
	int j, k, total = 0;

	memset(&m, 0, sizeof m);
	m.kind = kind;
	m.eta = INFINITY;
	m.p[HP_ALPHA][0] = 150;
	m.p[HP_ALPHA][1] = 900;
	m.p[HP_C0][0] = 1200;
	m.p[HP_C0][1] = 6000;
	if (kind == HYS_SPENCER) {
		m.p[HP_C1][0] = 20000;
		m.p[HP_C1][1] = 120000;
		m.p[HP_K1][0] = 800;
	} else
		m.p[HP_K0][0] = 800;
	set_z(&m, 3, 2500, 500, 2000, 2);
	make_records(&m, &n, &t, &x, &v, &u, &f, 10, seed);
	d.n = n;
	d.t = t;
	d.x = x;
	d.v = v;
	d.u = u;
	d.f = f;
	CHECK(hys_fit_defaults(&F, kind, 1, &d, err, sizeof err) == 0);
	CHECK(F.fit_eta == 0 && F.normalise);
	F.threads = 2;
	F.tol = 1e-9;
	if (!CHECK_MSG(hys_fit_run(&d, &F, err, sizeof err) == 0, "%s", err))
		goto out;
	CHECK(F.ntests == 9 && F.n == 9000);
	/* the noise is 10 N: the residual is that of the noise */
	CHECK_MSG(fabs(F.rms - 10) < 0.5, "rms %g", F.rms);
	for (j = 0; j < HYS_NP; j++)
		for (k = 0; k < 3; k++) {
			double dev;

			if (isnan(F.se[j][k]))
				continue;
			total++;
			dev = fabs(F.m.p[j][k] - m.p[j][k]) / F.se[j][k];
			within2 += dev <= 2;
			within3 += dev <= 3;
			ndet++;
			worst = fmax(worst, dev);
		}
	CHECK_MSG(total >= 8, "%d determined", total);
	/* the fit is the least-squares point: no worse than the truth */
	CHECK(hys_simulate(&m, &d, NULL, &ssr, &sff, NULL) == 0);
	CHECK(F.ssr <= ssr);
	/* hys_simulate agrees with the fit's own sums */
	CHECK(hys_simulate(&F.m, &d, NULL, &ssr, &sff, NULL) == 0);
	CHECK_REL(ssr, F.ssr, 1e-12);
	if (seed == 1)
		check_se_by_differences(&F, &d);
out:
	free(t);
	free(x);
	free(v);
	free(u);
	free(f);
}

static void
test_file(void)
{
	struct hys_model m, r;
	char name[HYS_NAMESZ], err[256];
	FILE *fp = tmpfile();
	int j, k;

	hys_dyke1996(&m);
	m.p[HP_F0][0] = -0.1;	/* not a short decimal */
	m.p[HP_ALPHA][2] = 1.0 / 3;
	CHECK(hys_model_write(fp, &m, "u", NULL) == 0);
	rewind(fp);
	CHECK(hys_file_is_model(fp));
	CHECK(hys_model_read(fp, &r, name, sizeof name, err, sizeof err) == 0);
	CHECK(strcmp(name, "u") == 0);
	CHECK(r.kind == m.kind && r.eta == m.eta && r.hmax == m.hmax);
	for (j = 0; j < HYS_NP; j++)
		for (k = 0; k < 3; k++)
			CHECK(r.p[j][k] == m.p[j][k]);
	fclose(fp);
	/* the wrong kind of file, a parameter missing */
	fp = tmpfile();
	fputs("# erfit model 1\n# target f\n", fp);
	rewind(fp);
	CHECK(hys_model_read(fp, &r, name, sizeof name, err, sizeof err) != 0);
	CHECK(strstr(err, "Chebyshev") != NULL);
	fclose(fp);
	fp = tmpfile();
	fprintf(fp, "%s\n# model spencer\n# control I\n# lag none\n"
	    "alpha 1 2 3\n", HYS_MAGIC);
	rewind(fp);
	CHECK(hys_model_read(fp, &r, name, sizeof name, err, sizeof err) != 0);
	CHECK(strstr(err, "c0 missing") != NULL);
	fclose(fp);
	/* coefficient names */
	CHECK(hys_coef_lookup("c1_2", &j, &k) == 0 && j == HP_C1 && k == 2);
	CHECK(hys_coef_lookup("eta", &j, &k) == 0 && j == -1);
	CHECK(hys_coef_lookup("alpha_3", &j, &k) != 0);
	CHECK(hys_coef_lookup("gam", &j, &k) != 0);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_lag();
	test_bouc_wen_closed_form();
	test_spencer_reference();
	test_restart();
	{
		unsigned long seed;

		for (seed = 1; seed <= 3; seed++) {
			test_fit_recovers(HYS_BOUC_WEN, seed);
			test_fit_recovers(HYS_SPENCER, seed);
		}
		/* the standard errors cover: about 95 % within 2 se (white
		 * noise), all within 4 */
		CHECK_MSG(within2 >= 0.85 * ndet && worst < 4, "%d of %d within "
		    "2 se, %d within 3, worst %.2f se", within2, ndet, within3,
		    worst);
		fprintf(stderr, "coverage: %d of %d within 2 se, %d within 3, "
		    "worst %.2f se\n", within2, ndet, within3, worst);
	}
	test_file();
	return check_report(argv[0]);
}
