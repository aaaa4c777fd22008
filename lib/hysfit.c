/* Fitting the hysteretic models: see hysfit.h. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hysfit.h"
#include "num.h"
#include "lag.h"
#include "linalg.h"

#define NPMAX	(HYS_NP * 3 + 1)
#define MAXTHREADS 16

/* one fitted number: a model coefficient p[j][k] (j = -1: the lag rate),
 * and the coefficients it moves (gamma follows A and beta when
 * normalised) */
struct theta_map {
	int np;
	int j[NPMAX], k[NPMAX];
	int ne[NPMAX];
	int ej[NPMAX][2];
	double ew[NPMAX][2];
};

struct acc {
	double jtj[NPMAX * NPMAX], jtr[NPMAX];
	double ssr, sff;
	long nsub;
	size_t bad;
};

struct seg {
	size_t i0, i1;
};

struct job {
	const struct hys_model *m;
	const struct theta_map *tm;
	const struct hys_data *d;
	const struct seg *seg;
	size_t nseg, first, stride;
	int jac;
	double *fhat;
	struct acc a;
};

static void	map_build(const struct hys_fit *, struct theta_map *);
static void	theta_get(const struct hys_model *, const struct theta_map *,
		    double *);
static void	theta_put(struct hys_model *, const struct theta_map *,
		    const double *, int);
static void	partials(int, const double *, const double *, double, double,
		    double *, double [2][2], double [2][HYS_NP], double *,
		    double *, double *);
static void	stage(const struct hys_model *, const struct theta_map *,
		    const double *, const double *, double, double, double,
		    double, double *, double *, double *, double *);
static void	seg_eval(const struct hys_model *, const struct theta_map *,
		    const struct hys_data *, size_t, size_t, int, double *,
		    struct acc *);
static void	*job_run(void *);
static int	evaluate(const struct hys_model *, const struct theta_map *,
		    const struct hys_data *, const struct seg *, size_t, int,
		    int, double *, struct acc *);
static size_t	segments(const struct hys_data *, struct seg **);

static void
map_build(const struct hys_fit *F, struct theta_map *tm)
{
	int j, k, i;

	memset(tm, 0, sizeof *tm);
	for (j = 0; j < HYS_NP; j++) {
		if (F->normalise && j == HP_GAMMA)
			continue;
		for (k = 0; k < 3; k++) {
			if (!F->free[j][k])
				continue;
			i = tm->np++;
			tm->j[i] = j;
			tm->k[i] = k;
			tm->ej[i][0] = j;
			tm->ew[i][0] = 1;
			tm->ne[i] = 1;
			if (F->normalise && (j == HP_A || j == HP_BETA)) {
				tm->ej[i][1] = HP_GAMMA;
				tm->ew[i][1] = j == HP_A ? 1 : -1;
				tm->ne[i] = 2;
			}
		}
	}
	if (F->fit_eta) {
		i = tm->np++;
		tm->j[i] = -1;
		tm->k[i] = 0;
	}
}

static void
theta_get(const struct hys_model *m, const struct theta_map *tm, double *th)
{
	int i;

	for (i = 0; i < tm->np; i++)
		th[i] = tm->j[i] < 0 ? m->eta : m->p[tm->j[i]][tm->k[i]];
}

static void
theta_put(struct hys_model *m, const struct theta_map *tm, const double *th,
    int normalise)
{
	int i, k;

	for (i = 0; i < tm->np; i++) {
		if (tm->j[i] < 0)
			m->eta = th[i];
		else
			m->p[tm->j[i]][tm->k[i]] = th[i];
	}
	if (normalise)
		for (k = 0; k < 3; k++)
			m->p[HP_GAMMA][k] = m->p[HP_A][k] - m->p[HP_BETA][k];
}

/*
 * The state's rates ds and the force f at parameters q (HP_* order), with
 * their partial derivatives by the state (Js, fs) and by the parameters
 * (Jq, fq).  See hysteresis.h for the equations.
 */
