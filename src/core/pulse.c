/*
 * pulse.c - sled acceleration pulses: the shape tables and tabulated pulses
 * (their files, the [pulse] INI and the CSV: pulse_read.c; interface and
 * conventions in pulse.h).
 *
 * Each parametric shape is defined by its velocity change dv (m/s) and its
 * peak acceleration a_p (m/s^2); its duration T follows from dv = integral
 * of a(t) over [0, T]:
 *
 *   triangle   apex at t_a = apex*T: dv = a_p T / 2            T = 2 dv / a_p
 *   trapezoid  ramps r (rise), f (fall), plateau P:
 *              dv = a_p (P + (r + f)/2)                          T = r + P + f
 *   halfsine   a_p sin(pi t/T):      dv = 2 a_p T / pi          T = pi dv / (2 a_p)
 *   haversine  a_p sin^2(pi t/T):    dv = a_p T / 2             T = 2 dv / a_p
 *
 * and velocity(t) is the closed-form integral of each (written beside each
 * function).  Tabulated pulses interpolate linearly between samples; their
 * velocity is the exact integral of that interpolant, accumulated once per
 * sample (p->v) so that a look-up is a binary search plus one quadratic.
 *
 * Where the shipped pulses come from (and which numbers are sourced and
 * which estimated) is written in each data/pulses/ file.
 */
#include "config.h"
#include "pulse.h"
#include "pulse_int.h"
#include "datapath.h"
#include "csv.h"
#include "fileio.h"
#include "strbuf.h"

#include <ctype.h>
#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ------------------------------------------------------------------ */
/* Shapes                                                              */
/* ------------------------------------------------------------------ */

static tl_status
check_dv_peak(const tl_pulse *p, tl_error *err)
{
	if (!(isfinite(p->delta_v) && p->delta_v > 0))
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': delta_v must be a finite number > 0 (got %g m/s)",
				    p->name, p->delta_v);
	if (!(isfinite(p->peak) && p->peak > 0))
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': peak must be a finite number > 0 (got %g m/s^2)",
				    p->name, p->peak);
	return TL_OK;
}

/* none: a(t) = 0, no duration. */
static tl_status
none_setup(tl_pulse *p, tl_error *err)
{
	(void)err;
	p->delta_v = 0.0;
	p->peak = 0.0;
	p->rise = 0.0;
	p->duration = 0.0;
	return TL_OK;
}

static double
zero_fn(const tl_pulse *p, double t)
{
	(void)p;
	(void)t;
	return 0.0;
}

const tl_pulse_shape tl_pulse_none = {
	.name = "none",
	.summary = "no pulse (zero acceleration): settling only",
	.keys = 0,
	.optional_keys = 0,
	.setup = none_setup,
	.accel = zero_fn,
	.velocity = zero_fn,
};

/* triangle: T = 2 dv / a_p, apex at t_a = apex T. */
static tl_status
triangle_setup(tl_pulse *p, tl_error *err)
{
	tl_status st = check_dv_peak(p, err);

	if (st != TL_OK)
		return st;
	if (!(p->apex >= 0.0 && p->apex <= 1.0))
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': apex must be between 0 and 1 (got %g)", p->name,
				    p->apex);
	p->duration = 2.0 * p->delta_v / p->peak;
	p->rise = p->apex * p->duration;
	return TL_OK;
}

/* a = a_p t/t_a for t < t_a, a_p (T - t)/(T - t_a) after. */
static double
triangle_accel(const tl_pulse *p, double t)
{
	double ta = p->rise, T = p->duration;

	if (t < ta)
		return p->peak * t / ta;
	if (T > ta)
		return p->peak * (T - t) / (T - ta);
	return p->peak;   /* apex = 1: t == T == t_a */
}

/*
 * v = a_p t^2 / (2 t_a) for t < t_a;
 * v = a_p t_a / 2 + a_p [(T - t_a)^2 - (T - t)^2] / (2 (T - t_a)) after.
 */
