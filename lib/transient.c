/*
 * Unsteady slit flow (PHYSICS.md section 4): the field-off series solution
 * and the implicit finite-difference solver.  See transient.h.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "roots.h"
#include "slit.h"
#include "transient.h"
#include "util.h"

#define PI	3.14159265358979323846
#define PI2	9.86960440108935861883	/* pi^2 */

/* the drive over one advance: linear from (t0, x0, ty0) to (t1, x1, ty1) */
struct span {
	int flow;
	double t0, x0, ty0;
	double t1, x1, ty1;
};

struct centre {
	struct tr_series *ser;
	double target;		/* 1.5 F */
	double eps;
	long nterms;
	int err;
};

static double	mode_m(long);
static double	mode_sin(long);
static double	power_moment(long, double, double);
static double	tail_bound(long, double);
static double	centre_gap(double, void *);
static double	ls_slope(struct tr_fd *, const double *, const double *,
		    const double *, double, double, double, double, double *);
static double	line_search(struct tr_fd *, const double *, const double *,
		    const double *, double, double, double, double, double *);
static double	drive_at(double, double, double, double, double);
static void	fd_guess_flow(struct tr_fd *, double *, double);
static double	fd_residual(const struct tr_fd *, const double *,
		    const double *, double, double, double, double *,
		    double *, double *, double *);
static void	tridiag_solve(long, const double *, const double *, double *,
		    double *, double *);
static int	fd_solve(struct tr_fd *, const double *, double, int, double,
		    double, double *, double *);
static int	fd_step(struct tr_fd *, double, const struct span *, int,
		    double *);
static double	fd_flow(const struct tr_fd *, const double *);

const char *
tr_strerror(int r)
{
	switch (r) {
	case TR_OK:
		return "ok";
	case TR_EDOMAIN:
		return "input out of range";
	case TR_ETERMS:
		return "the series needs more than 1e6 terms at this time "
		    "(too close to 0 for the accuracy asked)";
	case TR_ENOCONV:
		return "the iteration did not converge";
	case TR_ESTEP:
		return "Newton's method failed at the smallest time step";
	case TR_ESTEPS:
		return "more than 1e6 time steps since the last record (the "
		    "iteration bound)";
	}
	return "unknown error";
}

double
tr_t_hat(double rho, double h, double eta)
{
	if (!(rho > 0 && h > 0 && eta > 0) || !isfinite(rho) ||
	    !isfinite(h) || !isfinite(eta))
		return NAN;
	return rho * h * h / eta;
}

/* ---- start profiles ---- */

int
tr_start_power(long n, struct tr_start *st)
{
	memset(st, 0, sizeof(*st));
	if (n < 1 || n > 1000000)
		return TR_EDOMAIN;
	st->kind = TR_POWER;
	st->n = n;
	st->mean = 1;
	return TR_OK;
}

int
tr_start_plug(double a, double L, int same_flow, struct tr_start *st)
{
	memset(st, 0, sizeof(*st));
	if (!(a >= 0 && L >= 0 && a <= 1 && L <= 1) ||
	    fabs(a + L - 1) > 1e-12 || (same_flow && !(L > 0)))
		return TR_EDOMAIN;
	st->kind = TR_PLUG;
	st->a = a;
	st->L = L;
	if (same_flow) {
		/* mean a c + (1 - a) 2c/3 = 1; 4c/L^2 - 6 = 6a(3 - a^2)/
		 * ((2 + a) L^2), since (2 + a)(1 - a)^2 = 2 - 3a + a^3 */
		st->c = 3 / (2 + a);
		st->r = 12 / ((2 + a) * L * L);
		st->q = 6 * a * (3 - a * a) / ((2 + a) * L * L);
		st->mean = 1;
	} else {
		/* the shear layers are the Newtonian parabola's curvature */
		st->c = 1.5 * L * L;
		st->r = 6;
		st->q = 0;
		st->mean = st->c * (a + 2 * L / 3);
	}
	return TR_OK;
}

