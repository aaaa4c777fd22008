/*
 * The options half of the front end: the common options and the
 * program's own, parameters given as --NAME VALUE, --map and --unit,
 * --help, usage errors, and the option-value parsers every program
 * uses.  The record loop is in erk.c; see erk.h for a program's shape.
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "erk.h"
#include "num.h"
#include "opt.h"
#include "progress.h"
#include "util.h"

enum {
	OPT_VERSION = 256, OPT_CSV, OPT_TSV, OPT_OCSV, OPT_OTSV, OPT_NAMES,
	OPT_MAP, OPT_UNIT, OPT_REPLACE, OPT_PROGRESS, OPT_NO_PROGRESS,
	OPT_PARAM = 2048	/* + index of the parameter */
};

static const struct option common_opts[] = {
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, OPT_VERSION },
	{ "csv", no_argument, NULL, OPT_CSV },
	{ "tsv", no_argument, NULL, OPT_TSV },
	{ "delimiter", required_argument, NULL, 'd' },
	{ "ocsv", no_argument, NULL, OPT_OCSV },
	{ "otsv", no_argument, NULL, OPT_OTSV },
	{ "names", required_argument, NULL, OPT_NAMES },
	{ "map", required_argument, NULL, OPT_MAP },
	{ "unit", required_argument, NULL, OPT_UNIT },
	{ "precision", required_argument, NULL, 'p' },
	{ "keep-going", no_argument, NULL, 'k' },
	{ "replace", no_argument, NULL, OPT_REPLACE },
	{ "progress", no_argument, NULL, OPT_PROGRESS },
	{ "no-progress", no_argument, NULL, OPT_NO_PROGRESS },
};
#define NCOMMON (sizeof(common_opts) / sizeof(common_opts[0]))

static const char common_help[] =
"Common options (erkit(7)):\n"
"  --csv, --tsv          input format (default: detected from the header)\n"
"  -d, --delimiter C     CSV with delimiter C, e.g. ';'\n"
"  --ocsv, --otsv        output format (default: the input's)\n"
"  --names LIST          the input has no header line; its columns are LIST\n"
"  --map NAME=COL,...    read quantity NAME from input column COL\n"
"  --unit NAME=UNIT,...  input unit of a quantity: mm, mm/s, kN, kPa, mPa.s,\n"
"                        l/min, ms, ... (applies to its column and option)\n"
"  -p, --precision N     round results to N significant digits (default:\n"
"                        the shortest decimal that reads back exactly)\n"
"  -k, --keep-going      write bad records with empty results and a status\n"
"                        column, count them, exit 1 at the end\n"
"  --replace             overwrite result columns already in the input\n"
"  --progress, --no-progress\n"
"                        progress on stderr always, or never (default:\n"
"                        when stderr is a terminal, stdout is not, and the\n"
"                        job runs longer than a second)\n"
"  -h, --help            show this help;  --version  show the version\n";

/* option tables: static, so the exit paths inside getopt's loop leak nothing */
#define MAXOPTS 128
#define MAXEARLY 8	/* erk_spec.early */
static struct option optbuf[MAXOPTS];
static char shortbuf[64];

static void	help(const struct erk_spec *);
static void	apply_lists(struct erk *);
static struct erk_param *find_param(const struct erk_spec *, const char *,
		    size_t);
static void	bad_option(const struct option *, const char *)
		    __attribute__((noreturn));
static const char *option_near(const struct option *, const char *, size_t);
static void	check_value(const struct erk_param *);
static int	close_stdout(void);

void
erk_usage(const char *fmt, ...)
{
	va_list ap;
	void (*hook)(void) = die_hook;

	die_hook = NULL;
	if (hook)	/* what was already made goes out first */
		hook();
	fflush(stdout);
	progress_clear();
	fprintf(stderr, "%s: ", progname);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry '%s --help' for more information.\n", progname);
	exit(2);
}

