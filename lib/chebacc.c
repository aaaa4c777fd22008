/*
 * The accumulator of the Chebyshev fits: records in, sums out, summed in
 * worker threads (the one part of the library that uses threads).  See
 * cheb.h.
 */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "cheb.h"
#include "chebint.h"
#include "util.h"

/*
 * The accumulator: records in blocks of CHEB_BLOCK, each block summed on
 * its own (by a worker thread) and added to the total in block order, so
 * the sums do not depend on the number of threads or their timing.
 */

struct block {
	double *v;		/* CHEB_BLOCK records of nvar + 1 values */
	int *fold;
	size_t n;
	long seq;
};

struct worker {
	struct cheb_acc *a;
	struct cheb_sums loc;
	struct cheb_work *w;
	pthread_t tid;
};

struct cheb_acc {
	struct cheb_model m;	/* the setup; bounds filled in at the end
				   when they come from the data */
	int folds, nthreads, nv, keep, started;
	long cvblock;
	int given[CHEB_MAXVAR];	/* bounds given, not from the data */
	double *kept;		/* keep: every record */
	size_t nkept, capkept;
	double lo[CHEB_MAXVAR], hi[CHEB_MAXVAR], tlo, thi;
	double nrec, nclamped;
	long index;		/* records so far, for the folds */
	struct cheb_sums total;
	struct block *blocks, *cur;
	size_t nblocks;
	/* threads */
	struct worker *wk;
	int nwk;
	pthread_mutex_t mu;
	pthread_cond_t work, freed, turn;
	struct block **queue, **idle;
	size_t qhead, qlen, nfree;
	long nextseq, merged;
	int done;
};

static void	sum_block(const struct cheb_acc *, struct cheb_sums *,
		    struct cheb_work *, const struct block *);
static void	*worker_main(void *);
static int	acc_start(struct cheb_acc *, char *, size_t);
static void	acc_submit(struct cheb_acc *);
static void	acc_put(struct cheb_acc *, const double *);
static void	acc_stop(struct cheb_acc *);

void (*cheb_acc_progress)(double, double);

struct cheb_acc *
cheb_acc_new(const struct cheb_model *m, int folds, long cvblock,
    int nthreads, char *err, size_t esz)
{
	struct cheb_acc *a;
	int d;

	if (cheb_check_setup(m, 0, err, esz))
		return NULL;
	if (folds < 1 || folds > 1000 || cvblock < 1) {
		errf(err, esz, "1 to 1000 folds and a block of 1 record or "
		    "more");
		return NULL;
	}
	a = xmalloc(sizeof(*a));
	memset(a, 0, sizeof(*a));
	a->m = *m;
	a->m.c = NULL;
	a->folds = folds;
	a->cvblock = cvblock;
	a->nthreads = nthreads < 1 ? 1 : nthreads > 64 ? 64 : nthreads;
	a->nv = m->nvar + 1;
	a->tlo = a->thi = NAN;
	for (d = 0; d < m->nvar; d++) {
		a->given[d] = isfinite(m->lo[d]) && isfinite(m->hi[d]) &&
		    m->lo[d] <= m->hi[d];
		if (!a->given[d])
			a->keep = 1;
		a->lo[d] = INFINITY;
		a->hi[d] = -INFINITY;
	}
	if (!a->keep && acc_start(a, err, esz)) {
		cheb_acc_free(a);
		return NULL;
	}
	return a;
}

