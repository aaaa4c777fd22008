/*
 * Herschel-Bulkley flow in a concentric annulus (annulus.h; PHYSICS.md
 * section 7).
 *
 * The stress.  tau(r) = -p'r/2 + C/r.  Mirrored to p' > 0 (or p' = 0,
 * C >= 0), |tau| = tau_y where p'r^2 + 2 s tau_y r - 2C = 0, s = +-1: with
 * D^2 = tau_y^2 + 2p'C >= 0 the plug is em <= r <= ep,
 *   em = 2|C|/(D + tau_y),   ep = (tau_y + D)/p',
 * (so ep - em = 2 tau_y/p' and, for C > 0, em ep = 2C/p' = r0^2, the
 * zero of the stress: Fredrickson & Bird 1958); inside em the stress has
 * the sign s of C, outside ep it is negative.  With D^2 < 0 (C < 0) the
 * stress is negative everywhere and |tau| > tau_y: no plug.
 *
 * A sheared layer in the stress magnitude.  In each layer sigma = |tau|
 * is monotone (its least value, for C < 0, lies in the plug), and the
 * radius is an explicit root, r = 2|C|/(sigma + S) inside the plug and
 * r = (sigma + S)/p' outside, S = sqrt(sigma^2 + 2p'C) = |p'r/2 + C/r|,
 * with dr/dsigma = -r/S and +r/S.  So, with F = ((sigma - tau_y)/K)^(1/n),
 *   integral of gamma dr over the inner layer  =  s * I,
 *   over the outer layer                       = -I,
 *   I = integral from tau_y to sigma_wall of F(sigma) r/S dsigma,
 * and the same with the weight (ro^2 - r^2) for the flow rate.  The
 * weight (sigma - tau_y)^(1/n) goes into Gauss-Jacobi rules (quad.h), so
 * a node costs a square root and no power; r/S is analytic except at the
 * branch points sigma^2 = -2p'C, whose distance from the edge decides the
 * number of nodes (Bernstein ellipses) and, when the points are close
 * (a thick annulus near its axis, a plug about to vanish), the graded
 * panels.  The derivatives in p' and C follow under the integral sign at
 * fixed sigma plus the moving wall end (the edge end stays at tau_y).  A
 * layer whose edge lies outside the annulus (no plug) is the difference
 * of two such integrals when the edge is near, else Gauss-Legendre in r
 * with the shear rate evaluated directly.
 *
 * The two conditions, with u(ri) = U:
 *   F1 = U + integral of gamma dr = u(ro) = 0,
 *   F2 = pi ((ro^2 - ri^2) U + integral of (ro^2 - r^2) gamma dr) - Q = 0,
 * solved by flow2.h with th = C/rm (a stress; rm = (ri + ro)/2) from the
 * slit approximation corrected to first order in the gap (thin_start()).
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "annulus.h"
#include "flow2.h"
#include "hb.h"
#include "quad.h"
#include "roots.h"
#include "slit.h"

#define PI		3.14159265358979323846
#define TOL_OK		1e-12
#define TOL_MATCH	1e-12
/* points of the scans of the inverses */
#define SCAN_MAX	64
#define MAXDEPTH	48
/* the most panels one adaptive halving (gl_r(), c > 4.5) may visit: the
 * tests and 62k random records need at most 157 */
#define PANELS_MAX	1024
/* a rho beyond what any rule needs */
#define RHO_FAR		1e6

/* the Gauss-Jacobi rules from an edge (2 and 3 nodes serve a thin layer
 * whose branch point is far), and the least rho of each: exp(16.5/m) */
static const int gj_sizes[ANN_NGJ] = { 2, 3, 4, 6, 8, 12, 16 };
static const double gj_need[ANN_NGJ] = { 3827, 244.7, 61.87, 15.64, 7.87,
	3.96, 2.80 };
/* the Gauss-Legendre rules, 4 to 16 nodes, and pick()'s rho: the same */
static const int *const sizes = gj_sizes + ANN_NGJ - ANN_NRULES;
static const double *const pick_need = gj_need + ANN_NGJ - ANN_NRULES;

/*
 * The least rho at which m-point Gauss-Legendre (m = 4, 6, 8, 12, 16)
 * integrates over [-1, 1], to 4.7e-15 (e^-33, as pick()), a pole
 * (x - x0)^-c, x0 = -(rho + 1/rho)/2, and a zero (x0 - x)^c, x0 = (rho +
 * 1/rho)/2 (c + 1/2: a non-integer power is the harder), each row c and
 * the five rho; solved once in 40-digit arithmetic (mpmath).  A pole of
 * order 1 is pick()'s; a higher one asks for about 17c (m = 4) to 0.18c
 * (m = 16), and a zero of an order above 5 grows as steeply.  The direct
 * integrand has a pole of order c = 1/n at r = 0 (the stress C/r) and
 * zeros of order c at the plug edges, and the stress-space weight (t/K)^c
 * a zero at t = 0: pick() alone left 1e-6 of the flow of a nearly
 * plastic fluid (n = 0.065) in 12 nodes.
 */
static const double pole_tab[][1 + ANN_NRULES] = {
	{ 1, 64.94, 16.18, 8.068, 4.021, 2.838 },
	{ 2, 85.46, 20.03, 9.628, 4.593, 3.16 },
	{ 4, 122.9, 26.92, 12.37, 5.568, 3.689 },
	{ 8, 194.3, 39.82, 17.42, 7.288, 4.587 },
	{ 16, 334, 64.73, 27.03, 10.45, 6.187 },
	{ 32, 611, 113.8, 45.8, 16.48, 9.177 },
	{ 64, 1163, 211.4, 82.97, 28.31, 14.96 },
	{ 128, 2268, 406.3, 157.1, 51.78, 26.38 },
	{ 256, 4475, 795.9, 305.2, 98.61, 49.1 },
	{ 512, 8890, 1575, 601.3, 192.2, 94.49 },
	{ 1024, 1.772e4, 3133, 1193, 379.4, 185.2 },
};
static const double zero_tab[][1 + ANN_NRULES] = {
	{ 4.5, 28.42, 7.045, 3.649, 1.944, 1.45 },
	{ 8.5, 75.41, 7.636, 2.966, 1, 1 },
	{ 16.5, 220.6, 31.41, 7.835, 1, 1 },
	{ 32.5, 498.5, 81.24, 27.83, 6.122, 1 },
	{ 64.5, 1051, 179, 65.18, 18.25, 7.337 },
	{ 128.5, 2155, 373.9, 139.3, 41.77, 18.86 },
	{ 256.5, 4363, 763.5, 287.4, 88.62, 41.6 },
	{ 512.5, 8778, 1543, 583.5, 182.2, 86.99 },
	{ 1024.5, 1.761e4, 3101, 1176, 369.4, 177.7 },
};

/* a table's rho at c: ln rho linear in ln c between its rows (its first
 * row below them, its last above), and never below pick()'s */
static void
order_rules(const double (*tab)[1 + ANN_NRULES], int rows, double c,
    double *need)
{
	double f = 0, x;
	int i, k;

	for (i = 0; i + 2 < rows && c > tab[i + 1][0]; i++)
		;
	if (c > tab[i][0])
		f = fmin(1, log(c / tab[i][0]) / log(tab[i + 1][0] /
		    tab[i][0]));
	for (k = 0; k < ANN_NRULES; k++) {
		x = exp((1 - f) * log(tab[i][1 + k]) + f *
		    log(tab[i + 1][1 + k]));
		need[k] = fmax(x, pick_need[k]);
	}
}

/* Gauss-Legendre on [0, 1] (quad_gauss_jacobi() with c = 0, symmetrised) */
static const double gl4[4][2] = {
	{ 0.069431844202973769, 0.17392742256872695 },
	{ 0.33000947820757182, 0.3260725774312731 },
	{ 0.66999052179242824, 0.3260725774312731 },
	{ 0.93056815579702623, 0.17392742256872695 },
};
static const double gl6[6][2] = {
	{ 0.033765242898423919, 0.085662246189585164 },
	{ 0.1693953067668677, 0.1803807865240693 },
	{ 0.38069040695840156, 0.23395696728634549 },
	{ 0.61930959304159838, 0.23395696728634549 },
	{ 0.83060469323313235, 0.1803807865240693 },
	{ 0.96623475710157614, 0.085662246189585164 },
};
static const double gl8[8][2] = {
	{ 0.019855071751231856, 0.050614268145188143 },
	{ 0.10166676129318658, 0.11119051722668723 },
	{ 0.2372337950418355, 0.15685332293894372 },
	{ 0.40828267875217517, 0.18134189168918097 },
	{ 0.59171732124782483, 0.18134189168918097 },
	{ 0.7627662049581645, 0.15685332293894372 },
	{ 0.89833323870681348, 0.11119051722668723 },
	{ 0.9801449282487682, 0.050614268145188143 },
};
static const double gl12[12][2] = {
	{ 0.0092196828766403782, 0.023587668193255786 },
	{ 0.047941371814762546, 0.053469662997659193 },
	{ 0.1150486629028476, 0.080039164271673152 },
	{ 0.20634102285669131, 0.10158371336153299 },
	{ 0.31608425050090988, 0.11674626826917742 },
	{ 0.4373832957442656, 0.12457352290670139 },
	{ 0.5626167042557344, 0.12457352290670139 },
	{ 0.68391574949909018, 0.11674626826917742 },
	{ 0.79365897714330869, 0.10158371336153299 },
	{ 0.88495133709715246, 0.080039164271673152 },
	{ 0.95205862818523745, 0.053469662997659193 },
	{ 0.99078031712335957, 0.023587668193255786 },
};
static const double gl16[16][2] = {
	{ 0.0052995325041749752, 0.013576229705876974 },
	{ 0.0277124884633837, 0.031126761969323905 },
	{ 0.067184398806084122, 0.047579255841246441 },
	{ 0.1222977958224985, 0.062314485627766952 },
	{ 0.19106187779867811, 0.07479799440828841 },
	{ 0.27099161117138637, 0.084578259697501323 },
	{ 0.35919822461037049, 0.091301707522461806 },
	{ 0.45249374508118129, 0.094725305227534251 },
	{ 0.54750625491881877, 0.094725305227534251 },
	{ 0.64080177538962957, 0.091301707522461806 },
	{ 0.72900838882861363, 0.084578259697501323 },
	{ 0.80893812220132189, 0.07479799440828841 },
	{ 0.87770220417750155, 0.062314485627766952 },
	{ 0.93281560119391593, 0.047579255841246441 },
	{ 0.9722875115366163, 0.031126761969323905 },
	{ 0.99470046749582508, 0.013576229705876974 },
};
static const double (*const gl[ANN_NRULES])[2] = { gl4, gl6, gl8, gl12, gl16 };

