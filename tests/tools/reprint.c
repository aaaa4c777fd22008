/*
 * Benchmark and test tool: read CSV/TSV records and write every field back
 * as a number in the shortest exact form (the header line as it is).  This
 * is the cost every record-wise erkit filter pays: parse, convert, print.
 */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "num.h"
#include "rec.h"
#include "util.h"

int
main(void)
{
	struct rec_reader r;
	struct rec_writer w;
	double x;
	size_t i;
	int k, header = 1;

	progname = "reprint";
	rec_reader_init(&r, STDIN_FILENO, REC_AUTO, ',');
	rec_writer_init(&w, STDOUT_FILENO, REC_CSV, ',');
	while ((k = rec_read(&r)) != REC_EOF) {
		if (k == REC_ERROR)
			die("line %ld: %s", r.line, r.err);
		w.fmt = r.fmt;
		if (k != REC_DATA || header) {
			rec_put(&w, r.raw, r.rawlen);
			rec_eol(&w);
			header = header && k != REC_DATA;
			continue;
		}
		for (i = 0; i < r.nf; i++) {
			if (num_parse(r.f[i].v, r.f[i].vlen, &x) != NUM_OK) {
				rec_flush(&w);
				die("line %ld, field %zu: not a number",
				    r.line, i + 1);
			}
			if (i > 0)
				rec_sep(&w);
			rec_put_num(&w, x);
		}
		rec_eol(&w);
	}
	k = rec_flush(&w) != 0;
	rec_reader_free(&r);
	rec_writer_free(&w);
	return k;
}
