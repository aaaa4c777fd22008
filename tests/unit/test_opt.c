/*
 * The option-value pieces of lib/opt.c: a name's index, the items of a
 * comma list (strsep-like, strtok-like, parentheses), NAME=VALUE, and
 * the "a, b or c" of a message.
 */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "opt.h"

/* the items of list as opt_item reads them, joined by '|' */
static const char *
items(const char *list, int flags)
{
	static char out[256];
	char buf[128], *p = buf, *it;
	int first = 1;

	strcpy(buf, list);
	out[0] = '\0';
	while ((it = opt_item(&p, flags)) != NULL) {
		if (!first)
			strcat(out, "|");
		strcat(out, "<");
		strcat(out, it);
		strcat(out, ">");
		first = 0;
	}
	return out;
}

static void
test_index(void)
{
	static const char *const names[] = { "lsq", "shepard" };

	CHECK(LEN(names) == 2);
	CHECK(opt_index("lsq", names, LEN(names)) == 0);
	CHECK(opt_index("shepard", names, LEN(names)) == 1);
	CHECK(opt_index("Lsq", names, LEN(names)) == -1);
	CHECK(opt_index("ls", names, LEN(names)) == -1);	/* no prefixes */
	CHECK(opt_index("", names, LEN(names)) == -1);
}

static void
test_items(void)
{
	/* as strsep(3): every comma separates, empty items kept */
	CHECK(strcmp(items("a,b", 0), "<a>|<b>") == 0);
	CHECK(strcmp(items("", 0), "<>") == 0);
	CHECK(strcmp(items(",a,,b,", 0), "<>|<a>|<>|<b>|<>") == 0);
	/* as strtok(3): empty items skipped, an empty list has none */
	CHECK(strcmp(items(",a,,b,", OPT_SKIP_EMPTY), "<a>|<b>") == 0);
	CHECK(strcmp(items("", OPT_SKIP_EMPTY), "") == 0);
	CHECK(strcmp(items(",,", OPT_SKIP_EMPTY), "") == 0);
	/* parentheses: lag(u,100) is one item; a stray ')' is a letter */
	CHECK(strcmp(items("x,lag(u,100),v", OPT_PARENS),
	    "<x>|<lag(u,100)>|<v>") == 0);
	CHECK(strcmp(items("x,lag(u,100),v", 0),
	    "<x>|<lag(u>|<100)>|<v>") == 0);
	CHECK(strcmp(items("a),b", OPT_PARENS), "<a)>|<b>") == 0);
	CHECK(strcmp(items("f(a,(b,c)),d", OPT_PARENS), "<f(a,(b,c))>|<d>")
	    == 0);
	CHECK(strcmp(items("lag(u,", OPT_PARENS), "<lag(u,>") == 0);
}

static void
test_split(void)
{
	char **v;
	size_t n;

	v = opt_split("x,,lag(u,1)", OPT_PARENS, &n);
	CHECK(n == 3 && strcmp(v[0], "x") == 0 && strcmp(v[1], "") == 0 &&
	    strcmp(v[2], "lag(u,1)") == 0);
	while (n > 0)
		free(v[--n]);
	free(v);
	v = opt_split("", OPT_SKIP_EMPTY, &n);
	CHECK(n == 0);
	free(v);
}

static void
test_value(void)
{
	char a[] = "h=1e-3", b[] = "h", c[] = "=x", d[] = "a=b=c";
	char *v;

	v = opt_value(a);
	CHECK(v && strcmp(a, "h") == 0 && strcmp(v, "1e-3") == 0);
	CHECK(opt_value(b) == NULL && strcmp(b, "h") == 0);
	v = opt_value(c);
	CHECK(v && strcmp(c, "") == 0 && strcmp(v, "x") == 0);
	v = opt_value(d);	/* the first '=' */
	CHECK(v && strcmp(d, "a") == 0 && strcmp(v, "b=c") == 0);
}

static void
test_either(void)
{
	static const char *const one[] = { "dyke1996" };
	static const char *const two[] = { "slit", "annulus" };
	static const char *const three[] = { "sine", "triangle", "random" };
	char buf[64];

	CHECK(strcmp(opt_either(buf, sizeof(buf), one, 1), "dyke1996") == 0);
	CHECK(strcmp(opt_either(buf, sizeof(buf), two, 2), "slit or annulus")
	    == 0);
	CHECK(strcmp(opt_either(buf, sizeof(buf), three, 3),
	    "sine, triangle or random") == 0);
	/* cut, never overrun */
	CHECK(strcmp(opt_either(buf, 8, three, 3), "sine, t") == 0);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_index();
	test_items();
	test_split();
	test_value();
	test_either();
	return check_report(argv[0]);
}