/* integrals over a range of r */
struct acc {
	double I0, J;		/* of gamma and (ro^2 - r^2) gamma */
	double sI0, sJ;		/* sums of the magnitudes of the pieces */
	double dI0[2], dJ[2];	/* d/dp', d/dC */
	int left;		/* gl_r()'s panels left */
};

/* one canonical evaluation: p >= 0 (p = 0: C >= 0) */
struct geo {
	struct ann_rules *ru;
	double c, K, ty, p, C, ro, ro2;
	double D2, D;
	double ip;		/* 1/p' */
	double sb;		/* sqrt(-2p'C) for C < 0 */
	double zr, zi;		/* the branch point nearest to the edge, in
				   t = sigma - tau_y */
};

struct ctx {
	struct annulus *a;
	double Q, rm;
};

struct pctx {
	struct annulus a;
	double dpdx, Q, th;
	int bad;
	int lnK;
};

static int	rules(struct annulus *);
static const double (*gj(struct ann_rules *, int))[2];
static double	rho(double, double, double, double);
static int	pick(double);
static void	order_rules(const double (*)[1 + ANN_NRULES], int, double,
		    double *);
static double	pw(double, double);
static void	acc_zero(struct acc *);
static inline void sig_node(const struct geo *, int, double, double, double,
		    double *);
static void	gl_sigma(const struct geo *, int, double, double, double,
		    double *, int);
static void	int_sigma(const struct geo *, int, double, double, double,
		    double *);
static void	gl_r_rule(const struct geo *, double, double, int,
		    struct acc *);
static void	acc_add(struct acc *, const struct acc *, double);
static void	gl_r(const struct geo *, double, double, struct acc *, int,
		    double, double);
static int	near_r(const struct geo *, double, double, double *,
		    double *);
static int	pick_from(double, const double *, int);
static int	rule_max(int, int);
static void	layer(const struct geo *, int, double, double, double, int,
		    struct acc *);
static void	wall_sigma(const struct geo *, int, double, double, double,
		    struct acc *);
static void	flow_over(const struct geo *, double, double, struct acc *);
static void	u_log1p(double, double *, double *, double *);
static void	bingham_edge(const struct geo *, double, double, double *,
		    double *, double *);
static void	bingham_piece(const struct geo *, double, double, double,
		    double, struct acc *);
static int	setup(struct annulus *, double, double, struct geo *,
		    double *);
static int	fn(double, double, struct flow2_eval *, void *);
static void	mkstate(struct annulus *, double, double,
		    struct annulus_state *);
static void	no_flow(const struct annulus *, double,
		    struct annulus_state *);
static int	at_p(struct annulus *, double, double, struct annulus_state *,
		    double *, double *);
static double	q_of(double, void *);
static int	scan_roots(struct pctx *, const double *, int, double,
		    double *);
static int	fits_root(const struct pctx *, double);
static int	hump(struct pctx *, double, double, double, double, int,
		    double *, double *);
static int	scan_solve(const struct annulus *, double, double, int,
		    const double *, int, double *);
static double	stress_scale(const struct annulus *, double, double);
static double	gamma_at(const struct annulus *, double, double, double);
static double	cx_rm2(const struct annulus *);
static double	start_C(const struct annulus *, double, enum slit_type,
		    double, double, double, double);
struct thin;
static void	thin_start(struct annulus *, const struct thin *, double *,
		    double *);

static int
bad_ann(const struct annulus *a)
{
	return !(isfinite(a->U) && a->tau_y >= 0 && isfinite(a->tau_y) &&
	    a->K > 0 && isfinite(a->K) && a->n >= ANN_NMIN && a->n <= 1e3 &&
	    a->ri > 0 && a->ro > a->ri && isfinite(a->ro));
}

int
annulus_check(const struct annulus *a)
{
	return bad_ann(a) ? SLIT_EDOMAIN : SLIT_OK;
}

void
annulus_slit(const struct annulus *a, struct hb_slit *s)
{
	s->U = a->U;
	s->tau_y = a->tau_y;
	s->K = a->K;
	s->n = a->n;
	s->h = a->ro - a->ri;
	s->b = PI * (a->ri + a->ro);
}

/* the Gauss-Jacobi rule k for the material's n, made on first use */
static const double (*gj(struct ann_rules *ru, int k))[2]
{
	double x[16], w[16];
	int i;

	if (!(ru->ready & (1u << k))) {
		if (quad_gauss_jacobi(gj_sizes[k], ru->c, x, w) != 0)
			return NULL;
		for (i = 0; i < gj_sizes[k]; i++) {
			ru->gj[k][i][0] = x[i];
			ru->gj[k][i][1] = w[i];
		}
		ru->ready |= 1u << k;
	}
	return (const double (*)[2])ru->gj[k];
}

static int
rules(struct annulus *a)
{
	double c = 1 / a->n, x[4], w[4];

	if (a->rules.c == c)
		return 0;
	a->rules.c = c;
	a->rules.ready = 0;
	order_rules(pole_tab, (int)(sizeof(pole_tab) / sizeof(pole_tab[0])),
	    c, a->rules.pole);
	order_rules(zero_tab, (int)(sizeof(zero_tab) / sizeof(zero_tab[0])),
	    c, a->rules.zero);
	if (quad_gauss_jacobi(2, c - 1, x, w) != 0)
		return -1;
	a->rules.gjm[0][0] = x[0];
	a->rules.gjm[0][1] = w[0];
	a->rules.gjm[1][0] = x[1];
	a->rules.gjm[1][1] = w[1];
	/* a rule now, so that a bad n shows at once */
	return quad_gauss_jacobi(4, c, x, w);
}

/*
 * The Bernstein ellipse parameter of the point zr + i zi for [a, b]
 * (only as far as the rules need it: beyond 2 |w| > 2e4, RHO_FAR).
 */
static double
rho(double a, double b, double zr, double zi)
{
	double wr = (2 * zr - a - b) / (b - a), wi = 2 * zi / (b - a), ae;

	if (wr * wr + wi * wi > 1e8)	/* rho > 2|w| - 1/|w| > 2e4 */
		return RHO_FAR;
	ae = 0.5 * (sqrt((wr - 1) * (wr - 1) + wi * wi) +
	    sqrt((wr + 1) * (wr + 1) + wi * wi));
	return ae + sqrt((ae - 1) * (ae + 1));
}

/*
 * The rule for a panel of ellipse parameter r, or -1 when it must be
 * split: m nodes when r^(2m) > e^33 (an error of a few 1e-15 of the
 * integral at most; the results are verified to 1e-12), for a singular
 * point of order at most 1 (a pole, a square root, a zero (r - r_k)^c).
 */
static int
pick(double r)
{
	return pick_from(r, pick_need, ANN_NRULES);
}

/* the rule that meets two needs: the larger, or -1 (split) if either is */
static int
rule_max(int k, int k0)
{
	return k < 0 || k0 < 0 ? -1 : k > k0 ? k : k0;
}

/* the first rule k < n whose need[k] r reaches, or -1 */
static int
pick_from(double r, const double *need, int n)
{
	int k;

	for (k = 0; k < n; k++)
		if (r >= need[k])
			return k;
	return -1;
}

/* x^c, exactly x for the Bingham c = 1 */
static double
pw(double x, double c)
{
	return c == 1 ? x : pow(x, c);
}

static void
acc_zero(struct acc *A)
{
	A->I0 = A->J = A->sI0 = A->sJ = 0;
	A->dI0[0] = A->dI0[1] = A->dJ[0] = A->dJ[1] = 0;
}

/*
 * One node sigma = tau_y + t of a layer: adds wt times r/S, (ro^2 - r^2)
 * r/S and their derivatives in p' and C at fixed sigma into v[0..6).
 */
