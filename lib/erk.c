/*
 * The shared front end of the erkit programs: options, parameters, the
 * record loop, errors.  See erk.h for the shape of a program.
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "deriv.h"
#include "erk.h"
#include "num.h"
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

static struct erk *current;	/* for the exit paths' flush */
static double insize;		/* bytes of a regular file on stdin, or 0 */
static volatile sig_atomic_t stop_signal;	/* a SIGTERM etc. to obey */
/* option tables: static, so the exit paths inside getopt's loop leak nothing */
#define MAXOPTS 128
static struct option optbuf[MAXOPTS];
static char shortbuf[64];

static void	help(const struct erk_spec *);
static void	flush_current(void);
static void	write_failed(int);
static void	apply_lists(struct erk *);
static struct erk_param *find_param(const struct erk_spec *, const char *,
		    size_t);
static char	**split_names(const char *, size_t *);
static int	read_header(struct erk *);
static void	resolve(struct erk *);
static void	write_header(struct erk *);
static void	write_record(struct erk *, int);
static void	bad_record(struct erk *, const char *);
static int	same_format(const struct erk *);
static void	on_stop(int);
static void	catch_stops(int);
static void	obey_stop(struct erk *);
static int	fill_window(struct erk *);
static void	bytes_append(char **, size_t *, size_t *, const char *,
		    size_t);
static int	parse_param(const struct rec_reader *, const struct erk_param *,
		    double *, char *, size_t);
static void	bad_option(const struct option *, const char *)
		    __attribute__((noreturn));
static const char *option_near(const struct option *, const char *, size_t);
static const char *column_list(const struct erk *, char *, size_t);
static void	check_value(const struct erk_param *);
static int	close_stdout(void);
static void	check_results(struct erk *);
static size_t	utf8_len(const unsigned char *, size_t);
static void	start_progress(void);
static void	show_progress(const struct erk *);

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
	long v;

	if (erk_whole(arg, strlen(arg), lo, hi, &v) != 0)
		erk_usage("%s: a whole number from %ld to %ld, not '%s'", opt,
		    lo, hi, arg);
	return v;
}

