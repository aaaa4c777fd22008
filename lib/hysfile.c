/*
 * The hysteretic model file: the erfit model family's "# key value"
 * header, then one row per parameter with its coefficients in the
 * control and their standard errors:
 *
 *	# erident hysteresis model 1
 *	# model spencer
 *	# control I
 *	# lag 190			(the rate eta, 1/s, or none)
 *	# ... (records, e, rms: what the fit said; ignored when read)
 *	# parameter p0 p1 p2 se0 se1 se2
 *	alpha 14000 69500 0 - - -
 *	...
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hysfile.h"
#include "num.h"

#define MAXTOK	16

static int	ferr(char *, size_t, long, const char *, ...)
		    __attribute__((format(printf, 4, 5)));
static int	split(char *, char **);
static int	number(const char *, double *);

static void
put(FILE *fp, double x)
{
	char buf[NUM_BUFSZ];

	if (isnan(x))
		fputs("-", fp);
	else {
		num_format(x, buf);
		fputs(buf, fp);
	}
}

int
hys_model_write(FILE *fp, const struct hys_model *m, const char *control,
    const struct hys_fit *fit)
{
	static const char *conv[2] = {
		"f = c0 v + k0 x + alpha z + f0; z' = -gamma |v| z |z|^(n-1) "
		"- beta v |z|^n + A v",
		"f = c1 y' + k1 x + f0; y' = (alpha z + c0 v + k0 (x - y)) / "
		"(c0 + c1); z' = -gamma |v - y'| z |z|^(n-1) - beta (v - y') "
		"|z|^n + A (v - y')"
	};
	int j, k;

	fprintf(fp, "%s\n# model %s\n# control %s\n# lag ", HYS_MAGIC,
	    hys_kind_names[m->kind], control);
	if (isinf(m->eta))
		fputs("none", fp);
	else
		put(fp, m->eta);
	fputs("\n# hmax ", fp);
	put(fp, m->hmax);
	fputc('\n', fp);
	if (fit != NULL) {
		fprintf(fp, "# records %zu\n# tests %zu\n# e ", fit->n,
		    fit->ntests);
		put(fp, fit->e);
		fputs("\n# rms ", fp);
		put(fp, fit->rms);
		fprintf(fp, "\n# iterations %d\n# converged %s\n# parameters "
		    "%d\n# rcond ", fit->iter, fit->converged ? "yes" : "no",
		    fit->nparam);
		put(fp, fit->rcond);
		fputs("\n# se_eta ", fp);
		put(fp, fit->se_eta);
		fputc('\n', fp);
	}
	fprintf(fp, "# convention %s; every parameter p(u) = p0 + p1 u + "
	    "p2 u^2 of the control u through its lag u' = -eta (u - %s); SI "
	    "units (N, m, s); se '-': not determined (fixed, at a bound, or "
	    "not seen by the records)\n", conv[m->kind], control);
	fputs("# parameter p0 p1 p2 se0 se1 se2\n", fp);
	for (j = 0; j < HYS_NP; j++) {
		fputs(hys_param_names[j], fp);
		for (k = 0; k < 3; k++) {
			fputc(' ', fp);
			put(fp, m->p[j][k]);
		}
		for (k = 0; k < 3; k++) {
			fputc(' ', fp);
			put(fp, fit != NULL ? fit->se[j][k] : NAN);
		}
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}

static int
ferr(char *err, size_t esz, long line, const char *fmt, ...)
{
	va_list ap;
	int n = line > 0 ? snprintf(err, esz, "line %ld: ", line) : 0;

	if (n < 0 || (size_t)n >= esz)
		n = 0;
	va_start(ap, fmt);
	vsnprintf(err + n, esz - (size_t)n, fmt, ap);
	va_end(ap);
	return -1;
}

/* the blank-separated words of a line, at most MAXTOK (then MAXTOK + 1) */
static int
split(char *s, char **tok)
{
	int n = 0;

	for (;;) {
		while (*s == ' ' || *s == '\t')
			s++;
		if (*s == '\0' || *s == '\n' || *s == '\r')
			return n;
		if (n > MAXTOK)
			return n;
		tok[n++] = s;
		while (*s && *s != ' ' && *s != '\t' && *s != '\n' &&
		    *s != '\r')
			s++;
		if (*s)
			*s++ = '\0';
	}
}

static int
number(const char *s, double *x)
{
	return num_parse(s, strlen(s), x) == NUM_OK && isfinite(*x) ? 0 : -1;
}

