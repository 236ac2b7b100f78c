/*
 * dopri.c - Dormand-Prince 5(4) with dense output and PI step control
 * (dopri.h).  Coefficients: Dormand & Prince 1980, Table 2 (RK5(4)7M);
 * continuous extension and controller constants: Hairer, Norsett & Wanner
 * (1993), DOPRI5 (contd5, beta = 0.04, fac1 = 0.2, fac2 = 10, safe = 0.9).
 */
#include "config.h"
#include "dopri.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Butcher tableau of RK5(4)7M */
static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
		    a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
		    a64 = 49.0 / 176, a65 = -5103.0 / 18656;
static const double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
		    a75 = -2187.0 / 6784, a76 = 11.0 / 84;
/* error estimate: 5th-order minus embedded 4th-order weights */
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
		    e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
/* continuous extension (Hairer's contd5) */
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
		    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
		    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

/* step-size controller (Hairer 1993, II.4) */
#define PI_BETA 0.04
#define PI_EXPO (0.2 - PI_BETA * 0.75)
#define FAC_MIN 0.2        /* the step shrinks at most 5 times ... */
#define FAC_MAX 10.0       /* ... and grows at most 10 times per step */
#define SAFETY 0.9
#define ERR_OLD_FLOOR 1e-4
#define REJECT_SHRINK 0.25 /* after a failed right-hand side */

