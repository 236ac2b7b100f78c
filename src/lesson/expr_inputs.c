/*
 * expr_inputs.c - the quantities of a lesson's other inputs (expr.h): its
 * modal targets (@targets) and their pairing with the model's damped modes,
 * its sled pulse (@pulse: samples, 10-90 % rise, spectrum), the rear impact
 * of the present model on its seat (impact(...), run once per state), the
 * paper's reported figures (paper.h), and plain math.  Each function is
 * one evaluator of a tl_expr_functions row (expr_int.h).
 */
#include "config.h"
#include "expr_int.h"
#include "../core/paper.h"

#include <math.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* Targets                                                             */
/* ------------------------------------------------------------------ */

static tl_status
no_targets(const tl_expr_call *k, tl_error *err)
{
	return tl_error_set(err, TL_ERR_INVALID, "%s: the lesson has no targets", k->f->name);
}

/*
 * Pair targets with damped modes by the rule `modes` and `identify` use
 * (tl_pair_modes: unreported joints' own modes set aside, dominant-joint
 * hints); when the targets' hints do not fit the model, in order, as the
 * modes report does.  Returns the number paired.
 */
static int
pair_targets(const tl_expr_state *s, const tl_targets *t, int *pair)
{
	tl_pairing pr;
	int n;

	if (tl_pair_modes(&s->model, &s->an.lin, &s->an.dmp, t, &pr, &n, NULL) == TL_OK) {
		memcpy(pair, pr.pair, sizeof(int) * (size_t)t->nmodes);
		return n;
	}
	return tl_pair_in_order(&s->an.dmp, t, pair);
}

tl_status
expr_fn_ntargets(const tl_expr_call *k, double *out, tl_error *err)
{
	if (k->c->targets == NULL)
		return no_targets(k, err);
	*out = k->c->targets->nmodes;
	return TL_OK;
}

tl_status
expr_fn_target_fmin(const tl_expr_call *k, double *out, tl_error *err)
{
	if (k->c->targets == NULL)
		return no_targets(k, err);
	*out = k->c->targets->min_frequency;
	return TL_OK;
}

tl_status
expr_fn_npaired(const tl_expr_call *k, double *out, tl_error *err)
{
	int pair[TL_MAX_TARGETS];

	if (k->c->targets == NULL)
		return no_targets(k, err);
	*out = pair_targets(k->s, k->c->targets, pair);
	return TL_OK;
}

/* The target x[0] (1-based), into 0-based *r. */
static tl_status
target_arg(const tl_expr_call *k, int *r, tl_error *err)
{
	if (k->c->targets == NULL)
		return no_targets(k, err);
	return expr_index_arg(k->x[0], k->c->targets->nmodes, k->f->name, "target", r, err);
}

tl_status
expr_fn_target_f(const tl_expr_call *k, double *out, tl_error *err)
{
	int r;
	tl_status st = target_arg(k, &r, err);

	if (st == TL_OK)
		*out = k->c->targets->mode[r].f;
	return st;
}

tl_status
expr_fn_target_zeta(const tl_expr_call *k, double *out, tl_error *err)
{
	int r;
	tl_status st = target_arg(k, &r, err);

	if (st == TL_OK)
		*out = k->c->targets->mode[r].zeta;
	return st;
}

/* The index in an.dmp.mode of the damped mode paired with target x[0]. */
static tl_status
paired_mode(const tl_expr_call *k, int *mode, tl_error *err)
{
	const tl_expr_state *s = k->s;
	int pair[TL_MAX_TARGETS], r;
	tl_status st;

	if ((st = target_arg(k, &r, err)) != TL_OK)
		return st;
	if (s->status != TL_OK)
		return tl_error_set(err, s->status, "%s: no analysis of this model (%s)", k->f->name,
				    s->err.text);
	pair_targets(s, k->c->targets, pair);
	if (pair[r] < 0)
		return tl_error_set(err, TL_ERR_RANGE,
				    "%s(%d): too few oscillatory modes above %.3g Hz to pair "
				    "target %d",
				    k->f->name, r + 1, k->c->targets->min_frequency, r + 1);
	*mode = pair[r];
	return TL_OK;
}

tl_status
expr_fn_paired(const tl_expr_call *k, double *out, tl_error *err)
{
	int m, n = 0;
	tl_status st = paired_mode(k, &m, err);

	if (st != TL_OK)
		return st;
	/* its number among the oscillatory modes */
	for (int i = 0; i <= m; i++)
		n += k->s->an.dmp.mode[i].kind == TL_ROOT_OSCILLATORY;
	*out = n;
	return TL_OK;
}

