/*
 * The progress meter of progress.h: its own small state, stderr only.
 */
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "progress.h"
#include "util.h"

int progress_mode = PROGRESS_AUTO;

static struct {
	int active;		/* this phase may show */
	int tty;		/* stderr is a terminal: rewrite in place */
	int shown;		/* a meter line is on the terminal, unended */
	int printed;		/* something of this phase went out */
	const char *what, *unit;
	double total, count, frac;
	double t0, last;	/* s: start of the phase, last line */
	size_t width;		/* of the line on the terminal */
} pm;

static double	now(void);
static void	show(int);

static double
now(void)
{
	struct timespec ts;

	if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
		return 0;
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void
progress_start(const char *what, const char *unit, double total)
{
	progress_clear();
	memset(&pm, 0, sizeof(pm));
	pm.tty = isatty(STDERR_FILENO);
	if (progress_mode == PROGRESS_ON)
		pm.active = 1;
	else if (progress_mode == PROGRESS_AUTO)
		pm.active = pm.tty && !isatty(STDOUT_FILENO);
	pm.what = what;
	pm.unit = unit;
	pm.total = total;
	pm.frac = -1;
	pm.t0 = pm.last = pm.active ? now() : 0;
}

/* the meter line: in place on a terminal, else a line of its own */
static void
show(int done)
{
	char line[256];
	double frac = pm.total > 0 ? pm.count / pm.total : pm.frac;
	size_t n;
	int k;

	if (pm.total > 0)
		k = snprintf(line, sizeof(line), "%s: %s: %.0f/%.0f %s",
		    progname, pm.what, pm.count, pm.total, pm.unit);
	else
		k = snprintf(line, sizeof(line), "%s: %s: %.0f %s", progname,
		    pm.what, pm.count, pm.unit);
	n = k < 0 ? 0 : (size_t)k < sizeof(line) ? (size_t)k :
	    sizeof(line) - 1;
	if (frac >= 0 && n < sizeof(line))
		n += (size_t)snprintf(line + n, sizeof(line) - n, " (%.0f%%)",
		    100 * (frac > 1 ? 1 : frac));
	if (done && n < sizeof(line))
		n += (size_t)snprintf(line + n, sizeof(line) - n, ", done.");
	if (n >= sizeof(line))
		n = sizeof(line) - 1;
	if (pm.tty) {
		/* over the last line: pad what it had beyond this one */
		fprintf(stderr, "\r%s%*s", line, pm.width > n ?
		    (int)(pm.width - n) : 0, "");
		pm.width = n;
		pm.shown = 1;
		if (done) {
			fputc('\n', stderr);
			pm.shown = 0;
		}
	} else
		fprintf(stderr, "%s\n", line);
	fflush(stderr);
	pm.printed = 1;
}

void
progress_update(double count, double frac)
{
	double t;

	if (!pm.active)
		return;
	pm.count = count;
	pm.frac = frac;
	t = now();
	if (progress_mode == PROGRESS_AUTO && t - pm.t0 < 1)
		return;		/* short jobs say nothing */
	if (pm.printed && t - pm.last < (pm.tty ? 0.2 : 1))
		return;
	pm.last = t;
	show(0);
}

void
progress_count(double count, double frac)
{
	pm.count = count;
	pm.frac = frac;
}

void
progress_done(void)
{
	if (pm.total > 0)
		pm.count = pm.total;	/* the phase is complete */
	if (pm.active && (pm.printed || progress_mode == PROGRESS_ON))
		show(1);
	pm.active = 0;
}

void
progress_clear(void)
{
	if (pm.shown) {
		fputc('\n', stderr);
		pm.shown = 0;
	}
}