double
erk_parse_option_number(const char *opt, const char *arg)
{
	char q[96];
	double x;

	switch (num_parse(arg, strlen(arg), &x)) {
	case NUM_OK:
		return x;
	case NUM_EMPTY:
		erk_usage("%s: missing value", opt);
	case NUM_RANGE:
		erk_quote(q, sizeof(q), arg, strlen(arg));
		erk_usage("%s: out of range: %s", opt, q);
	default:
		erk_quote(q, sizeof(q), arg, strlen(arg));
		erk_usage("%s: not a number: %s", opt, q);
	}
}

/*
 * The one parser of whole numbers in options: the n bytes at s are an
 * optional '-' and decimal digits, nothing else (no space, no '+', no
 * exponent), from lo to hi.  0 with *v set, or -1.  Every count, size
 * and seed of every program comes through here, so "4294967298" is out
 * of range rather than 2 after a cast.
 */
int
erk_whole(const char *s, size_t n, long lo, long hi, long *v)
{
	unsigned long x = 0, lim;
	size_t i = 0;
	int neg = 0;

	if (n > 0 && s[0] == '-') {
		neg = 1;
		i = 1;
	}
	if (i == n)
		return -1;
	lim = neg ? (unsigned long)LONG_MAX + 1 : (unsigned long)LONG_MAX;
	for (; i < n; i++) {
		if (s[i] < '0' || s[i] > '9')
			return -1;
		if (x > (lim - (unsigned long)(s[i] - '0')) / 10)
			return -1;	/* beyond a long */
		x = 10 * x + (unsigned long)(s[i] - '0');
	}
	if (neg)
		*v = x == (unsigned long)LONG_MAX + 1 ? LONG_MIN : -(long)x;
	else
		*v = (long)x;
	if (*v < lo || *v > hi)
		return -1;
	return 0;
}

/* A whole number option from lo to hi, or a usage error. */
long
erk_parse_option_count(const char *opt, const char *arg, long lo, long hi)
{
	return erk_option_whole(opt, arg, lo, hi, NULL);
}

long
erk_option_whole(const char *opt, const char *arg, long lo, long hi,
    const char *what)
{
	long v;

	if (erk_whole(arg, strlen(arg), lo, hi, &v) == 0)
		return v;
	if (what)
		erk_usage("%s: %s, not '%s'", opt, what, arg);
	erk_usage("%s: a whole number from %ld to %ld, not '%s'", opt, lo, hi,
	    arg);
}

double
erk_option_real(const char *opt, const char *arg, double lo, double hi,
    const char *what)
{
	double x = erk_parse_option_number(opt, arg);

	if (!(x >= lo && x <= hi))
		erk_usage("%s: %s, not '%s'", opt, what, arg);
	return x;
}

int
erk_keyword(const char *opt, const char *arg, const char *const *names,
    size_t n, const char *what)
{
	char buf[512];
	int i;

	if ((i = opt_index(arg, names, n)) >= 0)
		return i;
	if (what)
		erk_usage("%s: %s, not '%s'", opt, what, arg);
	if (n == 1)
		erk_usage("%s: only %s, not '%s'", opt, names[0], arg);
	erk_usage("%s: %s, not '%s'", opt, opt_either(buf, sizeof(buf), names,
	    n), arg);
}

const char *
erk_option_column(const char *opt, const char *arg)
{
	if (*arg == '\0')
		erk_usage("%s: a column name", opt);
	return arg;
}

size_t
erk_numbers(const char *opt, const char *arg, double *v, size_t max,
    int flags)
{
	char *s = xstrdup(arg), *list = s, *item;
	size_t n = 0;

	while ((item = opt_item(&list, flags)) != NULL) {
		if (n == max)
			erk_usage("%s: at most %zu values", opt, max);
		v[n++] = erk_parse_option_number(opt, item);
	}
	free(s);
	return n;
}

/*
 * The getopt table of a spec: the common options, the quantities (each
 * reset to its default), the program's own; the short options in
 * shortbuf.
 */
