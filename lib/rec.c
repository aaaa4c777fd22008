/*
 * CSV and TSV records, streamed.  The reader copies each physical line once
 * into the record buffer and splits it there; a value is copied again only
 * when it must be decoded (doubled quotes, TSV escapes).  The writer fills
 * one buffer and writes it out only at record boundaries, so a reader
 * downstream never sees half a record from a flush.
 */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "num.h"
#include "rec.h"
#include "util.h"

#define IBUFSZ	(64 * 1024)
#define OBUFSZ	(128 * 1024)
#define INVAL	((size_t)1 << (sizeof(size_t) * 8 - 1))
#define RAWPAD	8

static size_t	fill(struct rec_reader *);
static int	read_line(struct rec_reader *);
static void	raw_append(struct rec_reader *, const char *, size_t);
static size_t	find_delim(const char *, size_t, size_t, char);
static size_t	val_append(struct rec_reader *, const char *, size_t);
static void	more_fields(struct rec_reader *);
static void	add_field(struct rec_reader *, size_t, size_t, size_t, size_t);
static int	split_csv(struct rec_reader *);
static int	split_tsv(struct rec_reader *);
static void	finish_fields(struct rec_reader *);
static void	wgrow(struct rec_writer *, size_t);
static void	wreserve(struct rec_writer *, size_t);
static size_t	put_num(const struct rec_writer *, char *, double);

void (*rec_write_failed)(int);

void
rec_reader_init(struct rec_reader *r, int fd, int fmt, char delim)
{
	*r = (struct rec_reader){ .fd = fd, .fmt = fmt, .delim = delim ?
	    delim : ',', .icap = IBUFSZ, .nextline = 1 };
	r->ib = xmalloc(r->icap);
}

void
rec_reader_free(struct rec_reader *r)
{
	free(r->ib);
	free(r->raw);
	free(r->val);
	free(r->f);
	free(r->voff);
	memset(r, 0, sizeof(*r));
}

/* Read more input after what is buffered; returns the bytes added. */
static size_t
fill(struct rec_reader *r)
{
	ssize_t n;

	if (r->ipos == r->ilen)
		r->ipos = r->ilen = 0;
	if (r->ilen == r->icap) {
		memmove(r->ib, r->ib + r->ipos, r->ilen - r->ipos);
		r->ilen -= r->ipos;
		r->ipos = 0;
	}
	for (;;) {
		n = read(r->fd, r->ib + r->ilen, r->icap - r->ilen);
		if (n >= 0)
			break;
		if (errno != EINTR)
			die("read error: %s", strerror(errno));
	}
	if (n == 0)
		r->ieof = 1;
	r->ilen += (size_t)n;
	return (size_t)n;
}

/*
 * Append one physical line, without its '\n', to raw.  Returns 0 at the end
 * of input when there was nothing left, 1 otherwise (a last line without a
 * line end counts).
 */
static int
read_line(struct rec_reader *r)
{
	const char *p, *nl;
	size_t n, take;
	int any = 0;

	for (;;) {
		if (r->ipos == r->ilen && (r->ieof || fill(r) == 0))
			return any;
		p = r->ib + r->ipos;
		n = r->ilen - r->ipos;
		nl = memchr(p, '\n', n);
		take = nl ? (size_t)(nl - p) : n;
		raw_append(r, p, take);
		r->ipos += take;
		any = 1;
		if (nl) {
			r->ipos++;
			r->nextline++;
			return 1;
		}
	}
}

/* raw keeps RAWPAD zero bytes after rawlen, for find_delim's loads */
static void
raw_append(struct rec_reader *r, const char *s, size_t n)
{
	if (r->rawlen + n + RAWPAD > r->rawcap) {
		r->rawcap = grow(r->rawcap, r->rawlen + n + RAWPAD, 256);
		r->raw = xrealloc(r->raw, r->rawcap);
		r->moved = 1;
	}
	memcpy(r->raw + r->rawlen, s, n);
	r->rawlen += n;
	memset(r->raw + r->rawlen, 0, RAWPAD);
}

/*
 * The first delim in raw[i..end), or end.  Eight bytes at a time (SWAR:
 * a byte equal to delim becomes zero, and the lowest zero byte is found
 * exactly); the loads stay within the RAWPAD bytes after rawlen >= end.
 */
