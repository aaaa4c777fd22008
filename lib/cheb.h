/*
 * Chebyshev non-parametric models (PHYSICS.md section 5): the basis and its
 * mapping, the model file, evaluation, and the fits, which are built from
 * sums over records so that slices of a big data set can be summed apart
 * (in threads, processes or on other machines) and merged exactly.
 *
 * A model of target y in variables u_0..u_{D-1}:
 *
 *	y = sum over i_0..i_{D-1} of c[i] T_{i_0}(u_0') ... T_{i_{D-1}}(u_{D-1}')
 *	u' = (2 u - hi - lo) / (hi - lo)	(0 when lo == hi)
 *
 * with the full T_0 coefficient (NumPy's chebval convention) and the
 * coefficients in row-major order: the last variable's index runs fastest.
 *
 * Fitting, in three steps:
 *	cheb_acc_new / cheb_acc_add / cheb_acc_end: records in, sums out
 *	    (threads; bounds from the data or given);
 *	cheb_sums_write / cheb_sums_read / cheb_sums_add: partial files;
 *	cheb_fit (a model) or cheb_cv (a cross-validation row) from the sums.
 *
 * The code, a concern a file (chebint.h: what they share):
 *	cheb.c		the basis, the model and its evaluation
 *	chebfile.c	the model and partial files, written and read
 *	chebsums.c	the sums: setup, one record in, the sum of two
 *	chebsolve.c	from the sums to coefficients and errors
 *	chebacc.c	the accumulator, the one user of threads (-lpthread)
 *	chebinv.c	the field for a wanted force: inverse and forward model
 */
#ifndef ERKIT_CHEB_H
#define ERKIT_CHEB_H

#include <stddef.h>
#include <stdio.h>

#include "linalg.h"

#define CHEB_MAXVAR	8	/* variables of one model */
#define CHEB_MAXDEG	60	/* degree per variable */
#define CHEB_MAXNODES	2000	/* Shepard nodes per variable */
#define CHEB_MAXPOWER	16	/* Shepard exponent: even, 2..16 */
#define CHEB_NAMESZ	64	/* a name's bytes, with the NUL */
#define CHEB_BLOCK	1024	/* records summed together (the sums do not
				   depend on the number of threads) */

enum cheb_method { CHEB_LSQ, CHEB_SHEPARD, CHEB_NMETHOD };
/* their names, in model files and erfit --method */
extern const char *const cheb_method_name[CHEB_NMETHOD];

struct cheb_model {
	int nvar;
	char name[CHEB_MAXVAR][CHEB_NAMESZ];	/* the variables */
	char target[CHEB_NAMESZ];
	int absvar;		/* the variable entering as |value| (the
				   inverse model's force), or -1 */
	double lo[CHEB_MAXVAR], hi[CHEB_MAXVAR];	/* bounds */
	int deg[CHEB_MAXVAR];
	int method;		/* CHEB_LSQ, CHEB_SHEPARD */
	int nodes[CHEB_MAXVAR];	/* Shepard grid: zeros of T_nodes */
	int power;		/* Shepard: the L_n exponent n */
	double ridge;		/* lsq: added to the diagonal, times records */
	double cond;		/* lsq: 1-norm condition estimate of the
				   scaled normal equations; NAN otherwise */
	double nrec;		/* training records */
	double nclamped;	/* of which clamped to the bounds */
	double tlo, thi;	/* range of the target in the training data */
	double e;		/* training error (6.12), NAN if not known */
	char derived[CHEB_NAMESZ];	/* variable derived as dx/dt, or "" */
	char dt[CHEB_NAMESZ], dx[CHEB_NAMESZ];	/* ... from these */
	int dwindow;		/* ... over +-dwindow records */
	size_t ncoef;
	double *c;		/* ncoef coefficients, or NULL */
};

/* The basis */
double	cheb_map(double x, double lo, double hi);
void	cheb_T(double u, int n, double *t);	/* T_0(u) .. T_n(u) */
double	cheb_node(int m, int M);	/* m-th zero of T_M, m = 0..M-1,
					   decreasing: cos(pi (m + 1/2) / M) */
size_t	cheb_ncoef(int nvar, const int *deg);

