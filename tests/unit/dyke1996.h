/*
 * The MR damper of Dyke, Spencer, Sain & Carlson (1996) as a structure's
 * damper on the first story, for the unit tests that include this after
 * structure.h: the Spencer model of hys_dyke1996, at most 2.25 V, the
 * command's lag at 190 1/s (ercontrol's dyke1996 damper).
 */
#ifndef ERKIT_TEST_DYKE1996_H
#define ERKIT_TEST_DYKE1996_H

#include <string.h>

static inline void
dyke1996_damper(struct st_damper *d)
{
	memset(d, 0, sizeof(*d));
	d->kind = SD_HYS;
	d->story = 1;
	hys_dyke1996(&d->hys);
	d->vmax = 2.25;
	d->eta = 190;
}

#endif
