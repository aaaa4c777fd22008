/*
 * Bingham flow in a slit (PHYSICS.md section 2).
 *
 * The profile.  With tau(y) = tau(0) - p'y and the Bingham law, the shear
 * rate is p'(y1 - y)/eta below the plug, 0 in it and p'(y2 - y)/eta above
 * it, for either sign of p' (y1 <= y2 the plug edges).  A wall layer of
 * thickness a therefore changes the velocity by p'a^2/(2 eta) and carries
 * the flow p'a^3/(3 eta) per width; everything below is exact algebra on
 * those pieces (trapezoid and Simpson are exact on them).
 *
 * Forward solve (Q given).  Symmetry reduces every case to a canonical one.
 * With S = b h U/2 (the Couette flow) the sign of p' is that of Q - S.  The
 * mirror x -> -x maps (Q, S, p', tau) to (-Q, -S, -p', -tau); the wall swap
 * (y -> h - y seen from the sliding wall) maps (Q, S) to (Q - 2S, -S) and
 * keeps p', swapping the wall layers, the wall stresses and the types
 * "plug at moving wall" / "plug at fixed wall".  Together they give
 * q >= s >= 0, p' >= 0, i.e. T >= 0 and 0 <= V <= 1, where
 *   V >= 3/4             no plug, P = 1 - V (3.19)
 *   1/2 < V < 3/4        plug at the moving wall, P = 4V^3/(27 (2V-1)^2)
 *                        (3.17), if that plug is wide enough:
 *                        P (1 - y1/h) <= 2T; else detached
 *   otherwise            detached plug: the quintic (3.16), solved for A
 *                        (for V = 0 the cubic (3.20) in closed form).
 * The original V maps to V/(2V-1) when V > 1 and to |V|/(1 + 2|V|) when
 * V < 0, so V in (3/4, 3/2] has no plug, V > 3/2 can have a plug on the
 * fixed wall ((3.18) P = -4V^3/27), V < 0 and V = infinity (Q = 0) always
 * have a detached plug.  The differences 1 - V and 2V - 1 of the canonical
 * flow are formed from the original Q and S, not from V, so that they keep
 * their relative precision.  A thin sheared layer is likewise computed
 * from a sum, not as a small difference (see detached()), and the state
 * keeps h - y2 beside y2.
 *
 * The quintic in A.  Dividing (3.16) by P^2 and using P^3 - 3T P^2 + 4T^3 =
 * (P - 2T)^2 (P + T) gives, with A = P - 2T,
 *   R(A) = A^2 (A + 3T)/P^2 + T V^2/(3 A^2) - (1 - V) = 0,     P = A + 2T,
 * which is also Q(p')/Q - 1 of the detached profile written in A.  Every
 * term is O(1) at both ends (T -> 0: A -> 1 - V; T -> inf: A ~ sqrt(T)),
 * so A, and P = 2T + A, come out to full precision where P - 2T computed
 * from P would lose log10(sqrt(T)) digits.  R is strictly convex
 * (R'' = 24T^3/P^4 + 2T V^2/A^4 > 0) and increasing for A >= A_lo, the A
 * where the upper layer vanishes (3A^2 = V P; R'(A_lo) = (A_lo/P)^3 > 0),
 * so the physical root is unique and a bracketed iteration cannot miss it.
 * (The (3.21)/(3.22) estimates are not used as starts: their A = P - 2T
 * grows like 0.07 T instead of sqrt(T), far off for large T.)
 *
 * Every fast result is verified against the profile (slit_residual); a
 * failure falls back to a Brent solve of Q(p') = Q with the general
 * closed-form profile of flow_at().
 */
#include <float.h>
#include <math.h>
#include <stddef.h>

#include "roots.h"
#include "slit.h"

#define SQRT3	1.7320508075688772935

/* accept a fast result whose profile residual is below this */
#define TOL_FAST	1e-12
/* ... and a Brent fallback result below this */
#define TOL_FALLBACK	1e-9
/* inverses: a measured flow this close (relative) to a limit matches it */
#define TOL_MATCH	1e-12

/* one forward problem; S = b h U/2 is passed so that the dimensionless
 * mode can give V exactly */
struct prob {
	const struct slit *sl;
	double Q;	/* flow rate, m^3/s */
	double S;	/* b h U/2, m^3/s */
};

/* the canonical dimensionless problem: T >= 0, 0 <= V <= 1 */
struct canon {
	double T, V;
	double omv;	/* 1 - V */
	double tvm1;	/* 2V - 1 */
	enum slit_type type;	/* DETACHED, AT_MOVING_WALL or NO_PLUG */
	double P, A;
	double alpha;	/* sheared layer at the fixed wall, / h */
	double kappa;	/* sheared layer at the moving wall, / h */
	double omalpha;	/* 1 - alpha (plug on the moving wall) */
};

/*
 * The largest |got - want|/scale so far, kept as a fraction d/s so that
 * recording costs no division; a NaN sticks.
 */
struct maxerr {
	double d, s;
};

struct eval_arg {
	struct slit sl;
	double dpdx;
	double Q;
	double *x;	/* the unknown: &dpdx, &sl.tau_y or &sl.eta */
};

static int	bad_slit(const struct slit *);
static void	set_no_flow(const struct slit *, double, struct slit_state *);
static void	flow_at(const struct slit *, double, struct slit_state *,
		    double *);
static void	canon_solve(struct canon *);
static void	detached(struct canon *);
static double	detached_guess(double, double, double, double);
static int	forward(const struct prob *, struct slit_state *, int);
static int	forward_fast(const struct prob *, struct slit_state *);
static int	forward_brent(const struct prob *, struct slit_state *);
static int	inverse_start(const struct slit *, double, double, int *,
		    double *, double *, double *);
static double	eval_Q_of_x(double, void *);
static void	maxerr_add(struct maxerr *, double, double, double);
static void	upper_layer(const struct slit *, const struct slit_state *,
		    double, double *, double *, double *);