int
tr_start_bingham(double tau_y, double eta, double h, double U0,
    int same_flow, struct tr_start *st)
{
	struct slit sl = { 0, tau_y, eta, h, 1 };
	struct slit_state ss;
	double Q, a, L;
	int r;

	memset(st, 0, sizeof(*st));
	if (!(U0 > 0) || !isfinite(U0) || slit_check(&sl) != SLIT_OK)
		return TR_EDOMAIN;
	if (same_flow)
		r = slit_dpdx(&sl, U0 * h, &ss);
	else
		r = slit_state_at(&sl, 12 * eta * U0 / (h * h), &ss, &Q);
	if (r == SLIT_EDOMAIN)
		return TR_EDOMAIN;
	if (r != SLIT_OK)
		return TR_ENOCONV;
	switch (ss.type) {
	case SLIT_NO_PLUG:
		a = 0;
		L = 1;
		break;
	case SLIT_NO_FLOW:
		a = 1;
		L = 0;
		break;
	case SLIT_PLUG_DETACHED:
		a = (ss.y2 - ss.y1) / h;
		L = (ss.y1 + ss.h_minus_y2) / h;
		break;
	default:	/* a plug on a wall: not with fixed walls */
		return TR_ENOCONV;
	}
	return tr_start_plug(a, L, same_flow, st);
}

double
tr_start_u(const struct tr_start *st, double s)
{
	double x = fabs(s);

	if (!(x < 1))
		return 0;	/* the walls, and outside */
	if (st->kind == TR_POWER)
		return (double)(st->n + 1) / (double)st->n *
		    -expm1((double)st->n * log(x));
	if (x <= st->a)
		return st->c;
	/* c (1 - z^2), z = (x - a)/L, as c (1 - z)(1 + z), 1 - z = (1 - x)/L */
	return st->c * ((1 - x) / st->L) * (1 + (x - st->a) / st->L);
}

/* ---- series coefficients (3.41) ---- */

static double
mode_m(long k)
{
	return (double)(2 * k - 1) * (PI / 2);
}

/* sin m_k = (-1)^(k+1) exactly (and cos m_k = 0) */
static double
mode_sin(long k)
{
	return k % 2 ? 1 : -1;
}

/*
 * Re of integral_0^1 s^n e^{i m s} ds, m = m_k (sin m = sg, cos m = 0).
 * Integration by parts gives I_j = (sg + i j I_{j-1}) / m: errors shrink by
 * j/m per step, so go forward from I_0 = (sg + i)/m when n <= m, and
 * backward, I_{j-1} = (m Im I_j + i (sg - m Re I_j)) / j, when n > m,
 * starting far enough above n (I_N ~ i sg/(N + 1)) that the start's error
 * has shrunk below 1e-18 by the time j reaches n.
 */
static double
power_moment(long n, double m, double sg)
{
	double x, y, t, prod;
	long j, N;

	if ((double)n <= m) {
		x = sg / m;
		y = 1 / m;
		for (j = 1; j <= n; j++) {
			t = (sg - (double)j * y) / m;
			y = (double)j * x / m;
			x = t;
		}
		return x;
	}
	prod = 1;
	for (N = n; prod > 1e-18; N++)
		prod *= m / (double)(N + 1);
	x = 0;
	y = sg / (double)(N + 1);
	for (j = N; j > n; j--) {
		t = m * y / (double)j;
		y = (sg - m * x) / (double)j;
		x = t;
	}
	return x;
}

double
tr_coef(const struct tr_start *st, long k)
{
	double m, sg, m3, nn;

	if (k < 1)
		return NAN;
	m = mode_m(k);
	sg = mode_sin(k);
	m3 = m * m * m;
	if (st->kind == TR_PLUG)
		return (st->q * sg - st->r * sin(st->a * m)) / m3;
	/* 2 int_0^1 (n+1)/n (1 - s^n) cos(ms) ds - 2 int_0^1 1.5 (1 - s^2)
	 * cos(ms) ds, the second 6 sin m / m^3 */
	nn = (double)st->n;
	return 2 * (nn + 1) / nn * (sg / m - power_moment(st->n, m, sg)) -
	    6 * sg / m3;
}

/* ---- the series ---- */

/* sum_{k > K} e^{-(2k-1)^2 pi^2 tau} <= e^{-(2K+1)^2 pi^2 tau} /
 * (1 - e^{-4 (2K+1) pi^2 tau}), since (2K+1+2j)^2 >= (2K+1)^2 + 4j(2K+1) */
static double
tail_bound(long K, double tau)
{
	double o = (double)(2 * K + 1);

	return TR_COEF_BOUND * exp(-o * o * PI2 * tau) /
	    -expm1(-4 * o * PI2 * tau);
}