tl_status
expr_fn_paired_fn(const tl_expr_call *k, double *out, tl_error *err)
{
	int m;
	tl_status st = paired_mode(k, &m, err);

	if (st == TL_OK)
		*out = k->s->an.dmp.mode[m].fn;
	return st;
}

tl_status
expr_fn_paired_zeta(const tl_expr_call *k, double *out, tl_error *err)
{
	int m;
	tl_status st = paired_mode(k, &m, err);

	if (st == TL_OK)
		*out = k->s->an.dmp.mode[m].zeta;
	return st;
}

/* r.m.s. over the targets of fn/f - 1 (frequency) or zeta - zeta_target; all must pair. */
static tl_status
fit_error(const tl_expr_call *k, int frequency, double *out, tl_error *err)
{
	const tl_targets *t = k->c->targets;
	int pair[TL_MAX_TARGETS], n;
	double sum = 0;

	if (t == NULL)
		return no_targets(k, err);
	n = pair_targets(k->s, t, pair);
	if (n < t->nmodes)
		return tl_error_set(err, TL_ERR_RANGE, "%s: only %d of the %d targets are paired",
				    k->f->name, n, t->nmodes);
	for (int i = 0; i < t->nmodes; i++) {
		const tl_damped_mode *md = &k->s->an.dmp.mode[pair[i]];
		double d = frequency ? md->fn / t->mode[i].f - 1 : md->zeta - t->mode[i].zeta;
		sum += d * d;
	}
	*out = sqrt(sum / t->nmodes);
	return TL_OK;
}

tl_status
expr_fn_fit_f(const tl_expr_call *k, double *out, tl_error *err)
{
	return fit_error(k, 1, out, err);
}

tl_status
expr_fn_fit_zeta(const tl_expr_call *k, double *out, tl_error *err)
{
	return fit_error(k, 0, out, err);
}

/* ------------------------------------------------------------------ */
/* The pulse                                                           */
/* ------------------------------------------------------------------ */

double
tl_expr_pulse_spectrum(const tl_expr_pulse *pu, double f)
{
	double re = 0, im = 0, om = 2 * M_PI * f;
	/*
	 * e^{-i om t_k} by rotation, one sincos a frequency instead of one a
	 * sample (the FRF grid's spectrum was most of a pulse lesson's load
	 * time); the phasor is renormalised every 64 steps, so the rounding of
	 * the product stays at a few ulp over the pulse's samples.
	 */
	double cr = cos(om * pu->dt), ci = -sin(om * pu->dt), zr = 1, zi = 0;

	for (int i = 0; i < pu->n; i++) {
		double w = (i == 0 || i == pu->n - 1) ? 0.5 : 1.0, t;
		re += w * pu->a[i] * zr;
		im += w * pu->a[i] * zi;
		t = zr * cr - zi * ci;
		zi = zr * ci + zi * cr;
		zr = t;
		if ((i & 63) == 63) {
			double r = hypot(zr, zi);
			zr /= r;
			zi /= r;
		}
	}
	return hypot(re, im) * pu->dt / pu->p->delta_v;
}

/* The lesson's pulse, or NULL with the error "NAME: the lesson has no @pulse". */
static const tl_expr_pulse *
pulse_of(const tl_expr_call *k, tl_error *err)
{
	if (k->c->pulse == NULL)
		tl_error_set(err, TL_ERR_INVALID, "%s: the lesson has no @pulse", k->f->name);
	return k->c->pulse;
}

tl_status
expr_fn_pulse_dv(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = pu->p->delta_v;
	return TL_OK;
}

tl_status
expr_fn_pulse_peak(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = pu->p->peak;
	return TL_OK;
}

tl_status
expr_fn_pulse_duration(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = pu->p->duration;
	return TL_OK;
}

tl_status
expr_fn_pulse_rise(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = pu->p->rise;
	return TL_OK;
}

tl_status
expr_fn_pulse_slope(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = pu->rise.slope;
	return TL_OK;
}