static inline void
sig_node(const struct geo *g, int outer, double t, double wt, double s,
    double *v)
{
	double sig = g->ty + t, S, r, iS, iS2, drC, drp, f0, f0p, f0C, w2;

	if (g->C < 0)
		/* sigma^2 - sb^2 = (t + delta)(sigma + sb), delta = tau_y -
		 * sb, without cancellation near the branch point */
		S = sqrt((t - g->zr) * (sig + g->sb));
	else
		S = sqrt(sig * sig + 2 * g->p * g->C);
	iS = 1 / S;
	if (outer) {
		r = (sig + S) * g->ip;
		drC = iS;		/* dr/dC = 1/(p'r + s sigma) = 1/S */
	} else {
		r = 2 * fabs(g->C) / (sig + S);
		drC = s * iS;		/* 1/(s S) */
	}
	iS2 = iS * iS;
	f0 = r * iS;
	drp = -0.5 * r * r * drC;
	f0C = (drC - r * g->p * iS2) * iS;
	f0p = (drp - r * g->C * iS2) * iS;
	w2 = g->ro2 - r * r;
	v[0] += wt * f0;
	v[1] += wt * w2 * f0;
	v[2] += wt * f0p;
	v[3] += wt * f0C;
	v[4] += wt * (w2 * f0p - 2 * r * f0 * drp);
	v[5] += wt * (w2 * f0C - 2 * r * f0 * drC);
}

/* Gauss-Legendre panels on [a, b] of t, with the weight (t/K)^c */
static void
gl_sigma(const struct geo *g, int outer, double s, double a, double b,
    double *v, int depth)
{
	double h, t, wt, r;
	int k, i;

	/* the branch point of 1/S, and the zero of (t/K)^c at t = 0; a NaN
	 * rho is not split (it would split every panel, 2^MAXDEPTH) */
	r = rho(a, b, g->zr, g->zi);
	k = rule_max(pick(r), pick_from(rho(a, b, 0, 0), g->ru->zero,
	    ANN_NRULES));
	if (k < 0 && depth < MAXDEPTH && !isnan(r)) {
		gl_sigma(g, outer, s, a, 0.5 * (a + b), v, depth + 1);
		gl_sigma(g, outer, s, 0.5 * (a + b), b, v, depth + 1);
		return;
	}
	if (k < 0)
		k = ANN_NRULES - 1;
	h = b - a;
	for (i = 0; i < sizes[k]; i++) {
		t = a + h * gl[k][i][0];
		wt = h * gl[k][i][1] * pw(t / g->K, g->c);
		sig_node(g, outer, t, wt, s, v);
	}
}

/*
 * The integrals from the edge (t = 0) to t = L of (t/K)^c times r/S and
 * the rest (v[0..6), as sig_node), FL = (L/K)^c: Gauss-Jacobi on [0, d],
 * d the longest start panel whose ellipse clears the branch point,
 * Gauss-Legendre panels beyond.
 */
static void
int_sigma(const struct geo *g, int outer, double s, double L, double FL,
    double *v)
{
	const double (*rule)[2];
	double d = L, f, t;
	int k, i, n;

	for (i = 0; i < 6; i++)
		v[i] = 0;
	if (!(L > 0))
		return;
	for (n = 0; (k = pick_from(rho(0, d, g->zr, g->zi), gj_need,
	    ANN_NGJ)) < 0 && n < 60; n++)
		d *= 0.25;
	if (k < 0)
		k = ANN_NGJ - 1;
	f = (d == L ? FL : pw(d / g->K, g->c)) * d;
	if ((rule = gj(g->ru, k)) == NULL) {
		v[0] = NAN;
		return;
	}
	for (i = 0; i < gj_sizes[k]; i++) {
		t = d * rule[i][0];
		sig_node(g, outer, t, f * rule[i][1], s, v);
	}
	if (d < L)
		gl_sigma(g, outer, s, d, L, v, 0);
}

/*
 * The nearest singular points of the direct integrand in r for the panel
 * [a, b]: *rr the rho of the four roots of |tau| = tau_y (complex when D^2
 * < 0), where the shear rate goes to 0 as (r - r_k)^c, and *r0 that of
 * r = 0, where it has a pole of order c (the stress C/r).
 */
static int
near_r(const struct geo *g, double a, double b, double *rr, double *r0)
{
	double r = RHO_FAR, x, im, re, q;
	int s;

	if (g->p > 0) {
		for (s = -1; s <= 1; s += 2) {
			re = s * g->ty / g->p;
			if (g->D2 >= 0) {
				im = 0;
				for (q = -1; q <= 1; q += 2) {
					x = rho(a, b, re + q * g->D / g->p, 0);
					if (x < r)
						r = x;
				}
			} else {
				im = sqrt(-g->D2) / g->p;
				x = rho(a, b, re, im);
				if (x < r)
					r = x;
			}
		}
	} else if (g->ty > 0) {
		x = rho(a, b, g->C / g->ty, 0);
		if (x < r)
			r = x;
	}
	*rr = r;
	*r0 = rho(a, b, 0, 0);
	return 0;
}

/* rule k on [a, b] of the direct integrand, added into A */
static void
gl_r_rule(const struct geo *g, double a, double b, int k, struct acc *A)
{
	double h = b - a, r, wt, tau, ex, F, gam, dg, w2;
	int i;

	for (i = 0; i < sizes[k]; i++) {
		r = a + h * gl[k][i][0];
		wt = h * gl[k][i][1];
		tau = -0.5 * g->p * r + g->C / r;
		ex = fabs(tau) - g->ty;
		if (!(ex > 0))
			continue;
		F = pw(ex / g->K, g->c);
		gam = tau > 0 ? F : -F;
		dg = g->c * F / ex;	/* d gamma/d tau */
		w2 = g->ro2 - r * r;
		A->I0 += wt * gam;
		A->J += wt * w2 * gam;
		A->sI0 += wt * F;
		A->sJ += wt * fabs(w2) * F;
		A->dI0[0] += wt * dg * -0.5 * r;
		A->dI0[1] += wt * dg / r;
		A->dJ[0] += wt * w2 * dg * -0.5 * r;
		A->dJ[1] += wt * w2 * dg / r;
	}
}

/* A += sgn B (sgn = 1 or -1); the magnitudes sI0, sJ always add */
static void
acc_add(struct acc *A, const struct acc *B, double sgn)
{
	A->I0 += sgn * B->I0;
	A->J += sgn * B->J;
	A->sI0 += B->sI0;
	A->sJ += B->sJ;
	A->dI0[0] += sgn * B->dI0[0];
	A->dI0[1] += sgn * B->dI0[1];
	A->dJ[0] += sgn * B->dJ[0];
	A->dJ[1] += sgn * B->dJ[1];
}

/*
 * Gauss-Legendre in r over [a, b], the shear rate evaluated directly.
 * Above c = 4.5 the pole at r = 0 and the zeros at the edges are each
 * steep, and their product more than either table says: the rule is then
 * checked against the same rule on the two halves, whose sum is taken
 * when the two agree within tI and tJ (< 0: 1e-14 of this panel's
 * magnitudes) or the rounding, and each half is taken on its own, with
 * half of them, otherwise.  A->left, PANELS_MAX where the halving
 * starts (tI < 0), counts down the panels it may visit: when none are
 * left, the integral is NaN (fn() refuses the point) rather than a long
 * wait or a silent error.
 */
static void
gl_r(const struct geo *g, double a, double b, struct acc *A, int depth,
    double tI, double tJ)
{
	double rr, r0, m, nI, nJ;
	struct acc W, H;
	int k;

	near_r(g, a, b, &rr, &r0);
	k = rule_max(pick_from(rr, g->ru->zero, ANN_NRULES), pick_from(r0,
	    g->ru->pole, ANN_NRULES));
	m = 0.5 * (a + b);
	/* (a NaN rho is not split: it would split every panel) */
	if (k < 0 && depth < MAXDEPTH && !isnan(rr) && !isnan(r0)) {
		gl_r(g, a, m, A, depth + 1, tI, tJ);
		gl_r(g, m, b, A, depth + 1, tI, tJ);
		return;
	}
	if (k < 0)
		k = ANN_NRULES - 1;
	if (!(g->c > 4.5)) {
		gl_r_rule(g, a, b, k, A);
		return;
	}
	if (tI < 0)
		A->left = PANELS_MAX;
	if (--A->left < 0) {
		A->I0 = NAN;
		return;
	}
	acc_zero(&W);
	acc_zero(&H);
	gl_r_rule(g, a, b, k, &W);
	gl_r_rule(g, a, m, k, &H);
	gl_r_rule(g, m, b, k, &H);
	if (!(isfinite(W.I0) && isfinite(W.J) && isfinite(H.sI0) &&
	    isfinite(H.sJ))) {
		/* an overflowed shear rate: fn() refuses the point */
		acc_add(A, &H, 1);
		return;
	}
	if (tI < 0) {
		tI = 1e-14 * H.sI0;
		tJ = 1e-14 * H.sJ;
	}
	/* never below the rounding of the sums, nor of the shear rate
	 * itself, c eps (|p'r/2| + |C/r|)/(|tau| - tau_y) of it, which near
	 * an edge is far above eps, nor of the weight ro^2 - r^2, eps ro^2
	 * (all of J's in a thin annulus: bounded by ro^2 times I's floor),
	 * nor of a shear rate that underflows (a nearly plastic fluid's
	 * (t/K)^c, c up to 20) */
	nI = 16 * DBL_EPSILON * (H.sI0 + fabs(H.dI0[0] * g->p) +
	    fabs(H.dI0[1] * g->C));
	nJ = 16 * DBL_EPSILON * (H.sJ + fabs(H.dJ[0] * g->p) +
	    fabs(H.dJ[1] * g->C)) + g->ro2 * nI;
	nI += 64 * DBL_MIN * DBL_EPSILON * (1 + (b - a));
	nJ += 64 * DBL_MIN * DBL_EPSILON * (1 + (b - a) * g->ro2);
	if ((fabs(W.I0 - H.I0) <= fmax(tI, nI) && fabs(W.J - H.J) <=
	    fmax(tJ, nJ)) || depth >= MAXDEPTH) {
		acc_add(A, &H, 1);
		return;
	}
	gl_r(g, a, m, A, depth + 1, 0.5 * tI, 0.5 * tJ);
	gl_r(g, m, b, A, depth + 1, 0.5 * tI, 0.5 * tJ);
}