static void
partials(int kind, const double *q, const double *s, double x, double v,
    double *ds, double Js[2][2], double Jq[2][HYS_NP], double *f, double *fs,
    double *fq)
{
	double z = s[0], az = fabs(z), n = q[HP_N], w, zn, zn1, sz, lz;
	double g, gz, gw, D, yd, yz, yy, ya, yc0, yc1, yk0;
	int j;

	for (j = 0; j < HYS_NP; j++)
		Jq[0][j] = Jq[1][j] = fq[j] = 0;
	if (az > 0) {
		lz = log(az);
		zn = exp(n * lz);
		zn1 = n * zn / az;
	} else {
		zn = 0;
		zn1 = n == 1 ? 1 : 0;
		lz = 0;
	}
	sz = z < 0 ? -zn : zn;
	if (kind == HYS_BOUC_WEN) {
		w = v;
		yz = yy = 0;
		D = yd = ya = yc0 = yc1 = yk0 = 0;
	} else {
		D = q[HP_C0] + q[HP_C1];
		yd = (q[HP_ALPHA] * z + q[HP_C0] * v + q[HP_K0] * (x - s[1])) / D;
		yz = q[HP_ALPHA] / D;
		yy = -q[HP_K0] / D;
		ya = z / D;
		yc0 = (v - yd) / D;
		yc1 = -yd / D;
		yk0 = (x - s[1]) / D;
		w = v - yd;
	}
	g = -q[HP_GAMMA] * fabs(w) * sz - q[HP_BETA] * w * zn + q[HP_A] * w;
	gz = -q[HP_GAMMA] * fabs(w) * zn1 - q[HP_BETA] * w * (z < 0 ? -zn1 :
	    zn1);
	gw = -q[HP_GAMMA] * (w < 0 ? -sz : w > 0 ? sz : 0) -
	    q[HP_BETA] * zn + q[HP_A];
	ds[0] = g;
	Jq[0][HP_GAMMA] = -fabs(w) * sz;
	Jq[0][HP_BETA] = -w * zn;
	Jq[0][HP_A] = w;
	Jq[0][HP_N] = (-q[HP_GAMMA] * fabs(w) * sz - q[HP_BETA] * w * zn) * lz;
	if (kind == HYS_BOUC_WEN) {
		ds[1] = 0;
		Js[0][0] = gz;
		Js[0][1] = Js[1][0] = Js[1][1] = 0;
		*f = q[HP_C0] * v + q[HP_K0] * x + q[HP_ALPHA] * z + q[HP_F0];
		fs[0] = q[HP_ALPHA];
		fs[1] = 0;
		fq[HP_ALPHA] = z;
		fq[HP_C0] = v;
		fq[HP_K0] = x;
		fq[HP_F0] = 1;
		return;
	}
	ds[1] = yd;
	Js[0][0] = gz - gw * yz;
	Js[0][1] = -gw * yy;
	Js[1][0] = yz;
	Js[1][1] = yy;
	Jq[0][HP_ALPHA] = -gw * ya;
	Jq[0][HP_C0] = -gw * yc0;
	Jq[0][HP_C1] = -gw * yc1;
	Jq[0][HP_K0] = -gw * yk0;
	Jq[1][HP_ALPHA] = ya;
	Jq[1][HP_C0] = yc0;
	Jq[1][HP_C1] = yc1;
	Jq[1][HP_K0] = yk0;
	*f = q[HP_C1] * yd + q[HP_K1] * x + q[HP_F0];
	fs[0] = q[HP_C1] * yz;
	fs[1] = q[HP_C1] * yy;
	fq[HP_ALPHA] = q[HP_C1] * ya;
	fq[HP_C0] = q[HP_C1] * yc0;
	fq[HP_C1] = yd + q[HP_C1] * yc1;
	fq[HP_K0] = q[HP_C1] * yk0;
	fq[HP_K1] = x;
	fq[HP_F0] = 1;
}

/*
 * One evaluation of the augmented system at the state st (2) and its
 * sensitivities St (2 x np, row-major), lagged control uf with
 * d(uf)/d(eta) = duf: the rates k (2) and KS (2 x np); the force *f and its
 * gradient g (np) when g is not NULL.
 */
static void
stage(const struct hys_model *m, const struct theta_map *tm, const double *st,
    const double *St, double x, double v, double uf, double duf, double *k,
    double *KS, double *f, double *g)
{
	double q[HYS_NP], cq[HYS_NP], Js[2][2], Jq[2][HYS_NP], fs[2], fq[HYS_NP];
	double up, ff, r0, r1, rf;
	int i, j, e, np = tm->np;

	for (j = 0; j < HYS_NP; j++)
		q[j] = m->p[j][0] + uf * (m->p[j][1] + uf * m->p[j][2]);
	partials(m->kind, q, st, x, v, k, Js, Jq, &ff, fs, fq);
	if (f != NULL)
		*f = ff;
	for (i = 0; i < np; i++) {
		r0 = Js[0][0] * St[i] + Js[0][1] * St[np + i];
		r1 = Js[1][0] * St[i] + Js[1][1] * St[np + i];
		rf = fs[0] * St[i] + fs[1] * St[np + i];
		if (tm->j[i] < 0) {
			for (j = 0; j < HYS_NP; j++) {
				cq[j] = (m->p[j][1] + 2 * m->p[j][2] * uf) * duf;
				r0 += Jq[0][j] * cq[j];
				r1 += Jq[1][j] * cq[j];
				rf += fq[j] * cq[j];
			}
		} else {
			up = tm->k[i] == 0 ? 1 : tm->k[i] == 1 ? uf : uf * uf;
			for (e = 0; e < tm->ne[i]; e++) {
				j = tm->ej[i][e];
				r0 += Jq[0][j] * tm->ew[i][e] * up;
				r1 += Jq[1][j] * tm->ew[i][e] * up;
				rf += fq[j] * tm->ew[i][e] * up;
			}
		}
		KS[i] = r0;
		KS[np + i] = r1;
		if (g != NULL)
			g[i] = rf;
	}
}

