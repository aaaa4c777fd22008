/*
 * Streaming CSV (RFC 4180) and TSV records: a reader that keeps every
 * record's raw bytes (for byte-for-byte pass-through) beside its decoded
 * fields, and a buffered writer.  Memory is bounded by the longest record.
 * Programs do not call this directly: erk.h reads and writes through it.
 *
 *	rec_reader_init(&r, 0, REC_AUTO, 0);
 *	while ((k = rec_read(&r)) != REC_EOF)
 *		if (k == REC_DATA)
 *			... r.f[i].v, r.f[i].vlen for i < r.nf ...
 *	rec_reader_free(&r);
 *
 * The reader.  rec_read reads one record from the descriptor (a CSV
 * record may span lines inside quotes) and says what it is: REC_DATA,
 * REC_COMMENT (a line starting with '#'), REC_BLANK, REC_ERROR (a
 * malformed record: err says why; the next read goes on after it) or
 * REC_EOF.  A UTF-8 BOM before the first record is dropped; REC_AUTO
 * takes TSV when the first data record holds a tab, else CSV.  raw is the
 * record as it came, without its line end (LF or CRLF); each field has
 * its decoded value (v, vlen: quotes and escapes undone; not
 * NUL-terminated) and the place of its raw bytes in raw (roff, rlen), so
 * a writer in the same format copies it byte for byte.
 *
 * Ownership.  The reader owns raw, val, f and the values they point to;
 * they stay valid until the next rec_read, rec_swap or rec_reader_free of
 * that reader, and no longer.  rec_swap exchanges the current records of
 * two readers (their buffers, not copies): the window of erk.c keeps
 * records read ahead that way, in readers that only hold buffers.
 *
 * The writer buffers output for its descriptor: rec_put writes bytes as
 * they are, rec_put_field one field quoted or escaped as the format
 * needs (CSV quotes only when needed), rec_put_num a number (the shortest
 * form that reads back the same double, or prec significant digits),
 * rec_sep and rec_eol the delimiter and an LF, rec_sep_num the delimiter
 * and a number.  rec_flush writes the
 * buffer out (so does a full buffer); on a write error it calls
 * rec_write_failed when that is set (erk.c's, which does not return),
 * else returns -1.  The writer owns its buffer; what it is given is
 * copied.  A field that starts with '#' is quoted, so that it does not
 * read back as a comment.
 */
#ifndef ERKIT_REC_H
#define ERKIT_REC_H

#include <stddef.h>

enum rec_fmt { REC_AUTO, REC_CSV, REC_TSV };

enum rec_kind {
	REC_EOF,	/* nothing more */
	REC_DATA,	/* a record with fields */
	REC_COMMENT,	/* a line starting with '#' */
	REC_BLANK,	/* an empty line */
	REC_ERROR	/* a malformed record: see rec_reader.err */
};

struct rec_field {
	const char *v;		/* decoded value (not NUL-terminated) */
	size_t vlen;
	size_t roff, rlen;	/* the field's raw bytes within raw */
};

struct rec_reader {
	int fd;
	char *ib;		/* input buffer */
	size_t ipos, ilen, icap;
	int ieof;
	int started;		/* BOM looked for */
	int fmt;		/* REC_AUTO until the first record is seen */
	char delim;		/* CSV delimiter */
	char *raw;		/* current record without its line end */
	size_t rawlen, rawcap;
	char *val;		/* decoded values that differ from raw */
	size_t vallen, valcap;
	struct rec_field *f;
	size_t nf, fcap;
	size_t *voff;		/* scratch: value offsets, (size_t)-1 = in raw */
	long line;		/* physical line where the record starts */
	long nextline;
	const char *err;	/* what was wrong with a REC_ERROR record */
	int moved;		/* raw or val moved while splitting */
};

struct rec_writer {
	int fd;
	char *b;
	size_t len, cap;
	int fmt;		/* REC_CSV or REC_TSV */
	char delim;
	int prec;		/* significant digits, 0 for shortest */
};

void	rec_reader_init(struct rec_reader *, int fd, int fmt, char delim);
void	rec_reader_free(struct rec_reader *);
int	rec_read(struct rec_reader *);
void	rec_swap(struct rec_reader *, struct rec_reader *);

void	rec_writer_init(struct rec_writer *, int fd, int fmt, char delim);
void	rec_writer_free(struct rec_writer *);
void	rec_put(struct rec_writer *, const char *, size_t);
void	rec_putc(struct rec_writer *, char);
void	rec_put_field(struct rec_writer *, const char *, size_t);
void	rec_put_num(struct rec_writer *, double);
void	rec_sep(struct rec_writer *);
void	rec_sep_num(struct rec_writer *, double);
void	rec_eol(struct rec_writer *);
void	rec_write_fields(struct rec_writer *, const struct rec_reader *,
	    int same_fmt);
int	rec_flush(struct rec_writer *);

/* Called when a write fails (other than a closed pipe); must not return. */
extern void (*rec_write_failed)(int err);

#endif
