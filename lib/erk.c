/*
 * The record half of the front end: reading up to the header, finding
 * each quantity's column, the record loop with its window, pass-through
 * of every input byte, appended result columns, and the error rules of
 * DESIGN.md.  The options are in erk_opt.c; see erk.h for a program's
 * shape.
 */
#include <errno.h>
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

static struct erk *current;	/* for the exit paths' flush */
static double insize;		/* bytes of a regular file on stdin, or 0 */
static volatile sig_atomic_t stop_signal;	/* a SIGTERM etc. to obey */

static void	flush_current(void);
static void	write_failed(int);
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
static inline const char *param_check(const struct rec_field *,
		    const struct erk_param *, double *);
static void	param_msg(const struct rec_field *, const char *, char *,
		    size_t);
static int	parse_param(const struct rec_reader *, const struct erk_param *,
		    double *, char *, size_t);
static const char *column_list(const struct erk *, char *, size_t);
static void	check_results(struct erk *);
static size_t	utf8_len(const unsigned char *, size_t);
static void	start_progress(void);
static void	show_progress(const struct erk *);

static void
flush_current(void)
{
	if (current)
		rec_flush(&current->impl.out);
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
	return e->impl.out.fmt == e->impl.in.fmt &&
	    (e->impl.in.fmt == REC_TSV || e->impl.out.delim == e->impl.in.delim);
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
	rec_flush(&e->impl.out);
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
	rec_reader_init(&e->impl.in, STDIN_FILENO, e->impl.ifmt, e->impl.delim);
	rec_writer_init(&e->impl.out, STDOUT_FILENO, REC_CSV, ',');
	e->impl.out.prec = e->impl.prec;
	for (i = 0; i < e->impl.spec.npar; i++) {
		struct erk_param *p = &e->impl.spec.par[i];

		if (p->optset && !(p->flags & PAR_USED))
			erk_usage("--%s is not used in this mode", p->name);
	}
	e->impl.nslot = 2 * (size_t)e->impl.win + 2;
	e->impl.ring = xmalloc(e->impl.nslot * sizeof(*e->impl.ring));
	memset(e->impl.ring, 0, e->impl.nslot * sizeof(*e->impl.ring));
	e->impl.cur = -1;
	e->impl.cr = &e->impl.in;
	if (!e->readonly)
		catch_stops(1);
	if (!read_header(e))
		return 0;
	resolve(e);
	if (e->readonly)
		e->impl.opened = 1;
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
	e->impl.win = k > 0 ? k : 0;
}

/*
 * No input at all (a grid of model values, a generated motion): only the
 * writer, in CSV or what --otsv/--ocsv says; then erk_columns and erk_row.
 */
void
erk_no_input(struct erk *e)
{
	size_t i;

	for (i = 0; i < e->impl.spec.npar; i++)
		if (e->impl.spec.par[i].optset &&
		    !(e->impl.spec.par[i].flags & PAR_USED))
			erk_usage("--%s is not used in this mode",
			    e->impl.spec.par[i].name);
	current = e;
	die_hook = flush_current;
	rec_write_failed = write_failed;
	rec_reader_init(&e->impl.in, STDIN_FILENO, REC_CSV, ',');
	rec_writer_init(&e->impl.out, STDOUT_FILENO, e->impl.ofmt ?
	    e->impl.ofmt : REC_CSV, e->impl.ofmt == REC_TSV ? '\t' : ',');
	e->impl.out.prec = e->impl.prec;
	e->impl.nslot = 0;
	e->impl.ring = NULL;
	e->impl.cr = &e->impl.in;
	e->nopass = 1;
	e->impl.opened = 1;
}

/* The text of quantity p's column in the current record (labels, groups). */
const char *
erk_text(const struct erk *e, const struct erk_param *p, size_t *len)
{
	if (p->col < 0 || e->impl.cr->nf != e->nnames) {
		*len = 0;
		return "";
	}
	*len = e->impl.cr->f[p->col].vlen;
	return e->impl.cr->f[p->col].v;
}

/*
 * The result columns, appended after the input's (a NULL name: a column
 * left out in this run, whose cells are ignored), and the header line.
 */
