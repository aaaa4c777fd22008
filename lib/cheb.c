/*
 * Chebyshev models (PHYSICS.md section 5): basis, model file, evaluation,
 * the additive sums behind both fits, the fits themselves, and the
 * threaded accumulator.  See cheb.h for the conventions.
 *
 * Why sums: the Shepard interpolation (5.9) at a node is a ratio of two
 * sums over records, and the least-squares normal equations G c = b are
 * sums too.  G needs no outer product per record: with
 * T_i T_j = (T_{i+j} + T_{|i-j|}) / 2 in each variable, every entry of G
 * is 2^-D times a sum of 2^D moments sum_t prod_d T_{a_d}(u_td), a_d <=
 * 2 deg_d.  So a record costs prod_d (2 deg_d + 1) products (4761 for
 * degrees 11, 11, 4) instead of P (P + 1) / 2 (259560 for P = 720), and the
 * memory is bounded by the basis, not the records.  The same moments give
 * the training error of any coefficient vector, Shepard's included:
 * sum (y - c.phi)^2 = sum y^2 - 2 c.b + c^T G c.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "lagvar.h"
#include "linalg.h"
#include "num.h"
#include "util.h"

#ifdef __clang__
#pragma STDC FP_CONTRACT OFF	/* the double-double sums need it */
#endif

#define PI		3.14159265358979323846
/* a distance term (u_node - u)^n below this is taken as 0: the record is
   on the node in that variable; it keeps every weight 1 / sum below
   1e280, so w y and sum w cannot overflow for any sane record */
#define TERM_TINY	1e-280
/* the smallest inner block worth a loop of its own */
#define INNER_MIN	64
/* the normal equations are refused above this condition number: in
   double-double that still leaves 8 digits */
#define COND_MAX	1e24
#define MAXTOK		(CHEB_MAXVAR + 8)

struct cheb_work {
	struct dd *t[CHEB_MAXVAR];	/* T_0 .. T_{2 deg} of each u */
	double *node[CHEB_MAXVAR];	/* Shepard node positions */
	double *term[CHEB_MAXVAR];	/* (node - u)^n */
	struct dd *inner;		/* one inner block */
	double *ih, *il;		/* its hi parts split (dd_split) */
	double *sinner;			/* Shepard's inner block */
	int msplit, bsplit, ssplit;	/* first variable of the inner block */
	size_t min, bin, sin;		/* inner block sizes */
};

/* a text being parsed, line by line */
struct lines {
	const char *p, *end;
	long line;
	char *tok[MAXTOK];
	int ntok;
	char buf[4096];
	int overlong;
};

static int	split_at(int, const int *);
static size_t	prod(const int *, int, int);
static void	cheb_T_dd(double, int, struct dd *);
static size_t	outer_fill(struct dd *, int, int, const int *,
		    struct dd *const *, double);
static void	axpy_dd(struct dd *restrict, struct dd,
		    const struct dd *restrict, const double *restrict,
		    const double *restrict, size_t);
static void	outer_add(struct dd *, size_t, int, const int *,
		    struct dd *const *, struct cheb_work *);
static void	shepard_add(struct cheb_sums *, struct cheb_work *,
		    const double *, double, int);
static double	ipow(double, int);
static void	fmt_put(FILE *, const char *, double);
static void	put_header(FILE *, const struct cheb_model *, const char *);
static int	next_line(struct lines *);
static int	errf(char *, size_t, const char *, ...)
		    __attribute__((format(printf, 3, 4)));
static int	lerr(char *, size_t, const struct lines *, const char *, ...)
		    __attribute__((format(printf, 4, 5)));
static int	parse_num(const char *, double *);
static int	parse_int(const char *, int, int, int *);
static double	*number_key(struct cheb_model *, const char *);
static unsigned	key_bit(const char *);
static int	header_line(struct lines *, struct cheb_model *, unsigned *,
		    char *, size_t);
static int	header_done(const struct lines *, const struct cheb_model *,
		    unsigned, char *, size_t);
static int	check_setup(const struct cheb_model *, int, char *, size_t);
static int	same_setup(const struct cheb_model *,
		    const struct cheb_model *);
static void	multi_index(int, const int *, size_t, int *);
static struct dd gram_entry(const struct cheb_sums *, const struct dd *,
		    const int *, const int *);
static void	select_folds(const struct cheb_sums *, int, int, struct dd *,
		    struct dd *, double *, struct dd *);
static int	solve_lsq(const struct cheb_sums *, const int *, int, double,
		    double *, double *, char *, size_t);
static int	solve_shepard(const struct cheb_sums *, const int *, int,
		    double *, char *, size_t);
static int	row_err(const struct lines *, int, const int *, char *,
		    size_t);
static int	read_values(struct lines *, double *const *, size_t, int,
		    char *, size_t);
static int	expect(struct lines *, const char *, double *, size_t, char *,
		    size_t);
static int	read_sums(struct lines *, struct cheb_sums *, char *, size_t);
static int	more(const struct lines *);
static char	*slurp(FILE *, size_t *, char *, size_t);
static void	vadd(double *, const double *, size_t);
static void	vadd_dd(struct dd *, const struct dd *, size_t);
static void	put_dd(FILE *, const char *, struct dd);
static int	read_dd(struct lines *, struct dd *, size_t, char *, size_t);

/*
 * The basis
 */

double
cheb_map(double x, double lo, double hi)
{
	double u;

	if (!(hi > lo))
		return 0;	/* a constant variable drops out */
	u = (2 * x - hi - lo) / (hi - lo);
	/* rounding can step just outside at the bounds */
	return u < -1 ? -1 : u > 1 ? 1 : u;
}

void
cheb_T(double u, int n, double *t)
{
	double tu = 2 * u;
	int k;

	t[0] = 1;
	if (n >= 1)
		t[1] = u;
	for (k = 2; k <= n; k++)
		t[k] = tu * t[k - 1] - t[k - 2];
}

double
cheb_node(int m, int M)
{
	/* cos(pi (m + 1/2) / M) written as a sine of a symmetric angle:
	   the nodes come out exactly antisymmetric, the middle one of an
	   odd M exactly 0 (as NumPy's chebpts1) */
	return sin(PI * (double)(M - 1 - 2 * m) / (2.0 * M));
}

size_t
cheb_ncoef(int nvar, const int *deg)
{
	size_t n = 1;
	int d;

	for (d = 0; d < nvar; d++)
		n *= (size_t)deg[d] + 1;
	return n;
}

static size_t
prod(const int *len, int from, int to)
{
	size_t n = 1;
	int d;

	for (d = from; d < to; d++)
		n *= (size_t)len[d];
	return n;
}

/* the first variable of the trailing block of at least INNER_MIN entries */
static int
split_at(int nvar, const int *len)
{
	size_t n = (size_t)len[nvar - 1];
	int s = nvar - 1;

	while (s > 0 && n < INNER_MIN)
		n *= (size_t)len[--s];
	return s;
}

/* the multi-index of flat index k (row-major, last fastest) */
static void
multi_index(int nvar, const int *len, size_t k, int *idx)
{
	int d;

	for (d = nvar - 1; d >= 0; d--) {
		idx[d] = (int)(k % (size_t)len[d]);
		k /= (size_t)len[d];
	}
}

/*
 * Models
 */

void
cheb_model_init(struct cheb_model *m)
{
	memset(m, 0, sizeof(*m));
	m->absvar = -1;
	m->power = 8;
	m->cond = NAN;
	m->e = NAN;
	m->tlo = NAN;
	m->thi = NAN;
}

void
cheb_model_free(struct cheb_model *m)
{
	free(m->c);
	m->c = NULL;
	m->ncoef = 0;
}

double
cheb_eval(const struct cheb_model *m, const double *vars, int *clamped)
{
	double t[CHEB_MAXVAR][CHEB_MAXDEG + 1], pre[CHEB_MAXVAR + 1];
	double x, s, acc;
	const double *cc, *tl;
	int d, idx[CHEB_MAXVAR], cl = 0, last = m->nvar - 1, k, nk;
	size_t o, nouter;

	if (clamped)
		*clamped = 0;
	for (d = 0; d <= last; d++) {
		x = d == m->absvar ? fabs(vars[d]) : vars[d];
		if (isnan(x))
			return NAN;
		if (x < m->lo[d]) {
			x = m->lo[d];
			cl = 1;
		} else if (x > m->hi[d]) {
			x = m->hi[d];
			cl = 1;
		}
		cheb_T(cheb_map(x, m->lo[d], m->hi[d]), m->deg[d], t[d]);
		idx[d] = 0;
	}
	if (clamped)
		*clamped = cl;
	/* sum over the last index inside, weighted by the product of the
	   others (kept as prefix products along an odometer) */
	nk = m->deg[last] + 1;
	nouter = m->ncoef / (size_t)nk;
	tl = t[last];
	pre[0] = 1;
	for (d = 0; d < last; d++)
		pre[d + 1] = pre[d] * t[d][0];
	acc = 0;
	for (o = 0, cc = m->c; o < nouter; o++, cc += nk) {
		for (k = 0, s = 0; k < nk; k++)
			s += cc[k] * tl[k];
		acc += pre[last] * s;
		for (d = last - 1; d >= 0; d--) {
			if (++idx[d] <= m->deg[d])
				break;
			idx[d] = 0;
		}
		if (d < 0)
			break;
		for (; d < last; d++)
			pre[d + 1] = pre[d] * t[d][idx[d]];
	}
	return acc;
}

/*
 * The model file
 */

static void
fmt_put(FILE *f, const char *sep, double x)
{
	char b[NUM_BUFSZ];

	num_format(x, b);
	fputs(sep, f);
	fputs(b, f);
}