/* one test, records i0..i1-1: residuals, and J^T J, J^T r when jac */
static void
seg_eval(const struct hys_model *m, const struct theta_map *tm,
    const struct hys_data *d, size_t i0, size_t i1, int jac, double *fhat,
    struct acc *a)
{
	static const double c[4] = { 0, 0.5, 0.5, 1 };
	double s[2], S[2 * NPMAX], st[2], St[2 * NPMAX], k[4][2];
	double KS[4][2 * NPMAX], g[NPMAX], kk[2];
	double uf, duf, f, r, h, hs, ti, rr, x, v, us, dus, du_uf, du_eta;
	int np = jac ? tm->np : 0, ii, jj, l;
	long nsub, sub;
	size_t i;

	hys_start(s, d->x[i0]);
	memset(S, 0, sizeof S);
	uf = d->u[i0];
	duf = 0;
	for (i = i0; i < i1; i++) {
		if (i > i0) {
			h = d->t[i] - d->t[i - 1];
			if (np == 0) {
				/* the model alone: the integrator erpredict
				 * and ercontrol use */
				nsub = hys_step(m, s, &uf, h, d->x[i - 1],
				    d->x[i], d->v[i - 1], d->v[i],
				    d->u[i - 1], d->u[i]);
				if (nsub < 0 || fabs(s[0]) > 1e100)
					goto blowup;
				a->nsub += nsub;
				goto record;
			}
			nsub = hys_substeps(m, s, uf, h, d->v[i - 1], d->v[i]);
			if (nsub < 0)
				goto blowup;
			hs = h / (double)nsub;
			for (sub = 0; sub < nsub; sub++) {
				for (l = 0; l < 4; l++) {
					ti = ((double)sub + c[l]) * hs;
					rr = ti / h;
					x = d->x[i - 1] + (d->x[i] - d->x[i - 1]) *
					    rr;
					v = d->v[i - 1] + (d->v[i] - d->v[i - 1]) *
					    rr;
					us = d->u[i - 1] + (d->u[i] -
					    d->u[i - 1]) * rr;
					if (isinf(m->eta))
						dus = 0;
					else if (tm->j[np - 1] < 0) {
						us = lag_step_deriv(uf, d->u[i - 1],
						    us, m->eta, ti, &du_uf,
						    &du_eta);
						dus = du_uf * duf + du_eta;
					} else {
						us = lag_step(uf, d->u[i - 1], us,
						    m->eta, ti);
						dus = 0;
					}
					for (jj = 0; jj < 2; jj++)
						st[jj] = l == 0 ? s[jj] : s[jj] +
						    c[l] * hs * k[l - 1][jj];
					for (ii = 0; ii < 2 * np; ii++)
						St[ii] = l == 0 ? S[ii] : S[ii] +
						    c[l] * hs * KS[l - 1][ii];
					stage(m, tm, st, St, x, v, us, dus, k[l],
					    KS[l], NULL, NULL);
				}
				for (jj = 0; jj < 2; jj++)
					s[jj] += hs / 6 * (k[0][jj] + 2 * k[1][jj] +
					    2 * k[2][jj] + k[3][jj]);
				for (ii = 0; ii < 2 * np; ii++)
					S[ii] += hs / 6 * (KS[0][ii] + 2 *
					    KS[1][ii] + 2 * KS[2][ii] + KS[3][ii]);
			}
			a->nsub += nsub;
			if (isinf(m->eta))
				uf = d->u[i];
			else if (tm->j[np - 1] < 0) {
				uf = lag_step_deriv(uf, d->u[i - 1], d->u[i],
				    m->eta, h, &du_uf, &du_eta);
				duf = du_uf * duf + du_eta;
			} else
				uf = lag_step(uf, d->u[i - 1], d->u[i], m->eta,
				    h);
			if (!isfinite(s[0]) || !isfinite(s[1]) ||
			    fabs(s[0]) > 1e100)
				goto blowup;
		}
record:
		if (np > 0)
			stage(m, tm, s, S, d->x[i], d->v[i], uf, duf, kk, St, &f,
			    g);
		else {
			struct hys_par q;

			hys_at(m, uf, &q);
			f = hys_force(m->kind, &q, s, d->x[i], d->v[i]);
		}
		if (fhat != NULL)
			fhat[i] = f;
		r = f - d->f[i];
		a->ssr += r * r;
		a->sff += d->f[i] * d->f[i];
		for (ii = 0; ii < np; ii++) {
			a->jtr[ii] += g[ii] * r;
			for (jj = 0; jj <= ii; jj++)
				a->jtj[ii * np + jj] += g[ii] * g[jj];
		}
	}
	return;
blowup:
	for (; i < i1; i++) {
		if (fhat != NULL)
			fhat[i] = NAN;
		a->sff += d->f[i] * d->f[i];
		a->bad++;
	}
}