static struct option *
build_table(const struct erk_spec *spec)
{
	struct option *lo = optbuf;
	size_t nprog = 0, i, n;

	while (spec->longopts && spec->longopts[nprog].name)
		nprog++;
	n = NCOMMON + spec->npar + nprog + 1;
	if (n > MAXOPTS || (spec->shortopts && strlen(spec->shortopts) >
	    sizeof(shortbuf) - 8))
		die("too many options (internal limit)");
	memcpy(lo, common_opts, sizeof(common_opts));
	for (i = 0; i < spec->npar; i++) {
		struct erk_param *p = &spec->par[i];

		p->col = -1;
		p->scale = 1;
		p->value = p->def;
		p->colname = p->name;
		lo[NCOMMON + i].name = p->name;
		lo[NCOMMON + i].has_arg = required_argument;
		lo[NCOMMON + i].flag = NULL;
		lo[NCOMMON + i].val = OPT_PARAM + (int)i;
		if (p->flags & PAR_NOOPTION)	/* unreachable by name */
			lo[NCOMMON + i].name = "\001";
	}
	for (i = 0; i < nprog; i++)
		lo[NCOMMON + spec->npar + i] = spec->longopts[i];
	memset(&lo[n - 1], 0, sizeof(lo[0]));
	strcpy(shortbuf, "hd:p:k");
	if (spec->shortopts)
		strcat(shortbuf, spec->shortopts);
	return lo;
}

/*
 * A first guess at the early options' values before there is a table of
 * quantities: each as written in full (--name VALUE, --name=VALUE, -c
 * VALUE, -cVALUE; the first, up to "--"), else as getopt_long reads it
 * against the table without the quantities still to come.  (So a
 * quantity given as --f, where there will be one, is taken for --forward
 * when --forward is not written in full.)
 */
static void
early_guess(const struct erk_spec *spec, const int *early, int argc,
    char **argv, const char **val)
{
	const struct option *o;
	char sh[3] = "-?";
	size_t n, k;
	int i;

	for (k = 0; early[k]; k++) {
		for (o = spec->longopts; o->name && o->val != early[k];
		    o++)
			;
		sh[1] = (char)early[k];
		if (early[k] >= 256 || spec->shortopts == NULL ||
		    strchr(spec->shortopts, early[k]) == NULL)
			sh[1] = '\0';
		n = o->name ? strlen(o->name) : 0;
		val[k] = NULL;
		for (i = 1; i < argc && val[k] == NULL; i++) {
			const char *a = argv[i];

			if (strcmp(a, "--") == 0)
				break;
			if (n && a[0] == '-' && a[1] == '-' &&
			    strncmp(a + 2, o->name, n) == 0) {
				if (o->has_arg == no_argument)
					val[k] = a[n + 2] ? NULL : "";
				else if (a[n + 2] == '=')
					val[k] = a + n + 3;
				else if (a[n + 2] == '\0' && i + 1 < argc)
					val[k] = argv[i + 1];
			} else if (sh[1] && strncmp(a, sh, 2) == 0)
				val[k] = a[2] ? a + 2 : i + 1 < argc ?
				    argv[i + 1] : NULL;
		}
	}
}

/*
 * The early options' values as getopt_long reads argv against table lo
 * (the first of each); 1 when they are those in val already.  A copy of
 * argv is read: getopt_long moves the operands of what it reads.
 */
static int
early_read(const int *early, const struct option *lo, int argc, char **argv,
    const char **val)
{
	const char *got[MAXEARLY] = { NULL };
	char **av;
	size_t k;
	int c, same = 1;

	av = xmalloc(((size_t)argc + 1) * sizeof(*av));
	memcpy(av, argv, ((size_t)argc + 1) * sizeof(*av));
	optind = 0;
	opterr = 0;
	for (;;) {
		optarg = NULL;
		if ((c = getopt_long(argc, av, shortbuf, lo, NULL)) == -1)
			break;
		for (k = 0; early[k]; k++)
			if (c == early[k] && got[k] == NULL)
				got[k] = optarg ? optarg : "";
	}
	free(av);
	for (k = 0; early[k]; k++) {
		same &= got[k] == val[k];
		val[k] = got[k];
	}
	return same;
}

