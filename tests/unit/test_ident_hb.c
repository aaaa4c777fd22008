/*
 * Unit tests of lib/ident_hb.c: Herschel-Bulkley fits of flow curves.
 * Noise-free curves give back tau_y, K, n; noisy ones (seeded) give
 * standard errors that cover the true values about as often as they
 * should; n = 1 curves give the Bingham line of ident.c; and on the real
 * curves (mr-rheometer/, when ../shared/data is there) the fit is never
 * worse than the Bingham line it contains.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ident.h"
#include "ident_hb.h"

static double
gauss(void)
{
	double u = check_urand(), v = check_urand();

	return sqrt(-2 * log(u + 1e-300)) * cos(6.283185307179586 * v);
}

static void
test_exact(void)
{
	struct hb_acc a;
	struct hb_fit f;
	double ty, K, n, g;
	int i, j;

	for (i = 0; i < 200; i++) {
		ty = check_urand() < 0.1 ? 0 : 1000 * check_urand();
		K = 0.05 + 20 * check_urand();
		n = 0.2 + 1.6 * check_urand();
		hb_acc_init(&a, 0, INFINITY);
		for (j = 0; j <= 40; j++) {
			g = 0.01 * pow(10, j / 10.0);
			hb_acc_add(&a, (j % 2 ? 1 : -1) * g, (j % 2 ? 1 : -1) *
			    (ty + K * pow(g, n)));
		}
		hb_acc_add(&a, 0, 5);		/* rate 0: left out */
		CHECK(hb_fit(&a, &f) == IDENT_OK);
		CHECK(f.count == 41);
		CHECK_NEAR(f.tau_y, ty, 1e-7 * (ty + K));
		CHECK_NEAR(f.K / K, 1, 1e-7);
		CHECK_NEAR(f.n, n, 1e-8);
		CHECK(f.r2 > 1 - 1e-12);
		CHECK(!f.n_at_bound);
		hb_acc_free(&a);
	}
}

static void
test_noise(void)
{
	struct hb_acc a;
	struct hb_fit f;
	double ty = 50, K = 3, n = 0.6, g, sd = 2;
	int i, j, in_ty = 0, in_K = 0, in_n = 0, m = 400;

	for (i = 0; i < m; i++) {
		hb_acc_init(&a, 0, INFINITY);
		for (j = 0; j <= 40; j++) {
			g = 0.1 * pow(10, j / 13.3);
			hb_acc_add(&a, g, ty + K * pow(g, n) + sd * gauss());
		}
		CHECK(hb_fit(&a, &f) == IDENT_OK);
		in_ty += fabs(f.tau_y - ty) <= 2 * f.se_tau_y;
		in_K += fabs(f.K - K) <= 2 * f.se_K;
		in_n += fabs(f.n - n) <= 2 * f.se_n;
		hb_acc_free(&a);
	}
	/* about 95 %; binomial spread over 400 curves is about 1 % */
	CHECK_MSG(in_ty > 0.91 * m && in_K > 0.91 * m && in_n > 0.91 * m,
	    "coverage %d %d %d of %d", in_ty, in_K, in_n, m);
	printf("hb fit, noisy curves: +-2 se covers tau_y %.1f%%, K %.1f%%, "
	    "n %.1f%%\n", 100.0 * in_ty / m, 100.0 * in_K / m,
	    100.0 * in_n / m);
}

static void
test_bingham(void)
{
	struct hb_acc a;
	struct bingham_acc b;
	struct hb_fit f;
	struct bingham_fit bf;
	double g, s;
	int j;

	hb_acc_init(&a, 0.1, 100);
	bingham_init(&b, 0.1, 100);
	for (j = 0; j <= 60; j++) {
		g = 0.01 * pow(10, j / 15.0);
		s = 120 + 0.8 * g + (j % 3 - 1) * 0.5;
		hb_acc_add(&a, g, s);
		bingham_add(&b, g, s);
	}
	CHECK(hb_fit(&a, &f) == IDENT_OK);
	CHECK(bingham_fit(&b, 0, &bf) == IDENT_OK);
	CHECK(f.count == bf.n);
	CHECK(f.r2 >= bf.r2 - 1e-12);
	hb_acc_free(&a);
	/* too few */
	hb_acc_init(&a, 0, INFINITY);
	hb_acc_add(&a, 1, 1);
	hb_acc_add(&a, 2, 2);
	hb_acc_add(&a, 2, 2.1);
	hb_acc_add(&a, 1, 1.1);
	CHECK(hb_fit(&a, &f) == IDENT_ETOOFEW);
	hb_acc_free(&a);
}

/* the real curves: a fit per sample and level, never worse than Bingham */
static void
test_real(void)
{
	char path[4096], line[512], sample[64], cur[64] = "";
	const char *sh = getenv("SHARED");
	struct hb_acc a;
	struct bingham_acc b;
	struct hb_fit f;
	struct bingham_fit bf;
	double phi, eta, lev, rate, stress, curlev = -1, nmin = 9, nmax = 0;
	int nfit = 0, nworse = 0, first = 1;
	FILE *fp;

	snprintf(path, sizeof(path), "%s/data/mr-rheometer/flowcurves.csv",
	    sh ? sh : "../shared");
	if ((fp = fopen(path, "r")) == NULL) {
		printf("hb fit, real curves: %s not there, skipped\n", path);
		return;
	}
	hb_acc_init(&a, 0.1, 100);
	bingham_init(&b, 0.1, 100);
	for (;;) {
		int end = fgets(line, sizeof(line), fp) == NULL, k = 0;

		if (!end) {
			if (first) {
				first = 0;
				continue;
			}
			k = sscanf(line, "%lf,%lf,%lf,%lf,%lf,%63s", &phi, &eta,
			    &lev, &rate, &stress, sample);
			if (k != 6)
				continue;
		}
		if (end || strcmp(sample, cur) != 0 || lev != curlev) {
			if (a.n >= 10 && hb_fit(&a, &f) == IDENT_OK &&
			    bingham_fit(&b, 0, &bf) == IDENT_OK) {
				nfit++;
				if (f.r2 < bf.r2 - 1e-9)
					nworse++;
				if (f.n < nmin)
					nmin = f.n;
				if (f.n > nmax)
					nmax = f.n;
			}
			hb_acc_free(&a);
			hb_acc_init(&a, 0.1, 100);
			bingham_init(&b, 0.1, 100);
			snprintf(cur, sizeof(cur), "%s", sample);
			curlev = lev;
		}
		if (end)
			break;
		hb_acc_add(&a, rate, stress);
		bingham_add(&b, rate, stress);
	}
	fclose(fp);
	hb_acc_free(&a);
	CHECK(nfit >= 45);
	CHECK(nworse == 0);
	CHECK(nmin > 0.2 && nmax < 1.2);
	printf("hb fit, real curves: %d fitted, none worse than Bingham; n "
	    "from %.2f to %.2f\n", nfit, nmin, nmax);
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
	check_seed(0x853c49e6748fea9bULL);
	test_exact();
	check_seed(0x85e181e88e529f93ULL);
	test_noise();
	check_seed(0x7132d8074c1403b0ULL);
	test_bingham();
	check_seed(0x7132d8074c1403b0ULL);
	test_real();
	return check_report(argv[0]);
}
