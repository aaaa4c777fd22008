/* Control laws: see control.h. */
#include <math.h>
#include <string.h>

#include "care.h"
#include "control.h"

const char *const ctl_law_names[CTL_NLAWS] = {
	"none", "off", "on", "constant", "sweep", "clipped-optimal",
	"lyapunov", "bang-bang", "max-energy", "mhf", "skyhook", "inverse"
};

int
ctl_law_byname(const char *s)
{
	int i;

	for (i = 0; i < CTL_NLAWS; i++)
		if (strcmp(s, ctl_law_names[i]) == 0)
			return i;
	return -1;
}

void
ctl_init(struct ctl *c, int law, const struct st_sim *sim)
{
	int j;

	memset(c, 0, sizeof(*c));
	c->law = law;
	c->n = sim->n;
	c->m = sim->m;
	for (j = 0; j < sim->m; j++) {
		/* mhf's gain: the story's stiffness, K_ii - K_i,i+1 ... */
		int a = sim->d[j].story - 1, n = sim->n;
		double k = sim->s->K[a * n + a];

		if (a + 1 < n)
			k += sim->s->K[a * n + a + 1];
		c->gain[j] = k;
	}
	c->csky = 0;
}

int
ctl_lqr(struct ctl *c, const struct st_sim *sim, int k, double qa,
    double qd, double qv, double r)
{
	int n = sim->n, m = sim->m, n2 = 2 * n, i, j, l;
	static double A[4 * ST_MAXN * ST_MAXN], B[2 * ST_MAXN * ST_MAXD];
	static double Ca[ST_MAXN * 2 * ST_MAXN], Da[ST_MAXN * ST_MAXD];
	static double Q[4 * ST_MAXN * ST_MAXN], N[2 * ST_MAXN * ST_MAXD];
	static double R[ST_MAXD * ST_MAXD], X[4 * ST_MAXN * ST_MAXN];

	st_state_space(sim, A, B, Ca, Da);
	for (i = 0; i < n2 * n2; i++)
		Q[i] = 0;
	for (i = 0; i < n2 * m; i++)
		N[i] = 0;
	for (i = 0; i < m * m; i++)
		R[i] = 0;
	for (i = 0; i < m; i++)
		R[i * m + i] = r;
	if (k >= 1 && k <= n && qa > 0) {
		const double *ca = Ca + (k - 1) * n2, *da = Da + (k - 1) * m;

		for (i = 0; i < n2; i++) {
			for (j = 0; j < n2; j++)
				Q[i * n2 + j] += qa * ca[i] * ca[j];
			for (j = 0; j < m; j++)
				N[i * m + j] += qa * ca[i] * da[j];
		}
		for (i = 0; i < m; i++)
			for (j = 0; j < m; j++)
				R[i * m + j] += qa * da[i] * da[j];
	}
	/* drifts: d_i = x_i - x_(i-1), and their velocities */
	for (l = 0; l < n; l++) {
		int off;

		for (off = 0; off <= n; off += n) {
			double q = off ? qv : qd;

			if (q <= 0)
				continue;
			Q[(off + l) * n2 + off + l] += q;
			if (l > 0) {
				Q[(off + l - 1) * n2 + off + l - 1] += q;
				Q[(off + l) * n2 + off + l - 1] -= q;
				Q[(off + l - 1) * n2 + off + l] -= q;
			}
		}
	}
	if (care_solve(A, B, Q, R, N, (size_t)n2, (size_t)m, X, c->g,
	    &c->resid) != 0)
		return -1;
	return 0;
}

int
ctl_lyapunov(struct ctl *c, const struct st_sim *sim, double qx, double qv)
{
	int n = sim->n, m = sim->m, n2 = 2 * n, i;
	static double A[4 * ST_MAXN * ST_MAXN], B[2 * ST_MAXN * ST_MAXD];
	static double Q[4 * ST_MAXN * ST_MAXN], P[4 * ST_MAXN * ST_MAXN];

	st_state_space(sim, A, B, NULL, NULL);
	for (i = 0; i < n2 * n2; i++)
		Q[i] = 0;
	for (i = 0; i < n2; i++)
		Q[i * n2 + i] = i < n ? qx : qv;
	if (lyap_solve(A, Q, P, (size_t)n2, &c->resid) != 0)
		return -1;
	mat_mul(P, B, c->pb, (size_t)n2, (size_t)n2, (size_t)m);
	return 0;
}

int
ctl_inverse_model(struct ctl *c, const struct cheb_model *m, const char **bad)
{
	int k;

	c->inv = m;
	c->ix = c->iv = c->iff = -1;
	for (k = 0; k < m->nvar; k++) {
		if (k == m->absvar)
			c->iff = k;
		else if (strcmp(m->name[k], "x") == 0)
			c->ix = k;
		else if (strcmp(m->name[k], "v") == 0)
			c->iv = k;
		else {
			*bad = m->name[k];
			return -1;
		}
	}
	if (c->iff < 0) {
		*bad = m->target;
		return -1;
	}
	return 0;
}

