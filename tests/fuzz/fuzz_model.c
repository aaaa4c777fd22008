/*
 * libFuzzer harness for the model-file reader (lib/cheb.c): a model that
 * reads must evaluate inside, on and outside its bounds, and written back
 * by cheb_model_write it must read again as the same model, bit for bit.
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

static int	same_model(const struct cheb_model *, const struct cheb_model *);

static int
same_model(const struct cheb_model *a, const struct cheb_model *b)
{
	int d;

	if (a->nvar != b->nvar || a->absvar != b->absvar ||
	    a->method != b->method || a->ncoef != b->ncoef ||
	    strcmp(a->target, b->target) != 0)
		return 0;
	for (d = 0; d < a->nvar; d++)
		if (strcmp(a->name[d], b->name[d]) != 0 ||
		    a->deg[d] != b->deg[d] || memcmp(&a->lo[d], &b->lo[d],
		    sizeof(double)) != 0 || memcmp(&a->hi[d], &b->hi[d],
		    sizeof(double)) != 0)
			return 0;
	return a->ncoef == 0 || memcmp(a->c, b->c, a->ncoef *
	    sizeof(double)) == 0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct cheb_model m, m2;
	double v[CHEB_MAXVAR];
	char err[256], *text = NULL;
	size_t len = 0;
	FILE *f;
	int d, k, cl;

	if (cheb_model_parse((const char *)data, size, &m, err,
	    sizeof(err)) != 0) {
		if (strncmp(err, "line ", 5) != 0)
			abort();	/* every error names its line */
		cheb_model_free(&m);
		return 0;
	}
	if (m.nvar < 1 || m.nvar > CHEB_MAXVAR || m.ncoef != cheb_ncoef(m.nvar,
	    m.deg) || m.c == NULL)
		abort();
	for (k = 0; k < 5; k++) {
		for (d = 0; d < m.nvar; d++) {
			double lo = m.lo[d], hi = m.hi[d];

			v[d] = k == 0 ? lo : k == 1 ? hi : k == 2 ?
			    lo / 2 + hi / 2 : k == 3 ? -INFINITY : 1e300;
		}
		(void)cheb_eval(&m, v, &cl);
		if (k == 3 && !cl)
			abort();	/* outside: clamped, and said so */
	}
	/*
	 * Once fixed in the reader, now invariants of any model that reads:
	 * a Shepard model has its nodes, no variable is named "-" (which
	 * "# absolute -" uses for none), the absolute variable is one of
	 * the variables (a header line given twice is refused).
	 */
	for (d = 0; d < m.nvar; d++)
		if (strcmp(m.name[d], "-") == 0)
			abort();
	if ((m.method == CHEB_SHEPARD && m.nodes[0] == 0) ||
	    m.absvar >= m.nvar)
		abort();
	f = open_memstream(&text, &len);
	if (f == NULL)
		abort();
	if (cheb_model_write(f, &m) != 0)
		abort();
	fclose(f);
	if (cheb_model_parse(text, len, &m2, err, sizeof(err)) != 0) {
		fprintf(stderr, "written model does not read back: %s\n%s",
		    err, text);
		abort();
	}
	if (!same_model(&m, &m2))
		abort();
	free(text);
	cheb_model_free(&m);
	cheb_model_free(&m2);
	return 0;
}
