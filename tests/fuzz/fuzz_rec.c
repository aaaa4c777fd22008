/*
 * libFuzzer harness for the record reader and writer (lib/rec.c).  The
 * first byte picks the format and the delimiter, the rest is the input.
 * Every record must be split consistently (each field's raw bytes inside
 * the record, an unquoted CSV field's value its raw bytes), and the
 * decoded fields, written back by the writer and read again, must give
 * the same fields (except the two ambiguities erkit(7) documents: a record
 * of one empty field is a blank line, and a TSV record whose first field
 * starts with '#' reads back as a comment).
 */
#define _GNU_SOURCE
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "rec.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

static int	load(int, const void *, size_t);
static void	check_record(const struct rec_reader *);
static void	round_trip(const struct rec_reader *, int, char);

static int fdin = -1, fdout = -1;

/* fd's contents become buf[0..n), read from the start */
static int
load(int fd, const void *buf, size_t n)
{
	if (ftruncate(fd, 0) != 0 || lseek(fd, 0, SEEK_SET) != 0 ||
	    (n > 0 && write(fd, buf, n) != (ssize_t)n) ||
	    lseek(fd, 0, SEEK_SET) != 0)
		abort();
	return fd;
}

static void
check_record(const struct rec_reader *r)
{
	size_t i;

	if (r->nf == 0)
		abort();
	for (i = 0; i < r->nf; i++) {
		const struct rec_field *f = &r->f[i];

		if (f->roff > r->rawlen || f->rlen > r->rawlen - f->roff)
			abort();
		if (r->fmt == REC_CSV && (f->rlen == 0 ||
		    r->raw[f->roff] != '"') && (f->vlen != f->rlen ||
		    memcmp(f->v, r->raw + f->roff, f->rlen) != 0))
			abort();
		if (i > 0 && f->roff < r->f[i - 1].roff + r->f[i - 1].rlen)
			abort();
	}
}

/* The decoded fields, written and read back, are the same fields. */
static void
round_trip(const struct rec_reader *r, int fmt, char delim)
{
	struct rec_writer w;
	struct rec_reader b;
	size_t i;
	int k;

	if (r->nf == 1 && r->f[0].vlen == 0)
		return;	/* one empty field: a blank line */
	if (fmt == REC_TSV && r->f[0].vlen > 0 && r->f[0].v[0] == '#')
		return;	/* a comment in TSV (erkit(7) BUGS) */
	load(fdout, NULL, 0);
	rec_writer_init(&w, fdout, fmt, delim);
	rec_put(&w, "#\n", 2);	/* not at the start: a BOM there is dropped */
	for (i = 0; i < r->nf; i++) {
		if (i > 0)
			rec_sep(&w);
		rec_put_field(&w, r->f[i].v, r->f[i].vlen);
	}
	rec_eol(&w);
	if (rec_flush(&w) != 0)
		abort();
	rec_writer_free(&w);
	lseek(fdout, 0, SEEK_SET);
	rec_reader_init(&b, fdout, fmt, delim);
	if (rec_read(&b) != REC_COMMENT)
		abort();
	k = rec_read(&b);
	if (k != REC_DATA || b.nf != r->nf)
		abort();
	for (i = 0; i < r->nf; i++)
		if (b.f[i].vlen != r->f[i].vlen || (b.f[i].vlen > 0 &&
		    memcmp(b.f[i].v, r->f[i].v, b.f[i].vlen) != 0))
			abort();
	if (rec_read(&b) != REC_EOF)
		abort();
	rec_reader_free(&b);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char delims[] = { ',', ';', '\t', '|' };
	struct rec_reader r;
	int fmt, k, n = 0;
	char delim;

	if (fdin < 0) {
		fdin = memfd_create("rec-in", 0);
		fdout = memfd_create("rec-out", 0);
		if (fdin < 0 || fdout < 0)
			abort();
	}
	if (size == 0)
		return 0;
	fmt = data[0] % 3;	/* REC_AUTO, REC_CSV, REC_TSV */
	delim = delims[(data[0] >> 2) % 4];
	load(fdin, data + 1, size - 1);
	rec_reader_init(&r, fdin, fmt, fmt == REC_CSV ? delim : ',');
	while ((k = rec_read(&r)) != REC_EOF) {
		if (++n > 1000000)
			abort();	/* no progress */
		if (k == REC_DATA) {
			check_record(&r);
			round_trip(&r, r.fmt, r.delim);
		} else if (k == REC_ERROR && r.err == NULL)
			abort();
		else if ((k == REC_BLANK && r.rawlen != 0) ||
		    (k == REC_COMMENT && (r.rawlen == 0 || r.raw[0] != '#')))
			abort();
	}
	rec_reader_free(&r);
	return 0;
}