/*
 * The integral from the edge to the wall (or the point) rw of a layer,
 * times sgn, with the derivative terms of the moving end: F(sigma_w)
 * (r/S)(rw) d sigma_w/dx.
 */
static void
wall_sigma(const struct geo *g, int outer, double s, double rw, double sgn,
    struct acc *A)
{
	double v[6], tau, sw, L, Fw, Sw, f0, w2, sc;

	tau = -0.5 * g->p * rw + g->C / rw;
	sw = s * tau;
	L = sw - g->ty;
	if (!(L > 0))
		return;
	Fw = pw(L / g->K, g->c);
	int_sigma(g, outer, s, L, Fw, v);
	Sw = fabs(0.5 * g->p * rw + g->C / rw);
	f0 = rw / Sw;
	w2 = g->ro2 - rw * rw;
	A->I0 += sgn * v[0];
	A->J += sgn * v[1];
	A->sI0 += fabs(v[0]);
	A->sJ += fabs(v[1]);
	/* d sigma_w/dp' = -s rw/2, d sigma_w/dC = s/rw */
	sc = sgn * Fw * f0;
	A->dI0[0] += sgn * v[2] + sc * -0.5 * s * rw;
	A->dI0[1] += sgn * v[3] + sc * s / rw;
	A->dJ[0] += sgn * v[4] + sc * w2 * -0.5 * s * rw;
	A->dJ[1] += sgn * v[5] + sc * w2 * s / rw;
}

/*
 * A layer over [ra, rb] whose plug edge is e (inner layer: e >= rb, outer
 * layer: e <= ra); real: the edge is the end of the range.  The Bingham
 * fluid's in closed form (bingham_piece()).
 */
static void
layer(const struct geo *g, int outer, double ra, double rb, double e,
    int real, struct acc *A)
{
	double s, sgn, near, far;
	struct acc B;

	s = outer ? -1 : (g->C > 0 ? 1 : -1);
	if (g->c == 1) {
		bingham_piece(g, ra, rb, e, s, A);
		return;
	}
	sgn = outer ? -1 : s;
	if (real) {
		wall_sigma(g, outer, s, outer ? rb : ra, sgn, A);
		return;
	}
	near = outer ? ra : rb;
	far = outer ? rb : ra;
	if (isfinite(e) && fabs(e - near) <= rb - ra) {
		/* the edge is near: the layer from the edge to the far end
		 * less the part beyond the near end */
		wall_sigma(g, outer, s, far, sgn, A);
		acc_zero(&B);
		wall_sigma(g, outer, s, near, sgn, &B);
		acc_add(A, &B, -1);
		return;
	}
	gl_r(g, ra, rb, A, 0, -1, -1);
}

/* all the layers within [ra, rb] */
static void
flow_over(const struct geo *g, double ra, double rb, struct acc *A)
{
	double em, ep;

	acc_zero(A);
	if (!(rb > ra) || (g->p == 0 && g->C == 0))
		return;
	if (g->D2 < 0) {
		if (g->c == 1)
			bingham_piece(g, ra, rb, NAN, -1, A);
		else
			gl_r(g, ra, rb, A, 0, -1, -1);
		return;
	}
	em = g->C == 0 ? 0 : 2 * fabs(g->C) / (g->D + g->ty);
	ep = g->p > 0 ? (g->ty + g->D) / g->p : INFINITY;
	if (em > ra)
		layer(g, 0, ra, em < rb ? em : rb, em, em <= rb, A);
	if (ep < rb)
		layer(g, 1, ep > ra ? ep : ra, rb, ep, ep >= ra, A);
}

/*
 * The Bingham fluid (c = 1) in closed form.  In a sheared piece [a, b]
 * of stress sign s the shear rate is (tau - s tau_y)/K, so
 *   K integral of gamma          = -p'(b^2 - a^2)/4 + C ln(b/a)
 *                                  - s tau_y (b - a),
 * and with the edge e of the layer (tau(e) = s tau_y) the same integrand
 * is tau(r) - tau(e) = -x (p'/2 + C/(r e)), x = r - e: from e to w,
 * d = w - e, u = d/e,
 *   G = integral of (tau - tau(e)) = -p'd^2/4 - C g1(u),
 * and with the weight ro^2 - r^2 = (ro^2 - e^2) - x (2e + x),
 *   (ro^2 - e^2) G + p'(2ed^3/3 + d^4/4)/2 + C (d^3/(3e) + e^2 g2(u)),
 * g1(u) = u - ln(1 + u), g2(u) = ln(1 + u) - u + u^2/2: nothing cancels
 * near the edge or in a thin annulus.  The shear rate is zero at the
 * edge, so the edges' motion adds nothing to the derivatives in p' and
 * C: those are the integrals of -r/2 and 1/r over the piece.
 */

/* g1(u) and g2(u), u > -1, to the rounding, and ln(1 + u): near 0 by
 * z = u/(2 + u), ln(1 + u) = 2 atanh z = 2(z + z^3/3 + z^5/5 + ...),
 * which makes them 2z^2/(1 - z) - 2S and 2z^3/(1 - z)^2 + 2S,
 * S = z^3/3 + z^5/5 + ..., each a sum of terms of one sign.  S to the
 * term z^(2m+1)/(2m+1), with m the least for which the first term left
 * out is below 1e-17 of the first, z^2 <= lim[m - 1]: lim[m - 1] =
 * (1e-17 (2m + 3)/3)^(1/m), rounded down; Horner from the smallest. */
static void
u_log1p(double u, double *g1, double *g2, double *l)
{
	static const double lim[17] = { 1.6e-17, 4.8e-9, 3.1e-6, 7.7e-5,
	    5.3e-4, 1.9e-3, 4.7e-3, 9.4e-3, 1.6e-2, 2.44e-2, 3.45e-2,
	    4.6e-2, 5.86e-2, 7.21e-2, 8.63e-2, 0.1009, 0.1159 };
	static const double odd[18] = { 1, 1.0 / 3, 1.0 / 5, 1.0 / 7,
	    1.0 / 9, 1.0 / 11, 1.0 / 13, 1.0 / 15, 1.0 / 17, 1.0 / 19,
	    1.0 / 21, 1.0 / 23, 1.0 / 25, 1.0 / 27, 1.0 / 29, 1.0 / 31,
	    1.0 / 33, 1.0 / 35 };
	double z, z2, q, sum;
	int m, k;

	if (u > 1 || u < -0.5) {
		*l = log1p(u);
		*g1 = u - *l;
		*g2 = *l - u + 0.5 * u * u;
		return;
	}
	z = u / (2 + u);	/* |z| <= 1/3: z^2 <= lim[16] */
	z2 = z * z;
	for (m = 1; m < 17 && z2 > lim[m - 1]; m++)
		;
	q = odd[m];
	for (k = m - 1; k >= 1; k--)
		q = q * z2 + odd[k];
	sum = z * z2 * q;
	*g1 = 2 * z2 / (1 - z) - 2 * sum;
	*g2 = 2 * z * z2 / ((1 - z) * (1 - z)) + 2 * sum;
	*l = 2 * (z + sum);
}

/* the edge terms from e to w: G, the rest of the weighted integral, and
 * ln(w/e) */
static void
bingham_edge(const struct geo *g, double e, double w, double *G, double *H,
    double *l)
{
	double d = w - e, d2 = d * d, g1, g2;

	u_log1p(d / e, &g1, &g2, l);
	*G = -0.25 * g->p * d2 - g->C * g1;
	*H = 0.5 * g->p * d2 * d * (2 * e / 3 + 0.25 * d) + g->C * (d2 * d /
	    (3 * e) + e * e * g2);
}

/*
 * The piece [a, b] of stress sign s, whose layer has its edge at e (not
 * finite: none).  A thin piece (b - a <= a) takes the edge terms from the
 * edge when it is near, else from a, with the stress excess there,
 * T = tau(a) - s tau_y, as a constant term; a thick one the plain closed
 * form, in which nothing cancels then.
 */
static void
bingham_piece(const struct geo *g, double a, double b, double e, double s,
    struct acc *A)
{
	double p = g->p, C = g->C, ro2 = g->ro2, w = b - a, ab = b + a, L, I,
	    J, Ga, Ha, La, Gb, Hb, Lb, T = 0, k = 1 / g->K;

