/*
 * Small things every program needs: the program's name for messages,
 * fatal errors, error messages into a buffer, allocation that cannot
 * fail quietly.
 */
#ifndef ERKIT_UTIL_H
#define ERKIT_UTIL_H

#include <stddef.h>

extern const char *progname;
/* run by die() before it exits, e.g. to flush the records already made */
extern void (*die_hook)(void);

void	die(const char *, ...) __attribute__((noreturn, format(printf, 1, 2)));
void	warnx(const char *, ...) __attribute__((format(printf, 1, 2)));
/* the message into err[0..size) (as snprintf), for functions that say
   why they failed; returns -1, their failure */
int	errf(char *err, size_t size, const char *fmt, ...)
	    __attribute__((format(printf, 3, 4)));
void	*xmalloc(size_t);
void	*xrealloc(void *, size_t);
char	*xstrdup(const char *);
size_t	grow(size_t cap, size_t need, size_t min);
/*
 * Labels in the order they first appear, for tallies grouped by label
 * (erident's groups, erpredict --summary-by): s[i] the i-th label, a
 * NUL-terminated copy, len[i] its length.
 */
struct labels {
	char **s;
	size_t *len;
	size_t n;
	size_t last;	/* the one found last (records come in runs) */
};
/* the index of the label s[0..len), added at the end if new (*added 1) */
size_t	labels_index(struct labels *, const char *s, size_t len, int *added);
void	labels_free(struct labels *);
/*
 * For messages, "a, b, c": name appended to the list of n < size bytes
 * in buf[0..size), after ", " unless it is the first.  The new length, as
 * snprintf counts it (>= size: cut short).
 */
size_t	list_add(char *buf, size_t size, size_t n, int first,
	    const char *name);
/*
 * For "did you mean": the name among cand[0..n) nearest to the len bytes
 * at s.  One that differs only in case comes first; then, for names of
 * three characters or more, one that differs (ignoring case) by a letter
 * changed, added or dropped, or two neighbours swapped.  NULL when there
 * is none, or when s is itself a candidate.
 */
const char *nearest_name(const char *s, size_t len, const char *const *cand,
	    size_t n);

#endif