long
tr_terms(double tau, double eps)
{
	double o;
	long lo, hi, mid;

	if (!(tau > 0) || !(eps > 0) || !isfinite(tau))
		return -1;
	/* the exponential alone: (2K+1)^2 pi^2 tau >= log(4/eps) */
	o = sqrt(fmax(log(TR_COEF_BOUND / eps), 0) / (PI2 * tau));
	lo = o > 2.0 * TR_MAXTERMS ? TR_MAXTERMS : (long)((o - 1) / 2);
	if (lo < 0)
		lo = 0;
	if (tail_bound(lo, tau) <= eps)
		return lo;
	/* the geometric factor adds a little: double, then bisect */
	for (hi = lo + 1; tail_bound(hi, tau) > eps; hi = 2 * hi + 1) {
		lo = hi;
		if (hi > TR_MAXTERMS)
			return -1;
	}
	while (hi - lo > 1) {
		mid = lo + (hi - lo) / 2;
		if (tail_bound(mid, tau) <= eps)
			hi = mid;
		else
			lo = mid;
	}
	return hi > TR_MAXTERMS ? -1 : hi;
}

void
tr_series_init(struct tr_series *ser, const struct tr_start *st)
{
	ser->st = *st;
	ser->D = NULL;
	ser->nD = ser->cap = 0;
}

void
tr_series_free(struct tr_series *ser)
{
	free(ser->D);
	ser->D = NULL;
	ser->nD = ser->cap = 0;
}

double
tr_series_coef(struct tr_series *ser, long k)
{
	if (k < 1)
		return NAN;
	if (k > ser->nD) {
		if (k > ser->cap) {
			ser->cap = (long)grow((size_t)ser->cap, (size_t)k, 64);
			ser->D = xrealloc(ser->D, (size_t)ser->cap *
			    sizeof(*ser->D));
		}
		for (; ser->nD < k; ser->nD++)
			ser->D[ser->nD] = tr_coef(&ser->st, ser->nD + 1);
	}
	return ser->D[k - 1];
}

int
tr_series_u(struct tr_series *ser, double s, double tau, double eps,
    double *u, long *nterms)
{
	double sum = 0, o;
	long K, k;

	if (nterms)
		*nterms = 0;
	*u = NAN;
	if (!(fabs(s) <= 1) || !(tau >= 0) || !isfinite(tau) || !(eps > 0))
		return TR_EDOMAIN;
	if (fabs(s) == 1) {
		*u = 0;		/* no slip, exactly (cos m_k = 0) */
		return TR_OK;
	}
	if (tau == 0) {
		*u = tr_start_u(&ser->st, s);
		return TR_OK;
	}
	K = tr_terms(tau, eps);
	if (K < 0)
		return TR_ETERMS;
	if (K > 0)
		tr_series_coef(ser, K);		/* all of them at once */
	/* smallest terms first */
	for (k = K; k >= 1; k--) {
		o = (double)(2 * k - 1);
		sum += ser->D[k - 1] * exp(-o * o * PI2 * tau) *
		    (s == 0 ? 1 : cos(mode_m(k) * s));
	}
	*u = 1.5 * (1 - s) * (1 + s) + sum;
	if (nterms)
		*nterms = K;
	return TR_OK;
}

/* ---- first-crossing times ---- */

static double
centre_gap(double tau, void *arg)
{
	struct centre *c = arg;
	double u;
	long K;
	int r;

	r = tr_series_u(c->ser, 0, tau, c->eps, &u, &K);
	if (r != TR_OK) {
		c->err = r;
		return NAN;
	}
	if (K > c->nterms)
		c->nterms = K;
	return u - c->target;
}