const char *
slit_type_name(enum slit_type t)
{
	switch (t) {
	case SLIT_NO_FLOW:
		return "no-flow";
	case SLIT_PLUG_DETACHED:
		return "plug-detached";
	case SLIT_PLUG_AT_MOVING_WALL:
		return "plug-at-moving-wall";
	case SLIT_PLUG_AT_FIXED_WALL:
		return "plug-at-fixed-wall";
	case SLIT_NO_PLUG:
		return "no-plug";
	}
	return "?";
}

const char *
slit_strerror(int e)
{
	switch (e) {
	case SLIT_OK:
		return "ok";
	case SLIT_EDOMAIN:
		return "parameter out of range";
	case SLIT_ELOW:
		return "pressure gradient too low for this flow: no value fits";
	case SLIT_EHIGH:
		return "pressure gradient too high for this flow: no value fits";
	case SLIT_ENOTUNIQUE:
		return "not determined: a whole range of values fits";
	case SLIT_ENOCONV:
		return "no converged solution (numerical failure)";
	}
	return "unknown error";
}

static int
bad_slit(const struct slit *sl)
{
	return !(isfinite(sl->U) && sl->tau_y >= 0 && isfinite(sl->tau_y) &&
	    sl->eta > 0 && isfinite(sl->eta) && sl->h > 0 && isfinite(sl->h) &&
	    sl->b > 0 && isfinite(sl->b));
}

int
slit_check(const struct slit *sl)
{
	return bad_slit(sl) ? SLIT_EDOMAIN : SLIT_OK;
}

/*
 * The whole gap at rest.  With tau_y > 0 the stress is any linear profile
 * inside the yield band, so p' (when not given) and the wall stresses are
 * not determined.  A Newtonian fluid at rest has p' = 0 and no stress.
 */
static void
set_no_flow(const struct slit *sl, double dpdx, struct slit_state *st)
{
	st->type = SLIT_NO_FLOW;
	if (sl->tau_y == 0) {
		st->dpdx = isnan(dpdx) ? 0 : dpdx;
		st->tau_w0 = st->tau_wh = 0;
	} else {
		st->dpdx = dpdx;
		st->tau_w0 = st->tau_wh = NAN;
	}
	st->dpdx_excess = st->dpdx - 2 * sl->tau_y / sl->h;
	st->y1 = 0;
	st->y2 = sl->h;
	st->h_minus_y2 = 0;
}

/*
 * The general engine: the profile for a given p' and U (u(h) = U decides
 * the wall stress; here in closed form by type rather than by a root in
 * tau_w), and its flow rate.  Mirrored to p' >= 0 first.  With Sig =
 * h - 2 tau_y/p' the room left by the plug and Uc = p'h^2/(2 eta) the wall
 * speed that a layer of the whole gap would give:
 *   |U| >= Uc (or tau_y = 0)          no plug: Newtonian plus tau_y
 *   Sig > 0, 2 eta |U| < p' Sig^2      detached: a + c = Sig,
 *                                      a^2 - c^2 = 2 eta U/p'
 *   U > 0                              plug on the moving wall, a^2 =
 *                                      2 eta U/p'
 *   U < 0                              plug on the fixed wall, c^2 =
 *                                      -2 eta U/p'
 *   U = 0                              plug spans the gap: no flow
 * These conditions partition the (U, p') plane, so the profile is unique.
 */
static void
flow_at(const struct slit *sl, double dpdx, struct slit_state *st,
    double *Qp)
{
	double p, U, h, eta, ty, a, c, sig, del, up, t0, twh, qb, sg;
	int mirror;

	h = sl->h;
	eta = sl->eta;
	ty = sl->tau_y;
	mirror = dpdx < 0;
	p = fabs(dpdx);
	U = mirror ? -sl->U : sl->U;
	if (p == 0 && U == 0) {
		set_no_flow(sl, dpdx, st);
		*Qp = 0;
		return;
	}
	st->dpdx = dpdx;
	st->dpdx_excess = dpdx - 2 * ty / h;
	if (ty == 0 || fabs(U) * 2 * eta >= p * h * h) {
		/* gamma = U/h + p'(h/2 - y)/eta keeps its sign */
		sg = U > 0 ? ty : U < 0 ? -ty : 0;
		t0 = sg + eta * U / h + p * h / 2;
		twh = p * h / 2 - eta * U / h - sg;
		qb = U * h / 2 + p * h * h * h / (12 * eta);
		st->type = SLIT_NO_PLUG;
		st->y1 = st->y2 = st->h_minus_y2 = NAN;
		goto done;
	}
	sig = h - 2 * ty / p;
	if (sig > 0 && 2 * eta * fabs(U) < p * sig * sig) {
		del = 2 * eta * U / (p * sig);
		a = (sig + del) / 2;
		c = (sig - del) / 2;
		up = p * a * a / (2 * eta);
		t0 = ty + p * a;
		twh = ty + p * c;
		st->type = SLIT_PLUG_DETACHED;
	} else if (U > 0) {
		a = sqrt(2 * eta * U / p);
		c = 0;
		up = U;
		t0 = ty + p * a;
		twh = p * (h - a) - ty;
		st->type = SLIT_PLUG_AT_MOVING_WALL;
	} else if (U < 0) {
		a = 0;
		c = sqrt(-2 * eta * U / p);
		up = 0;
		t0 = p * (h - c) - ty;
		twh = ty + p * c;
		st->type = SLIT_PLUG_AT_FIXED_WALL;
	} else {
		set_no_flow(sl, dpdx, st);
		*Qp = 0;
		return;
	}
	qb = p * a * a * a / (3 * eta) + up * (h - a - c) + c * U +
	    p * c * c * c / (3 * eta);
	st->y1 = a;
	st->y2 = h - c;
	st->h_minus_y2 = c;
done:
	if (mirror) {
		t0 = -t0;
		twh = -twh;
		qb = -qb;
	}
	st->tau_w0 = t0;
	st->tau_wh = twh;
	*Qp = sl->b * qb;
}

