/*
 * What every erkit program shares: the common options, parameters that come
 * from a column or from an option, input units, the record loop with
 * pass-through of every input byte, appended result columns, and the
 * error rules of DESIGN.md (line and column named, keep-going, exit codes).
 *
 * A program declares its parameters, options and result columns, then:
 *
 *	erk_init(&e, &spec, argc, argv);	(all options, --help)
 *	if (erk_open(&e))			(0: empty input)
 *		erk_columns(&e, outnames, nout);
 *	while (erk_next(&e)) {
 *		double h = erk_get(&e, &par[P_H]);
 *		...
 *		if (!erk_failed(&e))
 *			erk_num(&e, O_DPDX, dpdx);
 *		erk_emit(&e);
 *	}
 *	return erk_close(&e);
 *
 * The options half is lib/erk_opt.c, the records half lib/erk.c; the
 * state only they touch is in erk_impl.h.  The option-value helpers
 * (keywords, lists, whole numbers) are below and in opt.h.
 */
#ifndef ERKIT_ERK_H
#define ERKIT_ERK_H

#include <getopt.h>
#include <stddef.h>

#include "rec.h"
#include "units.h"

/* parameter flags */
#define PAR_USED	0x01	/* looked up in this run (set by the program) */
#define PAR_REQUIRED	0x02	/* a column or an option must give it */
#define PAR_POSITIVE	0x04	/* must be > 0 */
#define PAR_NONNEG	0x08	/* must be >= 0 */
#define PAR_NONFINITE	0x10	/* nan and inf are acceptable values */
#define PAR_NOOPTION	0x20	/* a column only: no --NAME option */

struct erk_param {
	const char *name;	/* canonical column name; option --NAME */
	int dim;		/* DIM_*: which --unit applies */
	int flags;
	double def;		/* value when neither column nor option */
	const char *help;	/* one line for --help */
	/* set by the library */
	const char *colname;	/* the input column looked up (--map) */
	int col;		/* its index, or -1 */
	int optset;		/* given by --NAME */
	double value;		/* option or default value, canonical units */
	double scale;		/* input unit to canonical unit */
	const char *arg;	/* the option's text, for messages */
};

/* A parameter table entry: PARAM("h", DIM_LENGTH, flags, default, help) */
#define PARAM(n, d, fl, df, hl) \
	{ .name = (n), .dim = (d), .flags = (fl), .def = (df), .help = (hl) }

struct erk_spec {
	const char *name;	/* program name */
	const char *synopsis;	/* the usage lines, each starting "usage:" or
				   indented */
	const char *about;	/* what the program does, one paragraph */
	const char *options;	/* help text of the program's own options */
	struct erk_param *par;
	size_t npar;
	const struct option *longopts;	/* the program's own; may be NULL */
	const char *shortopts;		/* the program's own; may be NULL */
	/* handle one of the program's options; returns -1 on a usage error
	 * after calling erk_usage() */
	int (*opt)(int c, const char *arg);
};

#include "erk_impl.h"

/* One program run: the fields a program reads or sets, then the rest. */
struct erk {
	int argi;		/* first operand after the options */
	int readonly;		/* set before erk_open: echo nothing */
	int nopass;		/* set before erk_open: write results only,
				   not the input fields */
	long nrec;		/* data records read so far */
	char **names;		/* the input's columns: --names, or the header */
	size_t nnames;
	struct erk_impl impl;	/* the front end's own (erk_impl.h) */
};

void	erk_init(struct erk *, const struct erk_spec *, int, char **);
/*
 * erk_init for a table of quantities that depends on options (erfit
 * --vars, the model of erpredict, erident hysteresis --control): early
 * lists the codes of those options, 0 ending the list, and declare builds
 * spec->par from their values (val[i] for early[i]: NULL when not given,
 * "" for an option without a value; the first of each counts) and
 * returns its npar (spec->npar is not read).  It is called before any
 * option is acted on, and the options are resolved against the table it
 * makes, abbreviations included; so it may be called more than once, and
 * starts afresh each time.  opt() sees the early options too.
 */
void	erk_init_early(struct erk *, const struct erk_spec *, const int *early,
	    size_t (*declare)(const char *const *val), int, char **);
void	erk_usage(const char *, ...) __attribute__((noreturn,
	    format(printf, 1, 2)));