int
tr_crossing(struct tr_series *ser, double F, double eps, double *tau,
    long *nterms)
{
	struct centre c = { ser, 1.5 * F, eps, 0, TR_OK };
	double u0, t, tprev, g = NAN, gprev, step = pow(10, 1.0 / 60);
	int r;

	*tau = NAN;
	if (nterms)
		*nterms = 0;
	if (!(F > 0 && F < 1) || !(eps > 0))
		return TR_EDOMAIN;
	u0 = tr_start_u(&ser->st, 0);
	if (u0 >= c.target) {
		*tau = 0;
		return TR_OK;
	}
	/*
	 * The pressure accelerates an unsheared centre at 12 U0/t_hat (du/dtau
	 * = 12 + 4 d2u/ds2), so the crossing cannot come much before
	 * (target - u0)/12; start the scan well below that.
	 */
	tprev = 0;
	gprev = u0 - c.target;
	for (t = (c.target - u0) / 12 * 1e-2; t < 100; t *= step) {
		g = centre_gap(t, &c);
		if (c.err != TR_OK)
			return c.err;
		if (g >= 0)
			break;
		tprev = t;
		gprev = g;
	}
	if (!(t < 100))
		return TR_ENOCONV;
	r = root_brent_fab(centre_gap, &c, tprev, gprev, t, g, 0, 200, tau);
	if (c.err != TR_OK)
		return c.err;
	if (nterms)
		*nterms = c.nterms;
	return r == ROOT_OK ? TR_OK : TR_ENOCONV;
}

/* ---- the regularised Bingham law ---- */

double
tr_law_stress(enum tr_law law, double eta, double reg, double tau_y,
    double g, double *slope)
{
	double eta0 = eta / reg, ag = fabs(g), gc, e;

	if (!(tau_y > 0)) {
		*slope = eta;
		return eta * g;
	}
	if (law == TR_BIVISCOUS) {
		gc = tau_y * reg / (eta * (1 - reg));	/* eta0 gc = tau_y +
							   eta gc */
		if (ag <= gc) {
			*slope = eta0;
			return eta0 * g;
		}
		*slope = eta;
		return copysign(tau_y + eta * ag, g);
	}
	e = exp(-(eta0 - eta) / tau_y * ag);
	*slope = eta + (eta0 - eta) * e;
	return eta * g + copysign(tau_y * -expm1(-(eta0 - eta) / tau_y * ag),
	    g);
}

/* ---- the finite-difference solver ---- */

/* work arrays, each n + 1 long, in fd->w */
enum {
	W_OLD, W_FULL, W_HALF, W_TRY, W_R, W_DIAG, W_OFF, W_X, W_Z, W_C,
	W_K, W_TAU, NWORK
};
#define WA(fd, i)	((fd)->w + (size_t)(i) * (size_t)((fd)->n + 1))

int
tr_fd_init(struct tr_fd *fd)
{
	fd->u = fd->w = NULL;
	if (!(fd->h > 0 && fd->b > 0 && fd->eta > 0 && fd->rho > 0) ||
	    !isfinite(fd->h) || !isfinite(fd->b) || !isfinite(fd->eta) ||
	    !isfinite(fd->rho) || !(fd->reg > 0 && fd->reg < 1) ||
	    fd->n < 4 || fd->n > 10000000 || !(fd->tol > 0) ||
	    (fd->law != TR_BIVISCOUS && fd->law != TR_PAPANASTASIOU))
		return TR_EDOMAIN;
	fd->u = xmalloc((size_t)(fd->n + 1) * sizeof(*fd->u));
	fd->w = xmalloc((size_t)NWORK * (size_t)(fd->n + 1) * sizeof(*fd->w));
	memset(fd->u, 0, (size_t)(fd->n + 1) * sizeof(*fd->u));
	fd->t = fd->dpdx = fd->Q = fd->tau_y = 0;
	fd->dt = 1e-4 * tr_t_hat(fd->rho, fd->h, fd->eta);
	fd->nsteps = fd->nreject = fd->nforced = fd->nnewton = 0;
	return TR_OK;
}

void
tr_fd_free(struct tr_fd *fd)
{
	free(fd->u);
	free(fd->w);
	fd->u = fd->w = NULL;
}

/* Q = 2 b (trapezoid over the half gap), u_0 = 0: the node masses' sum */
static double
fd_flow(const struct tr_fd *fd, const double *u)
{
	double dy = fd->h / (2 * (double)fd->n), s = u[fd->n] / 2;
	long i;

	for (i = fd->n - 1; i >= 1; i--)
		s += u[i];
	return 2 * fd->b * dy * s;
}