int
slit_state_at(const struct slit *sl, double dpdx, struct slit_state *st,
    double *Q)
{
	if (bad_slit(sl) || !isfinite(dpdx))
		return SLIT_EDOMAIN;
	flow_at(sl, dpdx, st, Q);
	return SLIT_OK;
}

/*
 * The canonical problem in closed form where there is one, else the
 * quintic.
 */
static void
canon_solve(struct canon *c)
{
	double T = c->T, V = c->V, al, omal, PV;

	if (T == 0 || V >= 3 * c->omv) {	/* V >= 3/4, or Newtonian */
		c->type = SLIT_NO_PLUG;
		c->P = c->omv;
		c->A = c->omv - 2 * T;
		c->alpha = c->kappa = c->omalpha = NAN;
		return;
	}
	if (c->tvm1 > 0) {
		/* 1/2 < V < 3/4: the moving-wall plug of (3.17), whose
		 * sheared layer is y1 = 3h(2V-1)/(2V), if the stress at the
		 * wall stays inside the yield band: p'(h - y1) <= 2 tau_y */
		al = 3 * c->tvm1 / (2 * V);
		omal = (3 * c->omv - V) / (2 * V);
		PV = 4 * V * V * V / (27 * c->tvm1 * c->tvm1);
		if (PV * omal <= 2 * T) {
			c->type = SLIT_PLUG_AT_MOVING_WALL;
			c->P = PV;
			c->A = PV - 2 * T;
			c->alpha = al;
			c->omalpha = omal;
			c->kappa = 0;
			return;
		}
	}
	if (V == 0) {
		/* U = 0: the cubic (3.20) in its cancellation-free form is
		 * exact and cheaper than the iteration; symmetric layers */
		c->type = SLIT_PLUG_DETACHED;
		c->A = slit_A_cubic(T);
		c->P = 2 * T + c->A;
		c->alpha = c->kappa = 0.5 * c->A / c->P;
		c->omalpha = 1 - c->alpha;
		return;
	}
	detached(c);
}

/*
 * A first A for the iteration.  Small T: A = 1 - V + T (1 - V^2/(3(1-V)^2))
 * (first order in T; better than 3% for T < 0.3).  Large T, V <= 1/2:
 * with x = A/sqrt(P) and eps = 1/sqrt(P) the flow condition reads
 * 6 ah^2 - 2 eps (ah^3 + kh^3) = 1, ah, kh = (x +- V/(3x))/2 the wall
 * layers over eps; one fixed-point step from ah = 1/sqrt6, kh =
 * sqrt((1 - 2V)/6) gives A to O(eps^1.5) (better than 9% for T > 0.6,
 * 1% for T > 10).  For 1/2 < V < 3/4 the root lies just right of A_lo
 * (it reaches A_lo where the plug touches the moving wall), so beyond
 * T = 0.3 A_lo itself is the start.  The crossovers minimise the mean
 * number of steps over lab-range records (2.1).
 */
static double
detached_guess(double T, double V, double omv, double Alo)
{
	double g, P0, e, k0, a1;

	g = omv + T * (1 - V * V / (3 * omv * omv));
	if (V <= 0.5) {
		if (T < 0.6)
			return g;
		P0 = 2 * T + sqrt(2 * T / 3 * (omv + sqrt(1 - 2 * V)));
		e = 1 / sqrt(P0);
		k0 = sqrt((1 - 2 * V) / 6);
		/* 1/sqrt(6)^3 = 0.068041381743977169 */
		a1 = sqrt((1 + 2 * e * (0.068041381743977169 +
		    k0 * k0 * k0)) / 6);
		g = (a1 + sqrt(a1 * a1 - V / 3)) * sqrt(P0);
	} else if (T >= 0.3 && Alo < g)
		g = Alo;
	return g > Alo ? g : Alo;
}

/*
 * The detached plug: R(A) = 0, each step the root of the second-order
 * Taylor model of R (cubically convergent, and well behaved near the
 * minimum of R that sits just left of the root when V is near 1/2 and T
 * is large, where Newton would overshoot far), Newton when the model has
 * no root, bisection when a step leaves the bracket [lo, hi] with
 * R(lo) < 0 < R(hi).  R' > 0 and R'' > 0 on the physical branch.
 */
static void
detached(struct canon *c)
{
	double T = c->T, V = c->V, omv = c->omv, tv2 = T * V * V;
	double A, Alo, lo, hi, P, iP, iA, R, dR, d2R, disc, step, An, sig, w;
	double t, al, ka;
	int n;

	/* 3A^2 = V(A + 2T): the upper layer vanishes */
	Alo = (V + sqrt(V * V + 24 * T * V)) / 6;
	lo = Alo;
	hi = INFINITY;
	A = detached_guess(T, V, omv, Alo);
	for (n = 0; n < 100; n++) {
		/* in sig = A/P and t = T/P (both <= 1) so that nothing
		 * overflows for T up to ~1e300 */
		P = A + 2 * T;
		iP = 1 / P;
		iA = 1 / A;
		sig = A * iP;
		t = T * iP;
		R = sig * sig * (A + 3 * T) + tv2 * iA * iA / 3 - omv;
		if (R == 0)
			break;
		dR = sig * (sig * sig + 6 * sig * t + 12 * t * t) -
		    2 * tv2 * iA * iA * iA / 3;
		d2R = 24 * t * t * t * iP + 2 * tv2 * iA * iA * iA * iA;
		if (R > 0)
			hi = A;
		else
			lo = A;
		disc = dR * dR - 2 * d2R * R;
		if (disc >= 0 && dR > 0)
			step = 2 * R / (dR + sqrt(disc));
		else
			step = R / dR;
		An = A - step;
		if (fabs(step) <= 1e-6 * A && dR > 0) {
			/* cubic convergence: the error after this step is
			 * of order (1e-6)^3 of A */
			A = An;
			break;
		}
		if (!(An > lo && An < hi) || !(dR > 0))
			An = isinf(hi) ? 2 * A : 0.5 * (lo + hi);
		A = An;
	}
	P = A + 2 * T;
	sig = A / P;		/* sheared fraction of the gap */
	w = V / (3 * A);	/* alpha - kappa */
	c->type = SLIT_PLUG_DETACHED;
	c->P = P;
	c->A = A;
	c->alpha = 0.5 * (sig + w);
	c->kappa = sig > w ? 0.5 * (sig - w) : 0;
	/*
	 * A thin upper layer (T large, V near 1/2) is the small difference
	 * (sig - w)/2.  The flow condition P(6 alpha^2 - 2 alpha^3 -
	 * 2 kappa^3) = 1 and alpha^2 - kappa^2 = V/(3P) give it as
	 *   kappa^2 = (alpha^3 + kappa^3)/3 - (2V - 1)/(6P),
	 * a sum for V <= 1/2, and a milder difference than (sig - w)/2 just
	 * above 1/2; one fixed-point step from the first kappa (contraction
	 * kappa/2; alpha is insensitive to the error in A there).  Taken
	 * when its rounding error, ~ eps (alpha^3/3 + |2V - 1|/(6P))/kappa^2,
	 * is the smaller one; the other is ~ eps 2 alpha/kappa.
	 */
	al = c->alpha;
	ka = c->kappa;
	w = al * al * al / 3 + fabs(c->tvm1) / (6 * P);
	if (w < 2 * al * ka) {
		w = (al * al * al + ka * ka * ka) / 3 - c->tvm1 / (6 * P);
		if (w > 0)
			c->kappa = sqrt(w);
	}
	c->omalpha = 1 - c->alpha;
}

