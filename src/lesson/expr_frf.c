/*
 * expr_frf.c - frequency responses in the lesson language (frf.h): a
 * channel's value at one frequency (frf, frf_phase), and from its magnitude
 * curve on the lesson's grid, swept once per state and kept in the state's
 * cache (TL_EXPR_FRF_CACHE curves), its band or pulse-weighted mean and its
 * half-power peaks.  A channel is "mass" (the apparent mass along the
 * lesson's excitation) or POINT.x, POINT.z, POINT.pitch; the parser packs a
 * point channel as sub = kind | ptkind << 8 with the segment in arg.
 * A state with a growing root (a buckled posture) has no steady-state
 * response: every function here is then an error saying so
 * (tl_analysis_steady), never a number of a motion the chain cannot reach.
 */
#include "config.h"
#include "expr_int.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The channel of a node argument: (kind | ptkind << 8, seg). */
static tl_status
channel_of(const tl_expr_state *s, int sub, int seg, tl_frf_channel *ch, tl_error *err)
{
	int kind = sub & 0xff, ptkind = sub >> 8;

	if (seg < 0) {
		ch->kind = s->exc == TL_EXCITE_X ? TL_CH_MASS_X : TL_CH_MASS_Z;
		ch->point = 0;
		return TL_OK;
	}
	ch->kind = (tl_frf_channel_kind)kind;
	ch->point = expr_point_index(&s->an.lin, ptkind, seg);
	if (ch->point < 0)
		return tl_error_set(err, TL_ERR_NOTFOUND, "no such point in the model");
	return TL_OK;
}

/* The magnitude curve and peaks of a channel, computed once per state. */
static tl_status
frf_curve(tl_expr_state *s, int sub, int seg, const tl_expr_frf **out, tl_error *err)
{
	tl_frf_channel ch;
	tl_expr_frf *e;
	tl_status st;
	int kind = sub & 0xff, ptkind = sub >> 8;

	for (int i = 0; i < s->nfrf; i++) {
		e = &s->frf[i];
		if (e->kind == kind && e->seg == seg && (seg < 0 || e->ptkind == ptkind)) {
			*out = e;
			return TL_OK;
		}
	}
	if ((st = tl_analysis_steady(&s->an, NULL, err)) != TL_OK)
		return st;
	st = channel_of(s, sub, seg, &ch, err);
	if (st != TL_OK)
		return st;
	st = tl_frf_sweep(&s->an.lin, &s->an.dmp, s->exc, &s->grid, &ch, 1, s->work, err);
	if (st != TL_OK)
		return st;
	if (s->nfrf == TL_EXPR_FRF_CACHE)
		s->nfrf = 0;	/* full: start over (a lesson uses a handful of curves) */
	e = &s->frf[s->nfrf++];
	e->kind = kind;
	e->ptkind = ptkind;
	e->seg = seg;
	for (int i = 0; i < s->npts; i++)
		e->mag[i] = cabs(s->work[i]);
	e->npeaks = tl_frf_peaks(s->f, e->mag, s->npts, e->peak, TL_EXPR_MAX_PEAKS);
	*out = e;
	return TL_OK;
}

/* The channel as the lesson writes it ("mass", "T1.x", "head.pitch"), for messages. */
static const char *
channel_text(const tl_expr_state *s, int sub, int seg, char *buf, size_t size)
{
	static const char *const axis[] = { [TL_CH_POINT_X] = "x", [TL_CH_POINT_Z] = "z",
					     [TL_CH_PITCH] = "pitch" };
	int kind = sub & 0xff, ptkind = sub >> 8;

	if (seg < 0)
		snprintf(buf, size, "mass");
	else
		snprintf(buf, size, "%s.%s",
			 ptkind == TL_POINT_TOP ? "top"
			 : ptkind == TL_POINT_CG ? s->model.seg[seg].name
						 : s->model.seg[seg].joint,
			 kind >= TL_CH_POINT_X && kind <= TL_CH_PITCH ? axis[kind] : "?");
	return buf;
}

/* ------------------------------------------------------------------ */
/* At one frequency                                                    */
/* ------------------------------------------------------------------ */

/* H of channel arg[0] at frequency x[1] (Hz, > 0). */
static tl_status
response_at(const tl_expr_call *k, double complex *h, tl_error *err)
{
	tl_frf_channel ch;
	tl_frf_work w;
	tl_frf_value v;
	tl_status st;

	if (!(k->x[1] > 0))
		return tl_error_set(err, TL_ERR_RANGE, "%s: the frequency must be > 0 Hz, not %g",
				    k->f->name, k->x[1]);
	if ((st = tl_analysis_steady(&k->s->an, NULL, err)) != TL_OK ||
	    (st = channel_of(k->s, k->nd->sub[0], k->nd->arg[0], &ch, err)) != TL_OK ||
	    (st = tl_frf_eval(&k->s->an.lin, k->s->exc, k->x[1], &w, &v, err)) != TL_OK)
		return st;
	*h = tl_frf_channel_value(&v, ch);
	return TL_OK;
}

tl_status
expr_fn_frf(const tl_expr_call *k, double *out, tl_error *err)
{
	double complex h;
	tl_status st = response_at(k, &h, err);

	if (st == TL_OK)
		*out = cabs(h);
	return st;
}

tl_status
expr_fn_frf_phase(const tl_expr_call *k, double *out, tl_error *err)
{
	double complex h;
	tl_status st = response_at(k, &h, err);

	if (st == TL_OK)
		*out = carg(h) * 180.0 / M_PI;
	return st;
}

/* ------------------------------------------------------------------ */
/* Over the band                                                       */
/* ------------------------------------------------------------------ */

