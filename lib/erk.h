/*
 * What every erkit program shares: the common options, parameters that come
 * from a column or from an option, input units, the record loop with
 * pass-through of every input byte, appended result columns, and the
 * error rules of DESIGN.md (line and column named, keep-going, exit codes).
 *
 * A program declares its parameters and result columns, then:
 *
 *	erk_init(&e, &spec, argc, argv);
 *	if (erk_open(&e))	(0: empty input)
 *		erk_columns(&e, outnames, nout);
 *	while (erk_next(&e)) {
 *		double h = erk_get(&e, &par[P_H]);
 *		...
 *		if (!erk_failed(&e))
 *			erk_num(&e, O_DPDX, dpdx);
 *		erk_emit(&e);
 *	}
 *	return erk_close(&e);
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

enum { CELL_EMPTY, CELL_NUM, CELL_STR, CELL_COUNT };

/* a record kept for windowed access, with the lines that came before it */
struct erk_slot {
	struct rec_reader r;	/* only its record buffers are used */
	int kind;		/* REC_DATA or REC_ERROR */
	char *pre;		/* comment and blank lines before it, each
				   with its '\n' */
	size_t prelen, precap;
};

struct erk_cell {
	int kind;
	double x;
	const char *s;
};

struct erk {
	const struct erk_spec *spec;
	struct rec_reader in;
	struct rec_writer out;
	int ifmt, ofmt;		/* REC_AUTO: follow the input */
	char delim;
	int keep_going, replace, prec;
	int nopass;		/* set before erk_open: write results only,
				   not the input fields */
	char **names;		/* --names, or the header */
	size_t nnames;
	int have_names;		/* --names given: input has no header */
	char *maps;		/* --map, as given */
	char *units;		/* --unit, as given */
	const char **onames;	/* result columns */
	size_t nout;
	int *orepl;		/* input column a result replaces, or -1 */
	int *irepl;		/* per input column: result replacing it, or -1 */
	struct erk_cell *cells;
	int readonly;		/* set before erk_open: echo nothing */
	int opened;		/* header seen (and written) */
	int held;		/* kind of a record read ahead, or 0 */
	long nbad, nrec;
	int failed;		/* the current record is bad */
	int failcol;		/* ... and msg names a column */
	int rowsout;		/* its rows went out by erk_record_row */
	char msg[512];		/* why */
	struct rec_reader *cr;	/* the current record */
	struct erk_slot *ring;	/* the window: records cur-win..cur+win */
	size_t nslot;
	int win;
	long cur, head;		/* current record, next to be read (counts
				   of data records) */
	int eof;
	char *pend;		/* lines waiting for the next record */
	size_t pendlen, pendcap;
	int argi;		/* first operand after the options */
};

void	erk_init(struct erk *, const struct erk_spec *, int, char **);
void	erk_usage(const char *, ...) __attribute__((noreturn,
	    format(printf, 1, 2)));
double	erk_parse_option_number(const char *opt, const char *arg);
int	erk_whole(const char *s, size_t n, long lo, long hi, long *v);
long	erk_parse_option_count(const char *opt, const char *arg, long lo,
	    long hi);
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
 * Programs whose quantities depend on their options (erfit --vars, the
 * model of erpredict): the value of an option looked for before erk_init
 * parses them (shortopt may be NULL), and a parameter added to a table by
 * name (one per distinct name; its unit from its canonical name).
 */
const char *erk_prescan(int argc, char **argv, const char *shortopt,
	    const char *longopt);
int	erk_param_add(struct erk_param *par, size_t *npar, size_t max,
	    const char *name, int flags, const char *help);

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
