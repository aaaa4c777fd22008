/* The first-order lag of a control signal: see lag.h. */
#include <math.h>

#include "lag.h"

double
lag_step(double uf, double u0, double u1, double eta, double h)
{
	double x, decay, phi;

	if (isinf(eta))
		return u1;
	x = eta * h;
	if (x == 0)
		return uf;
	decay = exp(-x);
	phi = -expm1(-x) / x;	/* (1 - e^-x) / x, in (0, 1] */
	return u1 + (uf - u0) * decay - (u1 - u0) * phi;
}

double
lag_step_deriv(double uf, double u0, double u1, double eta, double h,
    double *d_uf, double *d_eta)
{
	double x = eta * h, decay = exp(-x), dphi;

	/* phi(x) = (1 - e^-x) / x, phi'(x) = (x e^-x - (1 - e^-x)) / x^2,
	 * by its series where the difference cancels */
	if (x < 1e-3)
		dphi = -0.5 + x * (1.0 / 3 + x * (-1.0 / 8 + x / 30));
	else
		dphi = (x * decay + expm1(-x)) / (x * x);
	*d_uf = decay;
	*d_eta = h * (-(uf - u0) * decay - (u1 - u0) * dphi);
	return lag_step(uf, u0, u1, eta, h);
}

void
lag_init(struct lag *l, double eta)
{
	l->eta = eta;
	l->t = l->u = l->uf = 0;
	l->started = 0;
}

double
lag_next(struct lag *l, double t, double u)
{
	if (!l->started || !(t > l->t))
		l->uf = u;
	else
		l->uf = lag_step(l->uf, l->u, u, l->eta, t - l->t);
	l->started = 1;
	l->t = t;
	l->u = u;
	return l->uf;
}