static void
put_header(FILE *f, const struct cheb_model *m, const char *kind)
{
	struct lagvar lv;
	char why[160];
	int d;

	fprintf(f, "# erfit %s 1\n# target %s\n# variables", kind, m->target);
	for (d = 0; d < m->nvar; d++)
		fprintf(f, " %s", m->name[d]);
	fprintf(f, "\n# absolute %s\n# lower", m->absvar >= 0 ?
	    m->name[m->absvar] : "-");
	for (d = 0; d < m->nvar; d++)
		fmt_put(f, " ", m->lo[d]);
	fputs("\n# upper", f);
	for (d = 0; d < m->nvar; d++)
		fmt_put(f, " ", m->hi[d]);
	fputs("\n# degree", f);
	for (d = 0; d < m->nvar; d++)
		fprintf(f, " %d", m->deg[d]);
	fprintf(f, "\n# method %s\n", m->method == CHEB_SHEPARD ? "shepard" :
	    "lsq");
	if (m->method == CHEB_SHEPARD) {
		fputs("# nodes", f);
		for (d = 0; d < m->nvar; d++)
			fprintf(f, " %d", m->nodes[d]);
		fprintf(f, "\n# power %d\n", m->power);
	}
	if (m->derived[0])
		fprintf(f, "# derived %s %s %s %d\n", m->derived, m->dt, m->dx,
		    m->dwindow);
	for (d = 0; d < m->nvar; d++)	/* for people: read from the names */
		if (lagvar_parse(m->name[d], 0, &lv, why, sizeof(why)) == 1) {
			num_format(lv.rate, why);
			fprintf(f, "# lag %s: du_f/dt = -%s (u_f - %s) along "
			    "t, first-order hold (exact), from the first "
			    "record's %s and again where t does not "
			    "increase\n", m->name[d], why, lv.col, lv.col);
		}
	fmt_put(f, "# records ", m->nrec);
	fmt_put(f, "\n# clamped ", m->nclamped);
	fmt_put(f, "\n# target_range ", m->tlo);
	fmt_put(f, " ", m->thi);
	fputc('\n', f);
}

int
cheb_model_write(FILE *f, const struct cheb_model *m)
{
	int d, idx[CHEB_MAXVAR], len[CHEB_MAXVAR];
	size_t k;

	put_header(f, m, "model");
	if (m->method == CHEB_LSQ) {
		fmt_put(f, "# ridge ", m->ridge);
		fmt_put(f, "\n# cond ", m->cond);
		fputc('\n', f);
	}
	fmt_put(f, "# e ", m->e);
	fprintf(f, "\n# convention %s = sum of c prod T_i(u') over the rows; "
	    "u' = (2 u - upper - lower) / (upper - lower), u clamped to "
	    "[lower, upper]; u' = 0 if lower = upper; T_0 = 1, T_1 = u', "
	    "T_n+1 = 2 u' T_n - T_n-1; full T_0 coefficient (NumPy "
	    "chebval)\n#", m->target);
	for (d = 0; d < m->nvar; d++) {
		fprintf(f, " i_%s", m->name[d]);
		len[d] = m->deg[d] + 1;
	}
	fputs(" c\n", f);
	for (k = 0; k < m->ncoef; k++) {
		multi_index(m->nvar, len, k, idx);
		for (d = 0; d < m->nvar; d++)
			fprintf(f, "%s%d", d ? " " : "", idx[d]);
		fmt_put(f, " ", m->c[k]);
		fputc('\n', f);
	}
	fflush(f);
	return ferror(f) ? -1 : 0;
}

static int
errf(char *err, size_t size, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(err, size, fmt, ap);
	va_end(ap);
	return -1;
}

static int
lerr(char *err, size_t size, const struct lines *l, const char *fmt, ...)
{
	va_list ap;
	int n;

	n = snprintf(err, size, "line %ld: ", l->line);
	if (n < 0 || (size_t)n >= size)
		return -1;
	va_start(ap, fmt);
	vsnprintf(err + n, size - (size_t)n, fmt, ap);
	va_end(ap);
	return -1;
}

/* The next line, split at blanks into tok; 0 at the end of the text. */
static int
next_line(struct lines *l)
{
	const char *q;
	size_t n;
	char *s;

	if (l->p >= l->end)
		return 0;
	l->line++;
	q = memchr(l->p, '\n', (size_t)(l->end - l->p));
	n = (size_t)((q ? q : l->end) - l->p);
	l->overlong = n >= sizeof(l->buf);
	if (l->overlong)
		n = sizeof(l->buf) - 1;
	memcpy(l->buf, l->p, n);
	l->buf[n] = '\0';
	l->p = q ? q + 1 : l->end;
	l->ntok = 0;
	for (s = l->buf; *s;) {
		while (*s == ' ' || *s == '\t' || *s == '\r')
			*s++ = '\0';
		if (*s == '\0')
			break;
		if (l->ntok == MAXTOK) {
			l->ntok++;	/* too many: the caller complains */
			break;
		}
		l->tok[l->ntok++] = s;
		while (*s && *s != ' ' && *s != '\t' && *s != '\r')
			s++;
	}
	if (l->ntok > MAXTOK)
		l->ntok = MAXTOK + 1;
	return 1;
}

static int
parse_num(const char *s, double *x)
{
	return num_parse(s, strlen(s), x) == NUM_OK ? 0 : -1;
}

static int
parse_int(const char *s, int lo, int hi, int *v)
{
	long x = 0;
	const char *p = s;

	if (*p == '\0')
		return -1;
	for (; *p; p++) {
		if (*p < '0' || *p > '9' || x > 1000000)
			return -1;
		x = 10 * x + (*p - '0');
	}
	if (x < lo || x > hi)
		return -1;
	*v = (int)x;
	return 0;
}

/* where a header key of one number goes, or NULL */
static double *
number_key(struct cheb_model *m, const char *key)
{
	if (strcmp(key, "records") == 0)
		return &m->nrec;
	if (strcmp(key, "clamped") == 0)
		return &m->nclamped;
	if (strcmp(key, "e") == 0)
		return &m->e;
	if (strcmp(key, "cond") == 0)
		return &m->cond;
	if (strcmp(key, "ridge") == 0)
		return &m->ridge;
	return NULL;
}

/* header keys seen */
enum {
	K_TARGET = 1, K_VARS = 2, K_ABS = 4, K_LOWER = 8, K_UPPER = 16,
	K_DEGREE = 32, K_METHOD = 64, K_NODES = 128, K_POWER = 256
};

/*
 * One "# key values" line into m.  Unknown keys are ignored (comments);
 * a known key with the wrong values is an error.
 */
static int
header_line(struct lines *l, struct cheb_model *m, unsigned *seen,
    char *err, size_t esz)
{
	const char *key;
	int d, n = l->ntok - 2, i, j;
	unsigned bit;
	double x, *xp;
	struct lagvar lv;
	char why[160];

	if (l->ntok < 2)
		return 0;
	key = l->tok[1];
	if ((bit = key_bit(key)) != 0 && (*seen & bit))
		return lerr(err, esz, l, "'# %s' given twice", key);
	if (strcmp(key, "target") == 0) {
		if (n != 1 || strlen(l->tok[2]) >= CHEB_NAMESZ)
			return lerr(err, esz, l, "target: expected one name");
		strcpy(m->target, l->tok[2]);
		*seen |= K_TARGET;
	} else if (strcmp(key, "variables") == 0) {
		if (n < 1 || n > CHEB_MAXVAR)
			return lerr(err, esz, l, "variables: expected 1 to %d "
			    "names", CHEB_MAXVAR);
		for (d = 0; d < n; d++) {
			if (strlen(l->tok[2 + d]) >= CHEB_NAMESZ)
				return lerr(err, esz, l, "variables: name too "
				    "long");
			if (strcmp(l->tok[2 + d], "-") == 0)
				return lerr(err, esz, l, "variables: '-' is "
				    "not a name (it means none)");
			if (lagvar_parse(l->tok[2 + d], 0, &lv, why,
			    sizeof(why)) < 0)
				return lerr(err, esz, l, "variables: %s", why);
			for (j = 0; j < d; j++)
				if (strcmp(l->tok[2 + d], m->name[j]) == 0)
					return lerr(err, esz, l, "variables: %s "
					    "twice", m->name[j]);
			strcpy(m->name[d], l->tok[2 + d]);
		}
		m->nvar = n;
		*seen |= K_VARS;
	} else if (strcmp(key, "target_range") == 0) {
		if (n != 2 || parse_num(l->tok[2], &m->tlo) ||
		    parse_num(l->tok[3], &m->thi))
			return lerr(err, esz, l, "target_range: expected two "
			    "numbers");
	} else if (strcmp(key, "method") == 0) {
		if (n == 1 && strcmp(l->tok[2], "lsq") == 0)
			m->method = CHEB_LSQ;
		else if (n == 1 && strcmp(l->tok[2], "shepard") == 0)
			m->method = CHEB_SHEPARD;
		else
			return lerr(err, esz, l, "method: lsq or shepard");
		*seen |= K_METHOD;
	} else if (strcmp(key, "power") == 0) {
		if (n != 1 || parse_int(l->tok[2], 2, CHEB_MAXPOWER, &m->power)
		    || m->power % 2)
			return lerr(err, esz, l, "power: an even number from 2 "
			    "to %d", CHEB_MAXPOWER);
		*seen |= K_POWER;
	} else if ((xp = number_key(m, key)) != NULL) {
		if (n != 1 || parse_num(l->tok[2], &x))
			return lerr(err, esz, l, "%s: expected a number", key);
		*xp = x;
	} else if (strcmp(key, "derived") == 0) {
		if (n != 4 || strlen(l->tok[2]) >= CHEB_NAMESZ ||
		    strlen(l->tok[3]) >= CHEB_NAMESZ || strlen(l->tok[4]) >=
		    CHEB_NAMESZ || parse_int(l->tok[5], 1, 1000000,
		    &m->dwindow))
			return lerr(err, esz, l, "derived: expected VAR T X "
			    "WINDOW");
		strcpy(m->derived, l->tok[2]);
		strcpy(m->dt, l->tok[3]);
		strcpy(m->dx, l->tok[4]);
	} else if (strcmp(key, "absolute") == 0 || strcmp(key, "lower") == 0
	    || strcmp(key, "upper") == 0 || strcmp(key, "degree") == 0 ||
	    strcmp(key, "nodes") == 0) {
		/* per-variable keys: after the variables */
		if (!(*seen & K_VARS))
			return lerr(err, esz, l, "%s before the variables",
			    key);
		if (strcmp(key, "absolute") == 0) {
			if (n != 1)
				return lerr(err, esz, l, "absolute: one name or "
				    "-");
			m->absvar = -1;
			for (d = 0; d < m->nvar; d++)
				if (strcmp(l->tok[2], m->name[d]) == 0)
					m->absvar = d;
			if (m->absvar < 0 && strcmp(l->tok[2], "-") != 0)
				return lerr(err, esz, l, "absolute: %s is not a "
				    "variable", l->tok[2]);
			*seen |= K_ABS;
			return 0;
		}
		if (n != m->nvar)
			return lerr(err, esz, l, "%s: expected %d values, one "
			    "per variable", key, m->nvar);
		for (d = 0; d < n; d++) {
			const char *s = l->tok[2 + d];

			switch (key[0]) {
			case 'l':
			case 'u':
				if (parse_num(s, key[0] == 'l' ? &m->lo[d] :
				    &m->hi[d]) || !isfinite(key[0] == 'l' ?
				    m->lo[d] : m->hi[d]))
					return lerr(err, esz, l, "%s: not a "
					    "finite number: %s", key, s);
				break;
			case 'd':
				if (parse_int(s, 0, CHEB_MAXDEG, &i))
					return lerr(err, esz, l, "degree: not "
					    "an integer from 0 to %d: %s",
					    CHEB_MAXDEG, s);
				m->deg[d] = i;
				break;
			default:
				if (parse_int(s, 1, CHEB_MAXNODES, &i))
					return lerr(err, esz, l, "nodes: not "
					    "an integer from 1 to %d: %s",
					    CHEB_MAXNODES, s);
				m->nodes[d] = i;
			}
		}
		*seen |= key[0] == 'l' ? K_LOWER : key[0] == 'u' ? K_UPPER :
		    key[0] == 'd' ? K_DEGREE : K_NODES;
	}
	return 0;
}