	if (w <= a) {
		if (!(isfinite(e) && (fabs(e - a) <= w || fabs(e - b) <= w))) {
			e = a;
			T = -0.5 * p * a + C / a - s * g->ty;
		}
		Ga = Ha = La = Gb = Hb = Lb = 0;
		if (e != a)
			bingham_edge(g, e, a, &Ga, &Ha, &La);
		if (e != b)
			bingham_edge(g, e, b, &Gb, &Hb, &Lb);
		L = Lb - La;
		I = Gb - Ga + T * w;
		J = (g->ro - e) * (g->ro + e) * (Gb - Ga) + (Hb - Ha) + T *
		    ((g->ro - a) * (g->ro + a) * w - a * w * w - w * w * w / 3);
	} else {
		L = log1p(w / a);
		I = -0.25 * p * w * ab + C * L - s * g->ty * w;
		J = ro2 * I - (-0.125 * p * w * ab * (b * b + a * a) + 0.5 * C *
		    w * ab - s * g->ty * w * (b * b + a * b + a * a) / 3);
	}
	I *= k;
	J *= k;
	A->I0 += I;
	A->J += J;
	A->sI0 += fabs(I);
	A->sJ += fabs(J);
	A->dI0[0] -= 0.25 * w * ab * k;
	A->dI0[1] += L * k;
	A->dJ[0] -= 0.5 * (0.5 * ro2 * w * ab - 0.25 * w * ab * (b * b + a *
	    a)) * k;
	A->dJ[1] += (ro2 * L - 0.5 * w * ab) * k;
}

/* the canonical geometry of (p', C); *m = -1 when mirrored */
static int
setup(struct annulus *a, double p, double C, struct geo *g, double *m)
{
	double sb;

	if (rules(a) != 0 || !isfinite(p) || !isfinite(C))
		return -1;
	*m = p < 0 || (p == 0 && C < 0) ? -1 : 1;
	g->ru = &a->rules;
	g->c = 1 / a->n;
	g->K = a->K;
	g->ty = a->tau_y;
	g->p = *m * p;
	g->C = *m * C;
	g->ro = a->ro;
	g->ro2 = a->ro * a->ro;
	g->ip = 1 / g->p;
	g->D2 = g->ty * g->ty + 2 * g->p * g->C;
	g->D = g->D2 >= 0 ? sqrt(g->D2) : NAN;
	g->sb = 0;
	if (g->C > 0 || g->p == 0) {
		g->zr = -g->ty;
		g->zi = sqrt(2 * g->p * g->C);
	} else {
		/* the real branch point sb = sqrt(-2p'C) < tau_y: t = -delta,
		 * delta = tau_y - sb = D^2/(tau_y + sb) */
		sb = g->sb = sqrt(-2 * g->p * g->C);
		g->zr = g->D2 >= 0 && g->ty + sb > 0 ? -g->D2 / (g->ty + sb) :
		    0;
		g->zi = 0;
	}
	return 0;
}

static int
fn(double p, double th, struct flow2_eval *ev, void *v)
{
	struct ctx *cx = v;
	struct annulus *a = cx->a;
	struct geo g;
	struct acc A;
	double m, C = th * cx->rm, ri = a->ri, ro = a->ro, A2;

	if (setup(a, p, C, &g, &m) != 0)
		return -1;
	flow_over(&g, ri, ro, &A);
	A2 = (ro - ri) * (ro + ri);
	ev->F1 = a->U + m * A.I0;
	ev->F2 = PI * (A2 * a->U + m * A.J) - cx->Q;
	ev->J[0][0] = A.dI0[0];
	ev->J[0][1] = A.dI0[1] * cx->rm;
	ev->J[1][0] = PI * A.dJ[0];
	ev->J[1][1] = PI * A.dJ[1] * cx->rm;
	/*
	 * The rounding of the stress |tau| - tau_y = |-p'r/2 + C/r| - tau_y
	 * in the integrals: eps times the integral of d gamma/d tau times
	 * |p'|r/2 + |C|/r + tau_y, the last by Cauchy-Schwarz at most
	 * tau_y sqrt(2 |dI/dp'| dI/dC) (d gamma/d tau >= 0 everywhere)
	 */
	ev->s1 = fabs(a->U) + A.sI0;
	ev->r1 = fabs(A.dI0[0] * p) + fabs(A.dI0[1] * C) + a->tau_y *
	    sqrt(2 * fabs(A.dI0[0])) * sqrt(fabs(A.dI0[1]));
	ev->s2 = fabs(cx->Q) + PI * (A2 * fabs(a->U) + A.sJ);
	ev->r2 = PI * (fabs(A.dJ[0] * p) + fabs(A.dJ[1] * C) + a->tau_y *
	    sqrt(2 * fabs(A.dJ[0])) * sqrt(fabs(A.dJ[1])));
	if (!(ev->s1 > 0))
		ev->s1 = DBL_MIN;
	if (!(ev->s2 > 0))
		ev->s2 = DBL_MIN;
	/* a scale that overflowed would make any residual 0 */
	return isfinite(ev->F1) && isfinite(ev->F2) && isfinite(ev->s1) &&
	    isfinite(ev->s2) && isfinite(ev->r1) && isfinite(ev->r2) ? 0 : -1;
}

static double
gamma_at(const struct annulus *a, double p, double C, double r)
{
	double tau = -0.5 * p * r + C / r, ex = fabs(tau) - a->tau_y, F;

	if (!(ex > 0))
		return 0;
	F = pw(ex / a->K, 1 / a->n);
	return tau > 0 ? F : -F;
}

static void
no_flow(const struct annulus *a, double dpdx, struct annulus_state *st)
{
	st->type = SLIT_NO_FLOW;
	st->dpdx = a->tau_y == 0 && isnan(dpdx) ? 0 : dpdx;
	st->C = a->tau_y == 0 ? 0 : NAN;
	st->tau_wi = st->tau_wo = a->tau_y == 0 ? 0 : NAN;
	st->r1 = a->ri;
	st->r2 = a->ro;
	st->gamma_wi = st->gamma_wo = 0;
}

static void
mkstate(struct annulus *a, double p, double C, struct annulus_state *st)
{
	struct geo g;
	double m, em, ep, ri = a->ri, ro = a->ro;

	st->dpdx = p;
	st->C = C;
	st->tau_wi = -0.5 * p * ri + C / ri;
	st->tau_wo = 0.5 * p * ro - C / ro;
	st->gamma_wi = gamma_at(a, p, C, ri);
	st->gamma_wo = gamma_at(a, p, C, ro);
	if (setup(a, p, C, &g, &m) != 0 || a->tau_y == 0 || g.D2 < 0 ||
	    (g.p == 0 && g.C == 0)) {
		st->type = SLIT_NO_PLUG;
		st->r1 = st->r2 = NAN;
		if (g.p == 0 && g.C == 0 && a->tau_y > 0)
			no_flow(a, p, st);
		return;
	}
	em = g.C == 0 ? 0 : 2 * fabs(g.C) / (g.D + g.ty);
	ep = g.p > 0 ? (g.ty + g.D) / g.p : INFINITY;
	if (em >= ro || ep <= ri) {
		st->type = SLIT_NO_PLUG;
		st->r1 = st->r2 = NAN;
		return;
	}
	st->r1 = em > ri ? em : ri;
	st->r2 = ep < ro ? ep : ro;
	if (em > ri && ep < ro)
		st->type = SLIT_PLUG_DETACHED;
	else if (ep < ro)
		st->type = SLIT_PLUG_AT_MOVING_WALL;
	else if (em > ri)
		st->type = SLIT_PLUG_AT_FIXED_WALL;
	else
		no_flow(a, p, st);
}

int
annulus_dpdx(struct annulus *a, double Q, struct annulus_state *st)
{
	return annulus_dpdx_slit(a, Q, st, NULL);
}

/* rm^2 of the mid radius */
static double
cx_rm2(const struct annulus *a)
{
	double rm = 0.5 * (a->ri + a->ro);

	return rm * rm;
}

/*
 * The start for C from the slit approximation's state (y from the outer
 * wall): a plug on a wall puts the edge of the sheared layer where the
 * slit has it, a detached plug its middle, no plug the mean of the two
 * wall stresses.
 */
static double
start_C(const struct annulus *a, double p, enum slit_type type, double y1,
    double y2, double tw0, double twh)
{
	double ro = a->ro, ri = a->ri, T = p < 0 ? -a->tau_y : a->tau_y, c1,
	    c2;

	/* tau = -p'r/2 + C/r is +-tau_y at the slit's edges, r = ro - y */
	c1 = (ro - y2) * (T + 0.5 * p * (ro - y2));
	c2 = (ro - y1) * (-T + 0.5 * p * (ro - y1));
	switch (type) {
	case SLIT_PLUG_AT_FIXED_WALL:
		return c1;
	case SLIT_PLUG_AT_MOVING_WALL:
		return c2;
	case SLIT_PLUG_DETACHED:
		return 0.5 * (c1 + c2);
	default:
		return 0.5 * (ro * (0.5 * p * ro - tw0) + ri * (twh + 0.5 * p *
		    ri));
	}
}