/*
 * The table of quantities of a program whose quantities depend on its
 * options (erk_init_early): declared from a first guess at the early
 * options, then again as long as the table read with it resolves them to
 * other values (an abbreviation, say).  Returns the table to parse with.
 */
static struct option *
declare(struct erk *e, const int *early,
    size_t (*decl)(const char *const *), int argc, char **argv)
{
	const char *val[MAXEARLY], *got[MAXEARLY] = { NULL };
	struct option *lo;
	int round;

	for (round = 0; early[round]; round++)
		if (round + 1 == MAXEARLY)
			die("too many early options (internal limit)");
	early_guess(&e->impl.spec, early, argc, argv, val);
	early_read(early, build_table(&e->impl.spec), argc, argv, got);
	for (round = 0; early[round]; round++)
		if (val[round] == NULL)
			val[round] = got[round];
	for (round = 0;; round++) {
		e->impl.spec.npar = decl(val);
		lo = build_table(&e->impl.spec);
		if (early_read(early, lo, argc, argv, val))
			return lo;
		if (round == 4)
			erk_usage("the options that choose the quantities "
			    "read differently with them: write them in full");
	}
}

void
erk_init(struct erk *e, const struct erk_spec *spec, int argc, char **argv)
{
	erk_init_early(e, spec, NULL, NULL, argc, argv);
}

void
erk_init_early(struct erk *e, const struct erk_spec *spec, const int *early,
    size_t (*decl)(const char *const *), int argc, char **argv)
{
	const struct erk_spec *sp = &e->impl.spec;
	struct option *lo;
	char *so = shortbuf;
	long v;
	int c;

	memset(e, 0, sizeof(*e));
	e->impl.spec = *spec;
	progname = spec->name;
	/* a closed pipe downstream ends us quietly, whatever we inherited */
	signal(SIGPIPE, SIG_DFL);

	lo = decl && early ? declare(e, early, decl, argc, argv) :
	    build_table(sp);
	optind = 0;	/* from the start, whatever declare() read */
	opterr = 0;	/* our messages name the option and say what to try */
	while ((c = getopt_long(argc, argv, so, lo, NULL)) != -1) {
		switch (c) {
		case 'h':
			help(sp);
			exit(close_stdout());
		case OPT_VERSION:
			printf("%s (erkit) %s\n", sp->name, ERKIT_VERSION);
			exit(close_stdout());
		case OPT_CSV:
		case OPT_TSV:
			e->impl.ifmt = c == OPT_CSV ? REC_CSV : REC_TSV;
			break;
		case 'd':
			if (strcmp(optarg, "\\t") == 0 ||
			    strcmp(optarg, "tab") == 0)
				optarg = "\t";
			if (strlen(optarg) != 1 || *optarg == '"' ||
			    *optarg == '\n' || *optarg == '\r')
				erk_usage("-d: the delimiter must be one "
				    "character other than a quote or a line "
				    "end: '%s'", optarg);
			e->impl.ifmt = REC_CSV;
			e->impl.delim = *optarg;
			break;
		case OPT_OCSV:
		case OPT_OTSV:
			e->impl.ofmt = c == OPT_OCSV ? REC_CSV : REC_TSV;
			break;
		case OPT_NAMES:
			e->names = opt_split(optarg, 0, &e->nnames);
			e->impl.have_names = 1;
			break;
		case OPT_MAP:
		case OPT_UNIT: {
			char **list = c == OPT_MAP ? &e->impl.maps : &e->impl.units;
			size_t old = *list ? strlen(*list) : 0;

			*list = xrealloc(*list, old + strlen(optarg) + 2);
			if (old)
				(*list)[old++] = ',';
			strcpy(*list + old, optarg);
			break;
		}
		case 'p':
			if (erk_whole(optarg, strlen(optarg), 1, 17, &v) != 0)
				erk_usage("-p: precision must be 1 to 17 "
				    "significant digits: '%s'", optarg);
			e->impl.prec = (int)v;
			break;
		case 'k':
			e->impl.keep_going = 1;
			break;
		case OPT_REPLACE:
			e->impl.replace = 1;
			break;
		case OPT_PROGRESS:
			progress_mode = PROGRESS_ON;
			break;
		case OPT_NO_PROGRESS:
			progress_mode = PROGRESS_OFF;
			break;
		case '?':
			bad_option(lo, argv[optind - 1]);
		default:
			if (c >= OPT_PARAM && c < OPT_PARAM + (int)sp->npar) {
				struct erk_param *p = &sp->par[c - OPT_PARAM];
				char oname[64];

				snprintf(oname, sizeof(oname), "--%s", p->name);
				p->value = erk_parse_option_number(oname,
				    optarg);
				p->optset = 1;
				p->arg = optarg;
			} else if (sp->opt == NULL || sp->opt(c, optarg))
				erk_usage("unknown option");
		}
	}
	e->argi = optind;
	apply_lists(e);
}