static void *
job_run(void *arg)
{
	struct job *j = arg;
	size_t s;

	for (s = j->first; s < j->nseg; s += j->stride)
		seg_eval(j->m, j->tm, j->d, j->seg[s].i0, j->seg[s].i1, j->jac,
		    j->fhat, &j->a);
	return NULL;
}

/* all tests, on up to nthr threads; returns 0, or -1 if one blew up */
static int
evaluate(const struct hys_model *m, const struct theta_map *tm,
    const struct hys_data *d, const struct seg *seg, size_t nseg, int jac,
    int nthr, double *fhat, struct acc *a)
{
	struct job jobs[MAXTHREADS];
	pthread_t tid[MAXTHREADS];
	int started[MAXTHREADS], t, np = jac ? tm->np : 0, i, j;

	if (nthr < 1)
		nthr = 1;
	if ((size_t)nthr > nseg)
		nthr = (int)nseg;
	if (nthr > MAXTHREADS)
		nthr = MAXTHREADS;
	for (t = 0; t < nthr; t++) {
		memset(&jobs[t], 0, sizeof jobs[t]);
		jobs[t].m = m;
		jobs[t].tm = tm;
		jobs[t].d = d;
		jobs[t].seg = seg;
		jobs[t].nseg = nseg;
		jobs[t].first = (size_t)t;
		jobs[t].stride = (size_t)nthr;
		jobs[t].jac = jac;
		jobs[t].fhat = fhat;
		started[t] = t > 0 && pthread_create(&tid[t], NULL, job_run,
		    &jobs[t]) == 0;
	}
	for (t = 0; t < nthr; t++)
		if (!started[t])
			job_run(&jobs[t]);
	memset(a, 0, sizeof *a);
	for (t = 0; t < nthr; t++) {
		if (started[t])
			pthread_join(tid[t], NULL);
		a->ssr += jobs[t].a.ssr;
		a->sff += jobs[t].a.sff;
		a->nsub += jobs[t].a.nsub;
		a->bad += jobs[t].a.bad;
		for (i = 0; i < np; i++) {
			a->jtr[i] += jobs[t].a.jtr[i];
			for (j = 0; j <= i; j++)
				a->jtj[i * np + j] += jobs[t].a.jtj[i * np + j];
		}
	}
	return a->bad ? -1 : 0;
}

/* the tests: runs of records in which t increases */
static size_t
segments(const struct hys_data *d, struct seg **out)
{
	size_t i, n = 0, cap = 16;
	struct seg *s = malloc(cap * sizeof *s);

	if (s == NULL)
		return 0;
	for (i = 0; i < d->n; i++) {
		if (i == 0 || !(d->t[i] > d->t[i - 1])) {
			if (n == cap) {
				struct seg *ns = realloc(s, 2 * cap * sizeof *s);

				if (ns == NULL) {
					free(s);
					return 0;
				}
				s = ns;
				cap *= 2;
			}
			if (n > 0)
				s[n - 1].i1 = i;
			s[n++].i0 = i;
		}
	}
	if (n > 0)
		s[n - 1].i1 = d->n;
	*out = s;
	return n;
}

/* segments sorted longest first, so that the threads share the work */
static int
seg_cmp(const void *a, const void *b)
{
	const struct seg *x = a, *y = b;
	size_t lx = x->i1 - x->i0, ly = y->i1 - y->i0;

	return lx < ly ? 1 : lx > ly ? -1 : 0;
}

size_t
hys_simulate(const struct hys_model *m, const struct hys_data *d,
    double *fhat, double *ssr, double *sff, long *nsub)
{
	struct theta_map tm;
	struct acc a;
	struct seg *seg = NULL;
	size_t nseg = segments(d, &seg);

	memset(&tm, 0, sizeof tm);
	memset(&a, 0, sizeof a);
	if (nseg > 0)
		(void)evaluate(m, &tm, d, seg, nseg, 0, 1, fhat, &a);
	free(seg);
	if (ssr != NULL)
		*ssr = a.ssr;
	if (sff != NULL)
		*sff = a.sff;
	if (nsub != NULL)
		*nsub = a.nsub;
	return a.bad;
}