static double
triangle_velocity(const tl_pulse *p, double t)
{
	double ta = p->rise, T = p->duration, ap = p->peak;

	if (t < ta)
		return ap * t * t / (2.0 * ta);
	if (T > ta)
		return ap * ta / 2.0 +
		       ap * ((T - ta) * (T - ta) - (T - t) * (T - t)) / (2.0 * (T - ta));
	return ap * ta / 2.0;
}

const tl_pulse_shape tl_pulse_triangle = {
	.name = "triangle",
	.summary = "linear rise to the peak at apex*T, linear fall (T = 2 dv/peak)",
	.keys = TL_PULSE_KEY_DELTA_V | TL_PULSE_KEY_PEAK | TL_PULSE_KEY_APEX,
	.optional_keys = TL_PULSE_KEY_APEX,
	.setup = triangle_setup,
	.accel = triangle_accel,
	.velocity = triangle_velocity,
};

/* trapezoid: plateau P = dv/a_p - (r + f)/2 must be >= 0; T = r + P + f. */
static tl_status
trapezoid_setup(tl_pulse *p, tl_error *err)
{
	tl_status st = check_dv_peak(p, err);
	double plateau;

	if (st != TL_OK)
		return st;
	if (!(isfinite(p->rise) && p->rise >= 0.0) || !(isfinite(p->fall) && p->fall >= 0.0))
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': rise and fall must be finite and >= 0 "
				    "(got %g ms and %g ms)",
				    p->name, p->rise * 1e3, p->fall * 1e3);
	plateau = p->delta_v / p->peak - 0.5 * (p->rise + p->fall);
	if (plateau < 0.0)
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': ramps of %g ms and %g ms are too long for "
				    "delta_v %g km/h at peak %g g: (rise + fall)/2 must not exceed "
				    "delta_v/peak = %g ms",
				    p->name, p->rise * 1e3, p->fall * 1e3, p->delta_v / TL_KMH,
				    p->peak / TL_G0, 1e3 * p->delta_v / p->peak);
	p->duration = p->rise + plateau + p->fall;
	return TL_OK;
}

static double
trapezoid_accel(const tl_pulse *p, double t)
{
	double r = p->rise, f = p->fall, T = p->duration;

	if (t < r)
		return p->peak * t / r;
	if (t <= T - f || f <= 0.0)
		return p->peak;
	return p->peak * (T - t) / f;
}

/*
 * v = a_p t^2/(2r) on the rise; a_p (r/2 + t - r) on the plateau;
 * a_p (r/2 + P) + a_p [f^2 - (T - t)^2]/(2f) on the fall.
 */
static double
trapezoid_velocity(const tl_pulse *p, double t)
{
	double r = p->rise, f = p->fall, T = p->duration, ap = p->peak;
	double plateau = T - r - f;

	if (t < r)
		return ap * t * t / (2.0 * r);
	if (t <= T - f || f <= 0.0)
		return ap * (0.5 * r + (t - r));
	return ap * (0.5 * r + plateau) + ap * (f * f - (T - t) * (T - t)) / (2.0 * f);
}

const tl_pulse_shape tl_pulse_trapezoid = {
	.name = "trapezoid",
	.summary = "linear ramp up in `rise`, plateau at the peak, ramp down in `fall`",
	.keys = TL_PULSE_KEY_DELTA_V | TL_PULSE_KEY_PEAK | TL_PULSE_KEY_RISE | TL_PULSE_KEY_FALL,
	.optional_keys = TL_PULSE_KEY_FALL,
	.setup = trapezoid_setup,
	.accel = trapezoid_accel,
	.velocity = trapezoid_velocity,
};

/* half-sine: T = pi dv / (2 a_p). */
static tl_status
halfsine_setup(tl_pulse *p, tl_error *err)
{
	tl_status st = check_dv_peak(p, err);

	if (st != TL_OK)
		return st;
	p->duration = M_PI * p->delta_v / (2.0 * p->peak);
	p->rise = 0.5 * p->duration;
	return TL_OK;
}