/*
 * The fast path: reduce by symmetry, solve the canonical problem, map the
 * result back.
 */
static int
forward_fast(const struct prob *pb, struct slit_state *st)
{
	const struct slit *sl = pb->sl;
	double Q = pb->Q, S = pb->S, D, q, s, E, k, h = sl->h, ty = sl->tau_y;
	double Uc, dp, a, cc, t0, twh, x;
	struct canon c = { 0 };
	int mirror, swap;

	D = Q - S;
	mirror = D < 0;
	if (mirror) {
		Q = -Q;
		S = -S;
		D = -D;
	}
	swap = S < 0;
	if (swap) {
		q = Q - 2 * S;
		s = -S;
		E = -Q;
	} else {
		q = Q;
		s = S;
		E = 2 * S - Q;
	}
	/* now q > 0, 0 <= s <= q, D = q - s, E = 2s - q */
	k = 12 * q * sl->eta / (sl->b * h * h * h);	/* Pa/m per unit P */
	c.T = ty / (k * h);
	x = 1 / q;
	c.V = s * x;
	c.omv = D * x;
	c.tvm1 = E * x;
	canon_solve(&c);

	Uc = fabs(sl->U);
	dp = c.P * k;
	switch (c.type) {
	case SLIT_NO_PLUG:
		a = cc = NAN;
		t0 = ty + sl->eta * Uc / h + dp * h / 2;
		twh = dp * h / 2 - sl->eta * Uc / h - ty;
		break;
	case SLIT_PLUG_AT_MOVING_WALL:
		a = c.alpha * h;
		cc = 0;
		t0 = ty + dp * a;
		twh = dp * h * c.omalpha - ty;
		break;
	default:
		a = c.alpha * h;
		cc = c.kappa * h;
		t0 = ty + dp * a;
		twh = ty + dp * cc;
		break;
	}
	st->type = c.type;
	if (swap) {
		x = a;
		a = cc;
		cc = x;
		x = t0;
		t0 = twh;
		twh = x;
		if (c.type == SLIT_PLUG_AT_MOVING_WALL)
			st->type = SLIT_PLUG_AT_FIXED_WALL;
	}
	if (mirror) {
		st->dpdx = -dp;
		st->dpdx_excess = -(dp + 2 * ty / h);
		t0 = -t0;
		twh = -twh;
	} else {
		st->dpdx = dp;
		st->dpdx_excess = c.A * k;
	}
	st->tau_w0 = t0;
	st->tau_wh = twh;
	if (st->type == SLIT_NO_PLUG)
		st->y1 = st->y2 = st->h_minus_y2 = NAN;
	else {
		st->y1 = a;
		st->y2 = h - cc;
		st->h_minus_y2 = cc;
	}
	return SLIT_OK;
}

/*
 * The robust path: Brent on p' for Q(p') = Q, Q(p') from the general
 * profile (monotone increasing in p').  |p'| lies between the Newtonian
 * 12 eta |Q - S|/(b h^3) (a yield stress only adds pressure) and
 * 12 eta (|Q| + 2|S|)/(b h^3) + 3 tau_y/h (from P < 1 + 3T of the
 * canonical flow); the upper end is widened if ever needed.
 */
static int
forward_brent(const struct prob *pb, struct slit_state *st)
{
	const struct slit *sl = pb->sl;
	struct eval_arg ea;
	double D, kk, lo, hi, flo, fhi, p, Q;

	ea.sl = *sl;
	ea.Q = pb->Q;
	ea.x = &ea.dpdx;
	D = pb->Q - pb->S;
	if (D == 0) {
		flow_at(sl, 0, st, &Q);
		return SLIT_OK;
	}
	kk = 12 * sl->eta / (sl->b * sl->h * sl->h * sl->h);
	lo = copysign(kk * fabs(D), D);
	hi = copysign(kk * (fabs(pb->Q) + 2 * fabs(pb->S)) +
	    3 * sl->tau_y / sl->h, D);
	flo = eval_Q_of_x(lo, &ea);
	fhi = eval_Q_of_x(hi, &ea);
	if ((flo > 0) == (D > 0) && flo != 0) {
		/* rounding at a tiny yield stress: Q(0) = S is safe */
		lo = 0;
		flo = eval_Q_of_x(lo, &ea);
	}
	if (flo != 0 && fhi != 0 && (flo > 0) == (fhi > 0))
		root_widen(eval_Q_of_x, &ea, &lo, &flo, &hi, &fhi, 2, 0, 1,
		    200);
	if (root_brent_fab(eval_Q_of_x, &ea, lo, flo, hi, fhi, 0, 200,
	    &p) != ROOT_OK)
		return SLIT_ENOCONV;
	flow_at(sl, p, st, &Q);
	return SLIT_OK;
}