/* --unit and --map: NAME=VALUE lists naming the program's quantities. */
static void
apply_lists(struct erk *e)
{
	char *list, *item, *eq, buf[512];
	struct erk_param *p;
	double scale;
	int k, r;
	size_t i;

	for (k = 0; k < 2; k++) {
		list = k == 0 ? e->impl.maps : e->impl.units;
		if (list == NULL)
			continue;
		while ((item = opt_item(&list, OPT_SKIP_EMPTY)) != NULL) {
			eq = strchr(item, '=');
			if (eq == NULL || eq == item || eq[1] == '\0')
				erk_usage("%s: expected NAME=%s, got '%s'",
				    k ? "--unit" : "--map", k ? "UNIT" : "COLUMN",
				    item);
			p = find_param(&e->impl.spec, item, (size_t)(eq - item));
			if (p == NULL) {
				int n = 0;

				buf[0] = '\0';
				for (i = 0; i < e->impl.spec.npar && n < 400; i++)
					n = (int)list_add(buf, sizeof(buf),
					    (size_t)n, i == 0,
					    e->impl.spec.par[i].name);
				const char *pn[MAXOPTS], *near;

				for (i = 0; i < e->impl.spec.npar && i < MAXOPTS;
				    i++)
					pn[i] = e->impl.spec.par[i].name;
				near = nearest_name(item, (size_t)(eq - item),
				    pn, i);
				erk_usage("%s: %s has no quantity '%.*s' (it "
				    "has %s)%s%s%s", k ? "--unit" : "--map",
				    e->impl.spec.name, (int)(eq - item), item, buf,
				    near ? "; did you mean " : "",
				    near ? near : "", near ? "?" : "");
			}
			if (k == 0) {
				p->colname = eq + 1;
				continue;
			}
			r = unit_scale(p->dim, eq + 1, &scale);
			if (r < 0)
				erk_usage("--unit: %s '%s' for %s, which is in "
				    "%s; known: %s", r == -1 ? "unknown unit" :
				    "a unit of another kind", eq + 1, p->name,
				    dim_unit(p->dim),
				    dim_units(p->dim, buf, sizeof(buf)));
			p->scale = scale;
		}
	}
	for (i = 0; i < e->impl.spec.npar; i++) {
		p = &e->impl.spec.par[i];
		if (p->optset) {
			p->value *= p->scale;
			check_value(p);
		}
	}
}

/* stdio output (--help) must reach its destination too */
static int
close_stdout(void)
{
	if (fflush(stdout) != 0 || ferror(stdout) || fclose(stdout) != 0) {
		fprintf(stderr, "%s: write error: %s\n", progname,
		    strerror(errno));
		return 1;
	}
	return 0;
}

/* An option's value obeys the same rules as the column's would. */
static void
check_value(const struct erk_param *p)
{
	char q[96];
	double x = p->value;

	erk_quote(q, sizeof(q), p->arg, strlen(p->arg));
	if (!(p->flags & PAR_NONFINITE) && !isfinite(x))
		erk_usage("--%s: not a finite number: %s", p->name, q);
	if ((p->flags & PAR_POSITIVE) && !(x > 0))
		erk_usage("--%s: must be > 0: %s", p->name, q);
	if ((p->flags & PAR_NONNEG) && !(x >= 0))
		erk_usage("--%s: must be >= 0: %s", p->name, q);
}