/* add the multiple of a parabola that makes the guess carry flow Q */
static void
fd_guess_flow(struct tr_fd *fd, double *u, double Q)
{
	double dy = fd->h / (2 * (double)fd->n), y, c, phi = 0;
	long i;

	for (i = 1; i <= fd->n; i++) {
		y = (double)i * dy;
		phi += (i == fd->n ? 0.5 : 1) * y * (fd->h - y);
	}
	c = (Q - fd_flow(fd, u)) / (2 * fd->b * dy * phi);
	for (i = 1; i <= fd->n; i++) {
		y = (double)i * dy;
		u[i] += c * y * (fd->h - y);
	}
}

/*
 * The residual R_i = rho m_i (u_i - old_i)/dt - m_i p - tau_{i+1} + tau_i
 * (m_i = dy, dy/2 at the centre; tau_i the stress on the face below node
 * i, tau_{n+1} = 0 by symmetry) and, when diag != NULL, the Jacobian's
 * diagonal and off-diagonal (off[i]: between nodes i and i + 1).  Returns
 * max |R_i|; *fscale = the largest force term, for the convergence test.
 */
static double
fd_residual(const struct tr_fd *fd, const double *old, const double *u,
    double dt, double p, double tau_y, double *R, double *diag, double *off,
    double *fscale)
{
	double dy = fd->h / (2 * (double)fd->n), mi, g, sl, rmax = 0, fs;
	double *k = WA(fd, W_K), *tau = WA(fd, W_TAU);
	long i, n = fd->n;

	for (i = 1; i <= n; i++) {
		g = (u[i] - u[i - 1]) / dy;
		tau[i] = tr_law_stress(fd->law, fd->eta, fd->reg, tau_y, g, &sl);
		k[i] = sl / dy;
	}
	fs = fabs(p) * fd->h / 2;
	for (i = 1; i <= n; i++) {
		mi = i == n ? dy / 2 : dy;
		R[i] = -mi * p + tau[i] - (i < n ? tau[i + 1] : 0);
		if (isfinite(dt))
			R[i] += fd->rho * mi * (u[i] - old[i]) / dt;
		if (fabs(tau[i]) > fs)
			fs = fabs(tau[i]);
		if (fabs(R[i]) > rmax || isnan(R[i]))
			rmax = isnan(R[i]) ? INFINITY : fabs(R[i]);
		if (diag) {
			diag[i] = k[i] + (i < n ? k[i + 1] : 0) +
			    (isfinite(dt) ? fd->rho * mi / dt : 0);
			off[i] = i < n ? -k[i + 1] : 0;
		}
	}
	*fscale = fs;
	return rmax;
}

/*
 * Solve the symmetric tridiagonal system (diag[1..n], off[1..n-1]) for the
 * right-hand sides x[1..n] and z[1..n] (z may be NULL), in place; c is
 * scratch.  The matrix is an M-matrix (positive diagonal dominance with
 * the wall), so no pivoting.
 */
static void
tridiag_solve(long n, const double *diag, const double *off, double *c,
    double *x, double *z)
{
	double piv;
	long i;

	piv = diag[1];
	c[1] = off[1] / piv;
	x[1] /= piv;
	if (z)
		z[1] /= piv;
	for (i = 2; i <= n; i++) {
		piv = diag[i] - off[i - 1] * c[i - 1];
		c[i] = i < n ? off[i] / piv : 0;
		x[i] = (x[i] - off[i - 1] * x[i - 1]) / piv;
		if (z)
			z[i] = (z[i] - off[i - 1] * z[i - 1]) / piv;
	}
	for (i = n - 1; i >= 1; i--) {
		x[i] -= c[i] * x[i + 1];
		if (z)
			z[i] -= c[i] * z[i + 1];
	}
}

/*
 * One implicit (backward Euler) solve: from old over dt (INFINITY: the
 * steady state) with Q = x (flow) or p' = x, yield stress tau_y.  u holds
 * the guess and gets the solution, *p the guess and solution of p'.
 * Newton's method with an exact line search on the slope of the convex
 * functional whose gradient is the residual (the law's dissipation
 * potential plus the kinetic term, minus p' times the flow).  TR_OK
 * or TR_ENOCONV.
 */
