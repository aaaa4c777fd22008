#include <stdio.h>
#include <string.h>

#include "units.h"
#include "util.h"

struct unit {
	const char *name;
	int dim;
	double scale;	/* value in canonical unit = value in this * scale */
};

static const char *const canonical[DIM_COUNT_] = {
	"1", "m", "m/s", "m/s^2", "N", "Pa", "Pa s", "m^3/s", "Pa/m", "s",
	"kg/m^3", "kV/mm, kA/m or A", "A", "V", "J", "N s/m", "1/s", "kA/m",
	"Pa s^n"
};

/* Several spellings of a unit are accepted: what people type in a shell. */
static const struct unit units[] = {
	{ "1", DIM_ONE, 1 }, { "%", DIM_ONE, 1e-2 },
	{ "m", DIM_LENGTH, 1 }, { "cm", DIM_LENGTH, 1e-2 },
	{ "mm", DIM_LENGTH, 1e-3 }, { "um", DIM_LENGTH, 1e-6 },
	{ "in", DIM_LENGTH, 0.0254 },
	{ "m/s", DIM_VELOCITY, 1 }, { "cm/s", DIM_VELOCITY, 1e-2 },
	{ "mm/s", DIM_VELOCITY, 1e-3 }, { "in/s", DIM_VELOCITY, 0.0254 },
	{ "m/s^2", DIM_ACCEL, 1 }, { "m/s2", DIM_ACCEL, 1 },
	{ "mm/s^2", DIM_ACCEL, 1e-3 }, { "mm/s2", DIM_ACCEL, 1e-3 },
	{ "g", DIM_ACCEL, 9.80665 },
	{ "N", DIM_FORCE, 1 }, { "kN", DIM_FORCE, 1e3 },
	{ "lbf", DIM_FORCE, 4.4482216152605 },
	{ "Pa", DIM_PRESSURE, 1 }, { "kPa", DIM_PRESSURE, 1e3 },
	{ "MPa", DIM_PRESSURE, 1e6 }, { "bar", DIM_PRESSURE, 1e5 },
	{ "psi", DIM_PRESSURE, 6894.757293168361 },
	{ "Pa s", DIM_VISCOSITY, 1 }, { "Pa.s", DIM_VISCOSITY, 1 },
	{ "Pas", DIM_VISCOSITY, 1 }, { "Pa\xC2\xB7s", DIM_VISCOSITY, 1 },
	{ "mPa s", DIM_VISCOSITY, 1e-3 }, { "mPa.s", DIM_VISCOSITY, 1e-3 },
	{ "mPas", DIM_VISCOSITY, 1e-3 }, { "mPa\xC2\xB7s", DIM_VISCOSITY, 1e-3 },
	{ "cP", DIM_VISCOSITY, 1e-3 }, { "P", DIM_VISCOSITY, 0.1 },
	{ "m^3/s", DIM_FLOW, 1 }, { "m3/s", DIM_FLOW, 1 },
	{ "l/s", DIM_FLOW, 1e-3 }, { "L/s", DIM_FLOW, 1e-3 },
	{ "l/min", DIM_FLOW, 1e-3 / 60 }, { "L/min", DIM_FLOW, 1e-3 / 60 },
	{ "ml/s", DIM_FLOW, 1e-6 }, { "mL/s", DIM_FLOW, 1e-6 },
	{ "cm^3/s", DIM_FLOW, 1e-6 }, { "cm3/s", DIM_FLOW, 1e-6 },
	{ "Pa/m", DIM_PGRAD, 1 }, { "kPa/m", DIM_PGRAD, 1e3 },
	{ "MPa/m", DIM_PGRAD, 1e6 }, { "bar/m", DIM_PGRAD, 1e5 },
	{ "kPa/mm", DIM_PGRAD, 1e6 },
	{ "s", DIM_TIME, 1 }, { "ms", DIM_TIME, 1e-3 }, { "min", DIM_TIME, 60 },
	{ "kg/m^3", DIM_DENSITY, 1 }, { "kg/m3", DIM_DENSITY, 1 },
	{ "g/cm^3", DIM_DENSITY, 1e3 }, { "g/cm3", DIM_DENSITY, 1e3 },
	{ "g/ml", DIM_DENSITY, 1e3 },
	{ "kV/mm", DIM_FIELD, 1 }, { "MV/m", DIM_FIELD, 1 },
	{ "V/mm", DIM_FIELD, 1e-3 }, { "kV/m", DIM_FIELD, 1e-3 },
	{ "V/m", DIM_FIELD, 1e-6 },
	{ "A", DIM_CURRENT, 1 }, { "mA", DIM_CURRENT, 1e-3 },
	{ "V", DIM_VOLTAGE, 1 }, { "mV", DIM_VOLTAGE, 1e-3 },
	{ "J", DIM_ENERGY, 1 }, { "kJ", DIM_ENERGY, 1e3 },
	{ "mJ", DIM_ENERGY, 1e-3 },
	{ "N s/m", DIM_DAMPING, 1 }, { "Ns/m", DIM_DAMPING, 1 },
	{ "kN s/m", DIM_DAMPING, 1e3 }, { "kNs/m", DIM_DAMPING, 1e3 },
	{ "N s/mm", DIM_DAMPING, 1e3 }, { "Ns/mm", DIM_DAMPING, 1e3 },
	{ "1/s", DIM_RATE, 1 }, { "Hz", DIM_RATE, 1 },
	{ "kA/m", DIM_HFIELD, 1 }, { "A/m", DIM_HFIELD, 1e-3 },
	{ "kOe", DIM_HFIELD, 79.577471545947668 },
	{ "Oe", DIM_HFIELD, 0.079577471545947668 },
	{ "Pa s^n", DIM_CONSISTENCY, 1 }, { "Pa.s^n", DIM_CONSISTENCY, 1 },
	{ "mPa s^n", DIM_CONSISTENCY, 1e-3 },
	{ "mPa.s^n", DIM_CONSISTENCY, 1e-3 },
};