tl_status
expr_fn_pulse_a(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = tl_pulse_accel(pu->p, k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_pulse_v(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = tl_pulse_velocity(pu->p, k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_pulse_spectrum(const tl_expr_call *k, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);

	if (pu == NULL)
		return TL_ERR_INVALID;
	*out = tl_expr_pulse_spectrum(pu, k->x[0]);
	return TL_OK;
}

/* One step h of z'' + 2 zeta w z' + w^2 z = -(a0 + s t): exact for the ramp. */
static void
shock_step(double w, double zeta, double h, double a0, double s, double *z, double *v)
{
	double wd = w * sqrt(1 - zeta * zeta), e = exp(-zeta * w * h);
	double c = cos(wd * h), sn = sin(wd * h);
	/* particular solution A + B t of the ramp, the rest free vibration */
	double B = -s / (w * w), A = (-a0 - 2 * zeta * w * B) / (w * w);
	double u = *z - A, du = *v - B;
	double u1 = e * ((c + zeta * w / wd * sn) * u + sn / wd * du);
	double du1 = e * (-w * w / wd * sn * u + (c - zeta * w / wd * sn) * du);

	*z = u1 + A + B * h;
	*v = du1 + B;
}

tl_status
tl_expr_shock_response(const double *a, int n, double dt, double f, double zeta,
		       tl_expr_shock *out, tl_error *err)
{
	double w = 2 * M_PI * f, z = 0, v = 0, wd, h;
	int m, steps;

	if (!(f > 0) || !isfinite(f))
		return tl_error_set(err, TL_ERR_RANGE, "the frequency must be above 0 Hz (is %g)", f);
	if (!(zeta >= 0 && zeta < 1))
		return tl_error_set(err, TL_ERR_RANGE,
				    "the damping ratio must be from 0 to below 1 (is %g)", zeta);
	if (n < 2 || !(dt > 0))
		return tl_error_set(err, TL_ERR_INVALID, "the pulse has no samples");
	/* substeps of w h <= 0.005: a peak between two of them is missed by
	   at most about (w h)^2 / 8, some 3e-6 of it */
	m = (int)ceil(w * dt / 0.005);
	if (m < 1)
		m = 1;
	h = dt / m;
	out->primary = 0;
	out->travel = 0;
	for (int i = 0; i + 1 < n; i++) {
		double s = (a[i + 1] - a[i]) / dt;
		for (int j = 0; j < m; j++) {
			shock_step(w, zeta, h, a[i] + s * j * h, s, &z, &v);
			out->primary = fmax(out->primary, fabs(2 * zeta * w * v + w * w * z));
			out->travel = fmax(out->travel, -z);
		}
	}
	/* after the pulse: free vibration from (z, v) */
	if (zeta == 0) {
		double amp = sqrt(z * z + (v / w) * (v / w));
		out->residual = w * w * amp;
		out->travel = fmax(out->travel, amp);
		return TL_OK;
	}
	wd = w * sqrt(1 - zeta * zeta);
	steps = 4000;
	h = 2 * M_PI / wd / steps;
	/* the absolute acceleration is continuous at the end (z, z' are), and
	   the sup after it may be that end value itself */
	out->residual = fabs(2 * zeta * w * v + w * w * z);
	for (int j = 0; j < steps; j++) {
		shock_step(w, zeta, h, 0, 0, &z, &v);
		out->residual = fmax(out->residual, fabs(2 * zeta * w * v + w * w * z));
		out->travel = fmax(out->travel, -z);
	}
	return TL_OK;
}

/* shock_primary, shock_residual, shock_travel: which = 0, 1, 2. */
static tl_status
shock_fn(const tl_expr_call *k, int which, double *out, tl_error *err)
{
	const tl_expr_pulse *pu = pulse_of(k, err);
	tl_expr_shock r;
	tl_error e2;
	tl_status st;

	if (pu == NULL)
		return TL_ERR_INVALID;
	st = tl_expr_shock_response(pu->a, pu->n, pu->dt, k->x[0], k->x[1], &r, &e2);
	if (st != TL_OK)
		return tl_error_set(err, st, "%s(%g, %g): %s", k->f->name, k->x[0], k->x[1], e2.text);
	*out = which == 0 ? r.primary : which == 1 ? r.residual : r.travel;
	return TL_OK;
}

tl_status
expr_fn_shock_primary(const tl_expr_call *k, double *out, tl_error *err)
{
	return shock_fn(k, 0, out, err);
}

tl_status
expr_fn_shock_residual(const tl_expr_call *k, double *out, tl_error *err)
{
	return shock_fn(k, 1, out, err);
}

tl_status
expr_fn_shock_travel(const tl_expr_call *k, double *out, tl_error *err)
{
	return shock_fn(k, 2, out, err);
}

/* ------------------------------------------------------------------ */
/* The rear impact and the paper                                       */
/* ------------------------------------------------------------------ */

static double
pulse_accel_cb(const void *ctx, double t)
{
	return tl_pulse_accel(ctx, t);
}

/*
 * Metric arg[0] of the rear impact of the state, run once per state: the
 * model and seat of s hit by the lesson's pulse, with the paper's rigid
 * torso when s is the rigid(...) state, else the flexible one (impact.h:
 * every joint free; the model's own lock flags are not the impact's).
 */
tl_status
expr_fn_impact(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_expr_state *s = k->s;
	const char *name = tl_expr_metrics[k->nd->arg[0]].name;
	double v;

	if (!s->have_seat)
		return tl_error_set(err, TL_ERR_INVALID, "impact(%s): the lesson has no @seat", name);
	if (k->c->pulse == NULL)
		return tl_error_set(err, TL_ERR_INVALID, "impact(%s): the lesson has no @pulse", name);
	if (!s->imp_done) {
		tl_impact_opts o;
		tl_impact *w = NULL;
		tl_impact_opts_default(&o);
		o.torso = s->alt_of != NULL && s->alt_kind == 1 ? TL_TORSO_RIGID : TL_TORSO_FLEXIBLE;
		o.gravity = s->gravity != TL_GRAVITY_OFF && s->model.gravity > 0;
		tl_error_clear(&s->imp_err);
		s->imp_status = tl_impact_alloc(&s->model, &s->seat, &o, &w, &s->imp_err);
		if (s->imp_status == TL_OK)
			s->imp_status = tl_impact_run(w, pulse_accel_cb, k->c->pulse->p, &s->imp_err);
		if (s->imp_status == TL_OK)
			s->imp_status = tl_metrics_compute(w, &s->imp, &s->imp_err);
		tl_impact_free(w);
		s->imp_done = 1;
	}
	if (s->imp_status != TL_OK)
		return tl_error_set(err, s->imp_status, "impact(%s): %s", name, s->imp_err.text);
	v = expr_metric_value(&s->imp, k->nd->arg[0]);
	if (!isfinite(v))
		return tl_error_set(err, TL_ERR_RANGE, "impact(%s): the run has no such figure "
				    "(no head-restraint contact, or no rebound)",
				    name);
	*out = v;
	return TL_OK;
}

tl_status
expr_fn_paper(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = tl_paper_figures[k->nd->arg[0]].value;
	return TL_OK;
}

/* ------------------------------------------------------------------ */
/* Math                                                                */
/* ------------------------------------------------------------------ */

tl_status
expr_fn_pi(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)k;
	(void)err;
	*out = M_PI;
	return TL_OK;
}

tl_status
expr_fn_sqrt(const tl_expr_call *k, double *out, tl_error *err)
{
	if (k->x[0] < 0)
		return tl_error_set(err, TL_ERR_RANGE, "sqrt(%.4g): a negative number", k->x[0]);
	*out = sqrt(k->x[0]);
	return TL_OK;
}

static tl_status
positive_arg(const tl_expr_call *k, tl_error *err)
{
	if (k->x[0] <= 0)
		return tl_error_set(err, TL_ERR_RANGE, "%s(%.4g): not a positive number", k->f->name,
				    k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_log(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st = positive_arg(k, err);

	if (st == TL_OK)
		*out = log(k->x[0]);
	return st;
}

tl_status
expr_fn_log10(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st = positive_arg(k, err);

	if (st == TL_OK)
		*out = log10(k->x[0]);
	return st;
}

static tl_status
unit_interval_arg(const tl_expr_call *k, tl_error *err)
{
	if (k->x[0] < -1 || k->x[0] > 1)
		return tl_error_set(err, TL_ERR_RANGE, "%s(%.4g): outside -1 to 1", k->f->name,
				    k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_asin(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st = unit_interval_arg(k, err);

	if (st == TL_OK)
		*out = asin(k->x[0]);
	return st;
}

tl_status
expr_fn_acos(const tl_expr_call *k, double *out, tl_error *err)
{
	tl_status st = unit_interval_arg(k, err);

	if (st == TL_OK)
		*out = acos(k->x[0]);
	return st;
}

tl_status
expr_fn_abs(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = fabs(k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_exp(const tl_expr_call *k, double *out, tl_error *err)
{
	return expr_finite_or(exp(k->x[0]), "exp(...)", out, err);
}

tl_status
expr_fn_sin(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = sin(k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_cos(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = cos(k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_tan(const tl_expr_call *k, double *out, tl_error *err)
{
	return expr_finite_or(tan(k->x[0]), "tan(...)", out, err);
}

tl_status
expr_fn_atan(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = atan(k->x[0]);
	return TL_OK;
}

tl_status
expr_fn_atan2(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = atan2(k->x[0], k->x[1]);
	return TL_OK;
}

tl_status
expr_fn_min(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = k->x[0] < k->x[1] ? k->x[0] : k->x[1];
	return TL_OK;
}

tl_status
expr_fn_max(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = k->x[0] > k->x[1] ? k->x[0] : k->x[1];
	return TL_OK;
}

tl_status
expr_fn_deg(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = k->x[0] * 180.0 / M_PI;
	return TL_OK;
}

tl_status
expr_fn_rad(const tl_expr_call *k, double *out, tl_error *err)
{
	(void)err;
	*out = k->x[0] * M_PI / 180.0;
	return TL_OK;
}
