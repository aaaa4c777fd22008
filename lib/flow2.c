/*
 * Two-unknown steady flows (flow2.h).  The fast route is Newton on
 * (p, th) with the exact Jacobian the problem supplies, halving the step
 * until the scaled residual falls; it starts from an estimate that the
 * callers make close (the Bingham slit, or the slit approximation of an
 * annulus), and usually converges in 3-6 steps.  The safe route uses only
 * the monotonicity the problems guarantee: for each p the velocity
 * condition has one root in th (bracketed Newton), and the flow rate
 * along those roots increases with p (Brent).
 */
#include <float.h>
#include <math.h>

#include "flow2.h"
#include "roots.h"

/* a residual at the level of rounding (resid_round()) */
#define RES_DONE	4e-16
/* when Newton stalls below this (resid_round()), the rounding floor has
 * been reached */
#define RES_STALL	1e-13
/* from a point verified to this, the last Newton step is taken without
 * evaluating its end (its error is of the order of the square of this),
 * if it is small and the flow's rounding floor below this */
#define RES_LAST	1e-12
/* the most steps of the bracketed Newton in th: a bisection's halvings
 * from a bracket of 1e160 to 1e-16 of a root near 1 take 580 */
#define TH_STEPS	1200

struct nest {
	flow2_fn fn;
	void *arg;
	double th, thscale;
	struct flow2_eval ev;
	int bad;
};

static double	nest_g(double, void *);

/* max(|F1|/(s1 + w r1), |F2|/(s2 + w r2)) */
static double
resid_w(const struct flow2_eval *ev, double w)
{
	double a = fabs(ev->F1) / (ev->s1 + w * ev->r1), b = fabs(ev->F2) /
	    (ev->s2 + w * ev->r2);

	if (isnan(a) || isnan(b))
		return NAN;
	return a > b ? a : b;
}

double
flow2_resid(const struct flow2_eval *ev)
{
	return resid_w(ev, FLOW2_ROUND);
}

/* the residual against all that rounding can make of it, eps (s + r) */
static double
resid_round(const struct flow2_eval *ev)
{
	return resid_w(ev, 1);
}

int
flow2_solve_th(flow2_fn fn, void *arg, double p, double th0, double thscale,
    double *th, struct flow2_eval *ev)
{
	struct flow2_eval e;
	double lo, hi, x, xn, step, d, dold;
	int n, dir;

	if (fn(p, th0, ev, arg) != 0 || isnan(ev->F1))
		return FLOW2_FAIL;
	*th = th0;
	if (ev->F1 == 0)
		return FLOW2_OK;
	/* a bracket [lo, hi] with F1(lo) < 0 < F1(hi) */
	dir = ev->F1 < 0 ? 1 : -1;
	lo = hi = th0;
	e = *ev;
	step = thscale;
	for (n = 0; n < 2100; n++) {
		x = th0 + dir * step;
		if (!isfinite(x) || fn(p, x, &e, arg) != 0 || isnan(e.F1))
			return FLOW2_FAIL;
		if (e.F1 == 0) {
			*th = x;
			*ev = e;
			return FLOW2_OK;
		}
		if ((e.F1 > 0) == (dir > 0))
			break;
		if (dir > 0)
			lo = x;
		else
			hi = x;
		step *= 2;
	}
	if (n == 2100)
		return FLOW2_FAIL;
	if (dir > 0)
		hi = x;
	else
		lo = x;
	/* start from the end with the smaller residual */
	if (fabs(e.F1) > fabs(ev->F1)) {
		x = *th;
		e = *ev;
	}
	/*
	 * Newton, but a bisection whenever the Newton step leaves the
	 * bracket or, with F1 above 1e6 roundings (where a step's length is
	 * no longer noise), would not shrink it as fast as a bisection: twice
	 * the step would not reach the previous step's length (rtsafe, Press
	 * et al., Numerical Recipes, 9.4).  F1 can grow as the power 1/n of the
	 * stress, 17 for a nearly plastic fluid, where Newton from the far
	 * side of a wide bracket crawls (each step closes about n of the
	 * distance left: 400 fell short).  Now the Newton steps at least
	 * halve, and a loop that runs out has failed (it used to return its
	 * last point as the root).
	 */
	dold = hi - lo;
	for (n = 0; n < TH_STEPS; n++) {
		d = e.J[0][1];
		xn = d > 0 ? x - e.F1 / d : NAN;
		if (!(xn > lo && xn < hi) || (!(2 * fabs(xn - x) <= dold) &&
		    fabs(e.F1) > 0x1p20 * DBL_EPSILON * (e.s1 + e.r1)))
			xn = 0.5 * (lo + hi);
		step = xn - x;
		dold = fabs(step);
		x = xn;
		if (fn(p, x, &e, arg) != 0 || isnan(e.F1))
			return FLOW2_FAIL;
		if (e.F1 == 0 || fabs(e.F1) <= 0.5 * DBL_EPSILON * (e.s1 +
		    e.r1))
			break;
		if (e.F1 < 0)
			lo = x;
		else
			hi = x;
		if (fabs(step) <= 2 * DBL_EPSILON * fabs(x) ||
		    hi - lo <= 2 * DBL_EPSILON * (fabs(lo) + fabs(hi)))
			break;
	}
	if (n == TH_STEPS)
		return FLOW2_FAIL;
	*th = x;
	*ev = e;
	return FLOW2_OK;
}

