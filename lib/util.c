#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "progress.h"
#include "util.h"

static void	vwarnx(const char *, va_list);
static int	lower(int);
static int	near_rank(const char *, size_t, const char *);

const char *progname = "erkit";
void (*die_hook)(void);

static void
vwarnx(const char *fmt, va_list ap)
{
	progress_clear();
	fprintf(stderr, "%s: ", progname);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
}

void
die(const char *fmt, ...)
{
	va_list ap;
	void (*hook)(void) = die_hook;

	die_hook = NULL;	/* a failing hook must not loop */
	if (hook)
		hook();
	va_start(ap, fmt);
	vwarnx(fmt, ap);
	va_end(ap);
	exit(1);
}

void
warnx(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vwarnx(fmt, ap);
	va_end(ap);
}

int
errf(char *err, size_t size, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(err, size, fmt, ap);
	va_end(ap);
	return -1;
}

void *
xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);

	if (p == NULL)
		die("out of memory (%zu bytes)", n);
	return p;
}

void *
xrealloc(void *p, size_t n)
{
	p = realloc(p, n ? n : 1);
	if (p == NULL)
		die("out of memory (%zu bytes)", n);
	return p;
}

char *
xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;

	return memcpy(xmalloc(n), s, n);
}

/* A capacity of at least need: doubling, so appends cost O(1) amortised. */
size_t
grow(size_t cap, size_t need, size_t min)
{
	if (cap < min)
		cap = min;
	while (cap < need) {
		if (cap > SIZE_MAX / 2)
			die("out of memory (%zu bytes)", need);
		cap *= 2;
	}
	return cap;
}

static int
lower(int c)
{
	return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

/* 0: the same; 1: the same but for case; 2: one edit apart; 3: farther */
static int
near_rank(const char *a, size_t an, const char *b)
{
	size_t bn = strlen(b), i, j, d;
	const char *l, *s;
	size_t ln, sn;

	if (an == bn && memcmp(a, b, an) == 0)
		return 0;
	for (i = 0; i < an && i < bn && lower(a[i]) == lower(b[i]); i++)
		;
	if (i == an && i == bn)
		return 1;
	if ((an > bn ? an : bn) < 3)
		return 3;
	if (an == bn) {
		/* one letter changed, or two neighbours swapped */
		for (j = i + 1, d = 1; j < an; j++)
			d += lower(a[j]) != lower(b[j]);
		if (d == 1)
			return 2;
		if (i + 1 < an && lower(a[i]) == lower(b[i + 1]) &&
		    lower(a[i + 1]) == lower(b[i])) {
			for (j = i + 2; j < an; j++)
				if (lower(a[j]) != lower(b[j]))
					return 3;
			return 2;
		}
		return 3;
	}
	if (an + 1 == bn || bn + 1 == an) {
		/* one letter more in the longer: skip it at i */
		l = an > bn ? a : b;
		ln = an > bn ? an : bn;
		s = an > bn ? b : a;
		sn = an > bn ? bn : an;
		for (j = i; j < sn; j++)
			if (lower(s[j]) != lower(l[j + 1]))
				return 3;
		return ln == sn + 1 ? 2 : 3;
	}
	return 3;
}

const char *
nearest_name(const char *s, size_t len, const char *const *cand, size_t n)
{
	const char *best = NULL;
	int r, rbest = 3;
	size_t i;

	for (i = 0; i < n; i++) {
		if (cand[i] == NULL)
			continue;
		r = near_rank(s, len, cand[i]);
		if (r == 0)
			return NULL;	/* it is there: nothing to suggest */
		if (r < rbest) {
			rbest = r;
			best = cand[i];
		}
	}
	return best;
}

size_t
labels_index(struct labels *l, const char *s, size_t len, int *added)
{
	size_t i;

	*added = 0;
	if (l->last < l->n && l->len[l->last] == len &&
	    memcmp(l->s[l->last], s, len) == 0)
		return l->last;
	for (i = 0; i < l->n; i++)
		if (l->len[i] == len && memcmp(l->s[i], s, len) == 0)
			return l->last = i;
	l->s = xrealloc(l->s, (l->n + 1) * sizeof(*l->s));
	l->len = xrealloc(l->len, (l->n + 1) * sizeof(*l->len));
	l->s[i] = xmalloc(len + 1);
	memcpy(l->s[i], s, len);
	l->s[i][len] = '\0';
	l->len[i] = len;
	l->n++;
	*added = 1;
	return l->last = i;
}

void
labels_free(struct labels *l)
{
	size_t i;

	for (i = 0; i < l->n; i++)
		free(l->s[i]);
	free(l->s);
	free(l->len);
	memset(l, 0, sizeof(*l));
}

size_t
list_add(char *buf, size_t size, size_t n, int first, const char *name)
{
	int k = snprintf(buf + n, size - n, "%s%s", first ? "" : ", ", name);

	return n + (size_t)(k < 0 ? 0 : k);
}