static double
clampd(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

/*
 * Levenberg-Marquardt from th (its evaluation in *pa) for at most maxiter
 * iterations: on return th, F->m and *pa are the best point found.
 * Converged when the sum of squares falls by less than F->tol of itself
 * over 5 iterations, or no step lowers it (6 in a row rejected: the
 * sub-step counts follow the parameters, so the sum is smooth only to
 * about 1e-6 of itself).
 */
static int
lm(const struct hys_data *d, const struct seg *seg, size_t nseg,
    const struct theta_map *tm, const double *lo, const double *hi,
    struct hys_fit *F, double *th, struct acc **pa, struct acc **pb,
    int maxiter)
{
	struct hys_model trial;
	struct acc *a = *pa, *b = *pb, *sw;
	double A[NPMAX * NPMAX], dlt[NPMAX], th2[NPMAX], hist[5], lambda = 1e-2;
	double dg, rhs[NPMAX];
	int np = tm->np, i, j, it, ok, conv = 0, nrej = 0, act[NPMAX], nact;

	for (it = 0; it < maxiter; it++) {
		/*
		 * (J^T J + lambda diag(J^T J)) delta = -J^T r over the free
		 * parameters, less those at a bound that the gradient pushes
		 * out of the box (held there this iteration: a projected
		 * step alone would spoil the others' step)
		 */
		for (i = nact = 0; i < np; i++)
			if (!((th[i] <= lo[i] && a->jtr[i] > 0) ||
			    (th[i] >= hi[i] && a->jtr[i] < 0)))
				act[nact++] = i;
		for (i = 0; i < nact; i++) {
			for (j = 0; j <= i; j++)
				A[i * nact + j] = a->jtj[act[i] * np + act[j]];
			dg = a->jtj[act[i] * np + act[i]];
			A[i * nact + i] = dg > 0 ? dg * (1 + lambda) : 1;
			rhs[i] = -a->jtr[act[i]];
		}
		hist[it % 5] = a->ssr;
		F->iter++;
		if (linalg_chol(A, (size_t)nact) != 0) {
			lambda *= 10;
			if (lambda > 1e12)
				break;
			continue;
		}
		linalg_chol_solve(A, (size_t)nact, rhs);
		memset(dlt, 0, sizeof dlt);
		for (i = 0; i < nact; i++)
			dlt[act[i]] = rhs[i];
		for (i = 0; i < np; i++)
			th2[i] = clampd(th[i] + dlt[i], lo[i], hi[i]);
		trial = F->m;
		theta_put(&trial, tm, th2, F->normalise);
		ok = evaluate(&trial, tm, d, seg, nseg, 1, F->threads, NULL,
		    b) == 0 && b->ssr < a->ssr;
		if (ok) {
			sw = a;
			a = b;
			b = sw;
			memcpy(th, th2, (size_t)np * sizeof *th);
			F->m = trial;
			lambda = fmax(lambda / 5, 1e-12);
			nrej = 0;
		} else if ((lambda *= 5) > 1e12 || ++nrej == 6) {
			conv = 1;	/* no step lowers it */
			break;
		}
		if (it >= 5 && hist[(it + 1) % 5] - a->ssr < F->tol * a->ssr) {
			conv = 1;
			break;
		}
	}
	*pa = a;
	*pb = b;
	return conv;
}

#define NGRID 7

/*
 * A starting point with A = Ag (beta and gamma in proportion): z from the
 * Bouc-Wen equation driven by the device's velocity (its force with
 * alpha = 1 and nothing else), then alpha(u), c0(u), the stiffness (k0
 * for Bouc-Wen, k1 for Spencer) and f0, those of them that are free, by
 * least squares on every stride-th record.  Returns the sum of squares
 * (HUGE_VAL when the state blows up or the problem is singular).
 */
static double
linear_start(const struct hys_data *d, const struct hys_fit *F, double Ag,
    struct hys_model *m)
{
	struct hys_model zm;
	size_t stride = d->n / 20000 + 1, rows = 0, r, i;
	double *z, *a, *y, coef[12], work[3 * 12], res = HUGE_VAL, ratio, up, fx;
	int col[12][2], nc = 0, j, k, kj = m->kind == HYS_SPENCER ? HP_K1 :
	    HP_K0, c;

	ratio = Ag / m->p[HP_A][0];
	for (k = 0; k < 3; k++) {
		m->p[HP_A][k] *= ratio;
		m->p[HP_BETA][k] *= ratio;
		m->p[HP_GAMMA][k] *= ratio;
	}
	for (k = 0; k < 3; k++) {
		if (F->free[HP_ALPHA][k] && !F->given[HP_ALPHA][k]) {
			col[nc][0] = HP_ALPHA;
			col[nc++][1] = k;
		}
		if (F->free[HP_C0][k] && !F->given[HP_C0][k]) {
			col[nc][0] = HP_C0;
			col[nc++][1] = k;
		}
	}
	if (F->free[kj][0] && !F->given[kj][0]) {
		col[nc][0] = kj;
		col[nc++][1] = 0;
	}
	if (F->free[HP_F0][0] && !F->given[HP_F0][0]) {
		col[nc][0] = HP_F0;
		col[nc++][1] = 0;
	}
	zm = *m;
	zm.kind = HYS_BOUC_WEN;
	for (j = 0; j < HYS_NP; j++)
		if (j != HP_GAMMA && j != HP_BETA && j != HP_A && j != HP_N)
			for (k = 0; k < 3; k++)
				zm.p[j][k] = 0;
	zm.p[HP_ALPHA][0] = 1;
	z = malloc(d->n * sizeof *z);
	for (i = 0; i < d->n; i += stride)
		rows++;
	a = malloc(rows * (size_t)(nc > 0 ? nc : 1) * sizeof *a);
	y = malloc(rows * sizeof *y);
	if (z == NULL || a == NULL || y == NULL || nc == 0 || rows < (size_t)nc)
		goto out;
	if (hys_simulate(&zm, d, z, NULL, NULL, NULL) != 0)
		goto out;
	for (r = 0, i = 0; i < d->n; i += stride, r++) {
		double u = d->u[i];

		/* the force of the fixed coefficients, to be taken off */
		fx = 0;
		for (j = 0; j < HYS_NP; j++)
			for (k = 0; k < 3; k++) {
				up = k == 0 ? 1 : k == 1 ? u : u * u;
				if (F->free[j][k] && !F->given[j][k])
					continue;
				if (j == HP_ALPHA)
					fx += m->p[j][k] * up * z[i];
				else if (j == HP_C0)
					fx += m->p[j][k] * up * d->v[i];
				else if (j == kj)
					fx += m->p[j][k] * up * d->x[i];
				else if (j == HP_F0)
					fx += m->p[j][k] * up;
			}
		for (c = 0; c < nc; c++) {
			j = col[c][0];
			k = col[c][1];
			up = k == 0 ? 1 : k == 1 ? u : u * u;
			a[r * (size_t)nc + (size_t)c] = up * (j == HP_ALPHA ? z[i] :
			    j == HP_C0 ? d->v[i] : j == kj ? d->x[i] : 1);
		}
		y[r] = d->f[i] - fx;
	}
	if (linalg_qr_lsq(a, rows, (size_t)nc, y, coef, &res, NULL, work) != 0) {
		res = HUGE_VAL;
		goto out;
	}
	res = res * res * (double)stride;
	for (c = 0; c < nc; c++)
		m->p[col[c][0]][col[c][1]] = coef[c];
	/* alpha and c0 may not start below their bounds */
	for (c = 0; c < nc; c++) {
		j = col[c][0];
		k = col[c][1];
		if (m->p[j][k] < F->lo[j][k])
			m->p[j][k] = F->lo[j][k];
	}
	if (m->kind == HYS_SPENCER && F->free[HP_C1][0]) {
		double vmax = 0;

		for (i = 0; i < d->n; i++)
			vmax = fmax(vmax, fabs(d->v[i]));
		for (k = 0; k < 3; k++)
			if (F->free[HP_C1][k] && !F->given[HP_C1][k])
				m->p[HP_C1][k] = m->p[HP_C0][k] +
				    m->p[HP_ALPHA][k] / (0.1 * vmax);
	}
out:
	free(z);
	free(a);
	free(y);
	return res;
}

int
hys_fit_run(const struct hys_data *d, struct hys_fit *F, char *err,
    size_t esz)
{
	struct theta_map tm;
	struct seg *seg = NULL;
	size_t nseg;
	struct acc *a = NULL, *b = NULL, *best = NULL;
	struct hys_model m0, bestm;
	double th[NPMAX], bestth[NPMAX], lo[NPMAX], hi[NPMAX], L[NPMAX * NPMAX];
	double work[3 * NPMAX], gssr[NGRID];
	struct hys_model gm[NGRID];
	int np, i, j, s, g, gord[NGRID], nstart, nfree, idx[NPMAX], rc = -1;

	map_build(F, &tm);
	np = tm.np;
	for (i = 0; i < HYS_NP; i++)
		for (j = 0; j < 3; j++)
			F->se[i][j] = NAN;
	F->se_eta = NAN;
	F->iter = F->converged = 0;
	F->nparam = np;
	F->n = d->n;
	if (d->n == 0) {
		snprintf(err, esz, "no records");
		return -1;
	}
	if ((nseg = segments(d, &seg)) == 0) {
		free(seg);
		snprintf(err, esz, "out of memory");
		return -1;
	}
	qsort(seg, nseg, sizeof *seg, seg_cmp);
	F->ntests = nseg;
	a = malloc(sizeof *a);
	b = malloc(sizeof *b);
	best = malloc(sizeof *best);
	if (a == NULL || b == NULL || best == NULL) {
		snprintf(err, esz, "out of memory");
		goto out;
	}
	theta_get(&F->m, &tm, th);
	for (i = 0; i < np; i++) {
		lo[i] = tm.j[i] < 0 ? F->eta_lo : F->lo[tm.j[i]][tm.k[i]];
		hi[i] = tm.j[i] < 0 ? F->eta_hi : F->hi[tm.j[i]][tm.k[i]];
		if (!(th[i] >= lo[i] && th[i] <= hi[i])) {
			char b1[NUM_BUFSZ], b2[NUM_BUFSZ], b3[NUM_BUFSZ];

			snprintf(err, esz, "the start %s = %s is outside its "
			    "bounds [%s, %s]", tm.j[i] < 0 ? "eta" :
			    hys_param_names[tm.j[i]], num_str(th[i], b1),
			    num_str(lo[i], b2), num_str(hi[i], b3));
			goto out;
		}
	}
	/*
	 * Starting points: for each A of a grid (how fast z rises: what the
	 * records say least about at the start), z of the Bouc-Wen
	 * equation with the device's velocity, and the coefficients in
	 * which the force is then linear by least squares (exact for
	 * Bouc-Wen, Spencer's limit c1 >> c0 otherwise); the best few a few
	 * iterations each, then the best of those on to convergence.
	 */
	m0 = F->m;
	nstart = F->starts < 1 ? 1 : F->starts > 3 ? 3 : F->starts;
	for (g = 0; g < NGRID; g++) {
		gm[g] = m0;
		gssr[g] = linear_start(d, F, F->given[HP_A][0] ? m0.p[HP_A][0] :
		    m0.p[HP_A][0] * pow(5, (g - 3) / 2.0), &gm[g]);
		gord[g] = g;
	}
	for (g = 1; g < NGRID; g++)
		for (s = g; s > 0 && gssr[gord[s]] < gssr[gord[s - 1]]; s--) {
			int t = gord[s];

			gord[s] = gord[s - 1];
			gord[s - 1] = t;
		}
	best->ssr = HUGE_VAL;
	for (s = 0; s < nstart; s++) {
		F->m = gm[gord[s]];
		theta_get(&F->m, &tm, th);
		for (i = 0; i < np; i++)
			th[i] = clampd(th[i], lo[i], hi[i]);
		theta_put(&F->m, &tm, th, F->normalise);
		if (evaluate(&F->m, &tm, d, seg, nseg, 1, F->threads, NULL,
		    a) < 0)
			continue;
		if (nstart > 1)
			(void)lm(d, seg, nseg, &tm, lo, hi, F, th, &a, &b, 5);
		if (a->ssr < best->ssr) {
			struct acc *sw = best;

			best = a;
			a = sw;
			bestm = F->m;
			memcpy(bestth, th, sizeof th);
		}
	}
	if (best->ssr == HUGE_VAL) {
		snprintf(err, esz, "the model's state blows up at the starting "
		    "values");
		goto out;
	}
	{
		struct acc *sw = a;

		a = best;
		best = sw;
	}
	F->m = bestm;
	memcpy(th, bestth, sizeof th);
	F->converged = lm(d, seg, nseg, &tm, lo, hi, F, th, &a, &b,
	    F->maxiter);
	/* standard errors of the ones inside their bounds, from
	 * s^2 (J^T J)^-1 (the residuals taken as independent) */
	nfree = 0;
	for (i = 0; i < np; i++)
		if (th[i] > lo[i] && th[i] < hi[i] && a->jtj[i * np + i] > 0)
			idx[nfree++] = i;
	F->rcond = 0;
	if (nfree > 0) {
		double s2 = d->n > (size_t)nfree ? a->ssr /
		    (double)(d->n - (size_t)nfree) : NAN, col[NPMAX], anorm;

		for (i = 0; i < nfree; i++)
			for (j = 0; j <= i; j++)
				L[i * nfree + j] = a->jtj[idx[i] * np + idx[j]];
		anorm = linalg_sym_norm1(L, (size_t)nfree);
		if (linalg_chol(L, (size_t)nfree) == 0) {
			F->rcond = linalg_chol_rcond(L, (size_t)nfree, anorm,
			    work);
			for (i = 0; i < nfree; i++) {
				double se;

				memset(col, 0, sizeof col);
				col[i] = 1;
				linalg_chol_solve(L, (size_t)nfree, col);
				se = F->rcond < 1e-15 ? NAN : sqrt(s2 * col[i]);
				j = idx[i];
				if (tm.j[j] < 0)
					F->se_eta = se;
				else
					F->se[tm.j[j]][tm.k[j]] = se;
			}
		}
	}
	F->ssr = a->ssr;
	F->sff = a->sff;
	F->nsub = a->nsub;
	F->rms = sqrt(a->ssr / (double)d->n);
	F->e = a->sff > 0 ? sqrt(a->ssr / a->sff) : NAN;
	rc = 0;
out:
	free(a);
	free(b);
	free(best);
	free(seg);
	return rc;
}

int
hys_fit_defaults(struct hys_fit *F, int kind, int order,
    const struct hys_data *d, char *err, size_t esz)
{
	double vmax = 0, xmax = 0, fpk = 0, umin = HUGE_VAL, umax = -HUGE_VAL;
	int j, k, varies = 0;
	size_t i;

	memset(F, 0, sizeof *F);
	F->m.kind = kind;
	F->m.eta = INFINITY;
	F->normalise = 1;
	F->maxiter = 100;
	F->starts = 1;
	F->tol = 1e-6;
	F->threads = 2;
	for (i = 0; i < d->n; i++) {
		vmax = fmax(vmax, fabs(d->v[i]));
		xmax = fmax(xmax, fabs(d->x[i]));
		fpk = fmax(fpk, fabs(d->f[i]));
		umin = fmin(umin, d->u[i]);
		umax = fmax(umax, d->u[i]);
		if (i > 0 && d->t[i] > d->t[i - 1] && d->u[i] != d->u[i - 1])
			varies = 1;
	}
	if (d->n < 10 || !(vmax > 0) || !(fpk > 0)) {
		snprintf(err, esz, "too few records, or no motion or force");
		return -1;
	}
	if (umax == umin)
		order = 0;
	for (j = 0; j < HYS_NP; j++)
		for (k = 0; k < 3; k++) {
			F->lo[j][k] = -HUGE_VAL;
			F->hi[j][k] = HUGE_VAL;
		}
	/* placeholders: hys_fit_run starts from a grid of A with these
	 * found by least squares (linear_start) */
	for (k = 0; k <= order; k++) {
		F->free[HP_ALPHA][k] = F->free[HP_C0][k] = 1;
		if (kind == HYS_SPENCER)
			F->free[HP_C1][k] = 1;
	}
	F->m.p[HP_ALPHA][0] = 0.5 * fpk;
	F->m.p[HP_C0][0] = 0.5 * fpk / vmax;
	F->lo[HP_ALPHA][0] = 0;
	F->lo[HP_C0][0] = 0;
	F->free[HP_F0][0] = 1;
	if (kind == HYS_SPENCER) {
		/* c1 sets the velocity alpha / c1 below which the force rolls
		 * off: a tenth of the largest velocity */
		F->m.p[HP_C1][0] = F->m.p[HP_C0][0] + F->m.p[HP_ALPHA][0] /
		    (0.1 * vmax);
		F->lo[HP_C1][0] = 1e-9 * F->m.p[HP_C1][0];
		F->free[HP_K0][0] = F->free[HP_K1][0] = 1;
		F->lo[HP_K0][0] = 0;
	} else
		F->free[HP_K0][0] = 1;
	/* z normalised (gamma + beta = A, |z| <= 1): z rises over a stroke
	 * of about 2 / A; start at a tenth of the largest stroke */
	F->free[HP_A][0] = F->free[HP_BETA][0] = F->free[HP_N][0] = 1;
	F->m.p[HP_A][0] = 20 / xmax;
	F->m.p[HP_BETA][0] = 0.5 * F->m.p[HP_A][0];
	F->m.p[HP_GAMMA][0] = 0.5 * F->m.p[HP_A][0];
	F->m.p[HP_N][0] = 2;
	F->lo[HP_A][0] = 0;
	F->lo[HP_N][0] = 1;
	F->hi[HP_N][0] = 4;
	if (varies) {
		F->fit_eta = 1;
		F->m.eta = 100;
		F->eta_lo = 1;
		F->eta_hi = 1e5;
	}
	return 0;
}

int
hys_coef_lookup(const char *name, int *j, int *k)
{
	size_t len = strcspn(name, "_");

	if (strcmp(name, "eta") == 0) {
		*j = -1;
		*k = 0;
		return 0;
	}
	for (*j = 0; *j < HYS_NP; (*j)++)
		if (strlen(hys_param_names[*j]) == len &&
		    strncmp(name, hys_param_names[*j], len) == 0)
			break;
	if (*j == HYS_NP)
		return -1;
	if (name[len] == '\0')
		*k = 0;
	else if (strcmp(name + len, "_1") == 0)
		*k = 1;
	else if (strcmp(name + len, "_2") == 0)
		*k = 2;
	else
		return -1;
	return 0;
}
