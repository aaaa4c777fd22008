/*
 * The model file and the partial-sums file of the Chebyshev models
 * (erfit(1), erpredict(1)): writing them, every number exactly, and
 * reading them back.  See cheb.h.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "chebint.h"
#include "lagvar.h"
#include "linalg.h"
#include "num.h"
#include "opt.h"
#include "util.h"

#define MAXTOK		(CHEB_MAXVAR + 8)

/* a text being parsed, line by line */
struct lines {
	const char *p, *end;
	long line;
	char *tok[MAXTOK];
	int ntok;
	char buf[4096];
	int overlong;
};

static void	fmt_put(FILE *, const char *, double);
static void	put_header(FILE *, const struct cheb_model *, const char *);
static int	next_line(struct lines *);
static int	lerr(char *, size_t, const struct lines *, const char *, ...)
		    __attribute__((format(printf, 4, 5)));
static int	parse_num(const char *, double *);
static int	parse_int(const char *, int, int, int *);
static int	header_line(struct lines *, struct cheb_model *, unsigned *,
		    char *, size_t);
static int	header_done(const struct lines *, const struct cheb_model *,
		    unsigned, char *, size_t);
static int	row_err(const struct lines *, int, const int *, char *,
		    size_t);
static int	read_values(struct lines *, double *const *, size_t, int,
		    char *, size_t);
static int	expect(struct lines *, const char *, double *, size_t, char *,
		    size_t);
static int	read_sums(struct lines *, struct cheb_sums *, char *, size_t);
static int	more(const struct lines *);
static char	*slurp(FILE *, size_t *, char *, size_t);
static void	put_dd(FILE *, const char *, struct dd);
static int	read_dd(struct lines *, struct dd *, size_t, char *, size_t);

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
	fprintf(f, "\n# method %s\n", cheb_method_name[m->method]);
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
		cheb_multi_index(m->nvar, len, k, idx);
		for (d = 0; d < m->nvar; d++)
			fprintf(f, "%s%d", d ? " " : "", idx[d]);
		fmt_put(f, " ", m->c[k]);
		fputc('\n', f);
	}
	fflush(f);
	return ferror(f) ? -1 : 0;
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

/* header keys seen */
enum {
	K_TARGET = 1, K_VARS = 2, K_ABS = 4, K_LOWER = 8, K_UPPER = 16,
	K_DEGREE = 32, K_METHOD = 64, K_NODES = 128, K_POWER = 256
};

/* a header key: "# key values" */
struct hkey {
	const char *key;
	unsigned bit;		/* K_*: may be given once; 0: again and again */
	int pervar;		/* per variable: after the variables */
	/* its values (n of them, from l->tok[2]) into m; 0, or -1 */
	int	(*read)(const struct lines *l, int n, const struct hkey *,
		    struct cheb_model *m, char *err, size_t esz);
	size_t off;		/* where in m (h_number, h_bounds, h_counts) */
	int min, max;		/* h_counts: the range of a value */
};

#define H_ARGS	const struct lines *, int, const struct hkey *, \
		    struct cheb_model *, char *, size_t
static int	h_target(H_ARGS);
static int	h_variables(H_ARGS);
static int	h_absolute(H_ARGS);
static int	h_bounds(H_ARGS);
static int	h_counts(H_ARGS);
static int	h_method(H_ARGS);
static int	h_power(H_ARGS);
static int	h_range(H_ARGS);
static int	h_number(H_ARGS);
static int	h_derived(H_ARGS);
#undef H_ARGS

#define OFF(f)	offsetof(struct cheb_model, f)
static const struct hkey hkeys[] = {
	{ "target", K_TARGET, 0, h_target, 0, 0, 0 },
	{ "variables", K_VARS, 0, h_variables, 0, 0, 0 },
	{ "absolute", K_ABS, 1, h_absolute, 0, 0, 0 },
	{ "lower", K_LOWER, 1, h_bounds, OFF(lo), 0, 0 },
	{ "upper", K_UPPER, 1, h_bounds, OFF(hi), 0, 0 },
	{ "degree", K_DEGREE, 1, h_counts, OFF(deg), 0, CHEB_MAXDEG },
	{ "nodes", K_NODES, 1, h_counts, OFF(nodes), 1, CHEB_MAXNODES },
	{ "method", K_METHOD, 0, h_method, 0, 0, 0 },
	{ "power", K_POWER, 0, h_power, 0, 0, 0 },
	{ "target_range", 0, 0, h_range, 0, 0, 0 },
	{ "records", 0, 0, h_number, OFF(nrec), 0, 0 },
	{ "clamped", 0, 0, h_number, OFF(nclamped), 0, 0 },
	{ "e", 0, 0, h_number, OFF(e), 0, 0 },
	{ "cond", 0, 0, h_number, OFF(cond), 0, 0 },
	{ "ridge", 0, 0, h_number, OFF(ridge), 0, 0 },
	{ "derived", 0, 0, h_derived, 0, 0, 0 },
};
#undef OFF

/*
 * One "# key values" line into m.  Unknown keys are ignored (comments);
 * a known key with the wrong values is an error.
 */
