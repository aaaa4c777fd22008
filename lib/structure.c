/* A linear structure with dampers on moving ground: see structure.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "care.h"
#include "lag.h"
#include "linalg.h"
#include "structure.h"
#include "util.h"

#define MAXSUB	1000000L	/* RK4 steps in one record step, at most */

static const char *const errs[] = {
	"ok",
	"the number of floors must be 1 to 32",
	"a matrix entry is not finite",
	"M, C and K must be symmetric",
	"the mass matrix is not positive definite",
	"the stiffness matrix is not positive definite",
	"the damping matrix is not symmetric positive semi-definite",
	"the eigenvalue iteration did not converge"
};

const char *
st_strerror(int e)
{
	if (e < 0 || e >= (int)(sizeof(errs) / sizeof(errs[0])))
		return "unknown error";
	return errs[e];
}

int
st_shear(struct structure *s, int n, const double *m, const double *k,
    const double *c)
{
	int i;

	if (n < 1 || n > ST_MAXN)
		return ST_ESIZE;
	memset(s, 0, sizeof(*s));
	s->n = n;
	for (i = 0; i < n; i++) {
		s->M[i * n + i] = m[i];
		s->K[i * n + i] = k[i] + (i + 1 < n ? k[i + 1] : 0);
		if (c)
			s->C[i * n + i] = c[i] + (i + 1 < n ? c[i + 1] : 0);
		if (i + 1 < n) {
			s->K[i * n + i + 1] = s->K[(i + 1) * n + i] = -k[i + 1];
			if (c)
				s->C[i * n + i + 1] = s->C[(i + 1) * n + i] =
				    -c[i + 1];
		}
	}
	return st_check(s);
}

static int
posdef(const double *a, int n)
{
	double l[ST_MAXN * ST_MAXN];

	memcpy(l, a, (size_t)(n * n) * sizeof(*l));
	return linalg_chol(l, (size_t)n) == 0;
}

int
st_check(const struct structure *s)
{
	int n = s->n, i, j;
	double c[ST_MAXN * ST_MAXN];

	if (n < 1 || n > ST_MAXN)
		return ST_ESIZE;
	for (i = 0; i < n * n; i++)
		if (!isfinite(s->M[i]) || !isfinite(s->C[i]) ||
		    !isfinite(s->K[i]))
			return ST_ENONFINITE;
	for (i = 0; i < n; i++)
		for (j = 0; j < i; j++) {
			if (s->M[i * n + j] != s->M[j * n + i] ||
			    s->C[i * n + j] != s->C[j * n + i] ||
			    s->K[i * n + j] != s->K[j * n + i])
				return ST_EASYM;
		}
	if (!posdef(s->M, n))
		return ST_EMASS;
	if (!posdef(s->K, n))
		return ST_ESTIFF;
	/* C positive semi-definite: C + eps ||C|| I positive definite */
	memcpy(c, s->C, (size_t)(n * n) * sizeof(*c));
	{
		double nrm = mat_norm_f(c, (size_t)n, (size_t)n);

		for (i = 0; i < n; i++)
			c[i * n + i] += 1e-12 * nrm + 1e-300;
	}
	if (!posdef(c, n))
		return ST_EDAMP;
	return ST_OK;
}

/* the eigenvalues (ascending) and vectors of a symmetric n x n matrix, by
 * cyclic Jacobi rotations; v columns the vectors */