/* the slit approximation's solution, as thin_start() takes it */
struct thin {
	enum slit_type type;
	double p, tw0, twh;	/* p', the wall stresses */
	double y1, y2, hy2;	/* the plug's edges, h - y2 */
	double g0, gh;		/* |du/dy| at the walls (not for n = 1) */
};

/* one node of thin_start()'s moments: f' (weight fp) times z^k in m[k],
 * f (weight f) times 1 and z^2 in m[4], m[5] */
static inline void
thin_node(double z, double fp, double f, double *m)
{
	double z2 = z * z;

	m[0] += fp;
	m[1] += fp * z;
	m[2] += fp * z2;
	m[3] += fp * z2 * z;
	m[4] += f;
	m[5] += f * z2;
}

/*
 * thin_start()'s moments over a sheared layer from its edge (where the
 * excess over the yield vanishes; z = ze there) a length L along dir
 * (+-1) to a wall of shear rate magnitude gw and stress sign sg, times
 * wt: 2-node Gauss-Jacobi of the weights x^(c-1) (f') and x^c (f).
 */
static void
thin_layer(const struct annulus *a, const double (*rc)[2], double P,
    double ze, double L, double dir, double gw, double sg, double wt,
    double *m)
{
	double c = a->rules.c;
	int i;

	for (i = 0; i < 2; i++) {
		thin_node(ze + dir * L * a->rules.gjm[i][0], wt *
		    a->rules.gjm[i][1] * c * gw / P, 0, m);
		thin_node(ze + dir * L * rc[i][0], 0, wt * L * rc[i][1] * sg *
		    gw, m);
	}
}

/* the stress s1 of a wall sheared at s0 is beyond twice its excess */
static int
far_wall(double s0, double s1, double ty)
{
	double ex = fabs(s0) - ty;

	return ex > 0 && !(fabs(s1 - s0) <= 2 * ex);
}

/*
 * The start from the slit approximation's solution t (y from the outer
 * wall; tw0 - p'y = -tau), corrected to first order in h/rm.  With
 * r = rm - z, z = y - h/2, the stress is
 *   sigma = -tau = sm - p'z + (sm z - p'z^2/2)/rm + O((h/rm)^2),
 * sm = sigma(rm), and the flow is b int u dy - 2 pi int z u dy, so at the
 * slit's solution the annulus misses the sliding wall's speed by
 *   dU = int f'(sigma) ds dy      (ds the first-order term above)
 * and the flow by
 *   dQ = b int f' ds (h - y) dy - 2 pi int f(sigma) (H^2 - z^2)/2 dy
 * (f the shear rate of a stress, H = h/2); one Newton step with the
 * slit's own derivatives (d sigma/d sm = 1, d sigma/dp' = -z) removes
 * them, leaving errors of second order.  The integrals run over the
 * slit's sheared layers, in which f' = (c/K)(u/K)^(c-1) with the excess
 * u = |p'| |y - ye| over the yield at the edge ye (thin_layer()); a flow
 * with no plug is the difference of two layers from the edge where the
 * stress would reach the yield, or where that is farther than h from the
 * gap, 4-node Gauss-Legendre in y.  Where there is no such correction (no
 * flow, p' = 0, a non-finite step, a step beyond the linearisation: see
 * far_wall()), the slit's p' and start_C().
 */
static void
thin_start(struct annulus *a, const struct thin *t, double *p0,
    double *C0)
{
	const double (*rc)[2] = gj(&a->rules, 0);
	double h = a->ro - a->ri, H = 0.5 * h, rm = 0.5 * (a->ri + a->ro),
	    c = a->rules.c, K = a->K, p = t->p, P = fabs(p),
	    sm = t->tw0 - p * H, m[6] = { 0, 0, 0, 0, 0, 0 }, v[7], y, s, u,
	    F, ze, g0, gh, s0, sh, det, dsm, dp;
	int i;

	*p0 = p;
	*C0 = start_C(a, p, t->type, t->y1, t->y2, t->tw0, t->twh);
	if (t->type == SLIT_NO_FLOW || rc == NULL || !isfinite(*C0) ||
	    !(P > 0))
		return;
	s0 = t->tw0 > 0 ? 1 : -1;	/* the stress's sign at y = 0, */
	sh = t->twh > 0 ? -1 : 1;	/* at y = h: sigma(h) = -twh */
	if (t->type != SLIT_NO_PLUG) {
		/* [0, y1] to the fixed wall, [y2, h] to the sliding one */
		g0 = a->n == 1 ? P * t->y1 / K : t->g0;
		gh = a->n == 1 ? P * t->hy2 / K : t->gh;
		if (t->y1 > 0)
			thin_layer(a, rc, P, t->y1 - H, t->y1, -1, g0, s0, 1,
			    m);
		if (t->hy2 > 0)
			thin_layer(a, rc, P, t->y2 - H, t->hy2, 1, gh, sh, 1,
			    m);
	} else {
		/* sigma = +-tau_y at y = ze + H: beyond the gap, or (tau_y
		 * = 0) in it */
		ze = (t->tw0 - s0 * a->tau_y) / p - H;
		g0 = a->n == 1 ? P * fabs(ze + H) / K : t->g0;
		gh = a->n == 1 ? P * fabs(H - ze) / K : t->gh;
		if (fabs(ze) <= H) {
			thin_layer(a, rc, P, ze, ze + H, -1, g0, s0, 1, m);
			thin_layer(a, rc, P, ze, H - ze, 1, gh, sh, 1, m);
		} else if (ze < -H && ze > -3 * H) {
			thin_layer(a, rc, P, ze, H - ze, 1, gh, sh, 1, m);
			thin_layer(a, rc, P, ze, -H - ze, 1, g0, s0, -1, m);
		} else if (ze > H && ze < 3 * H) {
			thin_layer(a, rc, P, ze, ze + H, -1, g0, s0, 1, m);
			thin_layer(a, rc, P, ze, ze - H, -1, gh, sh, -1, m);
		} else {
			for (i = 0; i < 4; i++) {
				y = h * gl4[i][0];
				s = t->tw0 - p * y;
				u = fabs(s) - a->tau_y;
				if (!(u > 0))
					return;
				F = pw(u / K, c);
				thin_node(y - H, h * gl4[i][1] * c * F / u,
				    h * gl4[i][1] * (s > 0 ? F : -F), m);
			}
		}
	}
	/* f' times 1, z, H - z, z (H - z), ds, ds (H - z), with the
	 * first-order stress ds = (sm z - p'z^2/2)/rm; f (H^2 - z^2)/2 */
	v[0] = m[0];
	v[1] = m[1];
	v[2] = H * m[0] - m[1];
	v[3] = H * m[1] - m[2];
	v[4] = (sm * m[1] - 0.5 * p * m[2]) / rm;
	v[5] = (sm * v[3] - 0.5 * p * (H * m[2] - m[3])) / rm;
	v[6] = 0.5 * (H * H * m[4] - m[5]);
	/* (dQ/b, dU) + [v2, -v3; v0, -v1] (dsm, dp') = 0 */
	det = v[3] * v[0] - v[2] * v[1];
	dsm = (v[1] * (v[5] - v[6] / rm) - v[3] * v[4]) / det;
	dp = (v[0] * (v[5] - v[6] / rm) - v[2] * v[4]) / det;
	if (!isfinite(dsm) || !isfinite(dp))
		return;
	/* a linearisation, so not where it moves a sheared wall's stress by
	 * more than twice its excess over the yield (a layer just above the
	 * yield beside a change of order stress times h/rm; a thick annulus,
	 * where a change of sm reaches the inner wall times rm/ri) */
	p = p + dp;
	s = rm * (0.5 * p * rm - (sm + dsm));
	if (far_wall(t->tw0, 0.5 * p * a->ro - s / a->ro, a->tau_y) ||
	    far_wall(-t->twh, 0.5 * p * a->ri - s / a->ri, a->tau_y))
		return;
	*p0 = p;
	*C0 = s;
}

int
annulus_start(struct annulus *a, double Q, double *p0, double *C0,
    double *dpdx_slit)
{
	struct hb_slit hs;
	struct hb_state hst;
	struct slit bs;
	struct slit_state bst;
	struct thin t;
	int r;

	*p0 = *C0 = NAN;
	if (dpdx_slit != NULL)
		*dpdx_slit = NAN;
	if (bad_ann(a) || !isfinite(Q) || rules(a) != 0)
		return SLIT_EDOMAIN;
	annulus_slit(a, &hs);
	if (a->n == 1) {
		/* (unverified where it is only the start) */
		hb_bingham_slit(&hs, hs.K, &bs);
		r = dpdx_slit != NULL ? slit_dpdx(&bs, Q, &bst) :
		    slit_dpdx_start(&bs, Q, &bst);
		t.type = bst.type;
		t.p = bst.dpdx;
		t.tw0 = bst.tau_w0;
		t.twh = bst.tau_wh;
		t.y1 = bst.y1;
		t.y2 = bst.y2;
		t.hy2 = bst.h_minus_y2;
		t.g0 = t.gh = NAN;	/* thin_start() makes them */
	} else {
		r = hb_dpdx(&hs, Q, &hst);
		t.type = hst.type;
		t.p = hst.dpdx;
		t.tw0 = hst.tau_w0;
		t.twh = hst.tau_wh;
		t.y1 = hst.y1;
		t.y2 = hst.y2;
		t.hy2 = hst.h_minus_y2;
		t.g0 = fabs(hst.gamma_w0);
		t.gh = fabs(hst.gamma_wh);
	}
	if (r == SLIT_OK) {
		if (dpdx_slit != NULL)
			*dpdx_slit = t.p;
		thin_start(a, &t, p0, C0);
	}
	return SLIT_OK;
}

