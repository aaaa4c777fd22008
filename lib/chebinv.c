/*
 * The field for a wanted force from a Chebyshev inverse model and its
 * forward model (PHYSICS.md section 5.2.2, erpredict(1) --forward).  See
 * cheb.h.
 */
#include <math.h>

#include "cheb.h"
#include "roots.h"

/* |f| of the forward model at field E, less the wanted |f| */
struct gap {
	const struct cheb_model *fwd;
	double *fv;	/* the forward model's variables at this motion */
	int fe;		/* which of them is the field */
	double fw;	/* the wanted |f| */
};

static double	force_gap(double, void *);

const char *const cheb_field_names[] = { "none", "emin", "emax", "no-root" };

double
cheb_field(const struct cheb_model *fwd, double *fv, int fe, double fw,
    double E, double emin, double emax, int refine, int *status,
    int *clamped)
{
	double flo = 0, fhi = 0;
	int reachable = fe >= 0 && !isnan(fw), cl;

	*status = CHEB_FIELD_NONE;
	*clamped = 0;
	if (reachable) {
		fv[fe] = emin;
		flo = fabs(cheb_eval(fwd, fv, &cl));
		fv[fe] = emax;
		fhi = fabs(cheb_eval(fwd, fv, clamped));
		if (fw <= flo) {
			E = emin;
			*status = CHEB_FIELD_EMIN;
			reachable = 0;
		} else if (fw >= fhi) {
			E = emax;
			*status = CHEB_FIELD_EMAX;
			reachable = 0;
		}
	}
	if (refine && reachable) {
		/* |f(emin)| < |f| < |f(emax)|: a root is bracketed, whatever
		   the inverse model said */
		struct gap g = { fwd, fv, fe, fw };
		double x;

		if (root_brent_fab(force_gap, &g, emin, flo - fw, emax,
		    fhi - fw, 0, 200, &x) == ROOT_OK)
			E = x;
		else
			*status = CHEB_FIELD_NOROOT;
	} else if (*status == CHEB_FIELD_NONE && E < emin) {
		E = emin;
		*status = CHEB_FIELD_EMIN;
	} else if (*status == CHEB_FIELD_NONE && E > emax) {
		E = emax;
		*status = CHEB_FIELD_EMAX;
	}
	return E;
}

static double
force_gap(double E, void *arg)
{
	struct gap *g = arg;
	int cl;

	g->fv[g->fe] = E;
	return fabs(cheb_eval(g->fwd, g->fv, &cl)) - g->fw;
}