static double
halfsine_accel(const tl_pulse *p, double t)
{
	return p->peak * sin(M_PI * t / p->duration);
}

/* v = a_p T/pi (1 - cos(pi t/T)) */
static double
halfsine_velocity(const tl_pulse *p, double t)
{
	double T = p->duration;

	return p->peak * T / M_PI * (1.0 - cos(M_PI * t / T));
}

const tl_pulse_shape tl_pulse_halfsine = {
	.name = "halfsine",
	.summary = "peak sin(pi t/T) (T = pi dv/(2 peak)); jumps in jerk at both ends",
	.keys = TL_PULSE_KEY_DELTA_V | TL_PULSE_KEY_PEAK,
	.optional_keys = 0,
	.setup = halfsine_setup,
	.accel = halfsine_accel,
	.velocity = halfsine_velocity,
};

/* haversine: T = 2 dv / a_p. */
static tl_status
haversine_setup(tl_pulse *p, tl_error *err)
{
	tl_status st = check_dv_peak(p, err);

	if (st != TL_OK)
		return st;
	p->duration = 2.0 * p->delta_v / p->peak;
	p->rise = 0.5 * p->duration;
	return TL_OK;
}

static double
haversine_accel(const tl_pulse *p, double t)
{
	double s = sin(M_PI * t / p->duration);

	return p->peak * s * s;
}

/* a = a_p (1 - cos(2 pi t/T))/2, so v = a_p/2 (t - T/(2 pi) sin(2 pi t/T)) */
static double
haversine_velocity(const tl_pulse *p, double t)
{
	double T = p->duration;

	return 0.5 * p->peak * (t - T / (2.0 * M_PI) * sin(2.0 * M_PI * t / T));
}

const tl_pulse_shape tl_pulse_haversine = {
	.name = "haversine",
	.summary = "peak sin^2(pi t/T) (T = 2 dv/peak); smooth onset, zero jerk at the ends",
	.keys = TL_PULSE_KEY_DELTA_V | TL_PULSE_KEY_PEAK,
	.optional_keys = 0,
	.setup = haversine_setup,
	.accel = haversine_accel,
	.velocity = haversine_velocity,
};

/* table: everything derived in tl_pulse_set_table. */
static tl_status
table_setup(tl_pulse *p, tl_error *err)
{
	if (p->nsamples < TL_PULSE_MIN_SAMPLES || p->t == NULL || p->a == NULL || p->v == NULL)
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': a table pulse needs samples (tl_pulse_set_table)",
				    p->name);
	return TL_OK;
}