int
flow2_solve(flow2_fn fn, void *arg, double p0, double th0, double pscale,
    double thscale, double *p, double *th, struct flow2_eval *ev)
{
	struct flow2_eval e, en;
	double x0 = p0, x1 = th0, det, d0, d1, lam, r, rn;
	int it, k, ok;

	if (fn(x0, x1, &e, arg) != 0 || isnan(flow2_resid(&e)))
		goto nested;
	r = flow2_resid(&e);
	for (it = 0; it < 60; it++) {
		if (resid_round(&e) <= RES_DONE)
			break;
		det = e.J[0][0] * e.J[1][1] - e.J[0][1] * e.J[1][0];
		if (!(isfinite(det) && det != 0))
			goto nested;
		d0 = (-e.F1 * e.J[1][1] + e.F2 * e.J[0][1]) / det;
		d1 = (-e.F2 * e.J[0][0] + e.F1 * e.J[1][0]) / det;
		if (!(isfinite(d0) && isfinite(d1)))
			goto nested;
		if (r <= RES_LAST) {
			/* a step that is not small, or one in a flow whose
			 * rounding floor lies above 1e-12 of its terms (the
			 * step may be noise), is taken only if its end
			 * evaluates better */
			ok = fabs(d0) <= 1e-8 * (fabs(x0) + pscale) &&
			    fabs(d1) <= 1e-8 * (fabs(x1) + thscale) &&
			    DBL_EPSILON * e.r1 <= RES_LAST * e.s1 &&
			    DBL_EPSILON * e.r2 <= RES_LAST * e.s2;
			if (!ok && fn(x0 + d0, x1 + d1, &en, arg) == 0 &&
			    flow2_resid(&en) < r) {
				e = en;
				ok = 1;
			}
			if (ok) {
				x0 += d0;
				x1 += d1;
			}
			goto done;
		}
		ok = 0;
		for (lam = 1, k = 0; k < 40; k++, lam *= 0.5) {
			if (fn(x0 + lam * d0, x1 + lam * d1, &en, arg) != 0)
				continue;
			rn = flow2_resid(&en);
			if (rn < r || resid_round(&en) <= RES_DONE) {
				ok = 1;
				break;
			}
		}
		if (!ok) {
			if (resid_round(&e) <= RES_STALL)
				break;	/* the rounding floor */
			goto nested;
		}
		x0 += lam * d0;
		x1 += lam * d1;
		e = en;
		r = rn;
		if (fabs(lam * d0) <= 2 * DBL_EPSILON * fabs(x0) &&
		    fabs(lam * d1) <= 2 * DBL_EPSILON * fabs(x1) + 1e-300)
			break;
	}
	if (resid_round(&e) <= RES_STALL) {
done:
		*p = x0;
		*th = x1;
		*ev = e;
		return FLOW2_OK;
	}
nested:
	return flow2_solve_nested(fn, arg, p0, th0, pscale, thscale, p, th,
	    ev);
}

double
flow2_pscale(double p0, double py)
{
	return p0 != 0 && isfinite(p0) ? fabs(p0) : py;
}

/* F2 along F1 = 0 */
static double
nest_g(double p, void *v)
{
	struct nest *ns = v;
	double th;

	if (flow2_solve_th(ns->fn, ns->arg, p, ns->th, ns->thscale, &th,
	    &ns->ev) != FLOW2_OK) {
		ns->bad = 1;
		return NAN;
	}
	ns->th = th;
	return ns->ev.F2;
}

int
flow2_solve_nested(flow2_fn fn, void *arg, double p0, double th0,
    double pscale, double thscale, double *p, double *th,
    struct flow2_eval *ev)
{
	struct nest ns;
	double g0, g, lo, hi, glo, ghi, x, xa, ga, step;
	int n, dir;

	ns.fn = fn;
	ns.arg = arg;
	ns.th = th0;
	ns.thscale = thscale;
	ns.bad = 0;
	g0 = nest_g(p0, &ns);
	if (ns.bad)
		return FLOW2_FAIL;
	if (g0 == 0) {
		*p = p0;
		*th = ns.th;
		*ev = ns.ev;
		return FLOW2_OK;
	}
	/* steps doubling from p0 until g changes sign: xa is the last point
	 * on g0's side, x the first beyond */
	dir = g0 < 0 ? 1 : -1;
	xa = p0;
	ga = g0;
	step = pscale;
	for (n = 0; n < 2100; n++) {
		x = p0 + dir * step;
		if (!isfinite(x))
			return FLOW2_FAIL;
		g = nest_g(x, &ns);
		if (ns.bad)
			return FLOW2_FAIL;
		if (g == 0 || (g > 0) == (dir > 0))
			break;
		xa = x;
		ga = g;
		step *= 2;
	}
	if (n == 2100)
		return FLOW2_FAIL;
	lo = dir > 0 ? xa : x;
	glo = dir > 0 ? ga : g;
	hi = dir > 0 ? x : xa;
	ghi = dir > 0 ? g : ga;
	ns.th = th0;
	if (root_brent_fab(nest_g, &ns, lo, glo, hi, ghi, 0, 400, &x) !=
	    ROOT_OK || ns.bad)
		return FLOW2_FAIL;
	g = nest_g(x, &ns);
	if (ns.bad)
		return FLOW2_FAIL;
	*p = x;
	*th = ns.th;
	*ev = ns.ev;
	return FLOW2_OK;
}