/* The bit of a header key that may appear once, or 0. */
static unsigned
key_bit(const char *key)
{
	static const struct { const char *k; unsigned b; } keys[] = {
		{ "target", K_TARGET }, { "variables", K_VARS },
		{ "absolute", K_ABS }, { "lower", K_LOWER },
		{ "upper", K_UPPER }, { "degree", K_DEGREE },
		{ "method", K_METHOD }, { "nodes", K_NODES },
		{ "power", K_POWER },
	};
	size_t i;

	for (i = 0; i < sizeof(keys) / sizeof(keys[0]); i++)
		if (strcmp(keys[i].k, key) == 0)
			return keys[i].b;
	return 0;
}

/* Everything a model or partial file must say, and consistently. */
static int
header_done(const struct lines *l, const struct cheb_model *m, unsigned seen,
    char *err, size_t esz)
{
	static const struct { unsigned k; const char *name; } need[] = {
		{ K_TARGET, "target" }, { K_VARS, "variables" },
		{ K_LOWER, "lower" }, { K_UPPER, "upper" },
		{ K_DEGREE, "degree" }, { K_METHOD, "method" },
	};
	size_t i;
	int d;

	for (i = 0; i < sizeof(need) / sizeof(need[0]); i++)
		if (!(seen & need[i].k))
			return lerr(err, esz, l, "no '# %s' line before this "
			    "one", need[i].name);
	if (m->method == CHEB_SHEPARD && !(seen & K_NODES))
		return lerr(err, esz, l, "no '# nodes' line before this one "
		    "(a shepard model)");
	for (d = 0; d < m->nvar; d++) {
		if (!(m->lo[d] <= m->hi[d]))
			return lerr(err, esz, l, "variable %s: lower bound "
			    "above the upper", m->name[d]);
		if (m->lo[d] == m->hi[d] && m->deg[d] != 0)
			return lerr(err, esz, l, "variable %s is constant "
			    "(lower = upper): its degree must be 0",
			    m->name[d]);
	}
	return 0;
}

/* a row not where it belongs: say which was expected */
static int
row_err(const struct lines *l, int nvar, const int *idx, char *err,
    size_t esz)
{
	char want[8 * CHEB_MAXVAR], got[8 * CHEB_MAXVAR];
	int d, a = 0, b = 0;

	for (d = 0; d < nvar; d++) {
		a += snprintf(want + a, sizeof(want) - (size_t)a, "%s%d",
		    d ? " " : "", idx[d]);
		b += snprintf(got + b, sizeof(got) - (size_t)b, "%s%.5s",
		    d ? " " : "", l->tok[d]);
	}
	return lerr(err, esz, l, "expected the row of coefficient %s, found "
	    "%s (rows out of order, or one missing?)", want, got);
}

int
cheb_model_parse(const char *text, size_t len, struct cheb_model *m,
    char *err, size_t esz)
{
	struct lines l;
	unsigned seen = 0;
	int d, idx[CHEB_MAXVAR], want[CHEB_MAXVAR], rows = 0, v;
	size_t k = 0;
	double c;

	cheb_model_init(m);
	memset(&l, 0, sizeof(l));
	l.p = text;
	l.end = text + len;
	if (!next_line(&l) || l.ntok != 4 || strcmp(l.tok[0], "#") != 0 ||
	    strcmp(l.tok[1], "erfit") != 0 || strcmp(l.tok[2], "model") != 0)
		return errf(err, esz, "line 1: not an erfit model (expected "
		    "'# erfit model 1')");
	if (strcmp(l.tok[3], "1") != 0)
		return errf(err, esz, "line 1: model format %s, this program "
		    "reads format 1", l.tok[3]);
	while (next_line(&l)) {
		if (l.overlong)
			return lerr(err, esz, &l, "line too long");
		if (l.ntok == 0)
			continue;
		if (l.tok[0][0] == '#') {
			if (rows)
				continue;	/* a comment after the rows */
			if (strcmp(l.tok[0], "#") == 0 &&
			    header_line(&l, m, &seen, err, esz))
				return -1;
			continue;
		}
		if (!rows) {
			rows = 1;
			if (header_done(&l, m, seen, err, esz))
				return -1;
			m->ncoef = cheb_ncoef(m->nvar, m->deg);
			m->c = xmalloc(m->ncoef * sizeof(*m->c));
			for (d = 0; d < m->nvar; d++)
				want[d] = m->deg[d] + 1;
		}
		if (k == m->ncoef)
			return lerr(err, esz, &l, "more coefficient rows than "
			    "the degrees give (%zu)", m->ncoef);
		multi_index(m->nvar, want, k, idx);
		if (l.ntok != m->nvar + 1)
			return lerr(err, esz, &l, "expected %d indices and a "
			    "coefficient", m->nvar);
		for (d = 0; d < m->nvar; d++)
			if (parse_int(l.tok[d], 0, CHEB_MAXDEG, &v) ||
			    v != idx[d])
				return row_err(&l, m->nvar, idx, err, esz);
		if (parse_num(l.tok[m->nvar], &c) || !isfinite(c))
			return lerr(err, esz, &l, "not a finite number: '%s'",
			    l.tok[m->nvar]);
		m->c[k++] = c;
	}
	if (!rows) {
		l.line++;
		if (header_done(&l, m, seen, err, esz))
			return -1;
		return lerr(err, esz, &l, "end of file before the "
		    "coefficients (truncated?)");
	}
	if (k < m->ncoef) {
		l.line++;
		return lerr(err, esz, &l, "end of file after %zu of %zu "
		    "coefficients (truncated?)", k, m->ncoef);
	}
	return 0;
}

/* the whole of a stream into memory (model and partial files are small) */
static char *
slurp(FILE *f, size_t *len, char *err, size_t esz)
{
	size_t n = 0, cap = 0, r;
	char *b = NULL;

	for (;;) {
		cap = grow(cap, n + 65536, 65536);
		b = xrealloc(b, cap);
		r = fread(b + n, 1, cap - n, f);
		n += r;
		if (r == 0)
			break;
	}
	if (ferror(f)) {
		errf(err, esz, "read error: %s", strerror(errno));
		free(b);
		return NULL;
	}
	*len = n;
	return b;
}

int
cheb_model_read(FILE *f, struct cheb_model *m, char *err, size_t esz)
{
	size_t n;
	char *b;
	int r;

	cheb_model_init(m);
	if ((b = slurp(f, &n, err, esz)) == NULL)
		return -1;
	r = cheb_model_parse(b, n, m, err, esz);
	free(b);
	return r;
}

/*
 * The sums
 */

/* The setup's own consistency; bounds too when with_bounds. */
static int
check_setup(const struct cheb_model *m, int with_bounds, char *err,
    size_t esz)
{
	double big = 1;
	int d;

	if (m->nvar < 1 || m->nvar > CHEB_MAXVAR)
		return errf(err, esz, "1 to %d variables, not %d",
		    CHEB_MAXVAR, m->nvar);
	if (m->method != CHEB_LSQ && m->method != CHEB_SHEPARD)
		return errf(err, esz, "unknown method");
	if (m->method == CHEB_SHEPARD && (m->power < 2 || m->power >
	    CHEB_MAXPOWER || m->power % 2))
		return errf(err, esz, "the Shepard power must be even, 2 to "
		    "%d, not %d", CHEB_MAXPOWER, m->power);
	for (d = 0; d < m->nvar; d++) {
		if (m->deg[d] < 0 || m->deg[d] > CHEB_MAXDEG)
			return errf(err, esz, "variable %s: degree %d is not "
			    "in 0..%d", m->name[d], m->deg[d], CHEB_MAXDEG);
		big *= 2.0 * m->deg[d] + 1;
		if (m->method == CHEB_SHEPARD) {
			if (m->nodes[d] < m->deg[d] + 1 || m->nodes[d] >
			    CHEB_MAXNODES)
				return errf(err, esz, "variable %s: %d nodes: "
				    "a degree %d fit needs %d to %d",
				    m->name[d], m->nodes[d], m->deg[d],
				    m->deg[d] + 1, CHEB_MAXNODES);
			big *= m->nodes[d];
		}
		if (!with_bounds)
			continue;
		if (!isfinite(m->lo[d]) || !isfinite(m->hi[d]) ||
		    m->lo[d] > m->hi[d])
			return errf(err, esz, "variable %s: bad bounds",
			    m->name[d]);
		if (m->lo[d] == m->hi[d] && m->deg[d] != 0) {
			char b[NUM_BUFSZ];

			num_format(m->lo[d], b);
			return errf(err, esz, "variable %s has the single value "
			    "%s: its degree must be 0, not %d", m->name[d], b,
			    m->deg[d]);
		}
	}
	if (big > 4e8)
		return errf(err, esz, "the model is too big (%.3g sums)", big);
	return 0;
}