/* the closed forms and the fast path, verified (verify) with the Brent
 * fallback, or not */
static int
forward(const struct prob *pb, struct slit_state *st, int verify)
{
	const struct slit *sl = pb->sl;
	double Q;

	if (pb->Q == 0 && sl->U == 0) {
		set_no_flow(sl, NAN, st);
		return SLIT_OK;
	}
	if (sl->tau_y == 0) {	/* Newtonian: exact in closed form */
		flow_at(sl, 12 * sl->eta * (pb->Q - pb->S) /
		    (sl->b * sl->h * sl->h * sl->h), st, &Q);
		return SLIT_OK;
	}
	forward_fast(pb, st);
	if (!verify || slit_residual(sl, pb->Q, st) <= TOL_FAST)
		return SLIT_OK;
	if (forward_brent(pb, st) == SLIT_OK &&
	    slit_residual(sl, pb->Q, st) <= TOL_FALLBACK)
		return SLIT_OK;
	return SLIT_ENOCONV;
}

int
slit_dpdx_brent(const struct slit *sl, double Q, struct slit_state *st)
{
	struct prob pb;

	if (bad_slit(sl) || !isfinite(Q))
		return SLIT_EDOMAIN;
	if (Q == 0 && sl->U == 0) {
		set_no_flow(sl, NAN, st);
		return SLIT_OK;
	}
	pb.sl = sl;
	pb.Q = Q;
	pb.S = 0.5 * sl->b * sl->h * sl->U;
	return forward_brent(&pb, st);
}

static int
dpdx(const struct slit *sl, double Q, struct slit_state *st, int verify)
{
	struct prob pb;

	if (bad_slit(sl) || !isfinite(Q))
		return SLIT_EDOMAIN;
	pb.sl = sl;
	pb.Q = Q;
	pb.S = 0.5 * sl->b * sl->h * sl->U;
	return forward(&pb, st, verify);
}

int
slit_dpdx(const struct slit *sl, double Q, struct slit_state *st)
{
	return dpdx(sl, Q, st, 1);
}

int
slit_dpdx_start(const struct slit *sl, double Q, struct slit_state *st)
{
	return dpdx(sl, Q, st, 0);
}

static void
maxerr_add(struct maxerr *e, double got, double want, double scale)
{
	double d = fabs(got - want);

	if (isnan(d) || isnan(scale))
		e->d = NAN;
	else if (d * e->s > e->d * scale) {
		e->d = d;
		e->s = scale;
	}
}

double
slit_residual(const struct slit *sl, double Q, const struct slit_state *st)
{
	double p = st->dpdx, h = sl->h, U = sl->U, b = sl->b, ie = 1 / sl->eta;
	double ty = sl->tau_y, y1 = st->y1, y2 = st->y2, c = st->h_minus_y2;
	double sg, ulo, dup, uplug, lo, pl, hi, t0, twh, vs;
	struct maxerr e = { 0, 1 };

	if (isnan(Q) || isnan(U) || isnan(ty))
		return NAN;
	switch (st->type) {
	case SLIT_NO_FLOW:
		if (Q != 0 || U != 0 || y1 != 0 || y2 != h || c != 0)
			return INFINITY;
		if (ty == 0 && !(p == 0 && st->tau_w0 == 0 &&
		    st->tau_wh == 0))
			return INFINITY;
		if (ty > 0 && !isnan(p) && !(fabs(p) * h <= 2 * ty))
			return INFINITY;
		return 0;
	case SLIT_NO_PLUG:
		if (!isnan(y1) || !isnan(y2) || !isnan(c))
			return INFINITY;
		/* u = U y/h + p'y(h - y)/(2 eta): Q = b(U h/2 + p'h^3/
		 * (12 eta)), and the shear rate U/h + p'(h/2 - y)/eta keeps
		 * one sign: |U|/h >= |p'|h/(2 eta) */
		lo = U * h / 2;
		hi = p * h * h * h * ie / 12;
		maxerr_add(&e, b * (lo + hi), Q, b * (fabs(lo) + fabs(hi)));
		vs = sl->eta * U / h;
		if (ty > 0 && fabs(vs) < fabs(p) * h / 2 * (1 - 1e-12))
			return INFINITY;
		sg = U > 0 ? ty : U < 0 ? -ty : 0;
		t0 = sg + vs + p * h / 2;
		twh = p * h / 2 - vs - sg;
		vs = ty + fabs(vs) + fabs(p) * h / 2;
		maxerr_add(&e, st->tau_w0, t0, vs);
		maxerr_add(&e, st->tau_wh, twh, vs);
		return e.d / e.s;
	case SLIT_PLUG_DETACHED:
	case SLIT_PLUG_AT_MOVING_WALL:
	case SLIT_PLUG_AT_FIXED_WALL:
		break;
	default:
		return INFINITY;
	}
	if (!(0 <= y1 && y1 <= y2 && y2 <= h) || p == 0 || isnan(p) ||
	    !(fabs(h - y2 - c) <= 4 * DBL_EPSILON * h))
		return INFINITY;
	sg = p > 0 ? ty : -ty;			/* tau(y1) */
	ulo = 0.5 * p * y1 * y1 * ie;		/* u(y1) from the fixed wall */
	dup = 0.5 * p * c * c * ie;		/* u(y2) - u(h) */
	switch (st->type) {
	case SLIT_PLUG_DETACHED:
		if (!(y1 > 0 && c > 0))
			return INFINITY;
		maxerr_add(&e, ulo - dup, U, fabs(ulo) + fabs(dup) + fabs(U));
		uplug = ulo;
		/* plug width 2 tau_y/|p'|; the edges carry errors of order
		 * eps h, so the scale is |p'| h */
		maxerr_add(&e, fabs(p) * (y2 - y1), 2 * ty,
		    2 * ty + fabs(p) * h);
		t0 = sg + p * y1;
		twh = sg + p * c;
		break;
	case SLIT_PLUG_AT_MOVING_WALL:
		if (!(y1 > 0 && y2 == h && c == 0))
			return INFINITY;
		maxerr_add(&e, ulo, U, fabs(U));
		uplug = U;
		/* the plug holds: |tau(h)| <= tau_y */
		if (fabs(p) * (h - y1) > 2 * ty + 1e-12 * fabs(p) * h)
			return INFINITY;
		t0 = sg + p * y1;
		twh = p * (h - y1) - sg;
		break;
	default:
		if (!(y1 == 0 && c > 0))
			return INFINITY;
		maxerr_add(&e, -dup, U, fabs(U));
		uplug = 0;
		if (fabs(p) * y2 > 2 * ty + 1e-12 * fabs(p) * h)
			return INFINITY;
		t0 = p * y2 - sg;
		twh = sg + p * c;
		break;
	}
	/* Q = b(p'y1^3/(3 eta) + u_plug (y2 - y1) + c U + p'c^3/(3 eta)) */
	lo = p * y1 * y1 * y1 * ie / 3;
	pl = uplug * (y2 - y1);
	hi = p * c * c * c * ie / 3;
	maxerr_add(&e, b * (lo + pl + c * U + hi), Q,
	    b * (fabs(lo) + fabs(pl) + fabs(c * U) + fabs(hi)));
	vs = ty + fabs(p) * h;
	maxerr_add(&e, st->tau_w0, t0, vs);
	maxerr_add(&e, st->tau_wh, twh, vs);
	return e.d / e.s;
}