void
erk_columns(struct erk *e, const char *const *outnames, size_t nout)
{
	size_t i, j;

	int status = e->impl.keep_going && !e->readonly;

	if (e->readonly)	/* rows made after reading (summaries) */
		e->nopass = 1;
	e->impl.nout = nout + (status ? 1 : 0);
	e->impl.onames = xmalloc((e->impl.nout + 1) * sizeof(*e->impl.onames));
	for (i = 0; i < nout; i++)
		e->impl.onames[i] = outnames[i];
	if (status)
		e->impl.onames[nout] = "status";
	e->impl.cells = xmalloc((e->impl.nout + 1) * sizeof(*e->impl.cells));
	e->impl.orepl = xmalloc((e->impl.nout + 1) * sizeof(*e->impl.orepl));
	e->impl.irepl = xmalloc((e->nnames + 1) * sizeof(*e->impl.irepl));
	for (j = 0; j < e->nnames; j++)
		e->impl.irepl[j] = -1;
	for (i = 0; i < e->impl.nout; i++) {
		e->impl.orepl[i] = -1;
		for (j = 0; e->impl.onames[i] && j < e->nnames && !e->nopass; j++) {
			if (strcmp(e->names[j], e->impl.onames[i]) != 0)
				continue;
			if (!e->impl.replace)
				die("column %s is already in the input (use "
				    "--replace to overwrite it)", e->impl.onames[i]);
			if (e->impl.orepl[i] < 0) {
				e->impl.orepl[i] = (int)j;
				e->impl.irepl[j] = (int)i;
			}
		}
	}
	/* for the record loop: the results that go out, in order */
	e->impl.olist = xmalloc((e->impl.nout + 1) * sizeof(*e->impl.olist));
	e->impl.nlist = 0;
	e->impl.anyrepl = 0;
	for (i = 0; i < e->impl.nout; i++) {
		if (e->impl.onames[i] != NULL)
			e->impl.olist[e->impl.nlist++] = i;
		if (e->impl.orepl[i] >= 0)
			e->impl.anyrepl = 1;
	}
	write_header(e);
	e->impl.opened = 1;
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
		k = rec_read(&e->impl.in);
		if (k == REC_EOF)
			return 0;
		if (k == REC_COMMENT || k == REC_BLANK) {
			if (!e->readonly) {
				rec_put(&e->impl.out, e->impl.in.raw, e->impl.in.rawlen);
				rec_eol(&e->impl.out);
			}
			continue;
		}
		break;
	}
	e->impl.out.fmt = e->impl.ofmt ? e->impl.ofmt : e->impl.in.fmt;
	e->impl.out.delim = e->impl.ofmt == REC_CSV ? ',' : e->impl.in.delim;
	if (e->impl.have_names) {
		e->impl.held = k;	/* the first record: erk_next takes it */
		return 1;
	}
	if (k == REC_ERROR) {
		rec_flush(&e->impl.out);
		die("line %ld: %s", e->impl.in.line, e->impl.in.err);
	}
	e->names = xmalloc((e->impl.in.nf + 1) * sizeof(*e->names));
	e->nnames = e->impl.in.nf;
	for (i = 0; i < e->impl.in.nf; i++) {
		e->names[i] = xmalloc(e->impl.in.f[i].vlen + 1);
		memcpy(e->names[i], e->impl.in.f[i].v, e->impl.in.f[i].vlen);
		e->names[i][e->impl.in.f[i].vlen] = '\0';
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

	for (i = 0; i < e->impl.spec.npar; i++) {
		struct erk_param *p = &e->impl.spec.par[i];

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
	} else if (e->impl.have_names || !same_format(e)) {
		for (i = 0; i < e->nnames; i++) {
			if (i > 0)
				rec_sep(&e->impl.out);
			rec_put_field(&e->impl.out, e->names[i],
			    strlen(e->names[i]));
		}
	} else
		rec_put(&e->impl.out, e->impl.in.raw, e->impl.in.rawlen);
	for (i = 0, first = 1; i < e->impl.nout; i++) {
		if (e->impl.orepl[i] >= 0 || e->impl.onames[i] == NULL)
			continue;
		if (!first || (!e->nopass && e->nnames > 0))
			rec_sep(&e->impl.out);
		first = 0;
		rec_put_field(&e->impl.out, e->impl.onames[i], strlen(e->impl.onames[i]));
	}
	rec_eol(&e->impl.out);
}