static inline size_t
find_delim(const char *raw, size_t i, size_t end, char delim)
{
#if (defined(__GNUC__) || defined(__clang__)) && \
    defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
	const uint64_t ones = UINT64_C(0x0101010101010101);
	const uint64_t d = ones * (unsigned char)delim;
	uint64_t v, x;

	for (; i < end; i += 8) {
		memcpy(&v, raw + i, 8);
		x = v ^ d;
		x = (x - ones) & ~x & ones << 7;
		if (x != 0) {
			i += (size_t)__builtin_ctzll(x) / 8;
			return i < end ? i : end;
		}
	}
	return end;
#else
	const char *q = memchr(raw + i, delim, end - i);

	return q ? (size_t)(q - raw) : end;
#endif
}

/* Append decoded bytes; returns the offset where they start. */
static size_t
val_append(struct rec_reader *r, const char *s, size_t n)
{
	size_t off = r->vallen;

	if (r->vallen + n > r->valcap) {
		r->valcap = grow(r->valcap, r->vallen + n, 256);
		r->val = xrealloc(r->val, r->valcap);
		r->moved = 1;
	}
	memcpy(r->val + r->vallen, s, n);
	r->vallen += n;
	return off;
}

static void
more_fields(struct rec_reader *r)
{
	r->fcap = grow(r->fcap, r->nf + 1, 16);
	r->f = xrealloc(r->f, r->fcap * sizeof(*r->f));
	r->voff = xrealloc(r->voff, r->fcap * sizeof(*r->voff));
}

/*
 * vo is an offset into raw, or INVAL|offset into val.  The value's pointer
 * is set now, and again by finish_fields if raw or val moved since.
 */
static inline void
add_field(struct rec_reader *r, size_t roff, size_t rlen, size_t vo,
    size_t vlen)
{
	struct rec_field *f;

	if (r->nf == r->fcap)
		more_fields(r);
	f = &r->f[r->nf];
	f->roff = roff;
	f->rlen = rlen;
	f->vlen = vlen;
	f->v = vo & INVAL ? r->val + (vo & ~INVAL) : r->raw + vo;
	r->voff[r->nf] = vo;
	r->nf++;
}

/* The pointers again, when raw or val moved while the record grew. */
static void
finish_fields(struct rec_reader *r)
{
	size_t i;

	if (!r->moved)
		return;
	for (i = 0; i < r->nf; i++) {
		if (r->voff[i] & INVAL)
			r->f[i].v = r->val + (r->voff[i] & ~INVAL);
		else
			r->f[i].v = r->raw + r->voff[i];
	}
}

int
rec_read(struct rec_reader *r)
{
	r->rawlen = r->vallen = r->nf = 0;
	r->err = NULL;
	r->moved = 0;
	if (!r->started) {
		r->started = 1;
		while (r->ilen - r->ipos < 3 && !r->ieof && fill(r) > 0)
			;
		if (r->ilen - r->ipos >= 3 &&
		    memcmp(r->ib + r->ipos, "\xEF\xBB\xBF", 3) == 0)
			r->ipos += 3;
	}
	r->line = r->nextline;
	if (!read_line(r))
		return REC_EOF;
	if (r->rawlen == 0 || (r->rawlen == 1 && r->raw[0] == '\r')) {
		r->rawlen = 0;
		return REC_BLANK;
	}
	if (r->raw[0] == '#') {
		if (r->raw[r->rawlen - 1] == '\r')
			r->rawlen--;
		return REC_COMMENT;
	}
	if (r->fmt == REC_AUTO)
		r->fmt = memchr(r->raw, '\t', r->rawlen) ? REC_TSV : REC_CSV;
	return r->fmt == REC_TSV ? split_tsv(r) : split_csv(r);
}

/*
 * RFC 4180: a field is either raw bytes up to the delimiter, or a quoted
 * string in which "" stands for " and delimiters and line ends are data.
 * A quote inside an unquoted field is taken literally (spreadsheets write
 * 5" for inches); text after a closing quote is an error, since there is
 * no telling what was meant.
 */
