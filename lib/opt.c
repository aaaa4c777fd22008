/*
 * Option values: names, comma lists, NAME=VALUE (see opt.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "opt.h"
#include "util.h"

int
opt_index(const char *s, const char *const *names, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (strcmp(s, names[i]) == 0)
			return (int)i;
	return -1;
}

char *
opt_item(char **list, int flags)
{
	char *s, *p;
	int depth;

	do {
		if ((s = *list) == NULL)
			return NULL;
		for (p = s, depth = 0; *p; p++)
			if ((flags & OPT_PARENS) && *p == '(')
				depth++;
			else if ((flags & OPT_PARENS) && *p == ')' && depth > 0)
				depth--;
			else if (*p == ',' && depth == 0)
				break;
		if (*p == ',') {
			*p = '\0';
			*list = p + 1;
		} else
			*list = NULL;
	} while ((flags & OPT_SKIP_EMPTY) && *s == '\0');
	return s;
}

char **
opt_split(const char *s, int flags, size_t *n)
{
	char *list = xstrdup(s), *p = list, *item, **v = NULL;

	for (*n = 0; (item = opt_item(&p, flags)) != NULL; (*n)++) {
		v = xrealloc(v, (*n + 1) * sizeof(*v));
		v[*n] = xstrdup(item);
	}
	free(list);
	return v;
}

char *
opt_value(char *item)
{
	char *eq = strchr(item, '=');

	if (eq == NULL)
		return NULL;
	*eq = '\0';
	return eq + 1;
}

char *
opt_either(char *buf, size_t size, const char *const *names, size_t n)
{
	size_t i, k = 0;

	buf[0] = '\0';
	for (i = 0; i < n && k < size; i++)
		k += (size_t)snprintf(buf + k, size - k, "%s%s", i == 0 ? "" :
		    i + 1 == n ? " or " : ", ", names[i]);
	return buf;
}