static int
jacobi(double *a, int n, double *w, double *v)
{
	int i, j, k, sweep, p, q;

	for (i = 0; i < n * n; i++)
		v[i] = 0;
	for (i = 0; i < n; i++)
		v[i * n + i] = 1;
	for (sweep = 0; sweep < 100; sweep++) {
		double off = 0, tot = 0;

		for (i = 0; i < n; i++)
			for (j = 0; j < n; j++) {
				tot += a[i * n + j] * a[i * n + j];
				if (i != j)
					off += a[i * n + j] * a[i * n + j];
			}
		if (off <= 1e-30 * tot)
			break;
		for (p = 0; p < n; p++)
			for (q = p + 1; q < n; q++) {
				double apq = a[p * n + q], th, t, c, sn;

				if (apq == 0)
					continue;
				th = (a[q * n + q] - a[p * n + p]) / (2 * apq);
				t = (th >= 0 ? 1 : -1) /
				    (fabs(th) + sqrt(th * th + 1));
				c = 1 / sqrt(t * t + 1);
				sn = t * c;
				for (k = 0; k < n; k++) {
					double akp = a[k * n + p],
					    akq = a[k * n + q];

					a[k * n + p] = c * akp - sn * akq;
					a[k * n + q] = sn * akp + c * akq;
				}
				for (k = 0; k < n; k++) {
					double apk = a[p * n + k],
					    aqk = a[q * n + k];

					a[p * n + k] = c * apk - sn * aqk;
					a[q * n + k] = sn * apk + c * aqk;
				}
				for (k = 0; k < n; k++) {
					double vkp = v[k * n + p],
					    vkq = v[k * n + q];

					v[k * n + p] = c * vkp - sn * vkq;
					v[k * n + q] = sn * vkp + c * vkq;
				}
			}
	}
	if (sweep == 100)
		return -1;
	for (i = 0; i < n; i++)
		w[i] = a[i * n + i];
	/* sort ascending, with the vectors */
	for (i = 1; i < n; i++)
		for (j = i; j > 0 && w[j - 1] > w[j]; j--) {
			double t = w[j];

			w[j] = w[j - 1];
			w[j - 1] = t;
			for (k = 0; k < n; k++) {
				t = v[k * n + j];
				v[k * n + j] = v[k * n + j - 1];
				v[k * n + j - 1] = t;
			}
		}
	return 0;
}

int
st_modes(const struct structure *s, double *w, double *phi)
{
	int n = s->n, i, j, k, e;
	double l[ST_MAXN * ST_MAXN], a[ST_MAXN * ST_MAXN];
	double y[ST_MAXN * ST_MAXN], t[ST_MAXN * ST_MAXN];

	if ((e = st_check(s)) != ST_OK)
		return e;
	memcpy(l, s->M, (size_t)(n * n) * sizeof(*l));
	if (linalg_chol(l, (size_t)n) != 0)
		return ST_EMASS;
	/* t = L^-1 K (forward substitution, column by column), then
	   a = L^-1 t^T = L^-1 K L^-T */
	for (j = 0; j < n; j++)
		for (i = 0; i < n; i++) {
			double sum = s->K[i * n + j];

			for (k = 0; k < i; k++)
				sum -= l[i * n + k] * t[k * n + j];
			t[i * n + j] = sum / l[i * n + i];
		}
	for (j = 0; j < n; j++)
		for (i = 0; i < n; i++) {
			double sum = t[j * n + i];

			for (k = 0; k < i; k++)
				sum -= l[i * n + k] * a[k * n + j];
			a[i * n + j] = sum / l[i * n + i];
		}
	for (i = 0; i < n; i++)
		for (j = 0; j < i; j++)
			a[i * n + j] = a[j * n + i] =
			    0.5 * (a[i * n + j] + a[j * n + i]);
	if (jacobi(a, n, w, y) != 0)
		return ST_ENOCONV;
	for (i = 0; i < n; i++)
		w[i] = sqrt(fmax(w[i], 0));
	if (phi) {
		/* phi = L^-T y (back substitution) */
		for (j = 0; j < n; j++)
			for (i = n - 1; i >= 0; i--) {
				double sum = y[i * n + j];

				for (k = i + 1; k < n; k++)
					sum -= l[k * n + i] * phi[k * n + j];
				phi[i * n + j] = sum / l[i * n + i];
			}
	}
	return ST_OK;
}