/* getopt_long said '?': tell an unknown option from a missing value. */
static void
bad_option(const struct option *lo, const char *arg)
{
	const struct option *lo0 = lo;
	const char *near;
	size_t n;

	if (arg != NULL && strncmp(arg, "--", 2) == 0) {
		arg += 2;
		n = strcspn(arg, "=");
		for (; lo->name; lo++)
			if (strlen(lo->name) == n &&
			    strncmp(lo->name, arg, n) == 0)
				erk_usage("option --%s %s", lo->name,
				    lo->has_arg ? "needs a value" :
				    "takes no value");
		near = option_near(lo0, arg, n);
		if (near)
			erk_usage("unknown option --%.*s; did you mean --%s?",
			    (int)n, arg, near);
		erk_usage("unknown or ambiguous option --%.*s", (int)n, arg);
	}
	if (optopt > 0 && optopt < 256 && strchr("dp", optopt))
		erk_usage("option -%c needs a value", optopt);
	if (optopt > 0 && optopt < 256)
		erk_usage("unknown option -%c", optopt);
	erk_usage("unknown option '%s'", arg ? arg : "");
}

/* the option name nearest to the n bytes at s, or NULL */
static const char *
option_near(const struct option *lo, const char *s, size_t n)
{
	const char *names[MAXOPTS];
	size_t k = 0;

	for (; lo->name && k < MAXOPTS; lo++)
		if (lo->name[0] != '\001')
			names[k++] = lo->name;
	return nearest_name(s, n, names, k);
}

static struct erk_param *
find_param(const struct erk_spec *spec, const char *name, size_t n)
{
	size_t i;

	for (i = 0; i < spec->npar; i++)
		if (strlen(spec->par[i].name) == n &&
		    memcmp(spec->par[i].name, name, n) == 0)
			return &spec->par[i];
	return NULL;
}

static void
help(const struct erk_spec *spec)
{
	size_t i, nopt;
	char opt[40];

	printf("%s\n", spec->synopsis);
	if (spec->about)
		printf("\n%s\n", spec->about);
	if (spec->options)
		printf("\nOptions:\n%s", spec->options);
	for (i = 0, nopt = 0; i < spec->npar; i++)
		nopt += !(spec->par[i].flags & PAR_NOOPTION);
	if (spec->npar > 0 && nopt > 0)
		printf("\nQuantities: each from the column of that name, or "
		    "from --NAME VALUE\nfor every record (never both); units "
		    "as shown unless --unit says:\n");
	else if (spec->npar > 0)
		printf("\nQuantities: each from the column of that name; "
		    "units as shown unless\n--unit says:\n");
	for (i = 0; i < spec->npar; i++) {
		const struct erk_param *p = &spec->par[i];

		if (p->flags & PAR_NOOPTION)
			snprintf(opt, sizeof(opt), "%s (column)", p->name);
		else
			snprintf(opt, sizeof(opt), "--%s X", p->name);
		printf("  %-20s  %s (%s)\n", opt, p->help, dim_unit(p->dim));
	}
	printf("\n%s\nSee %s(1) and erkit(7).\n", common_help, spec->name);
}


int
erk_param_add(struct erk_param *par, size_t *npar, size_t max,
    const char *name, int flags, const char *help)
{
	size_t i;

	for (i = 0; i < *npar; i++)
		if (strcmp(par[i].name, name) == 0) {
			par[i].flags |= flags;
			return (int)i;
		}
	if (*npar == max)
		die("too many quantities");
	memset(&par[*npar], 0, sizeof(par[0]));
	par[*npar].name = name;
	par[*npar].dim = dim_of_name(name);
	par[*npar].flags = flags | PAR_USED;
	par[*npar].def = NAN;
	par[*npar].help = help;
	return (int)(*npar)++;
}