static int
split_csv(struct rec_reader *r)
{
	const char delim = r->delim;
	const char *q;
	size_t i = 0, j, end, fstart, vo, vlen, k, before;
	int doubled;

	end = r->rawlen - (r->raw[r->rawlen - 1] == '\r');
	for (;;) {
		fstart = i;
		if (i < end && r->raw[i] == '"') {
			j = i + 1;
			doubled = 0;
			for (;;) {
				q = memchr(r->raw + j, '"', r->rawlen - j);
				if (q == NULL) {
					/* the field goes on past the line end */
					raw_append(r, "\n", 1);
					before = r->rawlen;
					if (!read_line(r)) {
						r->err = "unterminated quoted "
						    "field at end of input";
						finish_fields(r);
						return REC_ERROR;
					}
					j = before;
					continue;
				}
				j = (size_t)(q - r->raw);
				if (j + 1 < r->rawlen && r->raw[j + 1] == '"') {
					doubled = 1;
					j += 2;
					continue;
				}
				break;
			}
			end = r->rawlen - (r->raw[r->rawlen - 1] == '\r');
			if (!doubled) {
				vo = fstart + 1;
				vlen = j - fstart - 1;
			} else {
				vo = r->vallen | INVAL;
				for (k = fstart + 1; k < j; k++) {
					val_append(r, r->raw + k, 1);
					if (r->raw[k] == '"')
						k++;
				}
				vlen = r->vallen - (vo & ~INVAL);
			}
			i = j + 1;
			if (i < end && r->raw[i] != delim) {
				r->err = "text after the closing quote of a "
				    "quoted field";
				add_field(r, fstart, i - fstart, vo, vlen);
				finish_fields(r);
				r->rawlen = end;
				return REC_ERROR;
			}
		} else {
			j = find_delim(r->raw, i, end, delim);
			vo = i;
			vlen = j - i;
			i = j;
		}
		add_field(r, fstart, i - fstart, vo, vlen);
		if (i >= end)
			break;
		i++;	/* the delimiter; a trailing one ends an empty field */
	}
	r->rawlen = end;
	finish_fields(r);
	return REC_DATA;
}

/* TSV: tab-separated, no quoting; \t \n \r \\ stand for themselves. */
static int
split_tsv(struct rec_reader *r)
{
	const char *p, *q, *e;
	size_t i = 0, j, end, vo, k;

	end = r->rawlen - (r->raw[r->rawlen - 1] == '\r');
	for (;;) {
		q = memchr(r->raw + i, '\t', end - i);
		j = q ? (size_t)(q - r->raw) : end;
		if (memchr(r->raw + i, '\\', j - i) == NULL) {
			add_field(r, i, j - i, i, j - i);
		} else {
			vo = r->vallen;
			p = r->raw + i;
			e = r->raw + j;
			while (p < e) {
				char c = *p++;
				if (c == '\\' && p < e) {
					switch (*p) {
					case 't': c = '\t'; p++; break;
					case 'n': c = '\n'; p++; break;
					case 'r': c = '\r'; p++; break;
					case '\\': p++; break;
					default: break;	/* kept as written */
					}
				}
				val_append(r, &c, 1);
			}
			k = r->vallen - vo;
			add_field(r, i, j - i, vo | INVAL, k);
		}
		if (j >= end)
			break;
		i = j + 1;
	}
	r->rawlen = end;
	finish_fields(r);
	return REC_DATA;
}

/* Exchange the current records of two readers (buffers and all). */
void
rec_swap(struct rec_reader *a, struct rec_reader *b)
{
	struct rec_reader t;

	t = *a;
	a->raw = b->raw, a->rawlen = b->rawlen, a->rawcap = b->rawcap;
	a->val = b->val, a->vallen = b->vallen, a->valcap = b->valcap;
	a->f = b->f, a->nf = b->nf, a->fcap = b->fcap, a->voff = b->voff;
	a->line = b->line, a->err = b->err;
	b->raw = t.raw, b->rawlen = t.rawlen, b->rawcap = t.rawcap;
	b->val = t.val, b->vallen = t.vallen, b->valcap = t.valcap;
	b->f = t.f, b->nf = t.nf, b->fcap = t.fcap, b->voff = t.voff;
	b->line = t.line, b->err = t.err;
}

void
rec_writer_init(struct rec_writer *w, int fd, int fmt, char delim)
{
	*w = (struct rec_writer){ .fd = fd, .fmt = fmt, .delim = delim ?
	    delim : ',', .cap = OBUFSZ };
	w->b = xmalloc(w->cap);
}