int
annulus_dpdx_slit(struct annulus *a, double Q, struct annulus_state *st,
    double *dpdx_slit)
{
	struct hb_slit hs;
	struct flow2_eval ev;
	struct ctx cx;
	double p0, C0, g, S, ps, ts, p, th, ro = a->ro;
	int r;

	r = annulus_start(a, Q, &p0, &C0, dpdx_slit);
	if (r != SLIT_OK)
		return r;
	annulus_slit(a, &hs);
	if (Q == 0 && a->U == 0) {
		no_flow(a, NAN, st);
		return SLIT_OK;
	}
	S = 0.5 * hs.b * hs.h * hs.U;
	g = 6 * fabs(Q - S) / (hs.b * hs.h * hs.h) + fabs(hs.U) / hs.h;
	ts = a->tau_y + a->K * pw(g, a->n);
	if (!isfinite(p0) || !isfinite(C0)) {
		p0 = 2 * ts / hs.h;
		C0 = 0.5 * p0 * cx_rm2(a);
	}
	ps = flow2_pscale(p0, 2 * ts / hs.h);
	if (!(ts > 0) || !isfinite(ts))
		ts = ps = 1;
	cx.a = a;
	cx.Q = Q;
	cx.rm = 0.5 * (a->ri + ro);
	th = C0 / cx.rm;
	/* the residual is that of the last evaluation, at the solution */
	if (flow2_solve(fn, &cx, p0, th, ps, ts, &p, &th, &ev) != FLOW2_OK ||
	    !(flow2_resid(&ev) <= TOL_OK)) {
		if (flow2_solve_nested(fn, &cx, p0, C0 / cx.rm, ps, ts, &p,
		    &th, &ev) != FLOW2_OK ||
		    !(flow2_resid(&ev) <= TOL_OK))
			return SLIT_ENOCONV;
	}
	mkstate(a, p, th * cx.rm, st);
	return SLIT_OK;
}

double
annulus_residual(struct annulus *a, double Q, const struct annulus_state *st)
{
	struct flow2_eval ev;
	struct annulus_state chk;
	struct ctx cx;

	if (isnan(Q) || isnan(a->U))
		return NAN;
	if (st->type == SLIT_NO_FLOW)
		return Q == 0 && a->U == 0 ? 0 : INFINITY;
	cx.a = a;
	cx.Q = Q;
	cx.rm = 0.5 * (a->ri + a->ro);
	if (fn(st->dpdx, st->C / cx.rm, &ev, &cx) != 0)
		return INFINITY;
	mkstate(a, st->dpdx, st->C, &chk);
	if (chk.type != st->type)
		return INFINITY;
	return flow2_resid(&ev);
}

/* the state at a given p' and its flow rate */
static int
at_p(struct annulus *a, double p, double th0, struct annulus_state *st,
    double *Q, double *th)
{
	struct flow2_eval ev;
	struct ctx cx;
	double ts, t, h = a->ro - a->ri;

	if (p == 0 && a->U == 0) {
		no_flow(a, 0, st);
		*Q = 0;
		return 0;
	}
	cx.a = a;
	cx.Q = 0;
	cx.rm = 0.5 * (a->ri + a->ro);
	ts = fabs(p) * h / 2 + a->tau_y + a->K * pow(fabs(a->U) / h, a->n);
	if (!(ts > 0) || !isfinite(ts))
		ts = 1;
	if (isnan(th0))
		/* the zero of the stress mid-gap */
		th0 = 0.5 * p * cx.rm;
	if (flow2_solve_th(fn, &cx, p, th0, ts, &t, &ev) != FLOW2_OK)
		return -1;
	if (th != NULL)
		*th = t;
	*Q = ev.F2;
	mkstate(a, p, t * cx.rm, st);
	/* fixed walls hold the material where the pressure's force on it,
	 * p' pi (ro^2 - ri^2), is within what the yield stress on both walls
	 * can bear, 2 pi (ri + ro) tau_y: |p'|(ro - ri)/2 <= tau_y, as the
	 * slit's |p'|h <= 2 tau_y (F1 = 0 along a whole range of C there, any
	 * of which the root may land on, one a layer of 1e-17 m beside it) */
	if (st->type == SLIT_NO_FLOW || (a->U == 0 && a->tau_y > 0 &&
	    (ev.F2 == 0 || fabs(p) * (a->ro - a->ri) <= 2 * a->tau_y))) {
		no_flow(a, p, st);
		*Q = 0;
	}
	return 0;
}

int
annulus_solve_Q(struct annulus *a, double dpdx, double *Q,
    struct annulus_state *st)
{
	*Q = NAN;
	if (bad_ann(a) || !isfinite(dpdx) || rules(a) != 0)
		return SLIT_EDOMAIN;
	if (at_p(a, dpdx, NAN, st, Q, NULL) != 0)
		return SLIT_ENOCONV;
	return SLIT_OK;
}

static double
q_of(double x, void *v)
{
	struct pctx *pc = v;
	struct annulus_state st;
	double Q, th;

	if (pc->lnK)
		pc->a.K = exp(x);
	else
		pc->a.tau_y = x;
	if (!(pc->a.K > 0 && isfinite(pc->a.K)) || at_p(&pc->a, pc->dpdx,
	    pc->th, &st, &Q, &th) != 0) {
		pc->bad = 1;
		return NAN;
	}
	if (st.type != SLIT_NO_FLOW)
		pc->th = th;
	return Q - pc->Q;
}

/*
 * The roots of f = Q(x) - Q over a grid of the unknown (x[0..nx), in
 * the variable q_of() takes), each refined by Brent.  In the annulus the
 * flow need not be monotone in tau_y or K (with a sliding wall a plug on
 * the fixed wall gives way, as the yield stress falls or the consistency
 * grows, to a detached one that carries less), so a measured p' can fit
 * two values: all are found (each sign change of f on the grid, and the
 * two roots of a hump of f between grid points that reaches zero, found
 * by golden sections from each strict local extremum), each must pass
 * fits_root(), and the least is returned.  SLIT_OK with one root,
 * SLIT_ENOTUNIQUE with several or with a range of x over which f is zero
 * to TOL_MATCH, SLIT_ELOW when the flow is above every f (the pressure
 * too weak for it), SLIT_EHIGH below.  The grid's ends where the flow
 * cannot be computed (a nearly plastic fluid's shear rates overflow at a
 * small consistency: (stress/K)^(1/n), 1/n up to 20) are left out; a
 * flow beyond them could fit, so with no root the answer is then
 * SLIT_ENOCONV, not SLIT_ELOW or SLIT_EHIGH.
 */
static int
scan_roots(struct pctx *pc, const double *x, int nx, double sc, double *root)
{
	double f[SCAN_MAX], r, fr, xr, fmax = -INFINITY;
	int i, k, nroot = 0, flat = 0, ok, prev = 0, sg, lo, hi, trim;

	*root = NAN;
	/* [lo, hi): from the first point computed to the last */
	lo = hi = 0;
	for (i = 0; i < nx; i++) {
		pc->th = NAN;
		pc->bad = 0;
		f[i] = q_of(x[i], pc);
		if (pc->bad)
			f[i] = NAN;
		else {
			if (hi == 0)
				lo = i;
			hi = i + 1;
		}
	}
	pc->bad = 0;
	for (i = lo; i < hi; i++)
		if (isnan(f[i]))
			return SLIT_ENOCONV;
	trim = lo > 0 || hi < nx;
	x += lo;
	nx = hi - lo;
	memmove(f, f + lo, nx * sizeof f[0]);
	for (i = 0; i < nx; i++) {
		if (f[i] > fmax)
			fmax = f[i];
		if (fabs(f[i]) <= sc) {
			ok = fits_root(pc, x[i]);
			if (ok && prev)
				flat = 1;
			if (ok && nroot++ == 0)
				*root = x[i];
			prev = ok;
			continue;
		}
		prev = 0;
		if (i == 0 || fabs(f[i - 1]) <= sc || (f[i] > 0) == (f[i - 1] >
		    0))
			continue;
		pc->th = NAN;
		if (root_brent_fab(q_of, pc, x[i - 1], f[i - 1], x[i], f[i], 0,
		    200, &r) != ROOT_OK || pc->bad)
			return SLIT_ENOCONV;
		if (fits_root(pc, r) && nroot++ == 0)
			*root = r;
	}
	/* a hump of f between grid points that reaches zero: two roots */
	for (i = 1; i + 1 < nx; i++) {
		sg = f[i] < 0 ? 1 : -1;
		if (fabs(f[i]) <= sc || !(sg * f[i] > sg * f[i - 1]) ||
		    !(sg * f[i] > sg * f[i + 1]) || fabs(f[i - 1]) <= sc ||
		    fabs(f[i + 1]) <= sc)
			continue;
		if (hump(pc, x[i - 1], x[i], x[i + 1], f[i], sg, &r, &fr) != 0)
			return SLIT_ENOCONV;
		if ((fr > 0) == (f[i] > 0))
			continue;
		if (fr > fmax)
			fmax = fr;
		for (k = 0; k < 2; k++) {
			pc->th = NAN;
			if (root_brent_fab(q_of, pc, k ? r : x[i - 1], k ? fr :
			    f[i - 1], k ? x[i + 1] : r, k ? f[i + 1] : fr, 0, 200,
			    &xr) != ROOT_OK || pc->bad)
				return SLIT_ENOCONV;
			if (fits_root(pc, xr) && (nroot++ == 0 || xr < *root))
				*root = xr;
		}
	}
	if (nroot == 0)
		return trim ? SLIT_ENOCONV : fmax < 0 ? SLIT_ELOW : SLIT_EHIGH;
	return nroot > 1 || flat ? SLIT_ENOTUNIQUE : SLIT_OK;
}

