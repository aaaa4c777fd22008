/*
 * The hysteretic model file written by erident hysteresis and read by
 * erpredict and ercontrol: a header of "# key value" lines in the erfit
 * model family's style, then one row per parameter, readable by people.
 */
#ifndef ERKIT_HYSFILE_H
#define ERKIT_HYSFILE_H

#include <stdio.h>

#include "hysfit.h"
#include "hysteresis.h"

#define HYS_MAGIC "# erident hysteresis model 1"
#define HYS_NAMESZ 64

/*
 * Write m (control: the column name of the control; fit, if not NULL,
 * adds what the fit found: records, e, rms, standard errors).  Returns 0,
 * or -1 on a write error.
 */
int	hys_model_write(FILE *, const struct hys_model *, const char *control,
	    const struct hys_fit *fit);

/*
 * Read a model and the name of its control column (csz bytes).  Returns
 * 0, or -1 with a reason in err: not a model file (a Chebyshev model is
 * named as such), a parameter missing, given twice or not a number.
 */
int	hys_model_read(FILE *, struct hys_model *, char *control, size_t csz,
	    char *err, size_t esz);

/* 1 when the file (seekable) starts as a hysteretic model; rewinds it */
int	hys_file_is_model(FILE *);

#endif