/* The total sums and the workers, once the bounds are known. */
static int
acc_start(struct cheb_acc *a, char *err, size_t esz)
{
	size_t i, nb;
	int t;

	if (cheb_sums_init(&a->total, &a->m, a->folds, err, esz))
		return -1;
	a->started = 1;
	a->nwk = a->nthreads > 1 ? a->nthreads : 0;
	/* enough blocks to keep every worker busy while one is filled */
	nb = a->nblocks = (size_t)(a->nwk ? 2 * a->nwk + 1 : 1);
	a->blocks = xmalloc(nb * sizeof(*a->blocks));
	a->idle = xmalloc(nb * sizeof(*a->idle));
	a->queue = xmalloc(nb * sizeof(*a->queue));
	for (i = 0; i < nb; i++) {
		a->blocks[i].v = xmalloc(CHEB_BLOCK * (size_t)a->nv *
		    sizeof(double));
		a->blocks[i].fold = xmalloc(CHEB_BLOCK * sizeof(int));
		a->blocks[i].n = 0;
		a->idle[i] = &a->blocks[i];
	}
	a->nfree = nb;
	a->cur = a->idle[--a->nfree];
	a->wk = xmalloc((size_t)(a->nwk ? a->nwk : 1) * sizeof(*a->wk));
	memset(a->wk, 0, (size_t)(a->nwk ? a->nwk : 1) * sizeof(*a->wk));
	for (t = 0; t < (a->nwk ? a->nwk : 1); t++) {
		a->wk[t].a = a;
		if (cheb_sums_init(&a->wk[t].loc, &a->m, a->folds, err, esz))
			return -1;
		a->wk[t].w = cheb_work_new(&a->wk[t].loc);
	}
	if (!a->nwk)
		return 0;
	pthread_mutex_init(&a->mu, NULL);
	pthread_cond_init(&a->work, NULL);
	pthread_cond_init(&a->freed, NULL);
	pthread_cond_init(&a->turn, NULL);
	for (t = 0; t < a->nwk; t++)
		if (pthread_create(&a->wk[t].tid, NULL, worker_main,
		    &a->wk[t]) != 0)
			break;
	if (t == 0)
		die("cannot start a thread");
	a->nwk = t;	/* fewer, if the system refused some */
	return 0;
}

static void
sum_block(const struct cheb_acc *a, struct cheb_sums *loc,
    struct cheb_work *w, const struct block *b)
{
	double u[CHEB_MAXVAR];
	const double *r;
	size_t i;
	int d;

	cheb_sums_zero(loc);
	for (i = 0; i < b->n; i++) {
		r = b->v + i * (size_t)a->nv;
		for (d = 0; d < a->m.nvar; d++)
			u[d] = cheb_map(r[d], a->total.m.lo[d],
			    a->total.m.hi[d]);
		cheb_accumulate(loc, w, u, r[a->m.nvar], b->fold[i]);
	}
}

static void *
worker_main(void *arg)
{
	struct worker *me = arg;
	struct cheb_acc *a = me->a;
	struct block *b;

	for (;;) {
		pthread_mutex_lock(&a->mu);
		while (a->qlen == 0 && !a->done)
			pthread_cond_wait(&a->work, &a->mu);
		if (a->qlen == 0) {
			pthread_mutex_unlock(&a->mu);
			return NULL;
		}
		b = a->queue[a->qhead];
		a->qhead = (a->qhead + 1) % a->nblocks;
		a->qlen--;
		pthread_mutex_unlock(&a->mu);

		sum_block(a, &me->loc, me->w, b);

		pthread_mutex_lock(&a->mu);
		while (a->merged != b->seq)
			pthread_cond_wait(&a->turn, &a->mu);
		cheb_sums_add_arrays(&a->total, &me->loc);
		a->merged++;
		b->n = 0;
		a->idle[a->nfree++] = b;
		pthread_cond_broadcast(&a->turn);
		pthread_cond_signal(&a->freed);
		pthread_mutex_unlock(&a->mu);
	}
}

/* The current block is full (or the data ended): sum it. */
static void
acc_submit(struct cheb_acc *a)
{
	struct block *b = a->cur;

	if (b->n == 0)
		return;
	if (!a->nwk) {
		sum_block(a, &a->wk[0].loc, a->wk[0].w, b);
		cheb_sums_add_arrays(&a->total, &a->wk[0].loc);
		b->n = 0;
		return;
	}
	pthread_mutex_lock(&a->mu);
	b->seq = a->nextseq++;
	a->queue[(a->qhead + a->qlen) % a->nblocks] = b;
	a->qlen++;
	pthread_cond_signal(&a->work);
	while (a->nfree == 0)
		pthread_cond_wait(&a->freed, &a->mu);
	a->cur = a->idle[--a->nfree];
	pthread_mutex_unlock(&a->mu);
}

