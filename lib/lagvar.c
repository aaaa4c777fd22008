/* Lagged variables of the Chebyshev models: see lagvar.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lagvar.h"
#include "num.h"
#include "util.h"

int
lagvar_parse(const char *name, int allow_cv, struct lagvar *lv, char *err,
    size_t esz)
{
	const char *col, *comma, *rate, *close;
	size_t n;
	double x;

	if (strncmp(name, "lag(", 4) != 0)
		return 0;
	col = name + 4;
	n = strcspn(col, " \t\r\n(),=#");
	comma = col + n;
	if (n == 0 || *comma != ',')
		return errf(err, esz, "%s: expected lag(COLUMN,RATE), the "
		    "column a name", name);
	if (n >= LAGVAR_NAMESZ)
		return errf(err, esz, "%s: the column's name is too long",
		    name);
	rate = comma + 1;
	if ((close = strchr(rate, ')')) == NULL || close[1] != '\0')
		return errf(err, esz, "%s: expected lag(COLUMN,RATE) with "
		    "nothing after the ')'", name);
	if (allow_cv && close - rate == 2 && strncmp(rate, "cv", 2) == 0)
		x = LAGVAR_CV;
	else if (num_parse(rate, (size_t)(close - rate), &x) != NUM_OK ||
	    !isfinite(x) || !(x > 0))
		return errf(err, esz, "%s: the rate must be a number > 0 "
		    "(1/s)%s, not '%.*s'", name, allow_cv ? " or cv" : "",
		    (int)(close - rate), rate);
	memcpy(lv->col, col, n);
	lv->col[n] = '\0';
	lv->rate = x;
	lagvar_reset(lv);
	return 1;
}

int
lagvar_name(char *buf, size_t size, const char *col, double rate)
{
	char r[NUM_BUFSZ];

	num_format(rate, r);
	return snprintf(buf, size, "lag(%s,%s)", col, r);
}

void
lagvar_reset(struct lagvar *lv)
{
	lag_init(&lv->lag, lv->rate);
}

double
lagvar_next(struct lagvar *lv, double t, double u)
{
	if (isnan(t) || isnan(u))
		return NAN;
	return lag_next(&lv->lag, t, u);
}

size_t
lagvar_item(const char *s)
{
	size_t i;
	int depth = 0;

	for (i = 0; s[i] != '\0'; i++)
		if (s[i] == '(')
			depth++;
		else if (s[i] == ')' && depth > 0)
			depth--;
		else if (s[i] == ',' && depth == 0)
			break;
	return i;
}