static int
header_line(struct lines *l, struct cheb_model *m, unsigned *seen,
    char *err, size_t esz)
{
	const struct hkey *k;
	size_t i;

	if (l->ntok < 2)
		return 0;
	for (i = 0; i < sizeof(hkeys) / sizeof(hkeys[0]); i++)
		if (strcmp(hkeys[i].key, l->tok[1]) == 0)
			break;
	if (i == sizeof(hkeys) / sizeof(hkeys[0]))
		return 0;
	k = &hkeys[i];
	if (*seen & k->bit)
		return lerr(err, esz, l, "'# %s' given twice", k->key);
	if (k->pervar && !(*seen & K_VARS))
		return lerr(err, esz, l, "%s before the variables", k->key);
	if (k->read(l, l->ntok - 2, k, m, err, esz))
		return -1;
	*seen |= k->bit;
	return 0;
}

static int
h_target(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	(void)k;
	if (n != 1 || strlen(l->tok[2]) >= CHEB_NAMESZ)
		return lerr(err, esz, l, "target: expected one name");
	strcpy(m->target, l->tok[2]);
	return 0;
}

static int
h_variables(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	struct lagvar lv;
	char why[160];
	int d, j;

	(void)k;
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
	return 0;
}

static int
h_absolute(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	int d;

	(void)k;
	if (n != 1)
		return lerr(err, esz, l, "absolute: one name or -");
	m->absvar = -1;
	for (d = 0; d < m->nvar; d++)
		if (strcmp(l->tok[2], m->name[d]) == 0)
			m->absvar = d;
	if (m->absvar < 0 && strcmp(l->tok[2], "-") != 0)
		return lerr(err, esz, l, "absolute: %s is not a variable",
		    l->tok[2]);
	return 0;
}

/* lower, upper: a finite number per variable */
static int
h_bounds(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	double *v = (double *)(void *)((char *)m + k->off);
	int d;

	if (n != m->nvar)
		return lerr(err, esz, l, "%s: expected %d values, one "
		    "per variable", k->key, m->nvar);
	for (d = 0; d < n; d++)
		if (parse_num(l->tok[2 + d], &v[d]) || !isfinite(v[d]))
			return lerr(err, esz, l, "%s: not a finite number: %s",
			    k->key, l->tok[2 + d]);
	return 0;
}

/* degree, nodes: a whole number per variable, k->min to k->max */
static int
h_counts(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	int *v = (int *)(void *)((char *)m + k->off), d, i;

	if (n != m->nvar)
		return lerr(err, esz, l, "%s: expected %d values, one "
		    "per variable", k->key, m->nvar);
	for (d = 0; d < n; d++) {
		if (parse_int(l->tok[2 + d], k->min, k->max, &i))
			return lerr(err, esz, l, "%s: not an integer from %d "
			    "to %d: %s", k->key, k->min, k->max,
			    l->tok[2 + d]);
		v[d] = i;
	}
	return 0;
}

static int
h_method(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	(void)k;
	if (n != 1 || (m->method = opt_index(l->tok[2], cheb_method_name,
	    CHEB_NMETHOD)) < 0)
		return lerr(err, esz, l, "method: lsq or shepard");
	return 0;
}

static int
h_power(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	(void)k;
	if (n != 1 || parse_int(l->tok[2], 2, CHEB_MAXPOWER, &m->power) ||
	    m->power % 2)
		return lerr(err, esz, l, "power: an even number from 2 to %d",
		    CHEB_MAXPOWER);
	return 0;
}

static int
h_range(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	(void)k;
	if (n != 2 || parse_num(l->tok[2], &m->tlo) ||
	    parse_num(l->tok[3], &m->thi))
		return lerr(err, esz, l, "target_range: expected two "
		    "numbers");
	return 0;
}

/* records, clamped, e, cond, ridge: one number */
static int
h_number(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	double x;

	if (n != 1 || parse_num(l->tok[2], &x))
		return lerr(err, esz, l, "%s: expected a number", k->key);
	*(double *)(void *)((char *)m + k->off) = x;
	return 0;
}

static int
h_derived(const struct lines *l, int n, const struct hkey *k,
    struct cheb_model *m, char *err, size_t esz)
{
	(void)k;
	if (n != 4 || strlen(l->tok[2]) >= CHEB_NAMESZ ||
	    strlen(l->tok[3]) >= CHEB_NAMESZ || strlen(l->tok[4]) >=
	    CHEB_NAMESZ || parse_int(l->tok[5], 1, 1000000, &m->dwindow))
		return lerr(err, esz, l, "derived: expected VAR T X WINDOW");
	strcpy(m->derived, l->tok[2]);
	strcpy(m->dt, l->tok[3]);
	strcpy(m->dx, l->tok[4]);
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
		cheb_multi_index(m->nvar, want, k, idx);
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
 * The partial files
 */

static void
put_dd(FILE *f, const char *sep, struct dd x)
{
	fmt_put(f, sep, x.hi);
	fmt_put(f, " ", x.lo);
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