/*
 * The sheared layer at the sliding wall, from that wall: with s = h - y
 * and c its thickness, u = U + p's(2c - s)/(2 eta), gamma = p'(s - c)/eta
 * (accurate in a thin layer, where y2 = h - c has lost digits of c).
 */
static void
upper_layer(const struct slit *sl, const struct slit_state *st, double y,
    double *u, double *tau, double *gamma)
{
	double p = st->dpdx, c = st->h_minus_y2, s = sl->h - y;

	*gamma = p * (s - c) / sl->eta;
	*u = sl->U + p * s * (2 * c - s) / (2 * sl->eta);
	*tau = (p > 0 ? -sl->tau_y : sl->tau_y) + p * (s - c);
}

void
slit_profile_at(const struct slit *sl, const struct slit_state *st,
    double y, double *u, double *tau, double *gamma)
{
	double p = st->dpdx, eta = sl->eta, h = sl->h, U = sl->U;
	double ty = sl->tau_y, y1 = st->y1, y2 = st->y2, sg, uu, tt, gg;

	sg = p > 0 ? ty : -ty;		/* tau(y1) */
	if (!(y >= 0 && y <= h)) {
		uu = tt = gg = NAN;
		goto out;
	}
	switch (st->type) {
	case SLIT_NO_FLOW:
		uu = gg = 0;
		tt = st->tau_w0 - p * y;
		break;
	case SLIT_NO_PLUG:
		gg = U / h + p * (h / 2 - y) / eta;
		uu = U * y / h + p * y * (h - y) / (2 * eta);
		tt = (U > 0 ? ty : U < 0 ? -ty : 0) + eta * gg;
		break;
	case SLIT_PLUG_DETACHED:
	case SLIT_PLUG_AT_MOVING_WALL:
		if (y < y1) {
			gg = p * (y1 - y) / eta;
			uu = p * y * (2 * y1 - y) / (2 * eta);
			tt = sg + p * (y1 - y);
		} else if (y <= y2 || st->type == SLIT_PLUG_AT_MOVING_WALL) {
			gg = 0;
			uu = st->type == SLIT_PLUG_AT_MOVING_WALL ? U :
			    p * y1 * y1 / (2 * eta);
			tt = sg - p * (y - y1);
		} else
			upper_layer(sl, st, y, &uu, &tt, &gg);
		break;
	case SLIT_PLUG_AT_FIXED_WALL:
		if (y <= y2) {
			gg = uu = 0;
			tt = -sg - p * (y - y2);
		} else
			upper_layer(sl, st, y, &uu, &tt, &gg);
		break;
	default:
		uu = tt = gg = NAN;
		break;
	}
out:
	if (u != NULL)
		*u = uu;
	if (tau != NULL)
		*tau = tt;
	if (gamma != NULL)
		*gamma = gg;
}

int
slit_dimless(const struct slit *sl, double Q, const struct slit_state *st,
    struct slit_dimless *d)
{
	double k;

	if (Q == 0 || !isfinite(Q) || st->type == SLIT_NO_FLOW) {
		d->P = d->T = d->V = d->A = NAN;
		return SLIT_EDOMAIN;
	}
	k = sl->b * sl->h * sl->h * sl->h / (12 * Q * sl->eta);
	d->P = st->dpdx * k;
	d->A = st->dpdx_excess * k;
	d->T = sl->tau_y * k / sl->h;
	d->V = sl->b * sl->h * sl->U / (2 * Q);
	return SLIT_OK;
}

/*
 * Dimensionless mode through the physical solver on a unit slit chosen so
 * that the conversions are exact: h = 1, b = 12, eta = 1, Q = sgn T (so
 * that tau_y = |T|), and S = V Q, hence P = p'/Q and A = excess/Q.  (U =
 * S/6 is rounded but enters only the profile checks.)
 */
int
slit_P_of_TV(double T, double V, struct slit_dimless *d,
    enum slit_type *type)
{
	struct slit sl;
	struct slit_state st;
	struct prob pb;
	int e;

