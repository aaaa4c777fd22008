/*
 * erfit: Chebyshev models of damper force, forward and inverse.
 * Not written yet: it handles the common options and says so.
 */
#include <stdio.h>

#include "erk.h"
#include "util.h"

static const struct erk_spec spec = {
	"erfit", "usage: erfit [options] < records",
	"erfit: Chebyshev models of damper force, forward and inverse (not implemented yet).", NULL, NULL, 0, NULL, NULL, NULL
};

int
main(int argc, char **argv)
{
	struct erk e;

	erk_init(&e, &spec, argc, argv);
	warnx("not implemented yet");
	return 1;
}