/* Models */
void	cheb_model_init(struct cheb_model *);
void	cheb_model_free(struct cheb_model *);
/*
 * The value of the model at vars (raw values, one per variable; the
 * absvar one is made |value| here).  A value outside the bounds is taken
 * at the bound (never extrapolated) and *clamped (if not NULL) set to 1,
 * otherwise 0.  NAN in, NAN out.  Only + and *: every machine with IEEE
 * double arithmetic gives the same bits for the same model file.
 */
double	cheb_eval(const struct cheb_model *, const double *vars,
	    int *clamped);
/*
 * vars for a model of (some of) three quantities: vars[i0] = x0, vars[i1]
 * = x1, vars[i2] = x2 (an index < 0: that quantity is not a variable),
 * every other variable 0.
 */
void	cheb_vars3(const struct cheb_model *, double *vars, int i0,
	    double x0, int i1, double x1, int i2, double x2);
/*
 * The relative RMS error (6.12) from the sum of squared errors sse and the
 * sum of squared measured values sff: sqrt(sse / sff), sse below 0 (the
 * rounding of a sum of moments) taken as 0; NAN when sff is not > 0.
 */
double	cheb_rel_rms(double sse, double sff);

/*
 * The field for a wanted force (PHYSICS.md section 5.2.2): E, the
 * inverse model's value at this motion, unless the forward model fwd
 * says the wanted |f| = fw is out of reach here: at or below what emin
 * gives, emin; at or above what emax gives, emax.  Otherwise, with
 * refine, the field at which fwd gives exactly fw (Brent on
 * [emin, emax]); without, E held to [emin, emax].  fv: fwd's variables
 * at this motion; fv[fe], its field, is set here.  fe < 0 or fw NAN
 * (no forward model or no wanted force): E held to [emin, emax].
 * *status: how (CHEB_FIELD_*, named in cheb_field_names); *clamped:
 * fwd's value at emax was taken at its bounds.
 */
enum { CHEB_FIELD_NONE, CHEB_FIELD_EMIN, CHEB_FIELD_EMAX, CHEB_FIELD_NOROOT };
extern const char *const cheb_field_names[];
double	cheb_field(const struct cheb_model *fwd, double *fv, int fe,
	    double fw, double E, double emin, double emax, int refine,
	    int *status, int *clamped);

/* the model file (erfit(1)); 0, or -1 on a write error */
int	cheb_model_write(FILE *, const struct cheb_model *);
/*
 * Read a model file: 0, or -1 with "line N: why" in err.  The model is
 * initialised here; free it with cheb_model_free in either case.
 */
int	cheb_model_read(FILE *, struct cheb_model *, char *err, size_t);
int	cheb_model_parse(const char *text, size_t len, struct cheb_model *,
	    char *err, size_t);

/*
 * The sums a fit needs, per cross-validation fold: records, sum of y^2,
 * the moments sum of prod_d T_{a_d}(u_d') for a_d <= 2 deg_d (they give
 * the normal equations, since T_i T_j = (T_{i+j} + T_{|i-j|}) / 2), the
 * right-hand sides sum of y prod_d T_{i_d}(u_d'), and for Shepard the
 * node sums of w y and w (5.9) and of the records exactly on a node.
 */
struct cheb_sums {
	struct cheb_model m;	/* what is fitted (no coefficients) */
	int folds;		/* 1, or K for K-fold cross-validation */
	int mdim[CHEB_MAXVAR];	/* 2 deg + 1 */
	size_t nmom, nb, nnode;	/* sizes per fold */
	double *n;		/* per fold */
	/* double-double: the normal equations of real records can have
	   condition numbers beyond 1 / DBL_EPSILON (1e17 for the mr-sine
	   records at degrees 11, 11, 4) */
	struct dd *sff;		/* per fold */
	struct dd *mom, *b;	/* folds x nmom, folds x nb */
	double *num, *den, *hitn, *hits;	/* folds x nnode (Shepard) */
	/* two blocks: n, num, den, hitn, hits at n; sff, mom, b at sff */
};

/*
 * Check the setup m (bounds set, lo <= hi, degree 0 for a constant
 * variable, nodes > degree ...) and allocate zero sums.  A constant
 * variable gets one Shepard node (at 0: it drops out of the distance).
 * 0, or -1 with the reason in err.
 */