int
st_modal_damping(struct structure *s, const double *zeta, int nz)
{
	int n = s->n, i, j, k, e;
	double w[ST_MAXN], phi[ST_MAXN * ST_MAXN], mp[ST_MAXN * ST_MAXN];

	if ((e = st_modes(s, w, phi)) != ST_OK)
		return e;
	/* mp = M phi; C = mp diag(2 zeta w) mp^T */
	mat_mul(s->M, phi, mp, (size_t)n, (size_t)n, (size_t)n);
	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			double sum = 0;

			for (k = 0; k < n; k++)
				sum += mp[i * n + k] * mp[j * n + k] * 2 *
				    zeta[k < nz ? k : nz - 1] * w[k];
			s->C[i * n + j] = sum;
		}
	for (i = 0; i < n; i++)
		for (j = 0; j < i; j++)
			s->C[i * n + j] = s->C[j * n + i] =
			    0.5 * (s->C[i * n + j] + s->C[j * n + i]);
	return st_check(s);
}

double
st_damper_force(const struct st_damper *d, const double *s, double x,
    double v, double u, double *ds, int *out)
{
	struct hys_par q;
	struct damper dev;
	struct damper_state st;
	double vars[CHEB_MAXVAR];
	int cl, k;

	ds[0] = ds[1] = 0;
	switch (d->kind) {
	case SD_VISCOUS:
		return d->c * v;
	case SD_HYS:
		hys_at(&d->hys, u, &q);
		return hys_rates(d->hys.kind, &q, s, x, v, ds);
	case SD_BINGHAM:
		dev = d->dev;
		dev.tau_y = damper_tau_y_power(d->alpha, d->beta, u);
		{
			double v0 = d->v0 > 0 ? d->v0 : 1e-3;

			if (fabs(v) >= v0) {
				k = damper_split(&dev, v, &st);
				return k == DAMPER_OK ? st.f : NAN;
			}
			k = damper_split(&dev, v0, &st);
			return k == DAMPER_OK ? st.f * v / v0 : NAN;
		}
	case SD_CHEB:
		cheb_vars3(d->cheb, vars, d->cx, x, d->cv, v, d->ce, u);
		cl = 0;
		x = cheb_eval(d->cheb, vars, &cl);
		if (cl && out)
			*out = 1;
		return x;
	}
	return NAN;
}

double
st_default_step(const struct structure *s, const struct st_damper *d, int m)
{
	double w[ST_MAXN], c[ST_MAXN * ST_MAXN], mi[ST_MAXN * ST_MAXN];
	double rate, r;
	int n = s->n, i, j, k;

	if (st_modes(s, w, NULL) != ST_OK)
		return NAN;
	rate = w[n - 1];
	memcpy(c, s->C, (size_t)(n * n) * sizeof(*c));
	for (k = 0; k < m; k++) {
		int a = d[k].story - 1, b = d[k].story - 2;

		if (d[k].kind != SD_VISCOUS)
			continue;
		c[a * n + a] += d[k].c;
		if (b >= 0) {
			c[b * n + b] += d[k].c;
			c[a * n + b] -= d[k].c;
			c[b * n + a] -= d[k].c;
		}
	}
	if (mat_inv(s->M, mi, (size_t)n, NULL) != 0)
		return NAN;
	for (i = 0; i < n; i++) {
		double sum = 0;

		for (j = 0; j < n; j++) {
			double e = 0;

			for (k = 0; k < n; k++)
				e += mi[i * n + k] * c[k * n + j];
			sum += fabs(e);
		}
		r = sum;
		rate = fmax(rate, r);
	}
	return 1 / (8 * rate);
}

int
st_sim_init(struct st_sim *sim, const struct structure *s,
    const struct st_damper *d, int m, double h, int adapt, double ts,
    st_law *law, void *ctx)
{
	int e;

	memset(sim, 0, sizeof(*sim));
	if ((e = st_check(s)) != ST_OK)
		return e;
	sim->s = s;
	sim->n = s->n;
	sim->m = m;
	sim->d = d;
	if (mat_inv(s->M, sim->minv, (size_t)s->n, NULL) != 0)
		return ST_EMASS;
	sim->h = h > 0 ? h : st_default_step(s, d, m);
	sim->adapt = adapt;
	sim->ts = ts;
	sim->law = law;
	sim->lawctx = ctx;
	sim->nz = 2 * s->n + ST_NDS * m + 4;
	sim->z = xmalloc((size_t)sim->nz * sizeof(*sim->z));
	return ST_OK;
}