void
erk_init(struct erk *e, const struct erk_spec *spec, int argc, char **argv)
{
	struct option *lo;
	size_t nprog = 0, i, n;
	char *so;
	long v;
	int c;

	memset(e, 0, sizeof(*e));
	e->spec = spec;
	progname = spec->name;
	/* a closed pipe downstream ends us quietly, whatever we inherited */
	signal(SIGPIPE, SIG_DFL);

	while (spec->longopts && spec->longopts[nprog].name)
		nprog++;
	n = NCOMMON + spec->npar + nprog + 1;
	if (n > MAXOPTS || (spec->shortopts && strlen(spec->shortopts) >
	    sizeof(shortbuf) - 8))
		die("too many options (internal limit)");
	lo = optbuf;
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
	so = shortbuf;
	strcpy(so, "hd:p:k");
	if (spec->shortopts)
		strcat(so, spec->shortopts);

	opterr = 0;	/* our messages name the option and say what to try */
	while ((c = getopt_long(argc, argv, so, lo, NULL)) != -1) {
		switch (c) {
		case 'h':
			help(spec);
			exit(close_stdout());
		case OPT_VERSION:
			printf("%s (erkit) %s\n", spec->name, ERKIT_VERSION);
			exit(close_stdout());
		case OPT_CSV:
			e->ifmt = REC_CSV;
			break;
		case OPT_TSV:
			e->ifmt = REC_TSV;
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
			e->ifmt = REC_CSV;
			e->delim = *optarg;
			break;
		case OPT_OCSV:
			e->ofmt = REC_CSV;
			break;
		case OPT_OTSV:
			e->ofmt = REC_TSV;
			break;
		case OPT_NAMES:
			e->names = split_names(optarg, &e->nnames);
			e->have_names = 1;
			break;
		case OPT_MAP:
		case OPT_UNIT: {
			char **list = c == OPT_MAP ? &e->maps : &e->units;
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
			e->prec = (int)v;
			break;
		case 'k':
			e->keep_going = 1;
			break;
		case OPT_REPLACE:
			e->replace = 1;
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
			if (c >= OPT_PARAM && c < OPT_PARAM + (int)spec->npar) {
				struct erk_param *p = &spec->par[c - OPT_PARAM];
				char oname[64];

				snprintf(oname, sizeof(oname), "--%s", p->name);
				p->value = erk_parse_option_number(oname,
				    optarg);
				p->optset = 1;
				p->arg = optarg;
			} else if (spec->opt == NULL || spec->opt(c, optarg))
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
	char *list, *item, *eq, *save = NULL, buf[512];
	struct erk_param *p;
	double scale;
	int k, r;
	size_t i;

	for (k = 0; k < 2; k++) {
		list = k == 0 ? e->maps : e->units;
		if (list == NULL)
			continue;
		for (item = strtok_r(list, ",", &save); item;
		    item = strtok_r(NULL, ",", &save)) {
			eq = strchr(item, '=');
			if (eq == NULL || eq == item || eq[1] == '\0')
				erk_usage("%s: expected NAME=%s, got '%s'",
				    k ? "--unit" : "--map", k ? "UNIT" : "COLUMN",
				    item);
			p = find_param(e->spec, item, (size_t)(eq - item));
			if (p == NULL) {
				int n = 0;

				buf[0] = '\0';
				for (i = 0; i < e->spec->npar && n < 400; i++)
					n = (int)list_add(buf, sizeof(buf),
					    (size_t)n, i == 0,
					    e->spec->par[i].name);
				const char *pn[MAXOPTS], *near;

				for (i = 0; i < e->spec->npar && i < MAXOPTS;
				    i++)
					pn[i] = e->spec->par[i].name;
				near = nearest_name(item, (size_t)(eq - item),
				    pn, i);
				erk_usage("%s: %s has no quantity '%.*s' (it "
				    "has %s)%s%s%s", k ? "--unit" : "--map",
				    e->spec->name, (int)(eq - item), item, buf,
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
	for (i = 0; i < e->spec->npar; i++) {
		p = &e->spec->par[i];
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

static char **
split_names(const char *s, size_t *n)
{
	char **v = NULL;
	const char *p = s, *c;
	size_t k = 0;

	for (;;) {
		c = strchr(p, ',');
		v = xrealloc(v, (k + 1) * sizeof(*v));
		v[k] = xmalloc(c ? (size_t)(c - p) + 1 : strlen(p) + 1);
		memcpy(v[k], p, c ? (size_t)(c - p) : strlen(p) + 1);
		if (c)
			v[k][c - p] = '\0';
		k++;
		if (!c)
			break;
		p = c + 1;
	}
	*n = k;
	return v;
}

static void
help(const struct erk_spec *spec)
{
	size_t i;
	char opt[40];

	printf("%s\n", spec->synopsis);
	if (spec->about)
		printf("\n%s\n", spec->about);
	if (spec->options)
		printf("\nOptions:\n%s", spec->options);
	if (spec->npar > 0)
		printf("\nQuantities: each from the column of that name, or "
		    "from --NAME VALUE\nfor every record (never both); units "
		    "as shown unless --unit says:\n");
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

static void
flush_current(void)
{
	if (current)
		rec_flush(&current->out);
}

/* A closed pipe is the reader's choice, not an error; anything else is. */
static void
write_failed(int err)
{
	if (err == EPIPE)
		_exit(1);
	fprintf(stderr, "%s: write error: %s\n", progname, strerror(err));
	_exit(1);
}

static int
same_format(const struct erk *e)
{
	return e->out.fmt == e->in.fmt &&
	    (e->in.fmt == REC_TSV || e->out.delim == e->in.delim);
}

/*
 * A record filter stopped by SIGTERM, SIGINT or SIGHUP finishes writing
 * the records it has made and ends at a record boundary, so a reader
 * downstream never sees half a record; then it dies of the same signal.
 */
static void
on_stop(int sig)
{
	stop_signal = sig;
}

static void
catch_stops(int on)
{
	static const int sigs[] = { SIGTERM, SIGINT, SIGHUP };
	struct sigaction sa, old;
	size_t i;

	for (i = 0; i < sizeof(sigs) / sizeof(sigs[0]); i++) {
		memset(&sa, 0, sizeof(sa));
		sigemptyset(&sa.sa_mask);
		sa.sa_handler = on ? on_stop : SIG_DFL;
		sa.sa_flags = SA_RESTART;
		if (sigaction(sigs[i], NULL, &old) == 0 &&
		    old.sa_handler == SIG_IGN)
			continue;	/* nohup and the like: leave it */
		sigaction(sigs[i], &sa, NULL);
	}
}

static void
obey_stop(struct erk *e)
{
	int sig = stop_signal;

	if (sig == 0)
		return;
	rec_flush(&e->out);
	catch_stops(0);
	raise(sig);
	_exit(128 + sig);
}

/*
 * Read up to the header and find each quantity's column.  Returns 0 on
 * empty input (then there is nothing to write, not even a header).
 */
int
erk_open(struct erk *e)
{
	size_t i;

	current = e;
	die_hook = flush_current;
	rec_write_failed = write_failed;
	rec_reader_init(&e->in, STDIN_FILENO, e->ifmt, e->delim);
	rec_writer_init(&e->out, STDOUT_FILENO, REC_CSV, ',');
	e->out.prec = e->prec;
	for (i = 0; i < e->spec->npar; i++) {
		struct erk_param *p = &e->spec->par[i];

		if (p->optset && !(p->flags & PAR_USED))
			erk_usage("--%s is not used in this mode", p->name);
	}
	e->nslot = 2 * (size_t)e->win + 2;
	e->ring = xmalloc(e->nslot * sizeof(*e->ring));
	memset(e->ring, 0, e->nslot * sizeof(*e->ring));
	e->cur = -1;
	e->cr = &e->in;
	if (!e->readonly)
		catch_stops(1);
	if (!read_header(e))
		return 0;
	resolve(e);
	if (e->readonly)
		e->opened = 1;
	start_progress();
	return 1;
}

/* The record loop's meter: records, and the share of a file read. */
static void
start_progress(void)
{
	struct stat st;

	insize = fstat(STDIN_FILENO, &st) == 0 && S_ISREG(st.st_mode) &&
	    st.st_size > 0 ? (double)st.st_size : 0;
	progress_start("reading", "records", 0);
}

static void
show_progress(const struct erk *e)
{
	off_t pos;

	pos = insize > 0 ? lseek(STDIN_FILENO, 0, SEEK_CUR) : -1;
	progress_update((double)e->nrec, pos >= 0 ? (double)pos / insize :
	    -1);
}

void
erk_window(struct erk *e, int k)
{
	e->win = k > 0 ? k : 0;
}

/*
 * No input at all (a grid of model values, a generated motion): only the
 * writer, in CSV or what --otsv/--ocsv says; then erk_columns and erk_row.
 */
void
erk_no_input(struct erk *e)
{
	size_t i;

	for (i = 0; i < e->spec->npar; i++)
		if (e->spec->par[i].optset &&
		    !(e->spec->par[i].flags & PAR_USED))
			erk_usage("--%s is not used in this mode",
			    e->spec->par[i].name);
	current = e;
	die_hook = flush_current;
	rec_write_failed = write_failed;
	rec_reader_init(&e->in, STDIN_FILENO, REC_CSV, ',');
	rec_writer_init(&e->out, STDOUT_FILENO, e->ofmt ? e->ofmt : REC_CSV,
	    e->ofmt == REC_TSV ? '\t' : ',');
	e->out.prec = e->prec;
	e->nslot = 0;
	e->ring = NULL;
	e->cr = &e->in;
	e->nopass = 1;
	e->opened = 1;
}

/* The text of quantity p's column in the current record (labels, groups). */
const char *
erk_text(const struct erk *e, const struct erk_param *p, size_t *len)
{
	if (p->col < 0 || e->cr->nf != e->nnames) {
		*len = 0;
		return "";
	}
	*len = e->cr->f[p->col].vlen;
	return e->cr->f[p->col].v;
}

/*
 * The result columns, appended after the input's (a NULL name: a column
 * left out in this run, whose cells are ignored), and the header line.
 */
void
erk_columns(struct erk *e, const char *const *outnames, size_t nout)
{
	size_t i, j;

	int status = e->keep_going && !e->readonly;

	if (e->readonly)	/* rows made after reading (summaries) */
		e->nopass = 1;
	e->nout = nout + (status ? 1 : 0);
	e->onames = xmalloc((e->nout + 1) * sizeof(*e->onames));
	for (i = 0; i < nout; i++)
		e->onames[i] = outnames[i];
	if (status)
		e->onames[nout] = "status";
	e->cells = xmalloc((e->nout + 1) * sizeof(*e->cells));
	e->orepl = xmalloc((e->nout + 1) * sizeof(*e->orepl));
	e->irepl = xmalloc((e->nnames + 1) * sizeof(*e->irepl));
	for (j = 0; j < e->nnames; j++)
		e->irepl[j] = -1;
	for (i = 0; i < e->nout; i++) {
		e->orepl[i] = -1;
		for (j = 0; e->onames[i] && j < e->nnames && !e->nopass; j++) {
			if (strcmp(e->names[j], e->onames[i]) != 0)
				continue;
			if (!e->replace)
				die("column %s is already in the input (use "
				    "--replace to overwrite it)", e->onames[i]);
			if (e->orepl[i] < 0) {
				e->orepl[i] = (int)j;
				e->irepl[j] = (int)i;
			}
		}
	}
	write_header(e);
	e->opened = 1;
}

/*
 * Pass comments and blank lines through until the header (or, with
 * --names, the first record, which stays in the reader for erk_next).
 * Returns 0 on empty input.
 */
static int
read_header(struct erk *e)
{
	int k;
	size_t i;

	for (;;) {
		k = rec_read(&e->in);
		if (k == REC_EOF)
			return 0;
		if (k == REC_COMMENT || k == REC_BLANK) {
			if (!e->readonly) {
				rec_put(&e->out, e->in.raw, e->in.rawlen);
				rec_eol(&e->out);
			}
			continue;
		}
		break;
	}
	e->out.fmt = e->ofmt ? e->ofmt : e->in.fmt;
	e->out.delim = e->ofmt == REC_CSV ? ',' : e->in.delim;
	if (e->have_names) {
		e->held = k;	/* the first record: erk_next takes it */
		return 1;
	}
	if (k == REC_ERROR) {
		rec_flush(&e->out);
		die("line %ld: %s", e->in.line, e->in.err);
	}
	e->names = xmalloc((e->in.nf + 1) * sizeof(*e->names));
	e->nnames = e->in.nf;
	for (i = 0; i < e->in.nf; i++) {
		e->names[i] = xmalloc(e->in.f[i].vlen + 1);
		memcpy(e->names[i], e->in.f[i].v, e->in.f[i].vlen);
		e->names[i][e->in.f[i].vlen] = '\0';
	}
	return 1;
}

/* "a, b, c": the input's columns, for messages */
static const char *
column_list(const struct erk *e, char *buf, size_t size)
{
	size_t i, n = 0;

	buf[0] = '\0';
	for (i = 0; i < e->nnames && n + 80 < size; i++)
		n = list_add(buf, size, n, i == 0, e->names[i]);
	if (i < e->nnames)
		snprintf(buf + n, size - n, ", ...");
	return buf;
}

/*
 * The one missing-column message: what is missing (fmt), the columns
 * there are, and the nearest column to one of the names wanted (a
 * comma-separated list) when only case or a letter differs.
 */
void
erk_missing(const struct erk *e, const char *want, const char *fmt, ...)
{
	char head[512], have[1024], hint[256];
	const char *w, *c, *near = NULL;
	va_list ap;
	size_t n;

	va_start(ap, fmt);
	vsnprintf(head, sizeof(head), fmt, ap);
	va_end(ap);
	hint[0] = '\0';
	for (w = want; w && *w && near == NULL; w = *c ? c + 1 : c) {
		c = w + strcspn(w, ",");
		n = (size_t)(c - w);
		near = nearest_name(w, n, (const char *const *)e->names,
		    e->nnames);
		if (near && strchr(want, ','))
			snprintf(hint, sizeof(hint), "; did you mean %s for "
			    "%.*s?", near, (int)n, w);
		else if (near)
			snprintf(hint, sizeof(hint), "; did you mean %s?",
			    near);
	}
	if (e->nnames == 0)
		die("%s; the input has no columns", head);
	die("%s; the columns are: %s%s", head, column_list(e, have,
	    sizeof(have)), hint);
}

/* Find each quantity's column. */
static void
resolve(struct erk *e)
{
	size_t i, j;
	int col;

	for (i = 0; i < e->spec->npar; i++) {
		struct erk_param *p = &e->spec->par[i];

		if (!(p->flags & PAR_USED))
			continue;
		col = -1;
		for (j = 0; j < e->nnames; j++) {
			if (strcmp(e->names[j], p->colname) != 0)
				continue;
			if (col >= 0)
				die("column %s appears twice in the header "
				    "(fields %d and %zu)", p->colname, col + 1,
				    j + 1);
			col = (int)j;
		}
		if (col >= 0 && p->optset)
			erk_usage("%s is given both as column '%s' and as "
			    "option --%s", p->name, p->colname, p->name);
		if (col < 0 && !p->optset && (p->flags & PAR_REQUIRED)) {
			if (p->flags & PAR_NOOPTION)
				erk_missing(e, p->colname, "missing column %s",
				    p->colname);
			erk_missing(e, p->colname, "missing column %s (or "
			    "option --%s)", p->colname, p->name);
		}
		p->col = col;
	}
}

static void
write_header(struct erk *e)
{
	size_t i;
	int first;

	if (e->nopass) {
		/* results only */
	} else if (e->have_names || !same_format(e)) {
		for (i = 0; i < e->nnames; i++) {
			if (i > 0)
				rec_sep(&e->out);
			rec_put_field(&e->out, e->names[i],
			    strlen(e->names[i]));
		}
	} else
		rec_put(&e->out, e->in.raw, e->in.rawlen);
	for (i = 0, first = 1; i < e->nout; i++) {
		if (e->orepl[i] >= 0 || e->onames[i] == NULL)
			continue;
		if (!first || (!e->nopass && e->nnames > 0))
			rec_sep(&e->out);
		first = 0;
		rec_put_field(&e->out, e->onames[i], strlen(e->onames[i]));
	}
	rec_eol(&e->out);
}

/* Read ahead until the window around the next record is full. */
static int
fill_window(struct erk *e)
{
	struct erk_slot *sl;
	int k;

	while (!e->eof && e->head <= e->cur + e->win) {
		if (e->held) {	/* read while looking for a header */
			k = e->held;
			e->held = 0;
		} else
			k = rec_read(&e->in);
		if (k == REC_EOF) {
			e->eof = 1;
			break;
		}
		if (k == REC_COMMENT || k == REC_BLANK) {
			if (!e->readonly) {
				bytes_append(&e->pend, &e->pendlen,
				    &e->pendcap, e->in.raw, e->in.rawlen);
				bytes_append(&e->pend, &e->pendlen,
				    &e->pendcap, "\n", 1);
			}
			continue;
		}
		sl = &e->ring[(size_t)e->head % e->nslot];
		rec_swap(&e->in, &sl->r);
		sl->kind = k;
		/* the waiting lines go out just before this record */
		{
			char *t = sl->pre;
			size_t tc = sl->precap;

			sl->pre = e->pend;
			sl->prelen = e->pendlen;
			sl->precap = e->pendcap;
			e->pend = t;
			e->pendcap = tc;
			e->pendlen = 0;
		}
		e->head++;
	}
	return e->cur < e->head;
}

static void
bytes_append(char **b, size_t *len, size_t *cap, const char *s, size_t n)
{
	if (n == 0)
		return;	/* s may be NULL then */
	if (*len + n > *cap) {
		*cap = grow(*cap, *len + n, 256);
		*b = xrealloc(*b, *cap);
	}
	memcpy(*b + *len, s, n);
	*len += n;
}

int
erk_next(struct erk *e)
{
	struct erk_slot *sl;
	char msg[128];
	size_t i;

	if (!e->opened)
		return 0;
	for (;;) {
		obey_stop(e);
		e->rowsout = 0;
		e->cur++;
		if (!fill_window(e)) {
			progress_count((double)e->nrec, insize > 0 ? 1 : -1);
			progress_done();
			/* comments and blank lines after the last record */
			rec_put(&e->out, e->pend, e->pendlen);
			e->pendlen = 0;
			rec_flush(&e->out);
			obey_stop(e);
			catch_stops(0);	/* what follows may take long */
			return 0;
		}
		sl = &e->ring[(size_t)e->cur % e->nslot];
		e->cr = &sl->r;
		if (sl->prelen > 0) {
			rec_put(&e->out, sl->pre, sl->prelen);
			sl->prelen = 0;
		}
		e->nrec++;
		if ((e->nrec & 1023) == 0)
			show_progress(e);
		e->failed = 0;
		for (i = 0; i < e->nout; i++)
			e->cells[i].kind = CELL_EMPTY;
		if (sl->kind == REC_ERROR) {
			bad_record(e, e->cr->err);
			continue;
		}
		if (e->cr->nf != e->nnames) {
			snprintf(msg, sizeof(msg), "%zu field%s, but %s %zu",
			    e->cr->nf, e->cr->nf == 1 ? "" : "s",
			    e->have_names ? "--names gives" : "the header has",
			    e->nnames);
			bad_record(e, msg);
			continue;
		}
		return 1;
	}
}

/* A record the program never sees: malformed, or of the wrong width. */
static void
bad_record(struct erk *e, const char *why)
{
	e->failed = 1;
	snprintf(e->msg, sizeof(e->msg), "%s", why);
	if (!e->keep_going) {
		rec_flush(&e->out);
		die("line %ld: %s", e->cr->line, why);
	}
	e->nbad++;
	if (e->readonly)
		warnx("line %ld: %s (skipped)", e->cr->line, why);
	else
		write_record(e, 1);
}

int
erk_have(const struct erk_param *p)
{
	return p->col >= 0 || p->optset;
}

/*
 * Quantity p of record r in canonical units, checked against p's flags.
 * Returns 0, or -1 with the reason in msg.
 */
static int
parse_param(const struct rec_reader *r, const struct erk_param *p, double *x,
    char *msg, size_t size)
{
	const struct rec_field *f = &r->f[p->col];
	const char *why = NULL;
	char q[96];
	int k;

	k = num_parse(f->v, f->vlen, x);
	if (k == NUM_EMPTY) {
		snprintf(msg, size, "missing value");
		return -1;
	}
	if (k == NUM_OK) {
		*x *= p->scale;
		if (!(p->flags & PAR_NONFINITE) && !isfinite(*x))
			why = "not a finite number";
		else if ((p->flags & PAR_POSITIVE) && !(*x > 0))
			why = "must be > 0";
		else if ((p->flags & PAR_NONNEG) && !(*x >= 0))
			why = "must be >= 0";
		else
			return 0;
	} else
		why = k == NUM_RANGE ? "out of range" : "not a number";
	erk_quote(q, sizeof(q), f->v, f->vlen);
	snprintf(msg, size, "%s: %s", why, q);
	return -1;
}

double
erk_get(struct erk *e, struct erk_param *p)
{
	char msg[160];
	double x;

	if (e->failed)
		return NAN;
	if (p->col < 0)
		return p->value;
	if (parse_param(e->cr, p, &x, msg, sizeof(msg)) != 0) {
		erk_fail(e, p, "%s", msg);
		return NAN;
	}
	return x;
}

int
erk_get_rel(struct erk *e, struct erk_param *p, int j, double *x)
{
	const struct erk_slot *sl;
	char msg[160];
	long n = e->cur + j;

	if (j < -e->win || j > e->win || n < 0 || n >= e->head)
		return -1;
	if (p->col < 0) {
		*x = p->value;
		return 0;
	}
	sl = &e->ring[(size_t)n % e->nslot];
	if (sl->kind != REC_DATA || sl->r.nf != e->nnames)
		return -1;
	return parse_param(&sl->r, p, x, msg, sizeof(msg));
}

double
erk_velocity(struct erk *e, struct erk_param *tp, struct erk_param *xp,
    int w)
{
	double t[2 * 64 + 1], x[2 * 64 + 1], tj, xj, v;
	size_t n = 1, lo = 64, hi = 64;
	int j;

	if (w < 1 || w > e->win || w > 64)
		die("internal error: velocity window %d outside the record "
		    "window %d", w, e->win);
	t[64] = erk_get(e, tp);	/* the current record's own errors first */
	x[64] = erk_get(e, xp);
	if (e->failed)
		return NAN;
	/*
	 * Outwards from the record, as long as time increases: records of
	 * separate tests joined end to end (t starting again) stay apart.
	 */
	for (j = 1; j <= w; j++) {
		if (erk_get_rel(e, tp, j, &tj) != 0 ||
		    erk_get_rel(e, xp, j, &xj) != 0 || !(tj > t[hi]))
			break;
		hi++;
		t[hi] = tj;
		x[hi] = xj;
	}
	for (j = 1; j <= w; j++) {
		if (erk_get_rel(e, tp, -j, &tj) != 0 ||
		    erk_get_rel(e, xp, -j, &xj) != 0 || !(tj < t[lo]))
			break;
		lo--;
		t[lo] = tj;
		x[lo] = xj;
	}
	n = hi - lo + 1;
	v = deriv_slope(t + lo, x + lo, n);
	if (isnan(v))
		erk_fail(e, NULL, "cannot derive a velocity: %zu good "
		    "sample%s within %d record%s of increasing time", n,
		    n == 1 ? "" : "s", w, w == 1 ? "" : "s");
	return v;
}

void
erk_fail(struct erk *e, const struct erk_param *p, const char *fmt, ...)
{
	va_list ap;
	int n = 0;

	if (e->failed)
		return;	/* the first reason is the one to fix */
	e->failed = 1;
	e->failcol = p != NULL;
	if (p)
		n = snprintf(e->msg, sizeof(e->msg), "column %s: ",
		    p->colname);
	va_start(ap, fmt);
	vsnprintf(e->msg + n, sizeof(e->msg) - (size_t)n, fmt, ap);
	va_end(ap);
}

int
erk_failed(const struct erk *e)
{
	return e->failed;
}

/* the input line where the current record starts */
long
erk_line(const struct erk *e)
{
	return e->cr->line;
}

void
erk_num(struct erk *e, size_t i, double x)
{
	e->cells[i].kind = CELL_NUM;
	e->cells[i].x = x;
}

/* A count: a whole number, never rounded by -p. */
void
erk_count(struct erk *e, size_t i, double n)
{
	e->cells[i].kind = CELL_COUNT;
	e->cells[i].x = n;
}

/* A number, or an empty field where the value is not defined (NaN). */
void
erk_num_or_empty(struct erk *e, size_t i, double x)
{
	e->cells[i].kind = isnan(x) ? CELL_EMPTY : CELL_NUM;
	e->cells[i].x = x;
}

void
erk_str(struct erk *e, size_t i, const char *s)
{
	e->cells[i].kind = CELL_STR;
	e->cells[i].s = s;
}

static void
put_cell(struct erk *e, const struct erk_cell *c)
{
	if (c->kind == CELL_NUM)
		rec_put_num(&e->out, c->x);
	else if (c->kind == CELL_COUNT) {
		char b[32];

		snprintf(b, sizeof(b), "%.0f", c->x);
		rec_put(&e->out, b, strlen(b));
	}
	else if (c->kind == CELL_STR)
		rec_put_field(&e->out, c->s, strlen(c->s));
}

/*
 * The input fields (raw, re-encoded, or replaced), then the results.  A
 * malformed record (asis) goes out as it came, with empty results.
 */
static void
write_record(struct erk *e, int asis)
{
	const struct rec_reader *r = e->cr;
	size_t i;
	int same = same_format(e), plain = !asis;

	if (e->failed)
		for (i = 0; i < e->nout; i++)
			e->cells[i].kind = CELL_EMPTY;
	if (e->keep_going)
		erk_str(e, e->nout - 1, e->failed ? e->msg : "ok");
	for (i = 0; i < e->nout && plain; i++)
		plain = e->orepl[i] < 0;
	if (e->nopass) {	/* rows went out by erk_row; a bad one now */
		if (e->failed)
			erk_row(e);
		return;
	}
	if (asis)
		rec_put(&e->out, r->raw, r->rawlen);
	else if (plain)
		rec_write_fields(&e->out, r, same);
	else {
		for (i = 0; i < r->nf; i++) {
			if (i > 0)
				rec_sep(&e->out);
			if (e->irepl[i] >= 0)
				put_cell(e, &e->cells[e->irepl[i]]);
			else if (same)
				rec_put(&e->out, r->raw + r->f[i].roff,
				    r->f[i].rlen);
			else
				rec_put_field(&e->out, r->f[i].v,
				    r->f[i].vlen);
		}
	}
	for (i = 0; i < e->nout; i++) {
		if ((!asis && e->orepl[i] >= 0) || e->onames[i] == NULL)
			continue;
		rec_sep(&e->out);
		put_cell(e, &e->cells[i]);
	}
	rec_eol(&e->out);
}

/*
 * A row of results alone, for programs that set nopass (--profile and the
 * like): any number per record; erk_emit then writes only a bad record's.
 */
void
erk_row(struct erk *e)
{
	size_t i;

	int first = 1;

	if (e->keep_going && !e->readonly && !e->failed)
		erk_str(e, e->nout - 1, "ok");
	for (i = 0; i < e->nout; i++) {
		if (e->onames[i] == NULL)
			continue;
		if (!first)
			rec_sep(&e->out);
		first = 0;
		put_cell(e, &e->cells[i]);
	}
	rec_eol(&e->out);
}

/*
 * The current record with the results set so far, as one of several rows
 * it makes (erflow --profile): the input fields are repeated on each.
 */
void
erk_record_row(struct erk *e)
{
	write_record(e, 0);
	e->rowsout = 1;
}

/* A blank line: gnuplot's block separator. */
void
erk_blank(struct erk *e)
{
	rec_eol(&e->out);
}

/* A result that overflowed, or NaN, is an error, never a number. */
static void
check_results(struct erk *e)
{
	size_t i;
	double x;

	for (i = 0; i < e->nout; i++) {
		x = e->cells[i].x;
		if (e->cells[i].kind != CELL_NUM || e->onames[i] == NULL ||
		    isfinite(x))
			continue;
		if (isnan(x))
			erk_fail(e, NULL, "result %s not defined (nan)",
			    e->onames[i]);
		else
			erk_fail(e, NULL, "result %s out of range (%s)",
			    e->onames[i], x > 0 ? "inf" : "-inf");
		return;
	}
}

void
erk_emit(struct erk *e)
{
	if (!e->failed && !e->rowsout && !e->readonly)
		check_results(e);
	if (e->failed) {
		if (!e->keep_going) {
			rec_flush(&e->out);
			die("line %ld%s %s", e->cr->line, e->failcol ? "," : ":",
			    e->msg);
		}
		e->nbad++;
		if (e->readonly)
			warnx("line %ld%s %s (skipped)", e->cr->line,
			    e->failcol ? "," : ":", e->msg);
	} else if (e->rowsout)
		return;	/* its rows went out with erk_record_row */
	if (!e->readonly)
		write_record(e, 0);
}

int
erk_close(struct erk *e)
{
	size_t i;

	if (rec_flush(&e->out) != 0)
		return 1;
	if (e->nbad > 0)
		warnx("%ld bad record%s of %ld", e->nbad,
		    e->nbad == 1 ? "" : "s", e->nrec);
	rec_reader_free(&e->in);
	rec_writer_free(&e->out);
	for (i = 0; i < e->nslot; i++) {
		/* the slots hold only record buffers */
		free(e->ring[i].r.raw);
		free(e->ring[i].r.val);
		free(e->ring[i].r.f);
		free(e->ring[i].r.voff);
		free(e->ring[i].pre);
	}
	free(e->ring);
	free(e->pend);
	for (i = 0; i < e->nnames; i++)
		free(e->names[i]);
	free(e->names);
	free(e->onames);
	free(e->cells);
	free(e->orepl);
	free(e->irepl);
	free(e->maps);
	free(e->units);
	current = NULL;
	die_hook = NULL;
	return e->nbad > 0;
}

/*
 * The length of the valid UTF-8 character at s (at most n bytes), or 0
 * for a byte that does not start one (overlong forms, surrogates and
 * code points above U+10FFFF included).
 */
static size_t
utf8_len(const unsigned char *s, size_t n)
{
	size_t len, i;
	unsigned char lo = 0x80, hi = 0xbf;

	if (s[0] >= 0xc2 && s[0] <= 0xdf)
		len = 2;
	else if (s[0] >= 0xe0 && s[0] <= 0xef) {
		len = 3;
		if (s[0] == 0xe0)
			lo = 0xa0;
		else if (s[0] == 0xed)
			hi = 0x9f;
	} else if (s[0] >= 0xf0 && s[0] <= 0xf4) {
		len = 4;
		if (s[0] == 0xf0)
			lo = 0x90;
		else if (s[0] == 0xf4)
			hi = 0x8f;
	} else
		return 0;
	if (n < len || s[1] < lo || s[1] > hi)
		return 0;
	for (i = 2; i < len; i++)
		if (s[i] < 0x80 || s[i] > 0xbf)
			return 0;
	return len;
}

/*
 * A value for a message: quoted, control bytes and bytes that are not
 * UTF-8 escaped, long ones cut.
 */
void
erk_quote(char *buf, size_t size, const char *s, size_t n)
{
	size_t i, k, o = 0, lim = size > 12 ? size - 12 : 0;
	unsigned char c;

	buf[o++] = '"';
	for (i = 0; i < n && o < lim; i++) {
		c = (unsigned char)s[i];
		if (c == '"' || c == '\\') {
			buf[o++] = '\\';
			buf[o++] = (char)c;
		} else if (c < 0x20 || c == 0x7f || (c >= 0x80 &&
		    (k = utf8_len((const unsigned char *)s + i, n - i)) == 0))
			o += (size_t)snprintf(buf + o, size - o, "\\x%02x", c);
		else if (c >= 0x80) {	/* a whole UTF-8 character */
			memcpy(buf + o, s + i, k);
			o += k;
			i += k - 1;
		} else
			buf[o++] = (char)c;
	}
	if (i < n)
		o += (size_t)snprintf(buf + o, size - o, "...");
	snprintf(buf + o, size - o, "\"");
}

const char *
erk_prescan(int argc, char **argv, const char *shortopt, const char *longopt)
{
	size_t n = strlen(longopt);
	int i;

	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--") == 0)
			break;
		if (i + 1 < argc && (strcmp(argv[i], longopt) == 0 ||
		    (shortopt && strcmp(argv[i], shortopt) == 0)))
			return argv[i + 1];
		if (strncmp(argv[i], longopt, n) == 0 && argv[i][n] == '=')
			return argv[i] + n + 1;
		if (shortopt && strncmp(argv[i], shortopt, 2) == 0 &&
		    argv[i][2] != '\0' && argv[i][1] != '-')
			return argv[i] + 2;
	}
	return NULL;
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