static int
fd_solve(struct tr_fd *fd, const double *old, double dt, int flow, double x,
    double tau_y, double *u, double *p)
{
	double *R = WA(fd, W_R), *diag = WA(fd, W_DIAG), *off = WA(fd, W_OFF);
	double *dx = WA(fd, W_X), *dz = WA(fd, W_Z), *c = WA(fd, W_C);
	double *ut = WA(fd, W_TRY);
	double dy = fd->h / (2 * (double)fd->n), rmax, fs, slope;
	double dp, mz, mx, alpha, umax, du;
	long i, n = fd->n;
	int it;

	if (flow)
		fd_guess_flow(fd, u, x);
	else
		*p = x;
	for (it = 0; it < 200; it++) {
		fd->nnewton++;
		rmax = fd_residual(fd, old, u, dt, *p, tau_y, R, diag, off,
		    &fs);
		if (!isfinite(rmax))
			return TR_ENOCONV;
		for (i = 1; i <= n; i++) {
			dx[i] = -R[i];
			dz[i] = i == n ? dy / 2 : dy;
		}
		tridiag_solve(n, diag, off, c, dx, flow ? dz : NULL);
		dp = 0;
		if (flow) {
			/* the flow constraint: sum m_i (u_i + du_i) = Q/2b */
			mx = mz = 0;
			for (i = 1; i <= n; i++) {
				mx += (i == n ? dy / 2 : dy) * dx[i];
				mz += (i == n ? dy / 2 : dy) * dz[i];
			}
			dp = (x / (2 * fd->b) - fd_flow(fd, u) / (2 * fd->b) -
			    mx) / mz;
			for (i = 1; i <= n; i++)
				dx[i] += dp * dz[i];
		}
		umax = du = slope = 0;
		for (i = 1; i <= n; i++) {
			umax = fmax(umax, fabs(u[i]));
			du = fmax(du, fabs(dx[i]));
			slope += R[i] * dx[i];
		}
		if (rmax <= 1e-14 * fs)
			return TR_OK;
		if (du <= 1e-12 * umax) {
			/*
			 * u has converged.  p', the multiplier of the flow
			 * constraint, comes out of a stiff system (the pre-
			 * yield slope eta0 in the plug) and settles to about
			 * 1e-9 only: take the full step, no line search at
			 * rounding level.
			 */
			for (i = 1; i <= n; i++)
				u[i] += dx[i];
			*p += dp;
			if (!flow || fabs(dp) <= 1e-8 * (fabs(*p) + 2 * tau_y /
			    fd->h))
				return TR_OK;
			continue;
		}
		/*
		 * The line search: the functional is convex along dx, so its
		 * slope there, g(alpha) = sum R_i(u + alpha dx) dx_i, rises
		 * from g(0) = slope < 0.  Take the full step if g(1) <= 0,
		 * else the zero of g by regula falsi (Illinois): exact slopes,
		 * no differences of large sums at rounding level.
		 */
		alpha = line_search(fd, old, u, dx, dt, *p, tau_y, slope, ut);
		if (!(alpha > 0))
			return TR_ENOCONV;
		for (i = 1; i <= n; i++)
			u[i] += alpha * dx[i];
		*p += alpha * dp;
	}
	return TR_ENOCONV;
}

/* the slope of the functional at u + alpha dx along dx; ut is scratch */
static double
ls_slope(struct tr_fd *fd, const double *old, const double *u,
    const double *dx, double dt, double p, double tau_y, double alpha,
    double *ut)
{
	double *R = WA(fd, W_R), fs, g = 0;
	long i;

	ut[0] = 0;
	for (i = 1; i <= fd->n; i++)
		ut[i] = u[i] + alpha * dx[i];
	fd_residual(fd, old, ut, dt, p, tau_y, R, NULL, NULL, &fs);
	for (i = 1; i <= fd->n; i++)
		g += R[i] * dx[i];
	return g;
}

static double
line_search(struct tr_fd *fd, const double *old, const double *u,
    const double *dx, double dt, double p, double tau_y, double g0,
    double *ut)
{
	double a = 0, ga = g0, b = 1, gb, c, gc;
	int k, side = 0;

	if (!(g0 < 0))
		return 1;	/* rounding level: nothing to gain */
	gb = ls_slope(fd, old, u, dx, dt, p, tau_y, 1, ut);
	if (gb <= 0)
		return 1;
	if (!isfinite(gb))
		return 0;
	c = 1;
	for (k = 0; k < 40; k++) {
		c = (a * gb - b * ga) / (gb - ga);
		gc = ls_slope(fd, old, u, dx, dt, p, tau_y, c, ut);
		if (fabs(gc) <= 0.05 * -g0 || !isfinite(gc))
			break;
		if (gc < 0) {
			a = c;
			ga = gc;
			if (side == -1)
				gb /= 2;
			side = -1;
		} else {
			b = c;
			gb = gc;
			if (side == 1)
				ga /= 2;
			side = 1;
		}
	}
	return c;
}