/*
 * The pulse's spectrum at the state's grid frequencies, computed at the
 * first call on that grid and kept in the pulse's spectrum (expr.h).
 */
static const double *
pulse_weights(const tl_expr_pulse *pu, const tl_expr_state *s, tl_error *err)
{
	struct tl_expr_spectrum *sp = pu->spec;

	if (sp->n != s->npts || sp->grid.f0 != s->grid.f0 || sp->grid.df != s->grid.df) {
		double *v = realloc(sp->v, sizeof(double) * (size_t)s->npts);
		if (v == NULL) {
			tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			return NULL;
		}
		sp->v = v;
		for (int i = 0; i < s->npts; i++)
			v[i] = tl_expr_pulse_spectrum(pu, s->f[i]);
		sp->grid = s->grid;
		sp->n = s->npts;
	}
	return sp->v;
}

/* sum w_i |H_i| / sum w_i over the grid; pulse: w = the pulse's spectrum, else 1 in [x1, x2]. */
static tl_status
weighted_mean(const tl_expr_call *k, int pulse, double *out, tl_error *err)
{
	tl_expr_state *s = k->s;
	const tl_expr_frf *e;
	const double *spec = NULL;
	double sum = 0, wsum = 0;
	tl_status st;

	if ((st = frf_curve(s, k->nd->sub[0], k->nd->arg[0], &e, err)) != TL_OK)
		return st;
	if (pulse && (spec = pulse_weights(k->c->pulse, s, err)) == NULL)
		return TL_ERR_NOMEM;
	for (int i = 0; i < s->npts; i++) {
		double w = pulse ? spec[i] : (s->f[i] >= k->x[1] && s->f[i] <= k->x[2]);
		sum += w * e->mag[i];
		wsum += w;
	}
	if (wsum == 0)
		return tl_error_set(err, TL_ERR_RANGE,
				    "%s: no grid frequency between %g and %g Hz (band %g to %g)",
				    k->f->name, k->x[1], k->x[2], s->grid.f0, s->f[s->npts - 1]);
	*out = sum / wsum;
	return TL_OK;
}

tl_status
expr_fn_frf_avg(const tl_expr_call *k, double *out, tl_error *err)
{
	return weighted_mean(k, 0, out, err);
}

tl_status
expr_fn_frf_pulse(const tl_expr_call *k, double *out, tl_error *err)
{
	if (k->c->pulse == NULL)
		return tl_error_set(err, TL_ERR_INVALID, "frf_pulse: the lesson has no @pulse");
	return weighted_mean(k, 1, out, err);
}

tl_status
expr_fn_npeaks(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_frf *e;
	tl_status st = frf_curve(k->s, k->nd->sub[0], k->nd->arg[0], &e, err);

	if (st == TL_OK)
		*out = e->npeaks;
	return st;
}

/* The peak x[1] (1-based, ascending frequency) of channel arg[0]. */
static const tl_peak *
peak_arg(const tl_expr_call *k, int *r, tl_status *st, tl_error *err)
{
	tl_expr_state *s = k->s;
	const tl_expr_frf *e;
	char chbuf[TL_NAME_MAX + 8];

	if ((*st = frf_curve(s, k->nd->sub[0], k->nd->arg[0], &e, err)) != TL_OK)
		return NULL;
	if (expr_index_arg(k->x[1], e->npeaks, k->f->name, "peak", r, err) != TL_OK) {
		*st = tl_error_set(err, TL_ERR_RANGE,
				   "%s(%s, %g): the response has %d peak%s between %g and %g Hz",
				   k->f->name,
				   channel_text(s, k->nd->sub[0], k->nd->arg[0], chbuf, sizeof chbuf),
				   k->x[1], e->npeaks, e->npeaks == 1 ? "" : "s", s->grid.f0,
				   s->f[s->npts - 1]);
		return NULL;
	}
	return &e->peak[*r];
}

/*
 * Figure v of peak r (0-based) at pk->f; an error when it is not finite (a
 * half-power figure of a response that does not fall that low).
 */
static tl_status
peak_figure(const tl_expr_call *k, int r, const tl_peak *pk, double v, double *out,
	    tl_error *err)
{
	char chbuf[TL_NAME_MAX + 8];

	*out = v;
	if (isfinite(v))
		return TL_OK;
	return tl_error_set(err, TL_ERR_RANGE,
			    "%s(%s, %d): the response does not fall to the half-power level "
			    "(peak/sqrt 2) on both sides of the peak at %.3g Hz",
			    k->f->name,
			    channel_text(k->s, k->nd->sub[0], k->nd->arg[0], chbuf, sizeof chbuf),
			    r + 1, pk->f);
}

tl_status
expr_fn_peak_f(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st;
	int r;
	const tl_peak *pk = peak_arg(k, &r, &st, err);

	return pk ? peak_figure(k, r, pk, pk->f, out, err) : st;
}

tl_status
expr_fn_peak_mag(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st;
	int r;
	const tl_peak *pk = peak_arg(k, &r, &st, err);

	return pk ? peak_figure(k, r, pk, pk->mag, out, err) : st;
}

tl_status
expr_fn_peak_zeta(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st;
	int r;
	const tl_peak *pk = peak_arg(k, &r, &st, err);

	return pk ? peak_figure(k, r, pk, pk->zeta, out, err) : st;
}

tl_status
expr_fn_peak_f1(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st;
	int r;
	const tl_peak *pk = peak_arg(k, &r, &st, err);

	return pk ? peak_figure(k, r, pk, pk->f1, out, err) : st;
}

tl_status
expr_fn_peak_f2(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st;
	int r;
	const tl_peak *pk = peak_arg(k, &r, &st, err);

	return pk ? peak_figure(k, r, pk, pk->f2, out, err) : st;
}