double	erk_parse_option_number(const char *opt, const char *arg);
int	erk_whole(const char *s, size_t n, long lo, long hi, long *v);
long	erk_parse_option_count(const char *opt, const char *arg, long lo,
	    long hi);
/*
 * The option-value parsers, each a usage error "OPT: WHAT, not 'ARG'" on
 * a bad value.  erk_option_whole: a whole number from lo to hi (WHAT,
 * when NULL: "a whole number from LO to HI", as erk_parse_option_count
 * says).  erk_keyword: the index of arg among names[0..n) (WHAT, when
 * NULL: "a, b or c", or "only a").  erk_numbers: a comma list of numbers
 * into v[0..max), its length ("OPT: at most MAX values"; flags as
 * opt_item's).
 */
long	erk_option_whole(const char *opt, const char *arg, long lo, long hi,
	    const char *what);
/* a number from lo to hi (DBL_TRUE_MIN for "> 0", DBL_MAX for finite) */
double	erk_option_real(const char *opt, const char *arg, double lo, double hi,
	    const char *what);
int	erk_keyword(const char *opt, const char *arg, const char *const *names,
	    size_t n, const char *what);
size_t	erk_numbers(const char *opt, const char *arg, double *v, size_t max,
	    int flags);
/* A column's name (not empty: "OPT: a column name"). */
const char *erk_option_column(const char *opt, const char *arg);
/* A parameter added to a table by name (one per distinct name; its unit
   from its canonical name): its index.  For the declare() of erk_spec. */
int	erk_param_add(struct erk_param *par, size_t *npar, size_t max,
	    const char *name, int flags, const char *help);

int	erk_open(struct erk *);
void	erk_columns(struct erk *, const char *const *outnames, size_t nout);
void	erk_no_input(struct erk *);
const char *erk_text(const struct erk *, const struct erk_param *, size_t *);
int	erk_next(struct erk *);
double	erk_get(struct erk *, struct erk_param *);
int	erk_have(const struct erk_param *);
/* the missing-column error of every program (see erk.c): fmt says what
   is missing, want lists the names looked for, comma-separated */
void	erk_missing(const struct erk *, const char *want, const char *fmt,
	    ...) __attribute__((noreturn, format(printf, 3, 4)));
void	erk_fail(struct erk *, const struct erk_param *, const char *, ...)
	    __attribute__((format(printf, 3, 4)));
int	erk_failed(const struct erk *);
long	erk_line(const struct erk *);
void	erk_num(struct erk *, size_t, double);
void	erk_num_or_empty(struct erk *, size_t, double);
void	erk_count(struct erk *, size_t, double);
void	erk_row(struct erk *);
void	erk_record_row(struct erk *);
void	erk_blank(struct erk *);
void	erk_str(struct erk *, size_t, const char *);
void	erk_emit(struct erk *);
int	erk_close(struct erk *);
void	erk_quote(char *, size_t, const char *, size_t);

/*
 * Reading only (erfit, erident, erdamp --loops): set e.readonly before
 * erk_open; nothing of the input is echoed, and a bad record stops the
 * program (or, with -k, is warned about, counted and skipped).  Rows of
 * results made while or after reading (summaries, one row per cycle) go out
 * with erk_columns (called once, when the first row is due) and erk_row.
 * erk_no_input instead of erk_open: no input at all (grids, generators).
 * erk_text: the raw text of a quantity's column (group labels).
 *
 * Windows of records (velocity from t and x): erk_window(&e, k) before
 * erk_open makes erk_next deliver a record only once the k after it are
 * read; erk_get_rel(&e, p, j, &x) reads quantity p of the record j places
 * away (-k <= j <= k, 0 is the current one) and returns 0, or -1 when there
 * is no such record (start or end of the data) or its value is bad (that
 * record reports its own error in its turn).  Comments and blank lines keep
 * their places in the output.
 */
void	erk_window(struct erk *, int k);
int	erk_get_rel(struct erk *, struct erk_param *, int j, double *x);
/*
 * dx/dt at the current record from quantities t and x of the records
 * within w places of it (w >= 1; deriv_slope over the window, truncated at
 * the ends of the data and where time stops increasing, so records of
 * separate tests joined end to end are not mixed).  Needs erk_window(&e, w).  NAN (and the record
 * marked bad) when fewer than two samples or equal times.
 */
double	erk_velocity(struct erk *, struct erk_param *t, struct erk_param *x,
	    int w);

#endif
