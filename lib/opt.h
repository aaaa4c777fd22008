/*
 * Small pieces for reading option values and the like, with no I/O and
 * no error policy of their own (erk.h wraps them in usage errors): the
 * length of an array, a name's index in a table of names, the items of
 * a comma list, and the NAME=VALUE split of an item.
 */
#ifndef ERKIT_OPT_H
#define ERKIT_OPT_H

#include <stddef.h>

/* the number of elements of an array (not of a pointer) */
#define LEN(a)	(sizeof(a) / sizeof((a)[0]))

/* the index of s among names[0..n), or -1 */
int	opt_index(const char *s, const char *const *names, size_t n);

/* flags of opt_item */
#define OPT_SKIP_EMPTY	0x01	/* ",a,,b," is a, b (as strtok reads it);
				   otherwise "", a, "", b, "" */
#define OPT_PARENS	0x02	/* a comma inside parentheses separates
				   nothing: x,lag(u,100) is two items */

/*
 * The next item of the comma list at *list, which it cuts in place (as
 * strsep does): the item, NUL-terminated, and *list moved past it; NULL
 * at the end of the list (*list NULL).  An empty list is one empty item
 * unless OPT_SKIP_EMPTY.
 */
char	*opt_item(char **list, int flags);

/* the items of a comma list, each a copy, as opt_item reads them */
char	**opt_split(const char *s, int flags, size_t *n);

/*
 * NAME=VALUE: the VALUE of item, its '=' cut to a NUL so that item is
 * the NAME; NULL (and item untouched) when there is no '='.
 */
char	*opt_value(char *item);

/*
 * "a, b or c" (or "a or b", "a") of names[0..n) into buf; returns buf.
 */
char	*opt_either(char *buf, size_t size, const char *const *names,
	    size_t n);

#endif