tl_status
tl_dopri_init(tl_dopri *d, int n, tl_ode_fn f, void *ctx, const double *atol, double rtol,
	      double hmin, double hmax, tl_error *err)
{
	size_t nn;

	memset(d, 0, sizeof *d);
	if (n <= 0 || n > 100000 || !(rtol > 0) || !(hmin > 0) || !(hmax > hmin))
		return tl_error_set(err, TL_ERR_RANGE, "dopri: bad size or tolerances");
	nn = (size_t)n;
	/* atol + y k1..k7 ytmp ynew + 5 dense vectors = 17 vectors */
	d->mem = malloc(17 * nn * sizeof(double));
	if (d->mem == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the integrator");
	d->atol = d->mem;
	d->y = d->atol + nn;
	d->k1 = d->y + nn;
	d->k2 = d->k1 + nn;
	d->k3 = d->k2 + nn;
	d->k4 = d->k3 + nn;
	d->k5 = d->k4 + nn;
	d->k6 = d->k5 + nn;
	d->k7 = d->k6 + nn;
	d->ytmp = d->k7 + nn;
	d->ynew = d->ytmp + nn;
	d->rcont = d->ynew + nn;
	memcpy(d->atol, atol, nn * sizeof(double));
	d->n = n;
	d->f = f;
	d->ctx = ctx;
	d->rtol = rtol;
	d->hmin = hmin;
	d->hmax = hmax;
	return TL_OK;
}

void
tl_dopri_done(tl_dopri *d)
{
	free(d->mem);
	d->mem = NULL;
}

tl_status
tl_dopri_reset(tl_dopri *d, double t0, const double *y0, double h0, tl_error *err)
{
	tl_status st;

	memcpy(d->y, y0, (size_t)d->n * sizeof(double));
	d->t = d->t_old = t0;
	d->h = fmin(fmax(h0, d->hmin), d->hmax);
	d->h_old = 0.0;
	d->err_old = ERR_OLD_FLOOR;
	d->last_rejected = 0;
	d->nsteps = d->nrejected = 0;
	d->nfev = 1;
	st = d->f(t0, d->y, d->k1, d->ctx, err);
	/* a single point: dense output returns y */
	for (int i = 0; i < d->n; i++) {
		d->rcont[i] = d->y[i];
		d->rcont[d->n + i] = d->rcont[2 * d->n + i] = 0.0;
		d->rcont[3 * d->n + i] = d->rcont[4 * d->n + i] = 0.0;
	}
	return st;
}

/* ytmp = y + h (b1 k1 + ... ) helpers */
static void
combo(int n, double *out, const double *y, double h, const double *w, double *const *k, int nk)
{
	for (int i = 0; i < n; i++) {
		double s = 0.0;
		for (int j = 0; j < nk; j++)
			s += w[j] * k[j][i];
		out[i] = y[i] + h * s;
	}
}

/*
 * Long on purpose: one Dormand-Prince step as the method states it: the
 * stages, the error norm, accept (with the dense output) or reject.
 */
tl_status
tl_dopri_step(tl_dopri *d, double t_limit, tl_error *err)
{
	const int n = d->n;

	for (;;) {
		double h = d->h, t = d->t, errn = 0.0, fac11, hnew;
		int last = 0, failed = 0;
		tl_status st = TL_OK;

		if (t + h >= t_limit || t + 1.01 * h >= t_limit) {
			h = t_limit - t;
			last = 1;
		}
		if (!(h >= d->hmin) && !last) {
			return tl_error_set(err, TL_ERR_DIVERGED,
					    "integration diverged at t = %.4g ms: step size "
					    "collapsed below %.3g s%s%s",
					    t * 1e3, d->hmin, d->why.text[0] ? " (" : "",
					    d->why.text[0] ? d->why.text : "");
		}
		if (!(h > 0.0))
			return tl_error_set(err, TL_ERR_RANGE, "dopri: nothing to integrate");
		{
			double w2[] = { a21 };
			double w3[] = { a31, a32 };
			double w4[] = { a41, a42, a43 };
			double w5[] = { a51, a52, a53, a54 };
			double w6[] = { a61, a62, a63, a64, a65 };
			double w7[] = { a71, 0.0, a73, a74, a75, a76 };
			double *k[] = { d->k1, d->k2, d->k3, d->k4, d->k5, d->k6 };

			combo(n, d->ytmp, d->y, h, w2, k, 1);
			st = d->f(t + c2 * h, d->ytmp, d->k2, d->ctx, &d->why);
			if (st == TL_OK) {
				combo(n, d->ytmp, d->y, h, w3, k, 2);
				st = d->f(t + c3 * h, d->ytmp, d->k3, d->ctx, &d->why);
			}
			if (st == TL_OK) {
				combo(n, d->ytmp, d->y, h, w4, k, 3);
				st = d->f(t + c4 * h, d->ytmp, d->k4, d->ctx, &d->why);
			}
			if (st == TL_OK) {
				combo(n, d->ytmp, d->y, h, w5, k, 4);
				st = d->f(t + c5 * h, d->ytmp, d->k5, d->ctx, &d->why);
			}
			if (st == TL_OK) {
				combo(n, d->ytmp, d->y, h, w6, k, 5);
				st = d->f(t + h, d->ytmp, d->k6, d->ctx, &d->why);
			}
			if (st == TL_OK) {
				combo(n, d->ynew, d->y, h, w7, k, 6);
				st = d->f(t + h, d->ynew, d->k7, d->ctx, &d->why);
			}
			d->nfev += 6;
			failed = st != TL_OK;
		}
		if (!failed) {
			for (int i = 0; i < n; i++) {
				double e = h * (e1 * d->k1[i] + e3 * d->k3[i] + e4 * d->k4[i] +
						e5 * d->k5[i] + e6 * d->k6[i] + e7 * d->k7[i]);
				double sk = d->atol[i] +
					    d->rtol * fmax(fabs(d->y[i]), fabs(d->ynew[i]));
				errn += (e / sk) * (e / sk);
			}
			errn = sqrt(errn / n);
			if (!isfinite(errn)) {
				failed = 1;
				tl_error_set(&d->why, TL_ERR_DIVERGED, "non-finite state");
			}
		}
		if (failed) {
			d->nrejected++;
			d->h = h * REJECT_SHRINK;
			d->last_rejected = 1;
			if (d->h < d->hmin)
				return tl_error_set(err, TL_ERR_DIVERGED,
						    "integration diverged at t = %.4g ms: %s", t * 1e3,
						    d->why.text[0] ? d->why.text
								   : "right-hand side failed");
			continue;
		}
		fac11 = pow(errn, PI_EXPO);
		if (errn <= 1.0) {
			double fac = fac11 / pow(d->err_old, PI_BETA);
			fac = fmax(1.0 / FAC_MAX, fmin(1.0 / FAC_MIN, fac / SAFETY));
			hnew = h / fac;
			if (d->last_rejected)
				hnew = fmin(hnew, h);
			d->err_old = fmax(errn, ERR_OLD_FLOOR);
			/* dense output of [t, t + h] (Hairer's contd5) */
			for (int i = 0; i < n; i++) {
				double ydiff = d->ynew[i] - d->y[i];
				double bspl = h * d->k1[i] - ydiff;
				d->rcont[i] = d->y[i];
				d->rcont[n + i] = ydiff;
				d->rcont[2 * n + i] = bspl;
				d->rcont[3 * n + i] = -h * d->k7[i] + ydiff - bspl;
				d->rcont[4 * n + i] = h * (d1 * d->k1[i] + d3 * d->k3[i] +
							   d4 * d->k4[i] + d5 * d->k5[i] +
							   d6 * d->k6[i] + d7 * d->k7[i]);
			}
			memcpy(d->y, d->ynew, (size_t)n * sizeof(double));
			memcpy(d->k1, d->k7, (size_t)n * sizeof(double));
			d->t_old = t;
			d->h_old = h;
			d->t = last ? t_limit : t + h;
			if (!last || hnew < d->h)
				d->h = fmin(hnew, d->hmax);
			d->last_rejected = 0;
			d->nsteps++;
			d->why.text[0] = '\0';
			return TL_OK;
		}
		d->nrejected++;
		d->h = h / fmin(1.0 / FAC_MIN, fac11 / SAFETY);
		d->last_rejected = 1;
		if (d->h < d->hmin)
			return tl_error_set(err, TL_ERR_DIVERGED,
					    "integration diverged at t = %.4g ms: step size "
					    "collapsed below %.3g s (error estimate %.3g)",
					    t * 1e3, d->hmin, errn);
	}
}

void
tl_dopri_dense(const tl_dopri *d, double t, double *y, double *dy)
{
	const int n = d->n;
	double s, s1;

	if (d->h_old <= 0.0) {
		memcpy(y, d->rcont, (size_t)n * sizeof(double));
		if (dy)
			memcpy(dy, d->k1, (size_t)n * sizeof(double));
		return;
	}
	s = (t - d->t_old) / d->h_old;
	s1 = 1.0 - s;
	for (int i = 0; i < n; i++) {
		const double r1 = d->rcont[i], r2 = d->rcont[n + i], r3 = d->rcont[2 * n + i],
			     r4 = d->rcont[3 * n + i], r5 = d->rcont[4 * n + i];
		/* y = r1 + s (r2 + s1 (r3 + s (r4 + s1 r5))) */
		y[i] = r1 + s * (r2 + s1 * (r3 + s * (r4 + s1 * r5)));
		if (dy)
			dy[i] = (r2 + (1.0 - 2.0 * s) * r3 + s * (2.0 - 3.0 * s) * r4 +
				 2.0 * s * s1 * (s1 - s) * r5) / d->h_old;
	}
}

void
tl_dopri_dense_deriv(const tl_dopri *d, double t, int i0, int i1, double *dy)
{
	const int n = d->n;
	double s, s1;

	if (d->h_old <= 0.0) {
		for (int i = i0; i < i1; i++)
			dy[i] = d->k1[i];
		return;
	}
	s = (t - d->t_old) / d->h_old;
	s1 = 1.0 - s;
	{
		const double w3 = 1.0 - 2.0 * s, w4 = s * (2.0 - 3.0 * s), w5 = 2.0 * s * s1 * (s1 - s);
		const double ih = 1.0 / d->h_old;
		for (int i = i0; i < i1; i++)
			dy[i] = (d->rcont[n + i] + w3 * d->rcont[2 * n + i] + w4 * d->rcont[3 * n + i] +
				 w5 * d->rcont[4 * n + i]) * ih;
	}
}
