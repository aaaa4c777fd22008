/*
 * The front end's own state, shared by erk_opt.c (options) and erk.c
 * (records).  Programs never touch it: erk.h includes this file (after
 * struct erk_spec) only so that a struct erk can live on a program's
 * stack.
 */
#ifndef ERKIT_ERK_IMPL_H
#define ERKIT_ERK_IMPL_H

#include <stddef.h>

#include "rec.h"

enum { CELL_EMPTY, CELL_NUM, CELL_STR, CELL_COUNT };

/* a record kept for windowed access, with the lines that came before it */
struct erk_slot {
	struct rec_reader r;	/* only its record buffers are used */
	int kind;		/* REC_DATA or REC_ERROR */
	char *pre;		/* comment and blank lines before it, each
				   with its '\n' */
	size_t prelen, precap;
};

/* a result of the current record */
struct erk_cell {
	int kind;		/* CELL_* */
	double x;
	const char *s;
};

struct erk_impl {
	struct erk_spec spec;	/* the program's, npar as declare() set it */
	struct rec_reader in;
	struct rec_writer out;
	int ifmt, ofmt;		/* REC_AUTO: follow the input */
	char delim;
	int keep_going, replace, prec;
	int have_names;		/* --names given: input has no header */
	char *maps;		/* --map, as given */
	char *units;		/* --unit, as given */
	const char **onames;	/* result columns */
	size_t nout;
	int *orepl;		/* input column a result replaces, or -1 */
	int *irepl;		/* per input column: result replacing it, or -1 */
	size_t *olist;		/* the results written (a name), in order */
	size_t nlist;
	int anyrepl;		/* some result replaces an input column */
	struct erk_cell *cells;
	int opened;		/* header seen (and written) */
	int held;		/* kind of a record read ahead, or 0 */
	long nbad;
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
};

#endif