int	cheb_sums_init(struct cheb_sums *, const struct cheb_model *m,
	    int folds, char *err, size_t);
void	cheb_sums_free(struct cheb_sums *);
void	cheb_sums_zero(struct cheb_sums *);
/* dst += src; 0, or -1 when they are not sums of the same fit */
int	cheb_sums_add(struct cheb_sums *dst, const struct cheb_sums *src,
	    char *err, size_t);
/*
 * Partial files (erfit --partial, --merge): every sum printed exactly.
 * cheb_sums_read reads one, or several concatenated (their sum); s is
 * initialised there.  0, or -1 with "line N: why" in err.
 */
int	cheb_sums_write(FILE *, const struct cheb_sums *);
int	cheb_sums_read(FILE *, struct cheb_sums *s, char *err, size_t);

/* One record, in mapped coordinates u' (work: from cheb_work_new). */
struct cheb_work;
struct cheb_work *cheb_work_new(const struct cheb_sums *);
void	cheb_work_free(struct cheb_work *);
void	cheb_accumulate(struct cheb_sums *, struct cheb_work *,
	    const double *u, double y, int fold);

/*
 * Shepard grid values (5.9) at the nodes (row-major, node m of a variable
 * at cheb_node(m, nodes)) from every fold but skip (-1: all folds).
 * 0, or -1 when some node has no data (no records).
 */
int	cheb_grid(const struct cheb_sums *, int skip, double *g);
/* The coefficients (5.8) up to degree deg from grid values g. */
void	cheb_grid_coef(int nvar, const int *nodes, const double *g,
	    const int *deg, double *c);

/*
 * Coefficients of degree deg (<= the sums' degree in each variable) from
 * every fold but skip (-1: all): least squares from the normal equations
 * (with ridge * records added to the diagonal), or Shepard by (5.9) and
 * (5.8).  *cond: the lsq condition estimate (NAN for Shepard).  0, or -1
 * with the reason in err (singular, ill-conditioned, no data).
 */
int	cheb_solve(const struct cheb_sums *, const int *deg, int skip,
	    double ridge, double *c, double *cond, char *err, size_t);
/* sum of (y - model)^2 over fold k (-1: all) from the sums */
double	cheb_sse(const struct cheb_sums *, const int *deg, const double *c,
	    int fold);
/* The model of the sums' own degree from all folds, with e (6.12). */
int	cheb_fit(const struct cheb_sums *, double ridge, struct cheb_model *,
	    char *err, size_t);
/*
 * Cross-validation of degree deg: *ecv the held-out relative RMS error
 * (6.12) pooled over the folds, each fitted on the others; *etrain the
 * error of the fit to all folds; *cond its condition estimate.
 */
int	cheb_cv(const struct cheb_sums *, const int *deg, double ridge,
	    double *ecv, double *etrain, double *cond, char *err, size_t);

/*
 * Records in, sums out.  m is the setup as for cheb_sums_init, except
 * that a variable with lo > hi (or NAN bounds) takes its bounds from the
 * data: then every record is kept (8 (D + 1) bytes each) until
 * cheb_acc_end, otherwise the records are summed as they come, in memory
 * bounded by the model's size.  Records go to fold (index / cvblock) mod
 * folds.  nthreads workers sum blocks of CHEB_BLOCK records (1: in the
 * caller's thread); the sums are the same for any nthreads.
 */
struct cheb_acc;
struct cheb_acc *cheb_acc_new(const struct cheb_model *m, int folds,
	    long cvblock, int nthreads, char *err, size_t);
/* x: raw values (absvar already |x|, inside any given bounds); y target */
void	cheb_acc_add(struct cheb_acc *, const double *x, double y);
void	cheb_acc_clamped(struct cheb_acc *);	/* count a clamped record */
/* 0 and the sums in *out (initialised here), or -1 with err */
int	cheb_acc_end(struct cheb_acc *, struct cheb_sums *out, char *err,
	    size_t);
void	cheb_acc_free(struct cheb_acc *);
/* called every few thousand records while cheb_acc_end sums the records
   it kept, with the count summed and the total (a progress meter); NULL:
   not called */
extern void (*cheb_acc_progress)(double done, double total);

#endif