	d->P = d->A = NAN;
	d->T = T;
	d->V = V;
	if (!isfinite(T) || !isfinite(V))
		return SLIT_EDOMAIN;
	pb.Q = T < 0 ? -1 : 1;
	pb.S = V * pb.Q;
	sl.h = 1;
	sl.b = 12;
	sl.eta = 1;
	sl.tau_y = fabs(T);
	sl.U = pb.S / 6;
	pb.sl = &sl;
	if ((e = forward(&pb, &st, 1)) != SLIT_OK)
		return e;
	d->P = st.dpdx / pb.Q;
	d->A = st.dpdx_excess / pb.Q;
	if (type != NULL)
		*type = st.type;
	return SLIT_OK;
}

/*
 * (3.20) as P = m (2 cos(phi/3) + 1), m = (1 + 3T)/3, cos phi = 1 - 2r^3,
 * r = 3T/(1 + 3T).  With chi = pi - phi, 1 - cos chi = 2(1 - r^3) gives
 * chi = 2 asin(sqrt((1 - r)(1 + r + r^2))) (no 1 - cos at either end) and
 *   A = P - 2T = 2/3 + m (sqrt3 sin(chi/3) - 2 sin^2(chi/6)),
 * a difference of 1.5 - 0.5 at T = 0 and of sqrt3 chi/3 - chi^2/18 as
 * T -> inf: no cancellation anywhere.
 */
double
slit_A_cubic(double T)
{
	double m, omr, r, chi, s6;

	if (!(T >= 0))
		return NAN;
	m = (1 + 3 * T) / 3;
	omr = 1 / (1 + 3 * T);
	r = 3 * T * omr;
	chi = 2 * asin(sqrt(omr * (1 + r + r * r)));
	s6 = sin(chi / 6);
	return 2.0 / 3 + m * (SQRT3 * sin(chi / 3) - 2 * s6 * s6);
}

double
slit_P_cubic(double T)
{
	return 2 * T + slit_A_cubic(T);
}

/*
 * (B.22) T = P cos(arccos(1/P - 1)/3 + 4 pi/3), rewritten with psi =
 * arccos(1 - 1/P) = 2 asin(sqrt(1/(2P))) as T = P sin((pi/2 - psi)/3) =
 * P sin(asin(1 - 1/P)/3) (accurate near P = 1, where T -> (P - 1)/3) and,
 * for P > 2, through A = P - 2T = P (2 sin^2(x/2) + sqrt3 sin x),
 * x = psi/3 (accurate as P -> inf, where T -> P/2).
 */
double
slit_T_of_P(double P)
{
	double x, s;

	if (!(P >= 1))
		return NAN;
	if (isinf(P))
		return INFINITY;
	if (P <= 2)
		return P * sin(asin((P - 1) / P) / 3);
	x = 2 * asin(sqrt(0.5 / P)) / 3;
	s = sin(x / 2);
	return 0.5 * (P - P * (2 * s * s + SQRT3 * sin(x)));
}

double
slit_P_approx(double T)
{
	return 1 + 2.07 * T + T / (1 + 0.4 * T);
}

double
slit_P_approx_V(double T, double V)
{
	return 1 + 2.07 * T - V + T / (1 + 0.4 * T) -
	    1.5 * T * V * V / (1 + 0.4 * T * T);
}

int
slit_approx(double T, double V, double *P_approx)
{
	T = fabs(T);
	if (V == 0 && isfinite(T)) {
		*P_approx = slit_P_approx(T);
		return 0;
	}
	if (V > 0 && V <= 0.5 && isfinite(T)) {
		*P_approx = slit_P_approx_V(T, V);
		return 0;
	}
	*P_approx = NAN;
	return -1;
}

double
slit_quintic(double P, double T, double V)
{
	double A = P - 2 * T;

	return A * A * (P + T) - P * P * (1 - V) +
	    T * V * V * P * P / (3 * A * A);
}

int
slit_wrong_sign(double Q, double S, double dpdx, int *d0)
{
	double D = Q - S;

	*d0 = fabs(D) <= TOL_MATCH * (fabs(Q) + fabs(S));
	if (!*d0 && !(dpdx * D > 0))
		return SLIT_ELOW;
	return SLIT_OK;
}

int
slit_too_high(int d0, double dpdx)
{
	return d0 && dpdx < 0 ? SLIT_ELOW : SLIT_EHIGH;
}

/*
 * What both inverses do first: slit_wrong_sign(), then the frame mirrored
 * to p' >= 0: *p = |p'|, and U and Q of that frame.  SLIT_OK or SLIT_ELOW.
 */
static int
inverse_start(const struct slit *sl, double Q, double dpdx, int *d0,
    double *p, double *U, double *q)
{
	int e;

	if ((e = slit_wrong_sign(Q, 0.5 * sl->b * sl->h * sl->U, dpdx, d0)) !=
	    SLIT_OK)
		return e;
	*p = fabs(dpdx);
	*U = dpdx < 0 ? -sl->U : sl->U;
	*q = dpdx < 0 ? -Q : Q;
	return SLIT_OK;
}

/* Q(x) - Q with the unknown x (p', tau_y or eta) set */
static double
eval_Q_of_x(double x, void *v)
{
	struct eval_arg *ea = v;
	struct slit_state st;
	double Q;

	*ea->x = x;
	flow_at(&ea->sl, ea->dpdx, &st, &Q);
	return Q - ea->Q;
}

/*
 * At fixed p' (mirrored to p' >= 0) and U, Q falls with tau_y from the
 * Newtonian QN = S + p'b h^3/(12 eta) to the flow of the wall plug,
 * Qinf = b U (h - a/3) (U > 0) or b a U/3 (U < 0), a = sqrt(2 eta |U|/p'),
 * reached at tau_y* = p'(h - a)/2 and constant beyond; with |U| >= p'h^2/
 * (2 eta) there is no plug at all and Q = QN for every tau_y.
 */