int
cheb_sums_init(struct cheb_sums *s, const struct cheb_model *m, int folds,
    char *err, size_t esz)
{
	size_t nf;
	int d;

	memset(s, 0, sizeof(*s));
	if (check_setup(m, 1, err, esz))
		return -1;
	if (folds < 1 || folds > 1000)
		return errf(err, esz, "1 to 1000 folds, not %d", folds);
	s->m = *m;
	s->m.c = NULL;
	s->folds = folds;
	for (d = 0; d < m->nvar; d++) {
		s->mdim[d] = 2 * m->deg[d] + 1;
		if (m->lo[d] == m->hi[d])
			s->m.nodes[d] = 1;	/* at 0, where the data map */
		if (m->method != CHEB_SHEPARD)
			s->m.nodes[d] = 0;
	}
	s->m.ncoef = s->nb = cheb_ncoef(m->nvar, m->deg);
	s->nmom = prod(s->mdim, 0, m->nvar);
	s->nnode = m->method == CHEB_SHEPARD ? prod(s->m.nodes, 0,
	    m->nvar) : 0;
	nf = (size_t)folds;
	s->n = xmalloc(nf * sizeof(double));
	s->sff = xmalloc(nf * sizeof(struct dd));
	s->mom = xmalloc(nf * s->nmom * sizeof(struct dd));
	s->b = xmalloc(nf * s->nb * sizeof(struct dd));
	if (s->nnode) {
		s->num = xmalloc(nf * s->nnode * sizeof(double));
		s->den = xmalloc(nf * s->nnode * sizeof(double));
		s->hitn = xmalloc(nf * s->nnode * sizeof(double));
		s->hits = xmalloc(nf * s->nnode * sizeof(double));
	}
	cheb_sums_zero(s);
	return 0;
}

void
cheb_sums_free(struct cheb_sums *s)
{
	free(s->n);
	free(s->sff);
	free(s->mom);
	free(s->b);
	free(s->num);
	free(s->den);
	free(s->hitn);
	free(s->hits);
	memset(s, 0, sizeof(*s));
}

void
cheb_sums_zero(struct cheb_sums *s)
{
	size_t nf = (size_t)s->folds;

	memset(s->n, 0, nf * sizeof(double));
	memset(s->sff, 0, nf * sizeof(struct dd));
	memset(s->mom, 0, nf * s->nmom * sizeof(struct dd));
	memset(s->b, 0, nf * s->nb * sizeof(struct dd));
	if (s->nnode) {
		memset(s->num, 0, nf * s->nnode * sizeof(double));
		memset(s->den, 0, nf * s->nnode * sizeof(double));
		memset(s->hitn, 0, nf * s->nnode * sizeof(double));
		memset(s->hits, 0, nf * s->nnode * sizeof(double));
	}
}

/* the same fit: everything that shapes the sums, bounds to the bit */
static int
same_setup(const struct cheb_model *a, const struct cheb_model *b)
{
	int d;

	if (a->nvar != b->nvar || a->method != b->method || a->absvar !=
	    b->absvar || strcmp(a->target, b->target) != 0 ||
	    (a->method == CHEB_SHEPARD && a->power != b->power))
		return 0;
	for (d = 0; d < a->nvar; d++)
		if (strcmp(a->name[d], b->name[d]) != 0 || a->deg[d] !=
		    b->deg[d] || a->nodes[d] != b->nodes[d] ||
		    memcmp(&a->lo[d], &b->lo[d], sizeof(double)) != 0 ||
		    memcmp(&a->hi[d], &b->hi[d], sizeof(double)) != 0)
			return 0;
	return 1;
}

static void
vadd(double *a, const double *b, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		a[i] += b[i];
}

static void
vadd_dd(struct dd *a, const struct dd *b, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		a[i] = dd_add(a[i], b[i]);
}

static void
put_dd(FILE *f, const char *sep, struct dd x)
{
	fmt_put(f, sep, x.hi);
	fmt_put(f, " ", x.lo);
}

int
cheb_sums_add(struct cheb_sums *dst, const struct cheb_sums *src, char *err,
    size_t esz)
{
	size_t nf = (size_t)dst->folds;

	if (!same_setup(&dst->m, &src->m) || dst->folds != src->folds)
		return errf(err, esz, "not sums of the same fit (variables, "
		    "bounds, degrees, method, nodes, power and folds must "
		    "agree)");
	vadd(dst->n, src->n, nf);
	vadd_dd(dst->sff, src->sff, nf);
	vadd_dd(dst->mom, src->mom, nf * dst->nmom);
	vadd_dd(dst->b, src->b, nf * dst->nb);
	if (dst->nnode) {
		vadd(dst->num, src->num, nf * dst->nnode);
		vadd(dst->den, src->den, nf * dst->nnode);
		vadd(dst->hitn, src->hitn, nf * dst->nnode);
		vadd(dst->hits, src->hits, nf * dst->nnode);
	}
	dst->m.nrec += src->m.nrec;
	dst->m.nclamped += src->m.nclamped;
	/* fmin/fmax: a NAN range (no records yet) gives way */
	dst->m.tlo = fmin(dst->m.tlo, src->m.tlo);
	dst->m.thi = fmax(dst->m.thi, src->m.thi);
	return 0;
}

int
cheb_sums_write(FILE *f, const struct cheb_sums *s)
{
	size_t i, k;
	int fo;

	put_header(f, &s->m, "partial");
	fprintf(f, "# folds %d\n", s->folds);
	for (fo = 0; fo < s->folds; fo++) {
		fprintf(f, "# fold %d\n", fo);
		fmt_put(f, "# n ", s->n[fo]);
		put_dd(f, "\n# sff ", s->sff[fo]);
		fprintf(f, "\n# moments %zu (double-double: hi lo)\n", s->nmom);
		for (i = 0; i < s->nmom; i++)
			put_dd(f, i ? "\n" : "", s->mom[fo * s->nmom + i]);
		fprintf(f, "\n# rhs %zu (hi lo)\n", s->nb);
		for (i = 0; i < s->nb; i++)
			put_dd(f, i ? "\n" : "", s->b[fo * s->nb + i]);
		fputc('\n', f);
		if (!s->nnode)
			continue;
		fprintf(f, "# grid %zu (num den hits hitsum)\n", s->nnode);
		for (i = 0; i < s->nnode; i++) {
			k = fo * s->nnode + i;
			fmt_put(f, "", s->num[k]);
			fmt_put(f, " ", s->den[k]);
			fmt_put(f, " ", s->hitn[k]);
			fmt_put(f, " ", s->hits[k]);
			fputc('\n', f);
		}
	}
	fputs("# end\n", f);
	fflush(f);
	return ferror(f) ? -1 : 0;
}

/* "# KEY N" then n lines of ncol numbers into the ncol arrays v[] */
static int
read_values(struct lines *l, double *const *cols, size_t n, int ncol,
    char *err, size_t esz)
{
	size_t i;
	int j;

	for (i = 0; i < n; i++) {
		if (!next_line(l)) {
			l->line++;
			return lerr(err, esz, l, "end of file after %zu of %zu "
			    "values (truncated?)", i, n);
		}
		if (l->ntok != ncol || l->tok[0][0] == '#')
			return lerr(err, esz, l, "expected %d number%s", ncol,
			    ncol > 1 ? "s" : "");
		for (j = 0; j < ncol; j++) {
			double x;

			if (parse_num(l->tok[j], &x) || !isfinite(x))
				return lerr(err, esz, l, "not a finite number: "
				    "'%s'", l->tok[j]);
			cols[j][i] = x;
		}
	}
	return 0;
}

/* n lines of "hi lo" */
static int
read_dd(struct lines *l, struct dd *v, size_t n, char *err, size_t esz)
{
	double *cols[2];
	size_t i;
	int r;

	cols[0] = xmalloc(n * sizeof(double));
	cols[1] = xmalloc(n * sizeof(double));
	r = read_values(l, cols, n, 2, err, esz);
	for (i = 0; r == 0 && i < n; i++) {
		v[i].hi = cols[0][i];
		v[i].lo = cols[1][i];
	}
	free(cols[0]);
	free(cols[1]);
	return r;
}

/* the next line must be "# key [n]" */
static int
expect(struct lines *l, const char *key, double *val, size_t n, char *err,
    size_t esz)
{
	char want[32];

	if (!next_line(l)) {
		l->line++;
		return lerr(err, esz, l, "end of file before '# %s' "
		    "(truncated?)", key);
	}
	if (l->ntok < 2 || strcmp(l->tok[0], "#") != 0 ||
	    strcmp(l->tok[1], key) != 0)
		return lerr(err, esz, l, "expected '# %s'", key);
	if (val) {
		if (l->ntok < 3 || parse_num(l->tok[2], val) ||
		    !isfinite(*val) || (l->ntok > 3 && strcmp(key, "sff") != 0))
			return lerr(err, esz, l, "%s: expected a number", key);
	} else if (n != (size_t)-1) {
		snprintf(want, sizeof(want), "%zu", n);
		if (l->ntok < 3 || strcmp(l->tok[2], want) != 0)
			return lerr(err, esz, l, "%s: expected %zu values for "
			    "this model, found '%s'", key, n, l->ntok < 3 ?
			    "" : l->tok[2]);
	}
	return 0;
}