/* Index k with t[k] <= t < t[k+1], for t[0] <= t < t[n-1]. */
static int
table_find(const tl_pulse *p, double t)
{
	int lo = 0, hi = p->nsamples - 1;

	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (p->t[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

static double
table_accel(const tl_pulse *p, double t)
{
	int k;
	double h, s;

	if (t < p->t[0])
		return 0.0;
	if (t >= p->t[p->nsamples - 1])
		return p->a[p->nsamples - 1];
	k = table_find(p, t);
	h = p->t[k + 1] - p->t[k];
	s = (t - p->t[k]) / h;
	return p->a[k] + s * (p->a[k + 1] - p->a[k]);
}

/* v = v_k + a_k (t - t_k) + (a_{k+1} - a_k)(t - t_k)^2 / (2 h) on [t_k, t_{k+1}] */
static double
table_velocity(const tl_pulse *p, double t)
{
	int k;
	double h, u;

	if (t < p->t[0])
		return 0.0;
	if (t >= p->t[p->nsamples - 1])
		return p->v[p->nsamples - 1];
	k = table_find(p, t);
	h = p->t[k + 1] - p->t[k];
	u = t - p->t[k];
	return p->v[k] + p->a[k] * u + (p->a[k + 1] - p->a[k]) * u * u / (2.0 * h);
}

const tl_pulse_shape tl_pulse_table = {
	.name = "table",
	.summary = "measured: linear interpolation of (time, acceleration) samples from a CSV",
	.keys = TL_PULSE_KEY_FILE,
	.optional_keys = 0,
	.setup = table_setup,
	.accel = table_accel,
	.velocity = table_velocity,
};

const tl_pulse_shape *const tl_pulse_shapes[] = {
	&tl_pulse_haversine, &tl_pulse_triangle, &tl_pulse_trapezoid,
	&tl_pulse_halfsine, &tl_pulse_table, &tl_pulse_none,
};
const size_t tl_pulse_nshapes = sizeof tl_pulse_shapes / sizeof tl_pulse_shapes[0];

const tl_pulse_shape *
tl_pulse_shape_find(const char *name)
{
	for (size_t i = 0; i < tl_pulse_nshapes; i++)
		if (strcmp(tl_pulse_shapes[i]->name, name) == 0)
			return tl_pulse_shapes[i];
	return NULL;
}

/* ------------------------------------------------------------------ */
/* Generic operations                                                  */
/* ------------------------------------------------------------------ */

void
tl_pulse_init(tl_pulse *p)
{
	memset(p, 0, sizeof *p);
	snprintf(p->shape, sizeof p->shape, "%s", tl_pulse_none.name);
	p->type = &tl_pulse_none;
	p->apex = 0.5;
}

void
tl_pulse_shape_list(char *buf, size_t size)
{
	size_t used = 0;

	buf[0] = '\0';
	for (size_t i = 0; i < tl_pulse_nshapes && used < size; i++)
		used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? ", " : "",
					 tl_pulse_shapes[i]->name);
}

tl_status
tl_pulse_setup(tl_pulse *p, tl_error *err)
{
	const tl_pulse_shape *s = tl_pulse_shape_find(p->shape);
	tl_status st;

	if (s == NULL) {
		char known[256];
		tl_pulse_shape_list(known, sizeof known);
		return tl_error_set(err, TL_ERR_INVALID, "pulse '%s': no shape '%s' (shapes: %s)",
				    p->name, p->shape, known);
	}
	p->type = s;
	st = s->setup(p, err);
	if (st != TL_OK)
		return st;
	if (!(p->duration <= TL_PULSE_MAX_DURATION))
		return tl_error_set(err, TL_ERR_INVALID,
				    "pulse '%s': lasts %.4g s, longer than the %g s a pulse may "
				    "last (peak too small for its delta_v)",
				    p->name, p->duration, TL_PULSE_MAX_DURATION);
	return TL_OK;
}

void
tl_pulse_done(tl_pulse *p)
{
	if (p == NULL)
		return;
	free(p->t);
	free(p->a);
	free(p->v);
	p->t = p->a = p->v = NULL;
	p->nsamples = 0;
}

tl_status
tl_pulse_set_table(tl_pulse *p, int n, const double *t, const double *a, tl_error *err)
{
	double *nt, *na, *nv;
	int kmax = 0;

	if (n < TL_PULSE_MIN_SAMPLES)
		return tl_error_set(err, TL_ERR_INVALID,
				    "a measured pulse needs at least %d samples (got %d)",
				    TL_PULSE_MIN_SAMPLES, n);
	if (n > TL_PULSE_MAX_SAMPLES)
		return tl_error_set(err, TL_ERR_INVALID,
				    "a measured pulse may have at most %d samples (got %d)",
				    TL_PULSE_MAX_SAMPLES, n);
	for (int k = 0; k < n; k++) {
		if (!isfinite(t[k]) || !isfinite(a[k]))
			return tl_error_set(err, TL_ERR_INVALID, "sample %d is not finite", k);
		if (k == 0 && t[k] < 0.0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "sample 0: time %g s is negative (the pulse starts at "
					    "t = 0: shift the record so its T-zero is 0)",
					    t[k]);
		if (k > 0 && !(t[k] > t[k - 1]))
			return tl_error_set(err, TL_ERR_INVALID,
					    "sample %d: time %.9g s does not increase (previous %.9g s)",
					    k, t[k], t[k - 1]);
		if (t[k] > TL_PULSE_MAX_DURATION)
			return tl_error_set(err, TL_ERR_INVALID,
					    "sample %d: time %g s is past the %g s a pulse may last",
					    k, t[k], TL_PULSE_MAX_DURATION);
		if (fabs(a[k]) > TL_PULSE_MAX_SAMPLE_G * TL_G0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "sample %d: acceleration %g m/s^2 is beyond +-%g g", k,
					    a[k], TL_PULSE_MAX_SAMPLE_G);
	}
	nt = malloc((size_t)n * sizeof *nt);
	na = malloc((size_t)n * sizeof *na);
	nv = malloc((size_t)n * sizeof *nv);
	if (nt == NULL || na == NULL || nv == NULL) {
		free(nt);
		free(na);
		free(nv);
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory for %d pulse samples", n);
	}
	memcpy(nt, t, (size_t)n * sizeof *nt);
	memcpy(na, a, (size_t)n * sizeof *na);
	/* v_k: trapezoidal rule, exact for the linear interpolant */
	nv[0] = 0.0;
	for (int k = 1; k < n; k++) {
		nv[k] = nv[k - 1] + 0.5 * (na[k] + na[k - 1]) * (nt[k] - nt[k - 1]);
		if (na[k] > na[kmax])
			kmax = k;
	}
	tl_pulse_done(p);
	p->t = nt;
	p->a = na;
	p->v = nv;
	p->nsamples = n;
	snprintf(p->shape, sizeof p->shape, "%s", tl_pulse_table.name);
	p->type = &tl_pulse_table;
	p->delta_v = nv[n - 1];
	p->peak = na[kmax];
	p->rise = nt[kmax];
	p->duration = nt[n - 1];
	return TL_OK;
}

static const tl_pulse_shape *
type_of(const tl_pulse *p)
{
	return p->type ? p->type : &tl_pulse_none;
}

double
tl_pulse_end(const tl_pulse *p)
{
	return p->duration;
}

double
tl_pulse_accel(const tl_pulse *p, double t)
{
	if (!(t >= 0.0) || t > p->duration)
		return 0.0;
	return type_of(p)->accel(p, t);
}

double
tl_pulse_velocity(const tl_pulse *p, double t)
{
	if (!(t > 0.0))
		return 0.0;
	if (t >= p->duration)
		t = p->duration;
	return type_of(p)->velocity(p, t);
}

void
tl_pulse_sample(const tl_pulse *p, double t0, double dt, size_t n, double *a)
{
	for (size_t i = 0; i < n; i++)
		a[i] = tl_pulse_accel(p, t0 + (double)i * dt);
}

tl_status
tl_pulse_copy(tl_pulse *dst, const tl_pulse *src, tl_error *err)
{
	*dst = *src;
	dst->t = dst->a = dst->v = NULL;
	dst->nsamples = 0;
	if (src->nsamples > 0) {
		size_t bytes = (size_t)src->nsamples * sizeof(double);
		dst->t = malloc(bytes);
		dst->a = malloc(bytes);
		dst->v = malloc(bytes);
		if (dst->t == NULL || dst->a == NULL || dst->v == NULL) {
			tl_pulse_done(dst);
			tl_pulse_init(dst);
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory copying pulse '%s'",
					    src->name);
		}
		memcpy(dst->t, src->t, bytes);
		memcpy(dst->a, src->a, bytes);
		memcpy(dst->v, src->v, bytes);
		dst->nsamples = src->nsamples;
	}
	return TL_OK;
}
