/*
 * Lagged variables of the Chebyshev models: a model variable named
 * lag(COL,RATE) is the first-order lag of the quantity COL,
 *
 *	du_f/dt = -RATE (u_f - u),	RATE in 1/s,
 *
 * computed along the records in input order by lag_next (lag.h: exact for
 * u linear between samples), from COL and the time t.  The name alone
 * says how, so a model file whose variables include lag(u,100) is applied
 * by erpredict(1) recomputing u_f from u and t the way erfit(1) did.
 * erfit also takes lag(COL,cv): the rate is to be chosen by
 * cross-validation.
 */
#ifndef ERKIT_LAGVAR_H
#define ERKIT_LAGVAR_H

#include <stddef.h>

#include "lag.h"

#define LAGVAR_NAMESZ	64	/* a quantity's name, with the NUL */
#define LAGVAR_CV	0.0	/* the rate of lag(COL,cv): to be chosen */

struct lagvar {
	char col[LAGVAR_NAMESZ];	/* the quantity lagged */
	double rate;			/* 1/s, finite and > 0; or LAGVAR_CV */
	struct lag lag;			/* the state along the records */
};

/*
 * Is name a lagged variable?  0: no (it does not start with "lag(");
 * 1: yes, *lv set and its lag started (lagvar_reset); -1: a malformed
 * one, the reason in err.  COL is a name without blanks, '(', ')', ',',
 * '=' or '#'; RATE a number, finite and > 0, or with allow_cv the word
 * cv.
 */
int	lagvar_parse(const char *name, int allow_cv, struct lagvar *lv,
	    char *err, size_t esz);
/*
 * The name of the lag of col at rate (the shortest number that reads back
 * to rate) in buf; its length, which is >= size when it did not fit.
 */
int	lagvar_name(char *buf, size_t size, const char *col, double rate);
/* start again: the next record's u_f is its u */
void	lagvar_reset(struct lagvar *);
/*
 * u_f at the record (t, u), in record order: lag_next, so it starts at
 * the first record's u and again wherever t does not increase.  A record
 * whose t or u is NaN (a bad record) is left out: NAN is returned and the
 * state is that of the record before it.
 */
double	lagvar_next(struct lagvar *, double t, double u);
/*
 * The length of the first item of a comma-separated list: up to the first
 * comma outside parentheses (so x,v,lag(u,100) has three items).
 */
size_t	lagvar_item(const char *s);

#endif
