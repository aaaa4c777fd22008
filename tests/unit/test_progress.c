/*
 * The progress meter (lib/progress.c): forced on, it writes its lines to
 * standard error and nothing to standard output; by default, with
 * standard error not a terminal, it writes nothing even for a phase
 * longer than a second; forced off, nothing.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/types.h>
#include <unistd.h>

#include "check.h"
#include "progress.h"
#include "util.h"

static char errpath[] = "/tmp/erkit-progress-err.XXXXXX";
static char outpath[] = "/tmp/erkit-progress-out.XXXXXX";
static int fe, fo, saved_err, saved_out;

/* stderr and stdout into the files, for one phase of the meter */
static void
capture(void)
{
	fflush(stderr);
	fflush(stdout);
	if (ftruncate(fe, 0) != 0 || ftruncate(fo, 0) != 0 ||
	    lseek(fe, 0, SEEK_SET) != 0 || lseek(fo, 0, SEEK_SET) != 0 ||
	    dup2(fe, STDERR_FILENO) < 0 || dup2(fo, STDOUT_FILENO) < 0)
		abort();
}

/* back to the real ones; what went to stderr in buf, *nout the bytes
   that went to stdout */
static void
release(char *buf, size_t size, long *nout)
{
	ssize_t n;

	fflush(stderr);
	fflush(stdout);
	if (dup2(saved_err, STDERR_FILENO) < 0 ||
	    dup2(saved_out, STDOUT_FILENO) < 0)
		abort();
	n = pread(fe, buf, size - 1, 0);
	buf[n > 0 ? n : 0] = '\0';
	*nout = (long)lseek(fo, 0, SEEK_END);
}

int
main(int argc, char **argv)
{
	struct timespec ts = { 1, 200000000 };	/* 1.2 s */
	char buf[4096];
	long nout;

	(void)argc;
	fe = mkstemp(errpath);
	fo = mkstemp(outpath);
	saved_err = dup(STDERR_FILENO);
	saved_out = dup(STDOUT_FILENO);
	if (fe < 0 || fo < 0 || saved_err < 0 || saved_out < 0) {
		fprintf(stderr, "cannot make temporary files\n");
		return 1;
	}
	unlink(errpath);
	unlink(outpath);
	progname = "prog";
	/* forced on: every phase says what it did, on stderr */
	progress_mode = PROGRESS_ON;
	capture();
	progress_start("reading", "records", 0);
	progress_update(1024, 0.25);
	progress_update(2048, 0.5);	/* within a second: not shown */
	progress_count(3000, 1);
	progress_done();
	release(buf, sizeof(buf), &nout);
	CHECK_MSG(strcmp(buf, "prog: reading: 1024 records (25%)\n"
	    "prog: reading: 3000 records (100%), done.\n") == 0, "[%s]", buf);
	CHECK(nout == 0);
	capture();
	progress_start("cross-validation", "degree tuples", 9);
	progress_update(3, -1);
	progress_done();
	release(buf, sizeof(buf), &nout);
	CHECK_MSG(strcmp(buf, "prog: cross-validation: 3/9 degree tuples "
	    "(33%)\nprog: cross-validation: 9/9 degree tuples (100%), "
	    "done.\n") == 0, "[%s]", buf);
	CHECK(nout == 0);
	/* a phase without updates still ends with its line */
	capture();
	progress_start("summing", "records", 0);
	progress_done();
	release(buf, sizeof(buf), &nout);
	CHECK_MSG(strcmp(buf, "prog: summing: 0 records, done.\n") == 0,
	    "[%s]", buf);
	/* a message in the middle of a phase */
	capture();
	progress_start("reading", "records", 0);
	progress_update(10, -1);
	warnx("a warning");
	progress_done();
	release(buf, sizeof(buf), &nout);
	CHECK_MSG(strcmp(buf, "prog: reading: 10 records\nprog: a warning\n"
	    "prog: reading: 10 records, done.\n") == 0, "[%s]", buf);
	CHECK(nout == 0);

	/* the default with stderr a file: nothing, even after a second */
	progress_mode = PROGRESS_AUTO;
	capture();
	progress_start("reading", "records", 0);
	nanosleep(&ts, NULL);
	progress_update(5000, 0.5);
	progress_done();
	release(buf, sizeof(buf), &nout);
	CHECK_MSG(buf[0] == '\0', "[%s]", buf);
	CHECK(nout == 0);
	/* forced off */
	progress_mode = PROGRESS_OFF;
	capture();
	progress_start("reading", "records", 10);
	progress_update(5, -1);
	progress_done();
	release(buf, sizeof(buf), &nout);
	CHECK_MSG(buf[0] == '\0', "[%s]", buf);
	CHECK(nout == 0);
	return check_report(argv[0]);
}