static int
read_sums(struct lines *l, struct cheb_sums *s, char *err, size_t esz)
{
	struct cheb_model m;
	unsigned seen = 0;
	double *cols[4], x;
	char why[256];
	int fo, folds = 0;
	size_t k;

	cheb_model_init(&m);
	memset(s, 0, sizeof(*s));
	while (next_line(l) && l->ntok == 0)
		;	/* blank lines between concatenated partials */
	if (l->ntok != 4 || strcmp(l->tok[0], "#") != 0 ||
	    strcmp(l->tok[1], "erfit") != 0 || strcmp(l->tok[2], "partial") !=
	    0 || strcmp(l->tok[3], "1") != 0)
		return lerr(err, esz, l, "not an erfit partial file (expected "
		    "'# erfit partial 1')");
	for (;;) {
		if (!next_line(l)) {
			l->line++;
			return lerr(err, esz, l, "end of file in the header "
			    "(truncated?)");
		}
		if (l->ntok >= 2 && strcmp(l->tok[0], "#") == 0 &&
		    strcmp(l->tok[1], "folds") == 0)
			break;
		if (l->ntok > 0 && strcmp(l->tok[0], "#") == 0 &&
		    header_line(l, &m, &seen, err, esz))
			return -1;
	}
	if (l->ntok != 3 || parse_int(l->tok[2], 1, 1000, &folds))
		return lerr(err, esz, l, "folds: expected a number");
	if (header_done(l, &m, seen, err, esz))
		return -1;
	if (m.method == CHEB_SHEPARD && !(seen & K_NODES))
		return lerr(err, esz, l, "no '# nodes' line before this one");
	if (cheb_sums_init(s, &m, folds, why, sizeof(why)))
		return lerr(err, esz, l, "%s", why);
	s->m.nrec = m.nrec;
	s->m.nclamped = m.nclamped;
	s->m.tlo = m.tlo;
	s->m.thi = m.thi;
	for (fo = 0; fo < folds; fo++) {
		if (expect(l, "fold", NULL, (size_t)fo, err, esz) ||
		    expect(l, "n", &s->n[fo], 0, err, esz) ||
		    expect(l, "sff", &x, 0, err, esz))
			return -1;
		s->sff[fo].hi = x;
		if (l->ntok != 4 || parse_num(l->tok[3], &s->sff[fo].lo))
			return lerr(err, esz, l, "sff: expected two numbers");
		if (expect(l, "moments", NULL, s->nmom, err, esz) ||
		    read_dd(l, s->mom + fo * s->nmom, s->nmom, err, esz) ||
		    expect(l, "rhs", NULL, s->nb, err, esz) ||
		    read_dd(l, s->b + fo * s->nb, s->nb, err, esz))
			return -1;
		if (!s->nnode)
			continue;
		k = fo * s->nnode;
		cols[0] = s->num + k;
		cols[1] = s->den + k;
		cols[2] = s->hitn + k;
		cols[3] = s->hits + k;
		if (expect(l, "grid", NULL, s->nnode, err, esz) ||
		    read_values(l, cols, s->nnode, 4, err, esz))
			return -1;
	}
	return expect(l, "end", NULL, (size_t)-1, err, esz);
}

/* anything but blank lines left? */
static int
more(const struct lines *l)
{
	const char *p;

	for (p = l->p; p < l->end; p++)
		if (*p != '\n' && *p != '\r' && *p != ' ' && *p != '\t')
			return 1;
	return 0;
}

int
cheb_sums_read(FILE *f, struct cheb_sums *s, char *err, size_t esz)
{
	struct lines *l;
	size_t n;
	char *b;
	int r;

	memset(s, 0, sizeof(*s));
	if ((b = slurp(f, &n, err, esz)) == NULL)
		return -1;
	l = xmalloc(sizeof(*l));
	memset(l, 0, sizeof(*l));
	l->p = b;
	l->end = b + n;
	r = read_sums(l, s, err, esz);
	/* more partial files after the first (a stream of them, as GNU
	   parallel --pipe writes): their sum */
	while (r == 0 && more(l)) {
		struct cheb_sums t;
		long line = l->line + 1;

		r = read_sums(l, &t, err, esz);
		if (r == 0 && cheb_sums_add(s, &t, err, esz) != 0) {
			char why[256];

			snprintf(why, sizeof(why), "%s", err);
			r = errf(err, esz, "line %ld: %s", line, why);
		}
		if (t.n)
			cheb_sums_free(&t);
	}
	free(l);
	free(b);
	if (r && s->n)
		cheb_sums_free(s);
	return r;
}

/*
 * One record into the sums
 */

struct cheb_work *
cheb_work_new(const struct cheb_sums *s)
{
	const struct cheb_model *m = &s->m;
	struct cheb_work *w = xmalloc(sizeof(*w));
	int d, p, blen[CHEB_MAXVAR];
	size_t big;

	memset(w, 0, sizeof(*w));
	for (d = 0; d < m->nvar; d++) {
		w->t[d] = xmalloc((size_t)s->mdim[d] * sizeof(struct dd));
		blen[d] = m->deg[d] + 1;
		if (m->method != CHEB_SHEPARD)
			continue;
		w->node[d] = xmalloc((size_t)m->nodes[d] * sizeof(double));
		w->term[d] = xmalloc((size_t)m->nodes[d] * sizeof(double));
		for (p = 0; p < m->nodes[d]; p++)
			w->node[d][p] = cheb_node(p, m->nodes[d]);
	}
	w->msplit = split_at(m->nvar, s->mdim);
	w->min = prod(s->mdim, w->msplit, m->nvar);
	w->bsplit = split_at(m->nvar, blen);
	w->bin = prod(blen, w->bsplit, m->nvar);
	big = w->min > w->bin ? w->min : w->bin;
	w->inner = xmalloc(big * sizeof(struct dd));
	w->ih = xmalloc(big * sizeof(double));
	w->il = xmalloc(big * sizeof(double));
	if (m->method == CHEB_SHEPARD) {
		w->ssplit = split_at(m->nvar, m->nodes);
		w->sin = prod(m->nodes, w->ssplit, m->nvar);
		w->sinner = xmalloc(w->sin * sizeof(double));
	}
	return w;
}

void
cheb_work_free(struct cheb_work *w)
{
	int d;

	if (w == NULL)
		return;
	for (d = 0; d < CHEB_MAXVAR; d++) {
		free(w->t[d]);
		free(w->node[d]);
		free(w->term[d]);
	}
	free(w->inner);
	free(w->ih);
	free(w->il);
	free(w->sinner);
	free(w);
}

/* T_0 .. T_n at u in double-double (u itself is exact) */
static void
cheb_T_dd(double u, int n, struct dd *t)
{
	double tu = 2 * u;
	int k;

	t[0] = dd_from(1);
	if (n >= 1)
		t[1] = dd_from(u);
	for (k = 2; k <= n; k++)
		t[k] = dd_add(dd_mul_d(t[k - 1], tu), dd_neg(t[k - 2]));
}

/* out = scale * (v[from] x v[from+1] x ... x v[to-1]), the first len[d]
   entries of each v[d]; row-major */
static size_t
outer_fill(struct dd *out, int from, int to, const int *len,
    struct dd *const *v, double scale)
{
	size_t n = 1, i;
	int d, k;
	struct dd a;

	out[0] = dd_from(scale);
	for (d = from; d < to; d++) {
		/* expand in place from the end: out[i] is read before the
		   entries i*len.. (all >= i) are written */
		for (i = n; i-- > 0;) {
			a = out[i];
			for (k = len[d]; k-- > 0;)
				out[i * (size_t)len[d] + (size_t)k] =
				    dd_mul(a, v[d][k]);
		}
		n *= (size_t)len[d];
	}
	return n;
}

/*
 * acc[j] += w * in[j] for j < n in double-double: the hot loop of the
 * least-squares sums.  sh, sl: the split halves of in[j].hi, made once
 * per record; the product's error term and the sum are formed inline.
 */
static void
axpy_dd(struct dd *restrict acc, struct dd w, const struct dd *restrict in,
    const double *restrict sh, const double *restrict sl, size_t n)
{
	double wh, wl, p, e, s, bb, t, h;
	size_t j;

	dd_split(w.hi, &wh, &wl);
	for (j = 0; j < n; j++) {
		p = w.hi * in[j].hi;
		e = ((wh * sh[j] - p) + wh * sl[j] + wl * sh[j]) + wl * sl[j];
		e += w.hi * in[j].lo + w.lo * in[j].hi;
		s = acc[j].hi + p;
		bb = s - acc[j].hi;
		t = (acc[j].hi - (s - bb)) + (p - bb);
		t += acc[j].lo + e;
		h = s + t;
		acc[j].lo = t - (h - s);
		acc[j].hi = h;
	}
}

/* acc[o, j] += (prod_{d < split} v[d][o_d]) * inner[j] over the outer
   multi-indices o, inner blocks of ninner */
static void
outer_add(struct dd *acc, size_t ninner, int split, const int *len,
    struct dd *const *v, struct cheb_work *wk)
{
	struct dd pre[CHEB_MAXVAR + 1], *a;
	int idx[CHEB_MAXVAR], d;
	size_t j;

	for (j = 0; j < ninner; j++)
		dd_split(wk->inner[j].hi, &wk->ih[j], &wk->il[j]);
	pre[0] = dd_from(1);
	for (d = 0; d < split; d++) {
		idx[d] = 0;
		pre[d + 1] = dd_mul(pre[d], v[d][0]);
	}
	for (a = acc;; a += ninner) {
		axpy_dd(a, pre[split], wk->inner, wk->ih, wk->il, ninner);
		for (d = split - 1; d >= 0; d--) {
			if (++idx[d] < len[d])
				break;
			idx[d] = 0;
		}
		if (d < 0)
			return;
		for (; d < split; d++)
			pre[d + 1] = dd_mul(pre[d], v[d][idx[d]]);
	}
}

/* x^n for even n, by squaring */
static double
ipow(double x, int n)
{
	double r = 1, b = x * x;
	int e = n / 2;

	for (;;) {
		if (e & 1)
			r *= b;
		e >>= 1;
		if (e == 0)
			return r;
		b *= b;
	}
}

/*
 * (5.9) at every node: w = 1 / sum_d (node_d - u_d)^n.  The sum over the
 * variables is separable, so each variable's terms are computed once per
 * record and each node costs an add, a division and two updates.  A
 * record on a node (every term 0) is kept apart in hitn and hits: it gives
 * that node its value, and it weighs nothing elsewhere (its w there is
 * finite and summed as usual).
 */