/* a unit of dimension d is accepted for a quantity of dimension dim */
static int
accepts(int dim, int d)
{
	return d == dim || (dim == DIM_FIELD && (d == DIM_HFIELD ||
	    d == DIM_CURRENT));
}

const char *
dim_unit(int dim)
{
	return dim >= 0 && dim < DIM_COUNT_ ? canonical[dim] : "?";
}

int
unit_scale(int dim, const char *unit, double *scale)
{
	size_t i;
	int other = 0;

	for (i = 0; i < sizeof(units) / sizeof(units[0]); i++) {
		if (strcmp(units[i].name, unit) != 0)
			continue;
		if (accepts(dim, units[i].dim)) {
			*scale = units[i].scale;
			return 0;
		}
		other = 1;
	}
	return other ? -2 : -1;
}

const char *
dim_units(int dim, char *buf, int size)
{
	size_t i;
	int n = 0;

	buf[0] = '\0';
	for (i = 0; i < sizeof(units) / sizeof(units[0]) && n < size; i++)
		if (accepts(dim, units[i].dim))
			n = (int)list_add(buf, (size_t)size, (size_t)n,
			    n == 0, units[i].name);
	return buf;
}

int
dim_of_name(const char *name)
{
	static const struct { const char *n; int d; } names[] = {
		{ "Q", DIM_FLOW }, { "Qi", DIM_FLOW }, { "Qo", DIM_FLOW },
		{ "U", DIM_VELOCITY }, { "U0", DIM_VELOCITY },
		{ "tau_y", DIM_PRESSURE }, { "eta", DIM_VISCOSITY },
		{ "rho", DIM_DENSITY }, { "h", DIM_LENGTH }, { "b", DIM_LENGTH },
		{ "l", DIM_LENGTH }, { "hi", DIM_LENGTH }, { "ho", DIM_LENGTH },
		{ "thick", DIM_LENGTH }, { "dpdx", DIM_PGRAD },
		{ "dp", DIM_PRESSURE }, { "t", DIM_TIME }, { "x", DIM_LENGTH },
		{ "v", DIM_VELOCITY }, { "a", DIM_ACCEL }, { "E", DIM_FIELD },
		{ "I", DIM_CURRENT }, { "u", DIM_VOLTAGE }, { "f", DIM_FORCE },
		{ "alpha", DIM_PRESSURE }, { "ri", DIM_LENGTH },
		{ "ro", DIM_LENGTH }, { "K", DIM_CONSISTENCY },
	};
	size_t i;

	for (i = 0; i < sizeof(names) / sizeof(names[0]); i++)
		if (strcmp(names[i].n, name) == 0)
			return names[i].d;
	return DIM_ONE;
}