int
hys_model_read(FILE *fp, struct hys_model *m, char *control, size_t csz,
    char *err, size_t esz)
{
	char buf[1024], *tok[MAXTOK + 2];
	int n, j, k, seen[HYS_NP] = { 0 }, have_model = 0, have_control = 0;
	int have_lag = 0;
	long line = 0;

	memset(m, 0, sizeof *m);
	m->eta = INFINITY;
	while (fgets(buf, sizeof buf, fp) != NULL) {
		line++;
		if (strchr(buf, '\n') == NULL && !feof(fp))
			return ferr(err, esz, line, "line too long");
		if (line == 1) {
			if (strncmp(buf, "# erfit model", 13) == 0)
				return ferr(err, esz, 0, "a Chebyshev model "
				    "(erfit), not a hysteretic one (erident "
				    "hysteresis)");
			if (strncmp(buf, HYS_MAGIC, strlen(HYS_MAGIC)) != 0 ||
			    (buf[strlen(HYS_MAGIC)] != '\n' &&
			    buf[strlen(HYS_MAGIC)] != '\r'))
				return ferr(err, esz, 0, "not a hysteretic model "
				    "file: its first line is not '%s'",
				    HYS_MAGIC);
			continue;
		}
		n = split(buf, tok);
		if (n == 0)
			continue;
		if (strcmp(tok[0], "#") == 0) {
			if (n < 2)
				continue;
			if (strcmp(tok[1], "model") == 0) {
				if (n != 3)
					return ferr(err, esz, line, "model: "
					    "bouc-wen or spencer");
				for (k = 0; k < 2; k++)
					if (strcmp(tok[2], hys_kind_names[k]) ==
					    0)
						break;
				if (k == 2)
					return ferr(err, esz, line, "model: "
					    "bouc-wen or spencer, not '%s'",
					    tok[2]);
				m->kind = k;
				have_model = 1;
			} else if (strcmp(tok[1], "control") == 0) {
				if (n != 3 || strlen(tok[2]) >= csz)
					return ferr(err, esz, line, "control: "
					    "one column name");
				strcpy(control, tok[2]);
				have_control = 1;
			} else if (strcmp(tok[1], "lag") == 0) {
				if (n == 3 && strcmp(tok[2], "none") == 0)
					m->eta = INFINITY;
				else if (n != 3 || number(tok[2], &m->eta) ||
				    !(m->eta > 0))
					return ferr(err, esz, line, "lag: a rate "
					    "> 0 (1/s) or none");
				have_lag = 1;
			} else if (strcmp(tok[1], "hmax") == 0) {
				if (n != 3 || number(tok[2], &m->hmax) ||
				    m->hmax < 0)
					return ferr(err, esz, line, "hmax: a "
					    "time >= 0 (s)");
			}
			continue;
		}
		for (j = 0; j < HYS_NP; j++)
			if (strcmp(tok[0], hys_param_names[j]) == 0)
				break;
		if (j == HYS_NP)
			return ferr(err, esz, line, "unknown parameter '%s'",
			    tok[0]);
		if (seen[j])
			return ferr(err, esz, line, "parameter %s given twice",
			    tok[0]);
		if (n != 4 && n != 7)
			return ferr(err, esz, line, "%s: expected p0 p1 p2 "
			    "[se0 se1 se2]", tok[0]);
		for (k = 0; k < 3; k++)
			if (number(tok[1 + k], &m->p[j][k]))
				return ferr(err, esz, line, "%s: not a finite "
				    "number: '%s'", tok[0], tok[1 + k]);
		seen[j] = 1;
	}
	if (ferror(fp))
		return ferr(err, esz, 0, "read error: %s", strerror(errno));
	if (line == 0)
		return ferr(err, esz, 0, "empty model file");
	if (!have_model || !have_control || !have_lag)
		return ferr(err, esz, 0, "the header needs '# model', "
		    "'# control' and '# lag'");
	for (j = 0; j < HYS_NP; j++)
		if (!seen[j])
			return ferr(err, esz, 0, "parameter %s missing",
			    hys_param_names[j]);
	return 0;
}

int
hys_file_is_model(FILE *fp)
{
	char buf[64];
	int r = 0;

	if (fgets(buf, sizeof buf, fp) != NULL)
		r = strncmp(buf, HYS_MAGIC, strlen(HYS_MAGIC)) == 0;
	rewind(fp);
	return r;
}
