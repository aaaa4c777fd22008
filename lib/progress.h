/*
 * A progress meter on standard error, never on standard output, for
 * jobs that run longer than about a second (erkit(7), PROGRESS):
 *
 *	erfit: reading: 120000 records (65%)
 *	erfit: cross-validation: 3/9 degree tuples (33%)
 *
 * rewritten in place on a terminal and ended with ", done."; when forced
 * on to a file or pipe, one line per update (at most one a second) and
 * a last line per phase.  By default (PROGRESS_AUTO) it shows only when
 * standard error is a terminal and standard output is not (output on the
 * terminal is its own sign of life, and a meter would break it up), and
 * only once the phase has run for a second.
 */
#ifndef ERKIT_PROGRESS_H
#define ERKIT_PROGRESS_H

enum { PROGRESS_AUTO, PROGRESS_ON, PROGRESS_OFF };

extern int progress_mode;	/* --progress, --no-progress */

/* a phase: what it does, the unit counted, the count at its end (0:
   not known) */
void	progress_start(const char *what, const char *unit, double total);
/* count done so far; frac the share done when total is 0 (< 0: not
   known).  It reads the clock: call it every few hundred records, or
   per slow step. */
void	progress_update(double count, double frac);
/* the count (and share) so far, without showing it: for the last */
void	progress_count(double count, double frac);
/* the phase is over (the count its total, if it has one): ", done." after the meter, if one was shown (and
   always when forced on) */
void	progress_done(void);
/* before a message: end a meter line shown on the terminal */
void	progress_clear(void);

#endif