static void
shepard_add(struct cheb_sums *s, struct cheb_work *w, const double *u,
    double y, int fold)
{
	const struct cheb_model *m = &s->m;
	int d, p, hit[CHEB_MAXVAR], allhit = 1, idx[CHEB_MAXVAR];
	int split = w->ssplit, n;
	double *num = s->num + (size_t)fold * s->nnode;
	double *den = s->den + (size_t)fold * s->nnode;
	double pre[CHEB_MAXVAR + 1], base, sum, wt, *in = w->sinner, t;
	size_t h = 0, j, o, ni = w->sin, i;

	for (d = 0; d < m->nvar; d++) {
		hit[d] = -1;
		for (p = 0; p < m->nodes[d]; p++) {
			t = ipow(w->node[d][p] - u[d], m->power);
			if (t < TERM_TINY) {
				t = 0;
				hit[d] = p;
			}
			w->term[d][p] = t;
		}
		if (hit[d] < 0)
			allhit = 0;
		h = h * (size_t)m->nodes[d] + (size_t)(hit[d] < 0 ? 0 :
		    hit[d]);
	}
	if (allhit) {
		s->hitn[(size_t)fold * s->nnode + h] += 1;
		s->hits[(size_t)fold * s->nnode + h] += y;
	}
	/* the inner block: sums of the trailing variables' terms */
	in[0] = 0;
	for (d = split, n = 1; d < m->nvar; d++) {
		for (i = (size_t)n; i-- > 0;) {
			base = in[i];
			for (p = m->nodes[d]; p-- > 0;)
				in[i * (size_t)m->nodes[d] + (size_t)p] =
				    base + w->term[d][p];
		}
		n *= m->nodes[d];
	}
	pre[0] = 0;
	for (d = 0; d < split; d++) {
		idx[d] = 0;
		pre[d + 1] = pre[d] + w->term[d][0];
	}
	for (o = 0;; o += ni) {
		base = pre[split];
		for (j = 0; j < ni; j++) {
			sum = base + in[j];
			if (sum > 0) {	/* 0 only on the node a record hits */
				wt = 1 / sum;
				num[o + j] += wt * y;
				den[o + j] += wt;
			}
		}
		for (d = split - 1; d >= 0; d--) {
			if (++idx[d] < m->nodes[d])
				break;
			idx[d] = 0;
		}
		if (d < 0)
			return;
		for (; d < split; d++)
			pre[d + 1] = pre[d] + w->term[d][idx[d]];
	}
}

void
cheb_accumulate(struct cheb_sums *s, struct cheb_work *w, const double *u,
    double y, int fold)
{
	const struct cheb_model *m = &s->m;
	int d, blen[CHEB_MAXVAR];

	for (d = 0; d < m->nvar; d++) {
		cheb_T_dd(u[d], s->mdim[d] - 1, w->t[d]);
		blen[d] = m->deg[d] + 1;
	}
	s->n[fold] += 1;
	s->sff[fold] = dd_add(s->sff[fold], dd_two_prod(y, y));
	outer_fill(w->inner, w->msplit, m->nvar, s->mdim, w->t, 1);
	outer_add(s->mom + (size_t)fold * s->nmom, w->min, w->msplit, s->mdim,
	    w->t, w);
	outer_fill(w->inner, w->bsplit, m->nvar, blen, w->t, y);
	outer_add(s->b + (size_t)fold * s->nb, w->bin, w->bsplit, blen, w->t,
	    w);
	if (m->method == CHEB_SHEPARD)
		shepard_add(s, w, u, y, fold);
}

/*
 * From the sums to coefficients
 */

int
cheb_grid(const struct cheb_sums *s, int skip, double *g)
{
	double num, den, hn, hs;
	size_t j, k;
	int f;

	for (j = 0; j < s->nnode; j++) {
		num = den = hn = hs = 0;
		for (f = 0; f < s->folds; f++) {
			if (f == skip)
				continue;
			k = (size_t)f * s->nnode + j;
			num += s->num[k];
			den += s->den[k];
			hn += s->hitn[k];
			hs += s->hits[k];
		}
		if (hn > 0)
			g[j] = hs / hn;	/* the mean of the records on it */
		else if (den > 0)
			g[j] = num / den;
		else
			return -1;
	}
	return 0;
}

void
cheb_grid_coef(int nvar, const int *nodes, const double *g, const int *deg,
    double *c)
{
	size_t size = prod(nodes, 0, nvar), pre, post, a, q, r;
	double *in = xmalloc(size * sizeof(double));
	double *out = xmalloc(size * sizeof(double)), *A, *tmp, s;
	int d, M, i, p, cur[CHEB_MAXVAR];

	memcpy(in, g, size * sizeof(double));
	memcpy(cur, nodes, (size_t)nvar * sizeof(int));
	/* (5.8) is separable: contract one variable at a time with
	   A[i][p] = (c_i / M) T_i(x_p), c_0 = 1, c_i = 2 */
	for (d = 0; d < nvar; d++) {
		M = nodes[d];
		A = xmalloc((size_t)M * (size_t)(deg[d] + 1) * sizeof(double));
		tmp = xmalloc((size_t)(deg[d] + 1) * sizeof(double));
		for (p = 0; p < M; p++) {
			cheb_T(cheb_node(p, M), deg[d], tmp);
			for (i = 0; i <= deg[d]; i++)
				A[(size_t)i * (size_t)M + (size_t)p] =
				    (i ? 2.0 : 1.0) / M * tmp[i];
		}
		pre = prod(cur, 0, d);
		post = prod(cur, d + 1, nvar);
		for (a = 0; a < pre; a++)
			for (i = 0; i <= deg[d]; i++)
				for (r = 0; r < post; r++) {
					s = 0;
					for (q = 0; q < (size_t)M; q++)
						s += A[(size_t)i * (size_t)M +
						    q] * in[(a * (size_t)M + q) *
						    post + r];
					out[(a * (size_t)(deg[d] + 1) +
					    (size_t)i) * post + r] = s;
				}
		cur[d] = deg[d] + 1;
		free(A);
		free(tmp);
		tmp = in;
		in = out;
		out = tmp;
	}
	memcpy(c, in, cheb_ncoef(nvar, deg) * sizeof(double));
	free(in);
	free(out);
}

/* the folds but skip (or only fold only, if only >= 0) summed */
static void
select_folds(const struct cheb_sums *s, int skip, int only, struct dd *mom,
    struct dd *b, double *n, struct dd *sff)
{
	int f;

	memset(mom, 0, s->nmom * sizeof(struct dd));
	memset(b, 0, s->nb * sizeof(struct dd));
	*n = 0;
	*sff = dd_from(0);
	for (f = 0; f < s->folds; f++) {
		if (f == skip || (only >= 0 && f != only))
			continue;
		vadd_dd(mom, s->mom + (size_t)f * s->nmom, s->nmom);
		vadd_dd(b, s->b + (size_t)f * s->nb, s->nb);
		*n += s->n[f];
		*sff = dd_add(*sff, s->sff[f]);
	}
}

/*
 * G[i][j] = sum_t prod_d T_{i_d} T_{j_d} = 2^-D sum over the 2^D choices
 * of a_d = i_d + j_d or |i_d - j_d| of mom[a].
 */
static struct dd
gram_entry(const struct cheb_sums *s, const struct dd *mom, const int *i,
    const int *j)
{
	size_t plus[CHEB_MAXVAR], minus[CHEB_MAXVAR], stride = 1, off;
	int d, nvar = s->m.nvar;
	unsigned mask, nmask = 1u << nvar;
	struct dd sum = { 0, 0 };

	for (d = nvar - 1; d >= 0; d--) {
		plus[d] = (size_t)(i[d] + j[d]) * stride;
		minus[d] = (size_t)abs(i[d] - j[d]) * stride;
		stride *= (size_t)s->mdim[d];
	}
	for (mask = 0; mask < nmask; mask++) {
		for (d = 0, off = 0; d < nvar; d++)
			off += mask >> d & 1 ? minus[d] : plus[d];
		sum = dd_add(sum, mom[off]);
	}
	sum.hi = ldexp(sum.hi, -nvar);	/* exact */
	sum.lo = ldexp(sum.lo, -nvar);
	return sum;
}

/* the basis of degree deg: multi-indices and places in the sums' b */
static size_t *
basis(const struct cheb_sums *s, const int *deg, int **idx)
{
	int len[CHEB_MAXVAR], d, nvar = s->m.nvar;
	size_t P = cheb_ncoef(nvar, deg), k, *at, stride;

	for (d = 0; d < nvar; d++)
		len[d] = deg[d] + 1;
	*idx = xmalloc(P * (size_t)nvar * sizeof(int));
	at = xmalloc(P * sizeof(size_t));
	for (k = 0; k < P; k++) {
		multi_index(nvar, len, k, *idx + k * (size_t)nvar);
		at[k] = 0;
		for (d = nvar - 1, stride = 1; d >= 0; d--) {
			at[k] += (size_t)(*idx)[k * (size_t)nvar +
			    (size_t)d] * stride;
			stride *= (size_t)s->m.deg[d] + 1;
		}
	}
	return at;
}

/*
 * The normal equations G c = b in double-double: scaled to a unit
 * diagonal (so the condition estimate measures the basis on these
 * records, not the scale of the variables), factored by Cholesky.  The
 * condition estimate comes from the factor's leading parts, in double.
 */
