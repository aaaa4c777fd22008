/*
 * The checked whole-number parser of options (erk_whole) and the
 * "did you mean" helper (nearest_name).
 */
#include <limits.h>
#include <string.h>

#include "check.h"
#include "erk.h"
#include "util.h"

static int
whole(const char *s, long lo, long hi, long *v)
{
	return erk_whole(s, strlen(s), lo, hi, v);
}

static void
test_whole(void)
{
	long v = -7;

	CHECK(whole("0", 0, 10, &v) == 0 && v == 0);
	CHECK(whole("17", 1, 17, &v) == 0 && v == 17);
	CHECK(whole("-3", -5, 5, &v) == 0 && v == -3);
	CHECK(whole("18", 1, 17, &v) != 0);
	CHECK(whole("0", 1, 17, &v) != 0);
	/* the bug: 4294967298 = 2^32 + 2 is not 2 */
	CHECK(whole("4294967298", 2, 100000, &v) != 0);
	CHECK(whole("4294967298", 0, LONG_MAX, &v) == 0 &&
	    v == 4294967298L);
	CHECK(whole("9223372036854775807", 0, LONG_MAX, &v) == 0 &&
	    v == LONG_MAX);
	CHECK(whole("9223372036854775808", 0, LONG_MAX, &v) != 0);
	CHECK(whole("-9223372036854775808", LONG_MIN, 0, &v) == 0 &&
	    v == LONG_MIN);
	CHECK(whole("-9223372036854775809", LONG_MIN, 0, &v) != 0);
	CHECK(whole("99999999999999999999999", 0, LONG_MAX, &v) != 0);
	/* only digits: no sign but '-', no space, no exponent, no hex */
	CHECK(whole("", 0, 10, &v) != 0);
	CHECK(whole("-", -10, 10, &v) != 0);
	CHECK(whole("+3", 0, 10, &v) != 0);
	CHECK(whole(" 3", 0, 10, &v) != 0);
	CHECK(whole("3 ", 0, 10, &v) != 0);
	CHECK(whole("1e3", 0, 10000, &v) != 0);
	CHECK(whole("0x10", 0, 100, &v) != 0);
	CHECK(whole("3.0", 0, 10, &v) != 0);
	/* a prefix only: "3x4" read as its first 1 byte */
	CHECK(erk_whole("3x4", 1, 2, 10, &v) == 0 && v == 3);
}

static const char *
near(const char *s, const char *const *c, size_t n)
{
	return nearest_name(s, strlen(s), c, n);
}

static void
test_nearest(void)
{
	static const char *const cols[] = { "t", "x", "V", "f" };
	static const char *const opts[] = { "tau_y", "eta", "h", "b",
		"window", "Q", "U" };
	static const char *const two[] = { "Stress", "stres" };
	const char *r;

	r = near("v", cols, 4);
	CHECK(r && strcmp(r, "V") == 0);
	/* one letter off, but names this short are all one letter apart */
	CHECK(near("y", cols, 4) == NULL);
	CHECK(near("q", opts, 7) && strcmp(near("q", opts, 7), "Q") == 0);
	CHECK(near("hh", opts, 7) == NULL);
	r = near("tauy", opts, 7);	/* a letter dropped */
	CHECK(r && strcmp(r, "tau_y") == 0);
	r = near("tau_yy", opts, 7);	/* a letter added */
	CHECK(r && strcmp(r, "tau_y") == 0);
	r = near("tua_y", opts, 7);	/* two swapped */
	CHECK(r && strcmp(r, "tau_y") == 0);
	r = near("tau_z", opts, 7);	/* one changed */
	CHECK(r && strcmp(r, "tau_y") == 0);
	r = near("TAU_Y", opts, 7);	/* case */
	CHECK(r && strcmp(r, "tau_y") == 0);
	r = near("Eta", opts, 7);
	CHECK(r && strcmp(r, "eta") == 0);
	r = near("windows", opts, 7);
	CHECK(r && strcmp(r, "window") == 0);
	CHECK(near("tau", opts, 7) == NULL);	/* two letters off */
	CHECK(near("wnidwo", opts, 7) == NULL);
	CHECK(near("tau_y", opts, 7) == NULL);	/* there: no suggestion */
	/* case alone beats a letter */
	r = near("stress", two, 2);
	CHECK(r && strcmp(r, "Stress") == 0);
	CHECK(near("v", NULL, 0) == NULL);
}

static void
test_labels(void)
{
	struct labels l = { 0 };
	int added;

	CHECK(labels_index(&l, "b17", 1, &added) == 0 && added);
	CHECK(labels_index(&l, "a", 1, &added) == 1 && added);
	CHECK(labels_index(&l, "b", 1, &added) == 0 && !added);
	CHECK(labels_index(&l, "a", 1, &added) == 1 && !added);
	CHECK(labels_index(&l, "", 0, &added) == 2 && added);
	/* a NUL inside: the length decides */
	CHECK(labels_index(&l, "a\0x", 3, &added) == 3 && added);
	CHECK(labels_index(&l, "a\0x", 3, &added) == 3 && !added);
	CHECK(l.n == 4 && strcmp(l.s[0], "b") == 0 && l.len[3] == 3 &&
	    strcmp(l.s[2], "") == 0);
	labels_free(&l);
	CHECK(l.n == 0 && l.s == NULL);
}

static void
test_list(void)
{
	char b[8], e[16];
	size_t n = 0;

	n = list_add(b, sizeof(b), n, 1, "x");
	n = list_add(b, sizeof(b), n, 0, "v");
	CHECK(n == 4 && strcmp(b, "x, v") == 0);
	n = list_add(b, sizeof(b), n, 0, "long");
	CHECK(n == 10 && strcmp(b, "x, v, l") == 0);	/* cut short */
	CHECK(errf(e, sizeof(e), "%s %d", "no", 42) == -1 &&
	    strcmp(e, "no 42") == 0);
	CHECK(errf(e, 4, "%s", "truncated") == -1 && strcmp(e, "tru") == 0);
}

int
main(int argc, char **argv)
{
	(void)argc;
	test_whole();
	test_nearest();
	test_labels();
	test_list();
	return check_report(argv[0]);
}
