/*
 * Record reader and writer: random fields full of delimiters, quotes, line
 * ends and backslashes are written by the writer, read back through a pipe
 * by the reader, and must come back identical, in CSV, TSV and CSV with
 * another delimiter; records longer than the input buffer included.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/wait.h>

#include "check.h"
#include "rec.h"
#include "util.h"

#define NREC	3000
#define MAXF	7

static uint64_t rng = 88172645463325252ULL;

static uint64_t
next(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

/* a random field: mostly plain, sometimes nasty, sometimes huge */
static size_t
make_field(char *buf, size_t cap)
{
	static const char nasty[] = "ab,;\"\t\n\r\\ #x0";
	size_t n, i, k = next() % 100;

	if (k < 2)
		n = 70000 + next() % 70000;	/* longer than the buffer */
	else
		n = next() % 12;
	if (n > cap)
		n = cap;
	for (i = 0; i < n; i++)
		buf[i] = k < 50 ? "0123456789.e-"[next() % 13] :
		    nasty[next() % (sizeof(nasty) - 1)];
	/* a lone first field that is empty reads back as a blank line, and
	 * one starting with '#' as a comment: both are the format's rules */
	if (n == 0 || buf[0] == '#')
		buf[0] = 'q', n = n ? n : 1;
	return n;
}

struct recs {
	char **f[NREC];
	size_t *len[NREC];
	size_t nf[NREC];
};

static void
roundtrip(int fmt, char delim, struct recs *rs, const char *what)
{
	struct rec_writer w;
	struct rec_reader r;
	int fd[2], k, ok = 1;
	size_t i, j;
	pid_t pid;

	if (pipe(fd) != 0)
		die("pipe");
	pid = fork();
	if (pid == 0) {
		close(fd[0]);
		rec_writer_init(&w, fd[1], fmt, delim);
		for (i = 0; i < NREC; i++) {
			for (j = 0; j < rs->nf[i]; j++) {
				if (j > 0)
					rec_sep(&w);
				rec_put_field(&w, rs->f[i][j], rs->len[i][j]);
			}
			/* CRLF line ends must read the same as LF */
			if (i % 3 == 0)
				rec_putc(&w, '\r');
			rec_eol(&w);
		}
		rec_flush(&w);
		_exit(0);
	}
	close(fd[1]);
	rec_reader_init(&r, fd[0], fmt, delim);
	for (i = 0; i < NREC && ok; i++) {
		k = rec_read(&r);
		ok = CHECK_MSG(k == REC_DATA, "%s: record %zu: kind %d (%s)",
		    what, i, k, r.err ? r.err : "");
		if (!ok)
			break;
		ok = CHECK_MSG(r.nf == rs->nf[i], "%s: record %zu: %zu fields, "
		    "want %zu", what, i, r.nf, rs->nf[i]);
		for (j = 0; ok && j < r.nf; j++)
			ok = CHECK_MSG(r.f[j].vlen == rs->len[i][j] &&
			    memcmp(r.f[j].v, rs->f[i][j], r.f[j].vlen) == 0,
			    "%s: record %zu field %zu differs", what, i, j);
	}
	CHECK(!ok || rec_read(&r) == REC_EOF);
	rec_reader_free(&r);
	close(fd[0]);
	waitpid(pid, NULL, 0);
}

/* The reader on fixed text: line numbers, BOM, CRLF, kinds. */
static void
fixed(void)
{
	static const char text[] = "\xEF\xBB\xBF# c\r\n\na,\"b\r\nc\"\r\n"
	    "\"x\"\"y\",\r\nlast";
	struct rec_reader r;
	int fd[2];

	if (pipe(fd) != 0)
		die("pipe");
	if (write(fd[1], text, sizeof(text) - 1) != (ssize_t)sizeof(text) - 1)
		die("write");
	close(fd[1]);
	rec_reader_init(&r, fd[0], REC_AUTO, ',');
	CHECK(rec_read(&r) == REC_COMMENT && r.rawlen == 3 && r.line == 1 &&
	    memcmp(r.raw, "# c", 3) == 0);
	CHECK(rec_read(&r) == REC_BLANK && r.line == 2);
	CHECK(rec_read(&r) == REC_DATA && r.line == 3 && r.nf == 2 &&
	    r.f[1].vlen == 4 && memcmp(r.f[1].v, "b\r\nc", 4) == 0 &&
	    r.f[1].roff == 2 && r.f[1].rlen == 6 && r.fmt == REC_CSV);
	CHECK(rec_read(&r) == REC_DATA && r.line == 5 && r.nf == 2 &&
	    r.f[0].vlen == 3 && memcmp(r.f[0].v, "x\"y", 3) == 0 &&
	    r.f[1].vlen == 0 && r.rawlen == 7);
	CHECK(rec_read(&r) == REC_DATA && r.line == 6 && r.nf == 1 &&
	    r.f[0].vlen == 4);
	CHECK(rec_read(&r) == REC_EOF);
	rec_reader_free(&r);
	close(fd[0]);
}

int
main(int argc, char **argv)
{
	static char buf[200000];
	struct recs *rs = xmalloc(sizeof(*rs));
	size_t i, j, n;

	(void)argc;
	for (i = 0; i < NREC; i++) {
		rs->nf[i] = 1 + next() % MAXF;
		rs->f[i] = xmalloc(rs->nf[i] * sizeof(char *));
		rs->len[i] = xmalloc(rs->nf[i] * sizeof(size_t));
		for (j = 0; j < rs->nf[i]; j++) {
			n = make_field(buf, sizeof(buf));
			rs->f[i][j] = xmalloc(n);
			memcpy(rs->f[i][j], buf, n);
			rs->len[i][j] = n;
		}
	}
	roundtrip(REC_CSV, ',', rs, "csv");
	roundtrip(REC_CSV, ';', rs, "csv;");
	roundtrip(REC_TSV, '\t', rs, "tsv");
	fixed();
	for (i = 0; i < NREC; i++) {
		for (j = 0; j < rs->nf[i]; j++)
			free(rs->f[i][j]);
		free(rs->f[i]);
		free(rs->len[i]);
	}
	free(rs);
	return check_report(argv[0]);
}