static int
solve_lsq(const struct cheb_sums *s, const int *deg, int skip, double ridge,
    double *c, double *cond, char *err, size_t esz)
{
	int nvar = s->m.nvar, *idx, d;
	size_t P = cheb_ncoef(nvar, deg), i, j, *at, bad;
	struct dd *mom = xmalloc(s->nmom * sizeof(struct dd));
	struct dd *b = xmalloc(s->nb * sizeof(struct dd));
	struct dd *G = xmalloc(P * P * sizeof(struct dd));
	struct dd *y = xmalloc(P * sizeof(struct dd)), sff;
	double *sc = xmalloc(P * sizeof(double));
	double *work = xmalloc(3 * P * sizeof(double)), *H = NULL;
	double n, anorm, rc;
	int r = -1;

	at = basis(s, deg, &idx);
	select_folds(s, skip, -1, mom, b, &n, &sff);
	if (n < 1) {
		errf(err, esz, "no records to fit");
		goto out;
	}
	for (i = 0; i < P; i++) {
		for (j = 0; j <= i; j++)
			G[i * P + j] = gram_entry(s, mom, idx + i *
			    (size_t)nvar, idx + j * (size_t)nvar);
		G[i * P + i] = dd_add(G[i * P + i], dd_from(ridge * n));
		y[i] = b[at[i]];
	}
	for (i = 0; i < P; i++)
		sc[i] = G[i * P + i].hi > 0 ? 1 / sqrt(G[i * P + i].hi) : 0;
	H = xmalloc(P * P * sizeof(double));
	for (i = 0; i < P; i++) {
		for (j = 0; j <= i; j++) {
			G[i * P + j] = dd_mul_d(dd_mul_d(G[i * P + j], sc[i]),
			    sc[j]);
			H[i * P + j] = G[i * P + j].hi;
		}
		y[i] = dd_mul_d(y[i], sc[i]);
	}
	anorm = linalg_sym_norm1(H, P);
	if ((bad = linalg_chol_dd(G, P)) != 0) {
		int *ix = idx + (bad - 1) * (size_t)nvar, k;
		char b2[128];

		for (d = 0, k = 0; d < nvar && k < 100; d++)
			k += snprintf(b2 + k, sizeof(b2) - (size_t)k, "%s%d",
			    d ? "," : "", ix[d]);
		errf(err, esz, "the normal equations are singular at "
		    "coefficient (%s): the records do not determine a model "
		    "of this degree (too few distinct values of a variable?); "
		    "lower the degree or add a ridge", b2);
		goto out;
	}
	for (i = 0; i < P; i++)
		for (j = 0; j <= i; j++)
			H[i * P + j] = G[i * P + j].hi;
	rc = linalg_chol_rcond(H, P, anorm, work);
	*cond = rc > 0 ? 1 / rc : INFINITY;
	if (!(*cond <= COND_MAX)) {
		errf(err, esz, "the normal equations are too ill-conditioned "
		    "(condition number %.3g > %.0e): the records do not "
		    "determine a model of this degree; lower the degree or "
		    "add a ridge", *cond, COND_MAX);
		goto out;
	}
	linalg_chol_solve_dd(G, P, y);
	for (i = 0; i < P; i++)
		c[i] = dd_mul_d(y[i], sc[i]).hi;
	r = 0;
out:
	free(mom);
	free(b);
	free(G);
	free(H);
	free(y);
	free(sc);
	free(work);
	free(at);
	free(idx);
	return r;
}

static int
solve_shepard(const struct cheb_sums *s, const int *deg, int skip, double *c,
    char *err, size_t esz)
{
	double *g = xmalloc(s->nnode * sizeof(double));
	int r = 0;

	if (cheb_grid(s, skip, g) != 0)
		r = errf(err, esz, "no records to interpolate from");
	else
		cheb_grid_coef(s->m.nvar, s->m.nodes, g, deg, c);
	free(g);
	return r;
}

int
cheb_solve(const struct cheb_sums *s, const int *deg, int skip, double ridge,
    double *c, double *cond, char *err, size_t esz)
{
	int d;

	for (d = 0; d < s->m.nvar; d++)
		if (deg[d] < 0 || deg[d] > s->m.deg[d])
			return errf(err, esz, "variable %s: degree %d is above "
			    "the %d of the sums", s->m.name[d], deg[d],
			    s->m.deg[d]);
	*cond = NAN;
	if (s->m.method == CHEB_SHEPARD)
		return solve_shepard(s, deg, skip, c, err, esz);
	return solve_lsq(s, deg, skip, ridge, c, cond, err, esz);
}

double
cheb_sse(const struct cheb_sums *s, const int *deg, const double *c,
    int fold)
{
	int nvar = s->m.nvar, *idx;
	size_t P = cheb_ncoef(nvar, deg), i, j, *at;
	struct dd *mom = xmalloc(s->nmom * sizeof(struct dd));
	struct dd *b = xmalloc(s->nb * sizeof(struct dd));
	struct dd sff, quad = { 0, 0 }, cb = { 0, 0 }, row;
	double n;

	at = basis(s, deg, &idx);
	select_folds(s, -1, fold, mom, b, &n, &sff);
	/* sum (y - c.phi)^2 = sum y^2 - 2 c.b + c^T G c, in double-double:
	   the cancellation leaves the small residuals of a good fit */
	for (i = 0; i < P; i++) {
		row = dd_from(0);
		for (j = 0; j < P; j++)
			row = dd_add(row, dd_mul_d(gram_entry(s, mom, idx + i *
			    (size_t)nvar, idx + j * (size_t)nvar), c[j]));
		quad = dd_add(quad, dd_mul_d(row, c[i]));
		cb = dd_add(cb, dd_mul_d(b[at[i]], c[i]));
	}
	free(mom);
	free(b);
	free(at);
	free(idx);
	return dd_add(dd_add(sff, dd_mul_d(cb, -2)), quad).hi;
}

/* (6.12) from a sum of squares; NAN without a scale */
static double
rel_rms(double sse, double sff)
{
	if (!(sff > 0))
		return NAN;
	return sqrt((sse > 0 ? sse : 0) / sff);
}

int
cheb_fit(const struct cheb_sums *s, double ridge, struct cheb_model *m,
    char *err, size_t esz)
{
	double sff = 0;
	int f;

	*m = s->m;
	m->ncoef = cheb_ncoef(m->nvar, m->deg);
	m->c = xmalloc(m->ncoef * sizeof(double));
	m->ridge = m->method == CHEB_LSQ ? ridge : 0;
	if (cheb_solve(s, m->deg, -1, ridge, m->c, &m->cond, err, esz)) {
		cheb_model_free(m);
		return -1;
	}
	for (f = 0; f < s->folds; f++)
		sff += s->sff[f].hi;
	m->e = rel_rms(cheb_sse(s, m->deg, m->c, -1), sff);
	return 0;
}

int
cheb_cv(const struct cheb_sums *s, const int *deg, double ridge, double *ecv,
    double *etrain, double *cond, char *err, size_t esz)
{
	size_t P = cheb_ncoef(s->m.nvar, deg);
	double *c = xmalloc(P * sizeof(double)), sse = 0, sff = 0, cd;
	int f, r = -1;

	if (s->folds < 2) {
		errf(err, esz, "cross-validation needs 2 folds or more");
		goto out;
	}
	for (f = 0; f < s->folds; f++) {
		if (!(s->n[f] > 0)) {
			errf(err, esz, "fold %d has no records (fewer records "
			    "than folds times the block length?)", f + 1);
			goto out;
		}
		if (cheb_solve(s, deg, f, ridge, c, &cd, err, esz))
			goto out;
		sse += fmax(cheb_sse(s, deg, c, f), 0);
		sff += s->sff[f].hi;
	}
	*ecv = rel_rms(sse, sff);
	if (cheb_solve(s, deg, -1, ridge, c, cond, err, esz))
		goto out;
	*etrain = rel_rms(cheb_sse(s, deg, c, -1), sff);
	r = 0;
out:
	free(c);
	return r;
}

/*
 * The accumulator: records in blocks of CHEB_BLOCK, each block summed on
 * its own (by a worker thread) and added to the total in block order, so
 * the sums do not depend on the number of threads or their timing.
 */

struct block {
	double *v;		/* CHEB_BLOCK records of nvar + 1 values */
	int *fold;
	size_t n;
	long seq;
};

struct worker {
	struct cheb_acc *a;
	struct cheb_sums loc;
	struct cheb_work *w;
	pthread_t tid;
};

struct cheb_acc {
	struct cheb_model m;	/* the setup; bounds filled in at the end
				   when they come from the data */
	int folds, nthreads, nv, keep, started;
	long cvblock;
	int given[CHEB_MAXVAR];	/* bounds given, not from the data */
	double *kept;		/* keep: every record */
	size_t nkept, capkept;
	double lo[CHEB_MAXVAR], hi[CHEB_MAXVAR], tlo, thi;
	double nrec, nclamped;
	long index;		/* records so far, for the folds */
	struct cheb_sums total;
	struct block *blocks, *cur;
	size_t nblocks;
	/* threads */
	struct worker *wk;
	int nwk;
	pthread_mutex_t mu;
	pthread_cond_t work, freed, turn;
	struct block **queue, **idle;
	size_t qhead, qlen, nfree;
	long nextseq, merged;
	int done;
};

static void	sum_block(const struct cheb_acc *, struct cheb_sums *,
		    struct cheb_work *, const struct block *);
static void	merge_block(struct cheb_acc *, struct cheb_sums *);
static void	*worker_main(void *);
static int	acc_start(struct cheb_acc *, char *, size_t);
static void	acc_submit(struct cheb_acc *);
static void	acc_put(struct cheb_acc *, const double *);
static void	acc_stop(struct cheb_acc *);

void (*cheb_acc_progress)(double, double);

struct cheb_acc *
cheb_acc_new(const struct cheb_model *m, int folds, long cvblock,
    int nthreads, char *err, size_t esz)
{
	struct cheb_acc *a;
	int d;

	if (check_setup(m, 0, err, esz))
		return NULL;
	if (folds < 1 || folds > 1000 || cvblock < 1) {
		errf(err, esz, "1 to 1000 folds and a block of 1 record or "
		    "more");
		return NULL;
	}
	a = xmalloc(sizeof(*a));
	memset(a, 0, sizeof(*a));
	a->m = *m;
	a->m.c = NULL;
	a->folds = folds;
	a->cvblock = cvblock;
	a->nthreads = nthreads < 1 ? 1 : nthreads > 64 ? 64 : nthreads;
	a->nv = m->nvar + 1;
	a->tlo = a->thi = NAN;
	for (d = 0; d < m->nvar; d++) {
		a->given[d] = isfinite(m->lo[d]) && isfinite(m->hi[d]) &&
		    m->lo[d] <= m->hi[d];
		if (!a->given[d])
			a->keep = 1;
		a->lo[d] = INFINITY;
		a->hi[d] = -INFINITY;
	}
	if (!a->keep && acc_start(a, err, esz)) {
		cheb_acc_free(a);
		return NULL;
	}
	return a;
}