/* the inverse law's command for damper j at wanted force fc */
static double
inverse_cmd(struct ctl *c, const struct st_sim *sim, int j, double fc)
{
	const struct st_damper *d = &sim->d[j];
	const double *s = sim->z + 2 * sim->n + ST_NDS * j;
	double vars[CHEB_MAXVAR], ds[ST_NDS], dr, dd, f0, f1, e;
	int a = d->story - 1, out = 0;

	dr = sim->dr[a];
	dd = sim->ddr[a];
	if (!(fc * dd > 0)) {
		c->nclamp[0]++;
		return 0;
	}
	f0 = fabs(st_damper_force(d, s, dr, dd, 0, ds, &out));
	f1 = fabs(st_damper_force(d, s, dr, dd, d->vmax, ds, &out));
	if (fabs(fc) <= f0) {
		c->nclamp[1]++;
		return 0;
	}
	if (fabs(fc) >= f1) {
		c->nclamp[2]++;
		return d->vmax;
	}
	cheb_vars3(c->inv, vars, c->ix, dr, c->iv, dd, c->iff, fabs(fc));
	e = cheb_eval(c->inv, vars, &out);
	return e < 0 ? 0 : e > d->vmax ? d->vmax : e;
}

int
ctl_kalman(struct ctl *c, const struct st_sim *sim, double gamma)
{
	int n = sim->n, m = sim->m, n2 = 2 * n, nb = m + n, i, j, k;
	static double A[4 * ST_MAXN * ST_MAXN], B[2 * ST_MAXN * ST_MAXD];
	static double Ca[ST_MAXN * 2 * ST_MAXN], Da[ST_MAXN * ST_MAXD];
	static double At[4 * ST_MAXN * ST_MAXN], Ct[2 * ST_MAXN * ST_MAXN];
	static double W[4 * ST_MAXN * ST_MAXN], Rv[ST_MAXN * ST_MAXN];
	static double P[4 * ST_MAXN * ST_MAXN], G[ST_MAXN * 2 * ST_MAXN];

	st_state_space(sim, A, B, Ca, Da);
	mat_transpose(A, At, (size_t)n2, (size_t)n2);
	mat_transpose(Ca, Ct, (size_t)n, (size_t)n2);
	/* E gamma E^T: E = [0; -1] */
	for (i = 0; i < n2 * n2; i++)
		W[i] = 0;
	for (i = n; i < n2; i++)
		for (j = n; j < n2; j++)
			W[i * n2 + j] = gamma;
	for (i = 0; i < n * n; i++)
		Rv[i] = 0;
	for (i = 0; i < n; i++)
		Rv[i * n + i] = 1;
	if (care_solve(At, Ct, W, Rv, NULL, (size_t)n2, (size_t)n, P, G,
	    &c->kresid) != 0)
		return -1;
	/* L = G^T (G = Rv^-1 Ca P) */
	mat_transpose(G, c->lk, (size_t)n, (size_t)n2);
	for (i = 0; i < n2; i++) {
		for (j = 0; j < n2; j++) {
			double sum = A[i * n2 + j];

			for (k = 0; k < n; k++)
				sum -= c->lk[i * n + k] * Ca[k * n2 + j];
			c->ao[i * n2 + j] = sum;
		}
		for (j = 0; j < m; j++) {
			double sum = B[i * m + j];

			for (k = 0; k < n; k++)
				sum -= c->lk[i * n + k] * Da[k * m + j];
			c->bo[i * nb + j] = sum;
		}
		for (j = 0; j < n; j++)
			c->bo[i * nb + m + j] = c->lk[i * n + j];
	}
	c->observer = 1;
	c->T = 0;
	c->tprev = NAN;
	for (i = 0; i < n2; i++)
		c->zh[i] = 0;
	for (i = 0; i < nb; i++)
		c->uy[i] = 0;
	return 0;
}

