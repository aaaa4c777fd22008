/*
 * Nelder-Mead on the standard problems: Rosenbrock's valley (2 and 4
 * unknowns), a badly scaled quadratic, minima on and off the bounds,
 * and the argument checks.  The minima are known in closed form.
 */
#include <math.h>
#include <stddef.h>

#include "check.h"
#include "simplex.h"

static double	rosen(const double *, void *);
static double	scaled(const double *, void *);
static double	bowl(const double *, void *);
static double	nan_left(const double *, void *);
static void	check_min(int, const double *, double, double, double);
static void	test_rosenbrock(void);
static void	test_scaled(void);
static void	test_bounds(void);
static void	test_args(void);

/* sum of 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2: minimum 0 at all ones */
static double
rosen(const double *x, void *ctx)
{
	size_t n = *(size_t *)ctx, i;
	double s = 0;

	for (i = 0; i + 1 < n; i++)
		s += 100 * (x[i + 1] - x[i] * x[i]) * (x[i + 1] - x[i] * x[i]) +
		    (1 - x[i]) * (1 - x[i]);
	return s;
}

/* unknowns of sizes 1e3 and 1e-3 with curvatures 1e-6 and 1e6: in
   scaled units a round bowl, minimum 0 at (1000, 0.001) */
static double
scaled(const double *x, void *ctx)
{
	double a = (x[0] - 1000) / 1000, b = (x[1] - 0.001) / 0.001;

	(void)ctx;
	return a * a + b * b + 0.5 * a * b;
}

/* (x - 2)^2 + (y + 1)^2 */
static double
bowl(const double *x, void *ctx)
{
	(void)ctx;
	return (x[0] - 2) * (x[0] - 2) + (x[1] + 1) * (x[1] + 1);
}

/* undefined (NaN) for x < 0: treated as infinite; minimum at (0.5, 0) */
static double
nan_left(const double *x, void *ctx)
{
	(void)ctx;
	if (x[0] < 0)
		return NAN;
	return (x[0] - 0.5) * (x[0] - 0.5) + x[1] * x[1];
}

/* simplex_min ended with SIMPLEX_OK at (x0, x1), each within tol */
static void
check_min(int r, const double *x, double x0, double x1, double tol)
{
	CHECK(r == SIMPLEX_OK);
	CHECK_NEAR(x[0], x0, tol);
	CHECK_NEAR(x[1], x1, tol);
}

static void
test_rosenbrock(void)
{
	struct simplex_res res;
	struct simplex_opt o;
	double x[4] = { -1.2, 1 }, y[4] = { -1.2, 1, -1.2, 1 };
	size_t n = 2;
	int r;

	r = simplex_min(rosen, &n, 2, x, NULL, &res);
	check_min(r, x, 1, 1, 1e-7);
	CHECK(res.f < 1e-14);
	CHECK(res.neval < 1000);
	CHECK(res.restarts >= 1);	/* the restart confirmed the minimum */

	/* four unknowns: Gao and Han's coefficients */
	n = 4;
	simplex_defaults(&o);
	o.maxeval = 20000;
	r = simplex_min(rosen, &n, 4, y, &o, &res);
	CHECK(r == SIMPLEX_OK);
	CHECK_NEAR(y[0], 1, 1e-6);
	CHECK_NEAR(y[3], 1, 1e-6);
	CHECK(res.f < 1e-12);

	/* a budget too small is reported, with the best point */
	x[0] = -1.2;
	x[1] = 1;
	n = 2;
	o.maxeval = 30;
	r = simplex_min(rosen, &n, 2, x, &o, &res);
	CHECK(r == SIMPLEX_MAXEVAL);
	CHECK(res.neval <= 32);
	CHECK(res.f == rosen(x, &n));
	CHECK(res.f < rosen((double[]){ -1.2, 1 }, &n));
}

static void
test_scaled(void)
{
	struct simplex_res res;
	double x[2] = { 300, 0.004 };
	int r;

	/* the default steps (5% of each |x_j|) carry the scales */
	r = simplex_min(scaled, NULL, 2, x, NULL, &res);
	CHECK(r == SIMPLEX_OK);
	CHECK_REL(x[0], 1000, 1e-8);
	CHECK_REL(x[1], 0.001, 1e-8);
}

static void
test_bounds(void)
{
	struct simplex_opt o;
	struct simplex_res res;
	double lo[2] = { -INFINITY, 0 }, hi[2] = { 1, INFINITY };
	double x[2] = { -3, 5 }, z[2] = { 3, 1 };
	int r;

	/* the minimum (2, -1) is outside x <= 1, y >= 0: the corner (1, 0) */
	simplex_defaults(&o);
	o.lo = lo;
	o.hi = hi;
	r = simplex_min(bowl, NULL, 2, x, &o, &res);
	check_min(r, x, 1, 0, 1e-9);
	CHECK_NEAR(res.f, 2, 1e-12);
	/* a start outside the box is moved into it first */
	x[0] = 7;
	x[1] = -7;
	r = simplex_min(bowl, NULL, 2, x, &o, &res);
	CHECK(r == SIMPLEX_OK && fabs(x[0] - 1) < 1e-9 && fabs(x[1]) < 1e-9);
	/* inside the box the bounds change nothing */
	hi[0] = 10;
	lo[1] = -10;
	x[0] = 0;
	x[1] = 0;
	r = simplex_min(bowl, NULL, 2, x, &o, &res);
	CHECK_NEAR(x[0], 2, 1e-9);
	CHECK_NEAR(x[1], -1, 1e-9);
	/* NaN is +infinity: the method stays out of the undefined half */
	r = simplex_min(nan_left, NULL, 2, z, NULL, &res);
	check_min(r, z, 0.5, 0, 1e-9);
}

static void
test_args(void)
{
	struct simplex_opt o;
	double x[2] = { 0, 0 }, step[2] = { 1, 0 };
	size_t n = 2;

	CHECK(simplex_min(rosen, &n, 0, x, NULL, NULL) == SIMPLEX_EDOMAIN);
	CHECK(simplex_min(rosen, &n, SIMPLEX_MAXN + 1, x, NULL, NULL) ==
	    SIMPLEX_EDOMAIN);
	simplex_defaults(&o);
	o.step = step;		/* a zero edge: no simplex */
	CHECK(simplex_min(rosen, &n, 2, x, &o, NULL) == SIMPLEX_EDOMAIN);
	x[0] = -1;		/* no finite value at the start */
	CHECK(simplex_min(nan_left, NULL, 2, x, NULL, NULL) ==
	    SIMPLEX_EDOMAIN);
	/* x = 0 gets the absolute default step */
	x[0] = x[1] = 0;
	CHECK(simplex_min(bowl, NULL, 2, x, NULL, NULL) == SIMPLEX_OK);
	CHECK_NEAR(x[0], 2, 1e-9);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_rosenbrock();
	test_scaled();
	test_bounds();
	test_args();
	return check_report(argv[0]);
}
