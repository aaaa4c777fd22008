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
 * For "did you mean": the name among cand[0..n) nearest to the len bytes
 * at s.  One that differs only in case comes first; then, for names of
 * three characters or more, one that differs (ignoring case) by a letter
 * changed, added or dropped, or two neighbours swapped.  NULL when there
 * is none, or when s is itself a candidate.
 */
const char *nearest_name(const char *s, size_t len, const char *const *cand,
	    size_t n);

#endif