/* the estimate from the last sampling instant to this one */
static void
observe(struct ctl *c, const struct st_sim *sim)
{
	int n = sim->n, m = sim->m, n2 = 2 * n, nb = m + n, na = n2 + nb, i, j;
	double T = sim->t - c->tprev, zn[2 * ST_MAXN];
	static double aug[(4 * ST_MAXN + ST_MAXD) * (4 * ST_MAXN + ST_MAXD)];
	static double e[(4 * ST_MAXN + ST_MAXD) * (4 * ST_MAXN + ST_MAXD)];

	if (sim->nlaw > 0 && T > 0) {
		if (!(fabs(T - c->T) <= 1e-9 * T)) {
			/* exp([[Ao, Bo], [0, 0]] T) = [[Phi, Gamma], [0, I]] */
			for (i = 0; i < na * na; i++)
				aug[i] = 0;
			for (i = 0; i < n2; i++) {
				for (j = 0; j < n2; j++)
					aug[i * na + j] = c->ao[i * n2 + j] * T;
				for (j = 0; j < nb; j++)
					aug[i * na + n2 + j] = c->bo[i * nb + j] *
					    T;
			}
			if (mat_expm(aug, e, (size_t)na) == 0) {
				for (i = 0; i < n2; i++) {
					for (j = 0; j < n2; j++)
						c->phi[i * n2 + j] =
						    e[i * na + j];
					for (j = 0; j < nb; j++)
						c->gam[i * nb + j] =
						    e[i * na + n2 + j];
				}
				c->T = T;
			}
		}
		for (i = 0; i < n2; i++) {
			double sum = 0;

			for (j = 0; j < n2; j++)
				sum += c->phi[i * n2 + j] * c->zh[j];
			for (j = 0; j < nb; j++)
				sum += c->gam[i * nb + j] * c->uy[j];
			zn[i] = sum;
		}
		for (i = 0; i < n2; i++)
			c->zh[i] = zn[i];
	}
	for (j = 0; j < m; j++)
		c->uy[j] = sim->f[j];
	for (j = 0; j < n; j++)
		c->uy[m + j] = sim->a[j];
	c->tprev = sim->t;
}

/* the force the gains want of damper j: -G_j (zx, zv) */
static double
wanted(const struct ctl *c, int j, int n, const double *zx, const double *zv)
{
	double fc = 0;
	int i;

	for (i = 0; i < n; i++)
		fc -= c->g[j * 2 * n + i] * zx[i] + c->g[j * 2 * n + n + i] *
		    zv[i];
	return fc;
}

static double
heaviside(double x, double vmax)
{
	return x > 0 ? vmax : 0;
}

void
ctl_command(void *ctx, const struct st_sim *sim, double *cmd)
{
	struct ctl *c = ctx;
	int n = sim->n, m = sim->m, j, i;
	const double *zx = sim->x, *zv = sim->v;

	if (c->observer && (c->law == CTL_CLIPPED || c->law == CTL_INVERSE)) {
		observe(c, sim);
		zx = c->zh;
		zv = c->zh + n;
	}

	for (j = 0; j < m; j++) {
		const struct st_damper *d = &sim->d[j];
		int a = d->story - 1;
		double f = sim->f[j], vmax = d->vmax, s, fc;

		switch (c->law) {
		case CTL_OFF:
		case CTL_NONE:
			cmd[j] = 0;
			break;
		case CTL_ON:
			cmd[j] = vmax;
			break;
		case CTL_CONSTANT:
			cmd[j] = c->v;
			break;
		case CTL_CLIPPED:
			c->fc[j] = fc = wanted(c, j, n, zx, zv);
			cmd[j] = heaviside((fc - f) * f, vmax);
			if (cmd[j] > 0 && !((fc - f) * f > 0))
				c->nviol++;
			break;
		case CTL_LYAPUNOV:
			for (s = 0, i = 0; i < n; i++)
				s += sim->x[i] * c->pb[i * m + j] +
				    sim->v[i] * c->pb[(n + i) * m + j];
			cmd[j] = heaviside(-s * f, vmax);
			break;
		case CTL_BANGBANG:
			/* -x'a^T L_j f: L_j is -1 on floor a, +1 below */
			s = (sim->v[a] + sim->vg) - (a > 0 ? sim->v[a - 1] +
			    sim->vg : sim->vg);
			/* the ground's absolute velocity does not enter:
			   floor 0 is not a degree of freedom */
			if (a == 0)
				s = sim->v[0] + sim->vg;
			cmd[j] = heaviside(s * f, vmax);
			break;
		case CTL_MAXENERGY:
			cmd[j] = heaviside(f * sim->ddr[a], vmax);
			break;
		case CTL_MHF:
			/* the drift at its last local extremum: where the
			   drift velocity changed sign */
			if (sim->nlaw == 0 || (c->pdd[j] > 0) !=
			    (sim->ddr[a] > 0))
				c->ext[j] = sim->dr[a];
			c->pdd[j] = sim->ddr[a];
			cmd[j] = heaviside(c->gain[j] * fabs(c->ext[j]) -
			    fabs(f), vmax);
			break;
		case CTL_INVERSE:
			c->fc[j] = fc = wanted(c, j, n, zx, zv);
			cmd[j] = inverse_cmd(c, sim, j, fc);
			break;
		case CTL_SKYHOOK:
			fc = c->csky * (sim->v[a] + sim->vg);
			c->fc[j] = fc;
			cmd[j] = heaviside((fc - f) * f, vmax);
			break;
		default:
			cmd[j] = 0;
		}
	}
}
