/*
 * Streaming CSV (RFC 4180) and TSV records: a reader that keeps every
 * record's raw bytes (for byte-for-byte pass-through) beside its decoded
 * fields, and a buffered writer.  Memory is bounded by the longest record.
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
void	rec_eol(struct rec_writer *);
void	rec_write_fields(struct rec_writer *, const struct rec_reader *,
	    int same_fmt);
int	rec_flush(struct rec_writer *);

/* Called when a write fails (other than a closed pipe); must not return. */
extern void (*rec_write_failed)(int err);

#endif