/* Read ahead until the window around the next record is full. */
static int
fill_window(struct erk *e)
{
	struct erk_slot *sl;
	int k;

	while (!e->impl.eof && e->impl.head <= e->impl.cur + e->impl.win) {
		if (e->impl.held) {	/* read while looking for a header */
			k = e->impl.held;
			e->impl.held = 0;
		} else
			k = rec_read(&e->impl.in);
		if (k == REC_EOF) {
			e->impl.eof = 1;
			break;
		}
		if (k == REC_COMMENT || k == REC_BLANK) {
			if (!e->readonly) {
				bytes_append(&e->impl.pend, &e->impl.pendlen,
				    &e->impl.pendcap, e->impl.in.raw, e->impl.in.rawlen);
				bytes_append(&e->impl.pend, &e->impl.pendlen,
				    &e->impl.pendcap, "\n", 1);
			}
			continue;
		}
		sl = &e->impl.ring[(size_t)e->impl.head % e->impl.nslot];
		rec_swap(&e->impl.in, &sl->r);
		sl->kind = k;
		/* the waiting lines go out just before this record */
		{
			char *t = sl->pre;
			size_t tc = sl->precap;

			sl->pre = e->impl.pend;
			sl->prelen = e->impl.pendlen;
			sl->precap = e->impl.pendcap;
			e->impl.pend = t;
			e->impl.pendcap = tc;
			e->impl.pendlen = 0;
		}
		e->impl.head++;
	}
	return e->impl.cur < e->impl.head;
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

	if (!e->impl.opened)
		return 0;
	for (;;) {
		obey_stop(e);
		e->impl.rowsout = 0;
		e->impl.cur++;
		if (!fill_window(e)) {
			progress_count((double)e->nrec, insize > 0 ? 1 : -1);
			progress_done();
			/* comments and blank lines after the last record */
			rec_put(&e->impl.out, e->impl.pend, e->impl.pendlen);
			e->impl.pendlen = 0;
			rec_flush(&e->impl.out);
			obey_stop(e);
			catch_stops(0);	/* what follows may take long */
			return 0;
		}
		sl = &e->impl.ring[(size_t)e->impl.cur % e->impl.nslot];
		e->impl.cr = &sl->r;
		if (sl->prelen > 0) {
			rec_put(&e->impl.out, sl->pre, sl->prelen);
			sl->prelen = 0;
		}
		e->nrec++;
		if ((e->nrec & 1023) == 0)
			show_progress(e);
		e->impl.failed = 0;
		for (i = 0; i < e->impl.nout; i++)
			e->impl.cells[i].kind = CELL_EMPTY;
		if (sl->kind == REC_ERROR) {
			bad_record(e, e->impl.cr->err);
			continue;
		}
		if (e->impl.cr->nf != e->nnames) {
			snprintf(msg, sizeof(msg), "%zu field%s, but %s %zu",
			    e->impl.cr->nf, e->impl.cr->nf == 1 ? "" : "s",
			    e->impl.have_names ? "--names gives" : "the header has",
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
	e->impl.failed = 1;
	snprintf(e->impl.msg, sizeof(e->impl.msg), "%s", why);
	if (!e->impl.keep_going) {
		rec_flush(&e->impl.out);
		die("line %ld: %s", e->impl.cr->line, why);
	}
	e->impl.nbad++;
	if (e->readonly)
		warnx("line %ld: %s (skipped)", e->impl.cr->line, why);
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
/*
 * The value of a parameter's field: NULL when it is good (*x in canonical
 * units), else why not.  The good case is the record loop's, so it stays
 * small; the message is made only for a bad one (param_msg()).
 */
static inline const char *
param_check(const struct rec_field *f, const struct erk_param *p, double *x)
{
	int k = num_parse(f->v, f->vlen, x);

	if (k == NUM_EMPTY)
		return "missing value";
	if (k != NUM_OK)
		return k == NUM_RANGE ? "out of range" : "not a number";
	*x *= p->scale;
	if (!(p->flags & PAR_NONFINITE) && !isfinite(*x))
		return "not a finite number";
	if ((p->flags & PAR_POSITIVE) && !(*x > 0))
		return "must be > 0";
	if ((p->flags & PAR_NONNEG) && !(*x >= 0))
		return "must be >= 0";
	return NULL;
}

/* the message for param_check()'s why: the field quoted after it */
static void
param_msg(const struct rec_field *f, const char *why, char *msg, size_t size)
{
	char q[96];

	if (strcmp(why, "missing value") == 0) {
		snprintf(msg, size, "%s", why);
		return;
	}
	erk_quote(q, sizeof(q), f->v, f->vlen);
	snprintf(msg, size, "%s: %s", why, q);
}

/* a parameter's value from record r: 0, or -1 with the message in msg */
static int
parse_param(const struct rec_reader *r, const struct erk_param *p, double *x,
    char *msg, size_t size)
{
	const struct rec_field *f = &r->f[p->col];
	const char *why = param_check(f, p, x);

	if (why == NULL)
		return 0;
	param_msg(f, why, msg, size);
	return -1;
}

double
erk_get(struct erk *e, struct erk_param *p)
{
	const struct rec_field *f;
	const char *why;
	char msg[160];
	double x;

	if (e->impl.failed)
		return NAN;
	if (p->col < 0)
		return p->value;
	f = &e->impl.cr->f[p->col];
	if ((why = param_check(f, p, &x)) == NULL)
		return x;
	param_msg(f, why, msg, sizeof(msg));
	erk_fail(e, p, "%s", msg);
	return NAN;
}

int
erk_get_rel(struct erk *e, struct erk_param *p, int j, double *x)
{
	const struct erk_slot *sl;
	char msg[160];
	long n = e->impl.cur + j;

	if (j < -e->impl.win || j > e->impl.win || n < 0 || n >= e->impl.head)
		return -1;
	if (p->col < 0) {
		*x = p->value;
		return 0;
	}
	sl = &e->impl.ring[(size_t)n % e->impl.nslot];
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

	if (w < 1 || w > e->impl.win || w > 64)
		die("internal error: velocity window %d outside the record "
		    "window %d", w, e->impl.win);
	t[64] = erk_get(e, tp);	/* the current record's own errors first */
	x[64] = erk_get(e, xp);
	if (e->impl.failed)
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

	if (e->impl.failed)
		return;	/* the first reason is the one to fix */
	e->impl.failed = 1;
	e->impl.failcol = p != NULL;
	if (p)
		n = snprintf(e->impl.msg, sizeof(e->impl.msg), "column %s: ",
		    p->colname);
	va_start(ap, fmt);
	vsnprintf(e->impl.msg + n, sizeof(e->impl.msg) - (size_t)n, fmt, ap);
	va_end(ap);
}

int
erk_failed(const struct erk *e)
{
	return e->impl.failed;
}

/* the input line where the current record starts */
long
erk_line(const struct erk *e)
{
	return e->impl.cr->line;
}

void
erk_num(struct erk *e, size_t i, double x)
{
	e->impl.cells[i].kind = CELL_NUM;
	e->impl.cells[i].x = x;
}

/* A count: a whole number, never rounded by -p. */
void
erk_count(struct erk *e, size_t i, double n)
{
	e->impl.cells[i].kind = CELL_COUNT;
	e->impl.cells[i].x = n;
}

/* A number, or an empty field where the value is not defined (NaN). */
void
erk_num_or_empty(struct erk *e, size_t i, double x)
{
	e->impl.cells[i].kind = isnan(x) ? CELL_EMPTY : CELL_NUM;
	e->impl.cells[i].x = x;
}

void
erk_str(struct erk *e, size_t i, const char *s)
{
	e->impl.cells[i].kind = CELL_STR;
	e->impl.cells[i].s = s;
}

static void
put_cell(struct erk *e, const struct erk_cell *c)
{
	if (c->kind == CELL_NUM)
		rec_put_num(&e->impl.out, c->x);
	else if (c->kind == CELL_COUNT) {
		char b[32];

		snprintf(b, sizeof(b), "%.0f", c->x);
		rec_put(&e->impl.out, b, strlen(b));
	}
	else if (c->kind == CELL_STR)
		rec_put_field(&e->impl.out, c->s, strlen(c->s));
}

/*
 * The input fields (raw, re-encoded, or replaced), then the results.  A
 * malformed record (asis) goes out as it came, with empty results.
 */
static void
write_record(struct erk *e, int asis)
{
	const struct rec_reader *r = e->impl.cr;
	const struct erk_cell *c;
	size_t i, k;
	int same = same_format(e), plain = !asis && !e->impl.anyrepl;

	if (e->impl.failed)
		for (i = 0; i < e->impl.nout; i++)
			e->impl.cells[i].kind = CELL_EMPTY;
	if (e->impl.keep_going)
		erk_str(e, e->impl.nout - 1, e->impl.failed ? e->impl.msg : "ok");
	if (e->nopass) {	/* rows went out by erk_row; a bad one now */
		if (e->impl.failed)
			erk_row(e);
		return;
	}
	if (asis)
		rec_put(&e->impl.out, r->raw, r->rawlen);
	else if (plain)
		rec_write_fields(&e->impl.out, r, same);
	else {
		for (i = 0; i < r->nf; i++) {
			if (i > 0)
				rec_sep(&e->impl.out);
			if (e->impl.irepl[i] >= 0)
				put_cell(e, &e->impl.cells[e->impl.irepl[i]]);
			else if (same)
				rec_put(&e->impl.out, r->raw + r->f[i].roff,
				    r->f[i].rlen);
			else
				rec_put_field(&e->impl.out, r->f[i].v,
				    r->f[i].vlen);
		}
	}
	for (k = 0; k < e->impl.nlist; k++) {
		i = e->impl.olist[k];
		if (!asis && e->impl.orepl[i] >= 0)
			continue;
		c = &e->impl.cells[i];
		if (c->kind == CELL_NUM)
			rec_sep_num(&e->impl.out, c->x);
		else {
			rec_sep(&e->impl.out);
			put_cell(e, c);
		}
	}
	rec_eol(&e->impl.out);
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

	if (e->impl.keep_going && !e->readonly && !e->impl.failed)
		erk_str(e, e->impl.nout - 1, "ok");
	for (i = 0; i < e->impl.nout; i++) {
		if (e->impl.onames[i] == NULL)
			continue;
		if (!first)
			rec_sep(&e->impl.out);
		first = 0;
		put_cell(e, &e->impl.cells[i]);
	}
	rec_eol(&e->impl.out);
}

/*
 * The current record with the results set so far, as one of several rows
 * it makes (erflow --profile): the input fields are repeated on each.
 */
void
erk_record_row(struct erk *e)
{
	write_record(e, 0);
	e->impl.rowsout = 1;
}

/* A blank line: gnuplot's block separator. */
void
erk_blank(struct erk *e)
{
	rec_eol(&e->impl.out);
}

/* A result that overflowed, or NaN, is an error, never a number. */
static void
check_results(struct erk *e)
{
	size_t i, k;
	double x;

	for (k = 0; k < e->impl.nlist; k++) {
		i = e->impl.olist[k];
		x = e->impl.cells[i].x;
		if (e->impl.cells[i].kind != CELL_NUM || isfinite(x))
			continue;
		if (isnan(x))
			erk_fail(e, NULL, "result %s not defined (nan)",
			    e->impl.onames[i]);
		else
			erk_fail(e, NULL, "result %s out of range (%s)",
			    e->impl.onames[i], x > 0 ? "inf" : "-inf");
		return;
	}
}

void
erk_emit(struct erk *e)
{
	if (!e->impl.failed && !e->impl.rowsout && !e->readonly)
		check_results(e);
	if (e->impl.failed) {
		if (!e->impl.keep_going) {
			rec_flush(&e->impl.out);
			die("line %ld%s %s", e->impl.cr->line, e->impl.failcol ? "," : ":",
			    e->impl.msg);
		}
		e->impl.nbad++;
		if (e->readonly)
			warnx("line %ld%s %s (skipped)", e->impl.cr->line,
			    e->impl.failcol ? "," : ":", e->impl.msg);
	} else if (e->impl.rowsout)
		return;	/* its rows went out with erk_record_row */
	if (!e->readonly)
		write_record(e, 0);
}

int
erk_close(struct erk *e)
{
	size_t i;

	if (rec_flush(&e->impl.out) != 0)
		return 1;
	if (e->impl.nbad > 0)
		warnx("%ld bad record%s of %ld", e->impl.nbad,
		    e->impl.nbad == 1 ? "" : "s", e->nrec);
	rec_reader_free(&e->impl.in);
	rec_writer_free(&e->impl.out);
	for (i = 0; i < e->impl.nslot; i++) {
		/* the slots hold only record buffers */
		free(e->impl.ring[i].r.raw);
		free(e->impl.ring[i].r.val);
		free(e->impl.ring[i].r.f);
		free(e->impl.ring[i].r.voff);
		free(e->impl.ring[i].pre);
	}
	free(e->impl.ring);
	free(e->impl.pend);
	for (i = 0; i < e->nnames; i++)
		free(e->names[i]);
	free(e->names);
	free(e->impl.onames);
	free(e->impl.cells);
	free(e->impl.orepl);
	free(e->impl.irepl);
	free(e->impl.olist);
	free(e->impl.maps);
	free(e->impl.units);
	current = NULL;
	die_hook = NULL;
	return e->impl.nbad > 0;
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