int
slit_solve_tau_y(const struct slit *sl, double Q, double dpdx,
    double *tau_y, struct slit_state *st)
{
	struct slit w = *sl;
	struct eval_arg ea;
	double p, U, q, h = sl->h, b = sl->b, eta = sl->eta, S, QN, a, ts;
	double Qinf, ty, Qc, P, sc;
	int e, d0;

	*tau_y = NAN;
	w.tau_y = 0;
	if (bad_slit(&w) || !isfinite(Q) || !isfinite(dpdx))
		return SLIT_EDOMAIN;
	if ((e = inverse_start(sl, Q, dpdx, &d0, &p, &U, &q)) != SLIT_OK)
		return e;
	S = 0.5 * b * h * U;
	QN = S + p * b * h * h * h / (12 * eta);
	sc = TOL_MATCH * (fabs(S) + fabs(QN - S) + fabs(q));
	if (p == 0 || fabs(U) * 2 * eta >= p * h * h) {
		/* uniform shear, rest, or no plug for any tau_y: (3.19) */
		if (q > QN + sc)
			return SLIT_ELOW;
		if (q < QN - sc)
			return slit_too_high(d0, dpdx);
		*tau_y = 0;
		flow_at(&w, dpdx, st, &Qc);
		return SLIT_ENOTUNIQUE;
	}
	if (q > QN + sc)
		return SLIT_ELOW;
	if (q >= QN) {
		*tau_y = 0;
		flow_at(&w, dpdx, st, &Qc);
		return SLIT_OK;
	}
	a = sqrt(2 * eta * fabs(U) / p);
	ts = p * (h - a) / 2;
	Qinf = U >= 0 ? b * U * (h - a / 3) : b * a * U / 3;
	if (q < Qinf - sc)
		return slit_too_high(d0, dpdx);
	if (q <= Qinf + sc) {
		*tau_y = w.tau_y = ts;
		flow_at(&w, dpdx, st, &Qc);
		return SLIT_ENOTUNIQUE;
	}
	if (U == 0) {
		/* (B.22), exact; here q > 0 and P > 1 */
		P = p * b * h * h * h / (12 * q * eta);
		ty = P > 1 ? slit_T_of_P(P) * 12 * q * eta / (b * h * h) : 0;
	} else {
		/* in the mirrored frame, where Q falls with tau_y */
		ea.sl = w;
		ea.sl.U = U;
		ea.dpdx = p;
		ea.Q = q;
		ea.x = &ea.sl.tau_y;
		if (root_brent(eval_Q_of_x, &ea, 0, ts, 0, 200, &ty) !=
		    ROOT_OK)
			return SLIT_ENOCONV;
	}
	*tau_y = w.tau_y = ty;
	flow_at(&w, dpdx, st, &Qc);
	return SLIT_OK;
}

/*
 * At fixed p' >= 0 (mirrored), tau_y and U, Q falls with eta towards
 * S = b h U/2 (eta -> inf); as eta -> 0 it grows without bound when
 * Sig = h - 2 tau_y/p' > 0, else towards b h U (U > 0, plug on the moving
 * wall) or 0 (U <= 0).  A Newtonian fluid of the same eta flows more, so
 * the Newtonian eta bounds the root from above.
 */
int
slit_solve_eta(const struct slit *sl, double Q, double dpdx, double *eta,
    struct slit_state *st)
{
	struct slit w = *sl;
	struct eval_arg ea;
	double p, U, q, h = sl->h, b = sl->b, ty = sl->tau_y, S, sig, Q0;
	double lo, hi, flo, fhi, x, a, Qc, sc;
	int e, d0;

	*eta = NAN;
	w.eta = 1;
	if (bad_slit(&w) || !isfinite(Q) || !isfinite(dpdx))
		return SLIT_EDOMAIN;
	if ((e = inverse_start(sl, Q, dpdx, &d0, &p, &U, &q)) != SLIT_OK)
		return e;
	S = 0.5 * b * h * U;
	if (p == 0) {
		sc = TOL_MATCH * (fabs(S) + fabs(q));
		if (q > S + sc)
			return SLIT_ELOW;
		if (q < S - sc)
			return slit_too_high(d0, dpdx);
		flow_at(&w, dpdx, st, &Qc);
		return SLIT_ENOTUNIQUE;
	}
	sig = h - 2 * ty / p;
	Q0 = sig > 0 ? INFINITY : U > 0 ? b * h * U : 0;
	if (sig <= 0 && U == 0 && q == 0) {	/* plug spans the gap */
		flow_at(&w, dpdx, st, &Qc);
		return SLIT_ENOTUNIQUE;
	}
	if (q >= Q0)
		return SLIT_ELOW;
	if (q <= S)
		return slit_too_high(d0, dpdx);
	if (U == 0) {
		/* symmetric layers a = Sig/2 around a plug 2 tau_y/p':
		 * Q = (b p'/eta)(2a^3/3 + a^2 tau_y/p') */
		a = sig / 2;
		x = b * p * (2 * a * a * a / 3 + a * a * ty / p) / q;
	} else {
		ea.sl = w;
		ea.sl.U = U;
		ea.dpdx = p;
		ea.Q = q;
		ea.x = &ea.sl.eta;
		/* f(eta) = Q(eta) - Q falls; the Newtonian eta gives
		 * f <= 0, so step down until f >= 0 */
		hi = p * b * h * h * h / (12 * (q - S));
		fhi = eval_Q_of_x(hi, &ea);
		if (fhi > 0)
			root_widen(eval_Q_of_x, &ea, &lo, &flo, &hi, &fhi, 4,
			    0, 1, 400);
		lo = hi;
		flo = fhi;
		if (flo < 0)
			root_widen(eval_Q_of_x, &ea, &hi, &fhi, &lo, &flo,
			    0.25, 0, 1, 1200);
		if (root_brent_fab(eval_Q_of_x, &ea, lo, flo, hi, fhi, 0,
		    200, &x) != ROOT_OK)
			return SLIT_ENOCONV;
	}
	*eta = w.eta = x;
	flow_at(&w, dpdx, st, &Qc);
	return SLIT_OK;
}