/*
 * Golden sections for the extremum of f (the largest for sg = 1, the
 * least for -1) over [a, b] about the grid point m of value fm, stopped
 * once it has crossed zero: *x and *fx, 0; -1 when q_of() failed.
 */
static int
hump(struct pctx *pc, double a, double m, double b, double fm, int sg,
    double *x, double *fx)
{
	const double g = 0.38196601125010515;
	double u, fu;
	int n;

	*x = m;
	*fx = fm;
	for (n = 0; n < 40 && (*fx > 0) == (fm > 0) && b - a > 1e-7 *
	    (fabs(a) + fabs(b)); n++) {
		/* the point in the larger side */
		u = *x - a > b - *x ? *x - g * (*x - a) : *x + g * (b - *x);
		pc->th = NAN;
		fu = q_of(u, pc);
		if (pc->bad)
			return -1;
		if (sg * fu > sg * *fx) {
			if (u < *x)
				b = *x;
			else
				a = *x;
			*x = u;
			*fx = fu;
		} else if (u < *x)
			a = u;
		else
			b = u;
	}
	return 0;
}

/*
 * Whether the value x of the unknown gives the measured p' back through
 * the forward solve: a root of Q(x) - Q can be the rounding's, where the
 * flow at a fixed p' is too steep in the stress to be computed (a
 * consistency so small that the shear rates reach 1e40 /s)
 */
static int
fits_root(const struct pctx *pc, double x)
{
	struct annulus w = pc->a;
	struct annulus_state st;
	double h = w.ro - w.ri;

	if (pc->lnK)
		w.K = exp(x);
	else
		w.tau_y = x;
	if (annulus_dpdx(&w, pc->Q, &st) != SLIT_OK)
		return 0;
	if (st.type == SLIT_NO_FLOW)
		return 1;
	return fabs(st.dpdx - pc->dpdx) <= 1e-8 * (fabs(pc->dpdx) + 2 *
	    (stress_scale(&w, pc->dpdx, w.K) + w.tau_y) / h);
}

/* a stress scale of the flow at p' */
static double
stress_scale(const struct annulus *a, double p, double K)
{
	double h = a->ro - a->ri, g = fabs(a->U) / h, t;

	t = fabs(p) * h / 2 + (g > 0 ? K * pow(g, a->n) : 0);
	return t > 0 && isfinite(t) ? t : 1;
}

/*
 * The inverse for tau_y (lnK = 0) or K: scan_roots() over the grid x[0..nx)
 * of the unknown (its value, or ln K), the codes of a negative p' turned
 * to its own sense.  *root is the least root found.
 */
static int
scan_solve(const struct annulus *a, double Q, double dpdx, int lnK,
    const double *x, int nx, double *root)
{
	struct pctx pc;
	double sc;
	int e;

	pc.a = *a;
	if (lnK)
		pc.a.K = 1;
	else
		pc.a.tau_y = 0;
	if (bad_ann(&pc.a) || !isfinite(Q) || !isfinite(dpdx) ||
	    rules(&pc.a) != 0)
		return SLIT_EDOMAIN;
	pc.dpdx = dpdx;
	pc.Q = Q;
	pc.bad = 0;
	pc.lnK = lnK;
	sc = TOL_MATCH * (fabs(Q) + PI * (a->ro - a->ri) * (a->ro + a->ri) *
	    fabs(a->U));
	e = scan_roots(&pc, x, nx, sc, root);
	if (dpdx < 0 && (e == SLIT_ELOW || e == SLIT_EHIGH))
		e = e == SLIT_ELOW ? SLIT_EHIGH : SLIT_ELOW;
	return e;
}

/*
 * tau_y from Q and p': scan_roots() over 0 and a geometric grid of
 * yield stresses (factors of 2 about the flow's stress scale).
 */
int
annulus_solve_tau_y(struct annulus *a, double Q, double dpdx, double *tau_y,
    struct annulus_state *st)
{
	double x[SCAN_MAX], t0, Qd, r;
	int i, nx = 0, e;

	*tau_y = NAN;
	t0 = stress_scale(a, dpdx, a->K);
	x[nx++] = 0;
	for (i = -40; i <= 12; i++)
		x[nx++] = t0 * pow(2, i);
	e = scan_solve(a, Q, dpdx, 0, x, nx, &r);
	if (e != SLIT_OK && e != SLIT_ENOTUNIQUE)
		return e;
	*tau_y = a->tau_y = r;
	if (annulus_solve_Q(a, dpdx, &Qd, st) != SLIT_OK)
		return SLIT_ENOCONV;
	if (st->type == SLIT_NO_FLOW)
		return SLIT_ENOTUNIQUE;
	return e;
}

/*
 * K (eta) from Q and p'.  Between fixed walls C does not depend on K
 * (their condition, the integral of the shear rate across the gap, only
 * scales with it), so the flow goes exactly as K^(-1/n): K is k0
 * (Q(k0)/Q)^n from one forward solve, as in hb_solve_K().  Otherwise, or
 * should that fail, scan_roots() in ln K, factors of 4, or of 4^n for n
 * > 1, where the flow moves as K^(-1/n) in the sheared layers: factors
 * of 4 reach only 4^(30/n) in it from k0, which a tiny flow through a
 * nearly full plug's thin layers can lie beyond.
 */
int
annulus_solve_K(struct annulus *a, double Q, double dpdx, double *K,
    struct annulus_state *st)
{
	struct annulus w;
	double x[SCAN_MAX], g, k0, Qd, r, step;
	int i, nx = 0, e;

	*K = NAN;
	/* the consistency whose stress at the nominal shear rate is the
	 * pressure's over the gap */
	g = fabs(Q) / (PI * (a->ro + a->ri) * (a->ro - a->ri) * (a->ro -
	    a->ri)) + fabs(a->U) / (a->ro - a->ri);
	k0 = (fabs(dpdx) * (a->ro - a->ri) / 2 + a->tau_y) / pow(g > 0 ? g :
	    1, a->n);
	if (!(k0 > 0 && isfinite(k0)))
		k0 = 1;
	w = *a;
	w.K = k0;
	if (a->U == 0 && Q != 0 && !bad_ann(&w) && annulus_solve_Q(&w, dpdx,
	    &Qd, st) == SLIT_OK && Qd / Q > 0 && isfinite(Qd / Q)) {
		w.K = k0 * pow(Qd / Q, a->n);
		if (annulus_solve_Q(&w, dpdx, &Qd, st) == SLIT_OK &&
		    fabs(Qd - Q) <= 1e-10 * fabs(Q)) {
			*K = a->K = w.K;
			return SLIT_OK;
		}
	}
	step = 1.3862943611198906 * (a->n > 1 ? a->n : 1);
	for (i = -30; i <= 30; i++)
		x[nx++] = log(k0) + i * step;
	e = scan_solve(a, Q, dpdx, 1, x, nx, &r);
	if (e != SLIT_OK && e != SLIT_ENOTUNIQUE)
		return e;
	*K = a->K = exp(r);
	if (annulus_solve_Q(a, dpdx, &Qd, st) != SLIT_OK)
		return SLIT_ENOCONV;
	return e;
}

void
annulus_profile_at(struct annulus *a, const struct annulus_state *st,
    double r, double *u, double *tau, double *gamma)
{
	struct geo g;
	struct acc A;
	double m, uu, tt, gg;

	if (!(r >= a->ri && r <= a->ro)) {
		uu = tt = gg = NAN;
		goto out;
	}
	if (st->type == SLIT_NO_FLOW) {
		uu = gg = 0;
		tt = -0.5 * st->dpdx * r + st->C / r;
		goto out;
	}
	tt = -0.5 * st->dpdx * r + st->C / r;
	gg = gamma_at(a, st->dpdx, st->C, r);
	if (setup(a, st->dpdx, st->C, &g, &m) != 0) {
		uu = NAN;
		goto out;
	}
	if (r - a->ri <= a->ro - r) {
		flow_over(&g, a->ri, r, &A);
		uu = a->U + m * A.I0;
	} else {
		flow_over(&g, r, a->ro, &A);
		uu = -m * A.I0 + 0.0;	/* not -0 at the wall */
	}
out:
	if (u != NULL)
		*u = uu;
	if (tau != NULL)
		*tau = tt;
	if (gamma != NULL)
		*gamma = gg;
}