/* The total sums and the workers, once the bounds are known. */
static int
acc_start(struct cheb_acc *a, char *err, size_t esz)
{
	size_t i, nb;
	int t;

	if (cheb_sums_init(&a->total, &a->m, a->folds, err, esz))
		return -1;
	a->started = 1;
	a->nwk = a->nthreads > 1 ? a->nthreads : 0;
	/* enough blocks to keep every worker busy while one is filled */
	nb = a->nblocks = (size_t)(a->nwk ? 2 * a->nwk + 1 : 1);
	a->blocks = xmalloc(nb * sizeof(*a->blocks));
	a->idle = xmalloc(nb * sizeof(*a->idle));
	a->queue = xmalloc(nb * sizeof(*a->queue));
	for (i = 0; i < nb; i++) {
		a->blocks[i].v = xmalloc(CHEB_BLOCK * (size_t)a->nv *
		    sizeof(double));
		a->blocks[i].fold = xmalloc(CHEB_BLOCK * sizeof(int));
		a->blocks[i].n = 0;
		a->idle[i] = &a->blocks[i];
	}
	a->nfree = nb;
	a->cur = a->idle[--a->nfree];
	a->wk = xmalloc((size_t)(a->nwk ? a->nwk : 1) * sizeof(*a->wk));
	memset(a->wk, 0, (size_t)(a->nwk ? a->nwk : 1) * sizeof(*a->wk));
	for (t = 0; t < (a->nwk ? a->nwk : 1); t++) {
		a->wk[t].a = a;
		if (cheb_sums_init(&a->wk[t].loc, &a->m, a->folds, err, esz))
			return -1;
		a->wk[t].w = cheb_work_new(&a->wk[t].loc);
	}
	if (!a->nwk)
		return 0;
	pthread_mutex_init(&a->mu, NULL);
	pthread_cond_init(&a->work, NULL);
	pthread_cond_init(&a->freed, NULL);
	pthread_cond_init(&a->turn, NULL);
	for (t = 0; t < a->nwk; t++)
		if (pthread_create(&a->wk[t].tid, NULL, worker_main,
		    &a->wk[t]) != 0)
			break;
	if (t == 0)
		die("cannot start a thread");
	a->nwk = t;	/* fewer, if the system refused some */
	return 0;
}

static void
sum_block(const struct cheb_acc *a, struct cheb_sums *loc,
    struct cheb_work *w, const struct block *b)
{
	double u[CHEB_MAXVAR];
	const double *r;
	size_t i;
	int d;

	cheb_sums_zero(loc);
	for (i = 0; i < b->n; i++) {
		r = b->v + i * (size_t)a->nv;
		for (d = 0; d < a->m.nvar; d++)
			u[d] = cheb_map(r[d], a->total.m.lo[d],
			    a->total.m.hi[d]);
		cheb_accumulate(loc, w, u, r[a->m.nvar], b->fold[i]);
	}
}

/* total += loc: the array sums only (the counts are kept by the caller) */
static void
merge_block(struct cheb_acc *a, struct cheb_sums *loc)
{
	struct cheb_sums *t = &a->total;
	size_t nf = (size_t)t->folds;

	vadd(t->n, loc->n, nf);
	vadd_dd(t->sff, loc->sff, nf);
	vadd_dd(t->mom, loc->mom, nf * t->nmom);
	vadd_dd(t->b, loc->b, nf * t->nb);
	if (t->nnode) {
		vadd(t->num, loc->num, nf * t->nnode);
		vadd(t->den, loc->den, nf * t->nnode);
		vadd(t->hitn, loc->hitn, nf * t->nnode);
		vadd(t->hits, loc->hits, nf * t->nnode);
	}
}

static void *
worker_main(void *arg)
{
	struct worker *me = arg;
	struct cheb_acc *a = me->a;
	struct block *b;

	for (;;) {
		pthread_mutex_lock(&a->mu);
		while (a->qlen == 0 && !a->done)
			pthread_cond_wait(&a->work, &a->mu);
		if (a->qlen == 0) {
			pthread_mutex_unlock(&a->mu);
			return NULL;
		}
		b = a->queue[a->qhead];
		a->qhead = (a->qhead + 1) % a->nblocks;
		a->qlen--;
		pthread_mutex_unlock(&a->mu);

		sum_block(a, &me->loc, me->w, b);

		pthread_mutex_lock(&a->mu);
		while (a->merged != b->seq)
			pthread_cond_wait(&a->turn, &a->mu);
		merge_block(a, &me->loc);
		a->merged++;
		b->n = 0;
		a->idle[a->nfree++] = b;
		pthread_cond_broadcast(&a->turn);
		pthread_cond_signal(&a->freed);
		pthread_mutex_unlock(&a->mu);
	}
}

/* The current block is full (or the data ended): sum it. */
static void
acc_submit(struct cheb_acc *a)
{
	struct block *b = a->cur;

	if (b->n == 0)
		return;
	if (!a->nwk) {
		sum_block(a, &a->wk[0].loc, a->wk[0].w, b);
		merge_block(a, &a->wk[0].loc);
		b->n = 0;
		return;
	}
	pthread_mutex_lock(&a->mu);
	b->seq = a->nextseq++;
	a->queue[(a->qhead + a->qlen) % a->nblocks] = b;
	a->qlen++;
	pthread_cond_signal(&a->work);
	while (a->nfree == 0)
		pthread_cond_wait(&a->freed, &a->mu);
	a->cur = a->idle[--a->nfree];
	pthread_mutex_unlock(&a->mu);
}

/* one record of nv values into the current block */
static void
acc_put(struct cheb_acc *a, const double *r)
{
	struct block *b = a->cur;

	memcpy(b->v + b->n * (size_t)a->nv, r, (size_t)a->nv *
	    sizeof(double));
	b->fold[b->n] = (int)((a->index / a->cvblock) % a->folds);
	a->index++;
	if (++b->n == CHEB_BLOCK)
		acc_submit(a);
}

void
cheb_acc_add(struct cheb_acc *a, const double *x, double y)
{
	double r[CHEB_MAXVAR + 1];
	int d;

	a->nrec++;
	if (isnan(a->tlo) || y < a->tlo)
		a->tlo = y;
	if (isnan(a->thi) || y > a->thi)
		a->thi = y;
	if (!a->keep) {
		memcpy(r, x, (size_t)a->m.nvar * sizeof(double));
		r[a->m.nvar] = y;
		acc_put(a, r);
		return;
	}
	for (d = 0; d < a->m.nvar; d++) {
		if (x[d] < a->lo[d])
			a->lo[d] = x[d];
		if (x[d] > a->hi[d])
			a->hi[d] = x[d];
	}
	if (a->nkept == a->capkept) {
		a->capkept = grow(a->capkept, a->nkept + 1, 4096);
		a->kept = xrealloc(a->kept, a->capkept * (size_t)a->nv *
		    sizeof(double));
	}
	memcpy(a->kept + a->nkept * (size_t)a->nv, x, (size_t)a->m.nvar *
	    sizeof(double));
	a->kept[a->nkept * (size_t)a->nv + (size_t)a->m.nvar] = y;
	a->nkept++;
}

void
cheb_acc_clamped(struct cheb_acc *a)
{
	a->nclamped++;
}

static void
acc_stop(struct cheb_acc *a)
{
	int t;

	if (!a->started || !a->nwk)
		return;
	pthread_mutex_lock(&a->mu);
	a->done = 1;
	pthread_cond_broadcast(&a->work);
	pthread_mutex_unlock(&a->mu);
	for (t = 0; t < a->nwk; t++)
		pthread_join(a->wk[t].tid, NULL);
	pthread_mutex_destroy(&a->mu);
	pthread_cond_destroy(&a->work);
	pthread_cond_destroy(&a->freed);
	pthread_cond_destroy(&a->turn);
	a->nwk = 0;
}

int
cheb_acc_end(struct cheb_acc *a, struct cheb_sums *out, char *err,
    size_t esz)
{
	size_t i;
	int d;

	if (a->keep) {
		if (a->nkept == 0)
			return errf(err, esz, "no records");
		for (d = 0; d < a->m.nvar; d++)
			if (!a->given[d]) {
				a->m.lo[d] = a->lo[d];
				a->m.hi[d] = a->hi[d];
			}
		if (acc_start(a, err, esz))
			return -1;
		for (i = 0; i < a->nkept; i++) {
			if (cheb_acc_progress && (i & 4095) == 0)
				cheb_acc_progress((double)i, (double)a->nkept);
			acc_put(a, a->kept + i * (size_t)a->nv);
		}
		free(a->kept);
		a->kept = NULL;
	}
	if (a->nrec == 0)
		return errf(err, esz, "no records");
	acc_submit(a);
	acc_stop(a);
	*out = a->total;
	memset(&a->total, 0, sizeof(a->total));
	out->m.nrec = a->nrec;
	out->m.nclamped = a->nclamped;
	out->m.tlo = a->tlo;
	out->m.thi = a->thi;
	return 0;
}

void
cheb_acc_free(struct cheb_acc *a)
{
	size_t i;
	int t;

	if (a == NULL)
		return;
	acc_stop(a);
	if (a->wk)
		for (t = 0; t < (a->nthreads > 1 ? a->nthreads : 1); t++) {
			cheb_sums_free(&a->wk[t].loc);
			cheb_work_free(a->wk[t].w);
		}
	for (i = 0; i < a->nblocks; i++) {
		free(a->blocks[i].v);
		free(a->blocks[i].fold);
	}
	free(a->blocks);
	free(a->idle);
	free(a->queue);
	free(a->wk);
	free(a->kept);
	if (a->total.n)
		cheb_sums_free(&a->total);
	free(a);
}