void
st_sim_free(struct st_sim *sim)
{
	free(sim->z);
	sim->z = NULL;
}

/*
 * The rates dz of the state z at ground acceleration ag and lagged
 * commands uf; the forces into f, the accelerations (relative) into acc.
 */
static void
rates(const struct st_sim *sim, const double *z, const double *uf,
    double ag, double *dz, double *f, double *acc, int *out)
{
	int n = sim->n, m = sim->m, i, j;
	const double *x = z, *v = z + n, *M = sim->s->M;
	const double *C = sim->s->C, *K = sim->s->K;
	double r[ST_MAXN], pin = 0, pc = 0, pd = 0;

	for (i = 0; i < n; i++) {
		double sum = 0, sc = 0, m1 = 0;

		for (j = 0; j < n; j++) {
			sum += C[i * n + j] * v[j] + K[i * n + j] * x[j];
			sc += C[i * n + j] * v[j];
			m1 += M[i * n + j];
		}
		r[i] = -sum;
		pc += v[i] * sc;
		pin -= v[i] * m1 * ag;
	}
	for (j = 0; j < m; j++) {
		int a = sim->d[j].story - 1;
		double dr = x[a] - (a > 0 ? x[a - 1] : 0);
		double dv = v[a] - (a > 0 ? v[a - 1] : 0);
		double fj = st_damper_force(&sim->d[j], z + 2 * n + ST_NDS * j,
		    dr, dv, uf[j], dz + 2 * n + ST_NDS * j, out ? out + j : NULL);

		f[j] = fj;
		r[a] -= fj;
		if (a > 0)
			r[a - 1] += fj;
		pd += fj * dv;
	}
	for (i = 0; i < n; i++) {
		double sum = 0;

		for (j = 0; j < n; j++)
			sum += sim->minv[i * n + j] * r[j];
		acc[i] = sum - ag;
		dz[i] = v[i];
		dz[n + i] = acc[i];
	}
	i = 2 * n + ST_NDS * m;
	dz[i] = ag;
	dz[i + 1] = pin;
	dz[i + 2] = pc;
	dz[i + 3] = pd;
}

/* the outputs at the current state */
static void
outputs(struct st_sim *sim)
{
	int n = sim->n, m = sim->m, i, j;
	double dz[2 * ST_MAXN + ST_NDS * ST_MAXD + 4], acc[ST_MAXN];
	const double *z = sim->z;
	double ke = 0, se = 0;

	rates(sim, z, sim->uf, sim->ag, dz, sim->f, acc, NULL);
	for (i = 0; i < n; i++) {
		sim->x[i] = z[i];
		sim->v[i] = z[n + i];
		sim->a[i] = acc[i] + sim->ag;
		sim->dr[i] = z[i] - (i > 0 ? z[i - 1] : 0);
		sim->ddr[i] = z[n + i] - (i > 0 ? z[n + i - 1] : 0);
		for (j = 0; j < n; j++) {
			ke += 0.5 * z[n + i] * sim->s->M[i * n + j] * z[n + j];
			se += 0.5 * z[i] * sim->s->K[i * n + j] * z[j];
		}
	}
	i = 2 * n + ST_NDS * m;
	sim->vg = z[i];
	sim->e_in = z[i + 1];
	sim->e_damp = z[i + 2];
	sim->e_dev = z[i + 3];
	sim->e_kin = ke;
	sim->e_strain = se;
	for (j = 0; j < m; j++)
		if (!isfinite(sim->f[j]))
			sim->failed = 1;
}

void
st_sim_start(struct st_sim *sim, double t, double ag)
{
	int j;

	for (j = 0; j < sim->nz; j++)
		sim->z[j] = 0;
	for (j = 0; j < sim->m; j++) {
		hys_start(sim->z + 2 * sim->n + ST_NDS * j, 0);
		sim->uf[j] = 0;
		sim->cmd[j] = 0;
	}
	sim->t = sim->t0 = t;
	sim->ag = ag;
	sim->ksample = 0;
	sim->started = 1;
	sim->failed = 0;
	sim->nsub = 0;
	sim->hmin = INFINITY;
	sim->hmax = 0;
	sim->nlaw = 0;
	memset(sim->nout, 0, sizeof(sim->nout));
	outputs(sim);
}