static double
drive_at(double t, double t0, double x0, double t1, double x1)
{
	if (t >= t1)
		return x1;
	return x0 + (x1 - x0) * ((t - t0) / (t1 - t0));
}

int
tr_fd_steady(struct tr_fd *fd, double t, int flow, double x, double tau_y)
{
	struct slit sl = { 0, tau_y, fd->eta, fd->h, fd->b };
	struct slit_state ss;
	double Q, p, dy = fd->h / (2 * (double)fd->n);
	long i;
	int r;

	if (!isfinite(t) || !isfinite(x) || !(tau_y >= 0) || !isfinite(tau_y))
		return TR_EDOMAIN;
	/* the exact Bingham flow is the guess */
	if (flow)
		r = slit_dpdx(&sl, x, &ss);
	else
		r = slit_state_at(&sl, x, &ss, &Q);
	if (r != SLIT_OK)
		return r == SLIT_EDOMAIN ? TR_EDOMAIN : TR_ENOCONV;
	fd->u[0] = 0;
	for (i = 1; i <= fd->n; i++) {
		slit_profile_at(&sl, &ss, (double)i * dy, &fd->u[i], NULL,
		    NULL);
		if (!isfinite(fd->u[i]))
			fd->u[i] = 0;
	}
	p = flow ? (isfinite(ss.dpdx) ? ss.dpdx : 0) : x;
	r = fd_solve(fd, fd->u, INFINITY, flow, x, tau_y, fd->u, &p);
	if (r != TR_OK)
		return r;
	fd->t = t;
	fd->tau_y = tau_y;
	fd->dpdx = p;
	fd->Q = flow ? x : fd_flow(fd, fd->u);
	return TR_OK;
}

void
tr_fd_set(struct tr_fd *fd, double t, double (*f)(double, void *),
    void *arg, double dpdx, double tau_y)
{
	double dy = fd->h / (2 * (double)fd->n);
	long i;

	fd->u[0] = 0;
	for (i = 1; i <= fd->n; i++)
		fd->u[i] = f((double)i * dy, arg);
	fd->t = t;
	fd->dpdx = dpdx;
	fd->tau_y = tau_y;
	fd->Q = fd_flow(fd, fd->u);
}

/*
 * One step of dt from the state, the drive taken at the end of the step
 * (and of each half step): backward Euler over dt and twice over dt/2.  On
 * success the Richardson combination 2 half - full is the new state and
 * *err the estimated error over tol.
 */
static int
fd_step(struct tr_fd *fd, double dt, const struct span *sp, int force,
    double *err)
{
	double *old = WA(fd, W_OLD), *uf = WA(fd, W_FULL), *uh = WA(fd, W_HALF);
	double te = fd->t + dt, th, pf, ph, xe, xh, tye, tyh;
	double umax = 0, eu = 0, ep = 0, pscale;
	size_t sz = (size_t)(fd->n + 1) * sizeof(double);
	long i;
	int r;

	if (te >= sp->t1 - 1e-12 * dt)
		te = sp->t1;	/* land on the record's time exactly */
	dt = te - fd->t;
	th = fd->t + dt / 2;
	xe = drive_at(te, sp->t0, sp->x0, sp->t1, sp->x1);
	tye = drive_at(te, sp->t0, sp->ty0, sp->t1, sp->ty1);
	xh = drive_at(th, sp->t0, sp->x0, sp->t1, sp->x1);
	tyh = drive_at(th, sp->t0, sp->ty0, sp->t1, sp->ty1);
	memcpy(old, fd->u, sz);
	memcpy(uf, fd->u, sz);
	memcpy(uh, fd->u, sz);
	pf = ph = fd->dpdx;
	if ((r = fd_solve(fd, old, dt, sp->flow, xe, tye, uf, &pf)) != TR_OK ||
	    (r = fd_solve(fd, old, dt / 2, sp->flow, xh, tyh, uh, &ph)) !=
	    TR_OK)
		return r;
	memcpy(old, uh, sz);
	if ((r = fd_solve(fd, old, dt / 2, sp->flow, xe, tye, uh, &ph)) !=
	    TR_OK)
		return r;
	for (i = 1; i <= fd->n; i++) {
		umax = fmax(umax, fabs(uh[i]));
		eu = fmax(eu, fabs(uh[i] - uf[i]));
	}
	/*
	 * Velocities relative to the flow's own scale (the mean velocity, or
	 * the Newtonian centre velocity of the pressure gradient), so that a
	 * fluid starting from rest is not held to the digits of a creeping
	 * pre-yield flow; p' relative to its Bingham scale.
	 */
	umax = fmax(umax, sp->flow ? fabs(xe) / (fd->b * fd->h) :
	    fabs(xe) * fd->h * fd->h / (8 * fd->eta));
	pscale = fabs(ph) + 2 * tye / fd->h;
	if (sp->flow && pscale > 0)
		ep = fabs(ph - pf) / pscale;
	*err = fmax(umax > 0 ? eu / umax : 0, ep) / fd->tol;
	if (!(*err <= 1) && !force)
		return TR_OK;		/* rejected: the state stays */
	for (i = 1; i <= fd->n; i++)
		fd->u[i] = 2 * uh[i] - uf[i];
	fd->u[0] = 0;
	fd->t = te;
	fd->tau_y = tye;
	if (sp->flow) {
		fd->dpdx = 2 * ph - pf;
		fd->Q = xe;
	} else {
		fd->dpdx = xe;
		fd->Q = fd_flow(fd, fd->u);
	}
	return TR_OK;
}

