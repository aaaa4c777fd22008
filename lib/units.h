/*
 * Input units: labs record mm, kN, mm/s, kPa, mPa s; erkit computes in SI.
 * Each quantity has a dimension, and a unit is accepted only for its own.
 */
#ifndef ERKIT_UNITS_H
#define ERKIT_UNITS_H

enum dim {
	DIM_ONE,	/* dimensionless, or a count */
	DIM_LENGTH,	/* m */
	DIM_VELOCITY,	/* m/s */
	DIM_ACCEL,	/* m/s^2 */
	DIM_FORCE,	/* N */
	DIM_PRESSURE,	/* Pa (also stress) */
	DIM_VISCOSITY,	/* Pa s */
	DIM_FLOW,	/* m^3/s */
	DIM_PGRAD,	/* Pa/m */
	DIM_TIME,	/* s */
	DIM_DENSITY,	/* kg/m^3 */
	DIM_FIELD,	/* the control field: kV/mm (ER), or a unit of
			   DIM_HFIELD or DIM_CURRENT (MR), see unit_scale() */
	DIM_CURRENT,	/* A */
	DIM_VOLTAGE,	/* V */
	DIM_ENERGY,	/* J */
	DIM_DAMPING,	/* N s/m */
	DIM_RATE,	/* 1/s */
	DIM_HFIELD,	/* kA/m: magnetic field strength (MR fluids) */
	DIM_CONSISTENCY, /* Pa s^n: Herschel-Bulkley consistency */
	DIM_COUNT_	/* number of dimensions */
};

/* The SI (or erkit canonical) unit of a dimension, e.g. "Pa s". */
const char	*dim_unit(int dim);
/*
 * The factor that takes a value in unit to the dimension's canonical unit.
 * Returns 0, -1 when the unit is unknown, -2 when it is a unit of another
 * dimension.  A control field (DIM_FIELD, E of tau_y = alpha E^beta)
 * takes a unit of electric field (to kV/mm), of magnetic field strength
 * (to kA/m) or of current (to A): alpha is fitted against whichever of
 * them the records hold, so each keeps its own canonical unit.
 */
int	unit_scale(int dim, const char *unit, double *scale);
/* The dimension of a canonical column name (DESIGN.md), DIM_ONE if none */
int	dim_of_name(const char *name);
/* The units accepted for a dimension, comma-separated, for messages. */
const char	*dim_units(int dim, char *buf, int size);

#endif