/* the law's commands, limited to [0, vmax] */
static void
sample(struct st_sim *sim)
{
	int j;

	outputs(sim);
	if (sim->law)
		sim->law(sim->lawctx, sim, sim->cmd);
	for (j = 0; j < sim->m; j++) {
		double c = sim->cmd[j];

		if (!(c > 0))
			c = 0;
		if (c > sim->d[j].vmax)
			c = sim->d[j].vmax;
		sim->cmd[j] = c;
	}
	sim->nlaw++;
}

/* the fastest rate of the dampers' states (1/s) */
static double
damper_rate(const struct st_sim *sim)
{
	double rate = 0;
	int j;

	for (j = 0; j < sim->m; j++) {
		const struct st_damper *d = &sim->d[j];
		struct hys_par q;
		double u;

		u = fmax(sim->uf[j], sim->cmd[j]);
		if (d->kind == SD_BINGHAM || d->kind == SD_CHEB) {
			/* the damping rate of the tangent slope at this drift
			   velocity (or the regularised one near 0) over the
			   floors' masses */
			int a = d->story - 1, n = sim->n, out = 0;
			double ds[ST_NDS], v = sim->ddr[a], dv, c;

			dv = d->kind == SD_BINGHAM ? (d->v0 > 0 ? d->v0 : 1e-3) :
			    1e-3 * (d->cheb->hi[d->cv] - d->cheb->lo[d->cv]);
			/* Bingham: the regularised slope at full field, the
			   stiffest the device can be anywhere */
			if (d->kind == SD_BINGHAM) {
				v = 0;
				u = d->vmax;
			}
			c = fabs(st_damper_force(d, NULL, sim->dr[a], v + dv, u,
			    ds, &out) - st_damper_force(d, NULL, sim->dr[a], v -
			    dv, u, ds, &out)) / (2 * dv);
			rate = fmax(rate, c * (sim->minv[a * n + a] + (a > 0 ?
			    sim->minv[(a - 1) * n + a - 1] : 0)));
			continue;
		}
		if (d->kind != SD_HYS)
			continue;
		hys_at(&d->hys, u, &q);
		rate = fmax(rate, hys_max_rate(d->hys.kind, &q,
		    sim->z + 2 * sim->n + ST_NDS * j, 2 * fabs(sim->ddr[d->story
		    - 1])));
	}
	return rate;
}

/* RK4 from sim->t to t1 (a piece with the command held); ag linear from
 * (ta, aga) to (tb, agb) */
static int
piece(struct st_sim *sim, double t1, double ta, double aga, double tb,
    double agb)
{
	double len = t1 - sim->t, t00 = sim->t, nsub, hs, *z = sim->z;
	double k[4][2 * ST_MAXN + ST_NDS * ST_MAXD + 4];
	double zt[2 * ST_MAXN + ST_NDS * ST_MAXD + 4], uf[ST_MAXD];
	double f[ST_MAXD], acc[ST_MAXN], cst[4] = { 0, 0.5, 0.5, 1 };
	int nz = sim->nz, m = sim->m, out[ST_MAXD], i, j, s;
	long l, ns;

	if (!(len > 0))
		return 0;
	nsub = ceil(len / sim->h * (1 - 1e-12));
	if (sim->adapt)
		nsub = fmax(nsub, ceil(len * damper_rate(sim)));
	if (!(nsub <= MAXSUB))
		return -2;
	ns = nsub < 1 ? 1 : (long)nsub;
	hs = len / (double)ns;
	memset(out, 0, sizeof(out));
	for (l = 0; l < ns; l++) {
		double tau = t00 + (double)l * hs;	/* of this sub-step */

		for (s = 0; s < 4; s++) {
			double ts = tau + cst[s] * hs;
			double ag = aga + (agb - aga) * (ts - ta) / (tb - ta);
			double dt = ts - tau;

			for (i = 0; i < nz; i++)
				zt[i] = s == 0 ? z[i] : z[i] + cst[s] * hs *
				    k[s - 1][i];
			for (j = 0; j < m; j++)
				uf[j] = lag_step(sim->uf[j], sim->cmd[j],
				    sim->cmd[j], sim->d[j].eta, dt);
			rates(sim, zt, uf, ag, k[s], f, acc, out);
		}
		for (i = 0; i < nz; i++)
			z[i] += hs / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] +
			    k[3][i]);
		/* the lag of this piece is measured from its start: fold
		   it in at the end of each sub-step */
		for (j = 0; j < m; j++)
			sim->uf[j] = lag_step(sim->uf[j], sim->cmd[j],
			    sim->cmd[j], sim->d[j].eta, hs);
	}
	sim->t = t1;
	sim->nsub += ns;
	sim->hmin = fmin(sim->hmin, hs);
	sim->hmax = fmax(sim->hmax, hs);
	for (j = 0; j < m; j++)
		sim->nout[j] += out[j];
	for (i = 0; i < nz; i++)
		if (!isfinite(z[i]))
			return -1;
	return 0;
}