/* one record of nv values into the current block */
static void
acc_put(struct cheb_acc *a, const double *r)
{
	struct block *b = a->cur;

	memcpy(b->v + b->n * (size_t)a->nv, r, (size_t)a->nv *
	    sizeof(double));
	b->fold[b->n] = (int)((a->index / a->cvblock) % a->folds);
	a->index++;
	if (++b->n == CHEB_BLOCK)
		acc_submit(a);
}

void
cheb_acc_add(struct cheb_acc *a, const double *x, double y)
{
	double r[CHEB_MAXVAR + 1];
	int d;

	a->nrec++;
	if (isnan(a->tlo) || y < a->tlo)
		a->tlo = y;
	if (isnan(a->thi) || y > a->thi)
		a->thi = y;
	if (!a->keep) {
		memcpy(r, x, (size_t)a->m.nvar * sizeof(double));
		r[a->m.nvar] = y;
		acc_put(a, r);
		return;
	}
	for (d = 0; d < a->m.nvar; d++) {
		if (x[d] < a->lo[d])
			a->lo[d] = x[d];
		if (x[d] > a->hi[d])
			a->hi[d] = x[d];
	}
	if (a->nkept == a->capkept) {
		a->capkept = grow(a->capkept, a->nkept + 1, 4096);
		a->kept = xrealloc(a->kept, a->capkept * (size_t)a->nv *
		    sizeof(double));
	}
	memcpy(a->kept + a->nkept * (size_t)a->nv, x, (size_t)a->m.nvar *
	    sizeof(double));
	a->kept[a->nkept * (size_t)a->nv + (size_t)a->m.nvar] = y;
	a->nkept++;
}

void
cheb_acc_clamped(struct cheb_acc *a)
{
	a->nclamped++;
}

static void
acc_stop(struct cheb_acc *a)
{
	int t;

	if (!a->started || !a->nwk)
		return;
	pthread_mutex_lock(&a->mu);
	a->done = 1;
	pthread_cond_broadcast(&a->work);
	pthread_mutex_unlock(&a->mu);
	for (t = 0; t < a->nwk; t++)
		pthread_join(a->wk[t].tid, NULL);
	pthread_mutex_destroy(&a->mu);
	pthread_cond_destroy(&a->work);
	pthread_cond_destroy(&a->freed);
	pthread_cond_destroy(&a->turn);
	a->nwk = 0;
}

int
cheb_acc_end(struct cheb_acc *a, struct cheb_sums *out, char *err,
    size_t esz)
{
	size_t i;
	int d;

	if (a->keep) {
		if (a->nkept == 0)
			return errf(err, esz, "no records");
		for (d = 0; d < a->m.nvar; d++)
			if (!a->given[d]) {
				a->m.lo[d] = a->lo[d];
				a->m.hi[d] = a->hi[d];
			}
		if (acc_start(a, err, esz))
			return -1;
		for (i = 0; i < a->nkept; i++) {
			if (cheb_acc_progress && (i & 4095) == 0)
				cheb_acc_progress((double)i, (double)a->nkept);
			acc_put(a, a->kept + i * (size_t)a->nv);
		}
		free(a->kept);
		a->kept = NULL;
	}
	if (a->nrec == 0)
		return errf(err, esz, "no records");
	acc_submit(a);
	acc_stop(a);
	*out = a->total;
	memset(&a->total, 0, sizeof(a->total));
	out->m.nrec = a->nrec;
	out->m.nclamped = a->nclamped;
	out->m.tlo = a->tlo;
	out->m.thi = a->thi;
	return 0;
}

void
cheb_acc_free(struct cheb_acc *a)
{
	size_t i;
	int t;

	if (a == NULL)
		return;
	acc_stop(a);
	if (a->wk)
		for (t = 0; t < (a->nthreads > 1 ? a->nthreads : 1); t++) {
			cheb_sums_free(&a->wk[t].loc);
			cheb_work_free(a->wk[t].w);
		}
	for (i = 0; i < a->nblocks; i++) {
		free(a->blocks[i].v);
		free(a->blocks[i].fold);
	}
	free(a->blocks);
	free(a->idle);
	free(a->queue);
	free(a->wk);
	free(a->kept);
	if (a->total.n)
		cheb_sums_free(&a->total);
	free(a);
}