int
tr_fd_advance(struct tr_fd *fd, const struct tr_drive *d)
{
	struct span sp;
	double dt, err, fac, dtmin;
	long nstep = 0;
	int r, truncated;

	if (!(d->t1 > fd->t) || !isfinite(d->t1) || !isfinite(d->x1) ||
	    !(d->tau_y1 >= 0) || !isfinite(d->tau_y1))
		return TR_EDOMAIN;
	sp.flow = d->flow;
	sp.t0 = fd->t;
	sp.x0 = d->flow ? fd->Q : fd->dpdx;
	sp.ty0 = fd->tau_y;
	sp.t1 = d->t1;
	sp.x1 = d->x1;
	sp.ty1 = d->tau_y1;
	/*
	 * The floor of the step.  A sudden switch of the yield stress starts
	 * a transient on the time scale of the pre-yield viscosity across one
	 * grid cell (rho dy^2 / eta0, far below anything of interest); the
	 * error estimate cannot follow it, and backward Euler, L-stable,
	 * damps it within a step or two, so a step at the floor is taken
	 * whatever its estimate (counted in nforced).
	 */
	dtmin = fmax(TR_DTMIN * tr_t_hat(fd->rho, fd->h, fd->eta),
	    1e-14 * fabs(d->t1));
	if (!(fd->dt > 0) || !isfinite(fd->dt))
		fd->dt = 1e-4 * tr_t_hat(fd->rho, fd->h, fd->eta);
	while (fd->t < d->t1) {
		if (++nstep > TR_MAXSTEPS)
			return TR_ESTEPS;
		dt = fmax(fd->dt, dtmin);
		truncated = 0;
		if (fd->t + dt >= d->t1) {
			dt = d->t1 - fd->t;
			truncated = 1;
		}
		r = fd_step(fd, dt, &sp, dt <= dtmin * 1.000001, &err);
		if (r == TR_ENOCONV) {
			/* Newton lost its way: a smaller step starts closer */
			if (dt <= dtmin * 1.000001)
				return TR_ESTEP;
			fd->nreject++;
			fd->dt = fmax(dt / 4, dtmin);
		} else if (r != TR_OK)
			return r;
		else if (err <= 1 || dt <= dtmin * 1.000001) {
			fd->nsteps++;
			if (err > 1)
				fd->nforced++;
			fac = err > 0 ? 0.9 / sqrt(err) : 5;
			fac = fmin(5, fmax(0.2, fac));
			/* a step cut short by the record says little about
			 * the next one: keep the longer of the two */
			fd->dt = truncated ? fmax(fd->dt, dt * fac) : dt * fac;
		} else {
			fd->nreject++;
			fd->dt = fmax(dt * fmax(0.1, 0.9 / sqrt(err)), dtmin);
		}
	}
	return TR_OK;
}