int
st_sim_advance(struct st_sim *sim, double t, double ag)
{
	double ta = sim->t, aga = sim->ag, tn;
	int r;

	if (sim->failed)
		return -1;
	if (sim->ts <= 0) {
		sample(sim);
		if ((r = piece(sim, t, ta, aga, t, ag)) != 0)
			sim->failed = r == -2 ? 2 : 1;
	} else {
		while (!sim->failed && sim->t < t) {
			tn = sim->t0 + (double)sim->ksample * sim->ts;
			if (tn <= sim->t + 1e-9 * sim->ts) {
				/* a sampling instant, ag interpolated there
				   for the law's measurements */
				sim->ag = aga + (ag - aga) * (sim->t - ta) /
				    (t - ta);
				sample(sim);
				sim->ksample++;
				continue;
			}
			if (tn > t - 1e-9 * sim->ts)
				tn = t;
			if ((r = piece(sim, tn, ta, aga, t, ag)) != 0)
				sim->failed = r == -2 ? 2 : 1;
		}
	}
	sim->t = t;
	sim->ag = ag;
	if (!sim->failed)
		outputs(sim);
	return sim->failed ? -1 : 0;
}

void
st_state_space(const struct st_sim *sim, double *A, double *B, double *Ca,
    double *Da)
{
	int n = sim->n, m = sim->m, n2 = 2 * n, i, j, k;
	double mk[ST_MAXN * ST_MAXN], mc[ST_MAXN * ST_MAXN];
	double ml[ST_MAXN * ST_MAXD];

	mat_mul(sim->minv, sim->s->K, mk, (size_t)n, (size_t)n, (size_t)n);
	mat_mul(sim->minv, sim->s->C, mc, (size_t)n, (size_t)n, (size_t)n);
	for (i = 0; i < n; i++)
		for (j = 0; j < m; j++) {
			int a = sim->d[j].story - 1;

			ml[i * m + j] = -sim->minv[i * n + a] +
			    (a > 0 ? sim->minv[i * n + a - 1] : 0);
		}
	if (A) {
		for (i = 0; i < n2 * n2; i++)
			A[i] = 0;
		for (i = 0; i < n; i++) {
			A[i * n2 + n + i] = 1;
			for (k = 0; k < n; k++) {
				A[(n + i) * n2 + k] = -mk[i * n + k];
				A[(n + i) * n2 + n + k] = -mc[i * n + k];
			}
		}
	}
	if (B)
		for (i = 0; i < n; i++)
			for (j = 0; j < m; j++) {
				B[i * m + j] = 0;
				B[(n + i) * m + j] = ml[i * m + j];
			}
	if (Ca)
		for (i = 0; i < n; i++)
			for (k = 0; k < n; k++) {
				Ca[i * n2 + k] = -mk[i * n + k];
				Ca[i * n2 + n + k] = -mc[i * n + k];
			}
	if (Da)
		for (i = 0; i < n * m; i++)
			Da[i] = ml[i];
}