void
rec_writer_free(struct rec_writer *w)
{
	free(w->b);
	memset(w, 0, sizeof(*w));
}

static void
wgrow(struct rec_writer *w, size_t n)
{
	w->cap = grow(w->cap, w->len + n, OBUFSZ);
	w->b = xrealloc(w->b, w->cap);
}

static inline void
wreserve(struct rec_writer *w, size_t n)
{
	if (w->len + n > w->cap)
		wgrow(w, n);
}

void
rec_put(struct rec_writer *w, const char *s, size_t n)
{
	if (n == 0)
		return;	/* s may be NULL then */
	wreserve(w, n);
	memcpy(w->b + w->len, s, n);
	w->len += n;
}

void
rec_putc(struct rec_writer *w, char c)
{
	wreserve(w, 1);
	w->b[w->len++] = c;
}

void
rec_sep(struct rec_writer *w)
{
	rec_putc(w, w->fmt == REC_TSV ? '\t' : w->delim);
}

/* One field's value, quoted (CSV) or escaped (TSV) only where needed. */
void
rec_put_field(struct rec_writer *w, const char *s, size_t n)
{
	const char delim = w->delim;
	size_t i;
	char c, *p;

	if (w->fmt == REC_TSV) {
		for (i = 0; i < n; i++) {
			c = s[i];
			if (c == '\t' || c == '\n' || c == '\r' || c == '\\') {
				rec_putc(w, '\\');
				c = c == '\t' ? 't' : c == '\n' ? 'n' :
				    c == '\r' ? 'r' : '\\';
			}
			rec_putc(w, c);
		}
		return;
	}
	/*
	 * Copied as it is while it needs no quotes ('"', '\n', '\r' are below
	 * '#'; the delimiter may be too); a leading '#' would read back as a
	 * comment line.  Otherwise the bytes past w->len are written over.
	 */
	wreserve(w, n);
	p = w->b + w->len;
	for (i = 0; i < n; i++) {
		c = s[i];
		if (((unsigned char)c <= '"' || c == delim) && (c == delim ||
		    c == '"' || c == '\n' || c == '\r'))
			break;
		p[i] = c;
	}
	if (i == n && !(n > 0 && s[0] == '#')) {
		w->len += n;
		return;
	}
	rec_putc(w, '"');
	for (i = 0; i < n; i++) {
		if (s[i] == '"')
			rec_putc(w, '"');
		rec_putc(w, s[i]);
	}
	rec_putc(w, '"');
}

/* x at p (NUM_BUFSZ bytes free there); returns its length */
static size_t
put_num(const struct rec_writer *w, char *p, double x)
{
	if (w->prec > 0)
		return (size_t)num_format_prec(x, w->prec, p);
	return (size_t)num_format(x, p);
}

void
rec_put_num(struct rec_writer *w, double x)
{
	wreserve(w, NUM_BUFSZ);
	w->len += put_num(w, w->b + w->len, x);
}

void
rec_sep_num(struct rec_writer *w, double x)
{
	char *p;

	wreserve(w, 1 + NUM_BUFSZ);
	p = w->b + w->len;
	*p = w->fmt == REC_TSV ? '\t' : w->delim;
	w->len += 1 + put_num(w, p + 1, x);
}

/* The current record's fields: its raw bytes, or re-encoded. */
void
rec_write_fields(struct rec_writer *w, const struct rec_reader *r,
    int same_fmt)
{
	size_t i;

	if (same_fmt) {
		rec_put(w, r->raw, r->rawlen);
		return;
	}
	for (i = 0; i < r->nf; i++) {
		if (i > 0)
			rec_sep(w);
		rec_put_field(w, r->f[i].v, r->f[i].vlen);
	}
}

void
rec_eol(struct rec_writer *w)
{
	rec_putc(w, '\n');
	if (w->len >= OBUFSZ / 2)
		rec_flush(w);
}

int
rec_flush(struct rec_writer *w)
{
	size_t off = 0;
	ssize_t n;

	while (off < w->len) {
		n = write(w->fd, w->b + off, w->len - off);
		if (n < 0) {
			if (errno == EINTR)
				continue;
			if (rec_write_failed)
				rec_write_failed(errno);
			w->len = 0;
			return -1;
		}
		off += (size_t)n;
	}
	w->len = 0;
	return 0;
}
