/*
 * metrics.c - filtered channels and whiplash figures of an impact run
 * (metrics.h).
 */
#include "config.h"
#include "metrics.h"
#include "cfc.h"
#include "units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *
tl_rot_pattern_name(tl_rot_pattern p)
{
	switch (p) {
	case TL_ROT_NONE:
		return "no rotation";
	case TL_ROT_RETRACTION_ONLY:
		return "retraction only";
	case TL_ROT_EXTENSION_ONLY:
		return "extension only";
	case TL_ROT_RETRACTION_EXTENSION:
		return "retraction then extension";
	case TL_ROT_EXTENSION_RETRACTION:
		return "extension then retraction";
	}
	return "?";
}

tl_status
tl_metrics_filter(const tl_impact *w, double *out, tl_error *err)
{
	const int nc = tl_impact_nchannels(w), ns = tl_impact_nsamples(w);
	const double *d = tl_impact_data(w);
	const double dt = 1.0 / tl_impact_rate(w);
	double *col = NULL, *work = NULL;
	size_t nwork = 0;
	int nomem = 0;
	tl_status st = TL_OK;

	if (ns < 2)
		return tl_error_set(err, TL_ERR_RANGE, "metrics: the run has no samples yet");
	memcpy(out, d, (size_t)ns * (size_t)nc * sizeof(double));
	col = malloc((size_t)ns * sizeof(double));
	nomem = col == NULL;
	for (int c = 0; c < nc && !nomem; c++) {
		const tl_channel *ch = tl_impact_channel(w, c);
		tl_cfc f;
		size_t need;

		if (ch->cfc == 0)
			continue;
		st = tl_cfc_init(&f, ch->cfc, dt, err);
		if (st != TL_OK) {
			st = tl_error_set(err, st, "channel %s needs CFC %d: %s", ch->name, ch->cfc,
					  err ? err->text : "");
			break;
		}
		need = tl_cfc_work_size(&f, (size_t)ns);
		if (need > nwork) {
			free(work);
			work = malloc(need * sizeof(double));
			nwork = work ? need : 0;
			nomem = work == NULL;
			if (nomem)
				break;
		}
		for (int i = 0; i < ns; i++)
			col[i] = d[(size_t)i * nc + c];
		st = tl_cfc_apply(&f, col, col, (size_t)ns, work, nwork, err);
		if (st != TL_OK)
			break;
		for (int i = 0; i < ns; i++)
			out[(size_t)i * nc + c] = col[i];
	}
	if (st == TL_OK && nomem)
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory filtering the channels");
	free(col);
	free(work);
	return st;
}

/*
 * The filtered channels the figures read (compute), filtered four at a time
 * before the figures read them (tl_cfc_apply4: each exactly as fetch filters
 * it alone; the four recursions side by side, where one alone waits on its
 * last output); fetch takes them from here.  One left out is filtered by
 * fetch as before.
 */
static const char *const prefiltered[] = {
	"t1_ax", "t1_ax_sled", "t1_az", "head_ax", "f_head_restraint", "neck_fx", "neck_fz",
	"neck_my",
};
#define NPRE ((int)(sizeof prefiltered / sizeof prefiltered[0]))

typedef struct prefilt {
	int n;
	const char *name[NPRE];
	double *col[NPRE];
} prefilt;

/* A column of the run's table into x (ns values). */
static void
column(const tl_impact *w, int c, double *x)
{
	const int nc = tl_impact_nchannels(w), ns = tl_impact_nsamples(w);
	const double *d = tl_impact_data(w);

	for (int i = 0; i < ns; i++)
		x[i] = d[(size_t)i * nc + c];
}

/*
 * The channels of prefiltered that the run has with a class, filtered into
 * buf (NPRE columns of ns); work: nwork4 doubles (4 x the filter's).  On
 * any failure pf stays empty: fetch then filters, and reports, one at a time.
 */
static void
prefilter(const tl_impact *w, prefilt *pf, double *buf, double *work, size_t nwork4)
{
	const int ns = tl_impact_nsamples(w);
	tl_cfc f[NPRE];
	int k = 0;
	tl_error e;

	pf->n = 0;
	for (int i = 0; i < NPRE; i++) {
		int c = tl_impact_find_channel(w, prefiltered[i]);
		if (c < 0 || tl_impact_channel(w, c)->cfc == 0)
			continue;
		if (tl_cfc_init(&f[k], tl_impact_channel(w, c)->cfc, 1.0 / tl_impact_rate(w), &e) !=
		    TL_OK)
			return;
		pf->name[k] = prefiltered[i];
		pf->col[k] = buf + (size_t)k * (size_t)ns;
		column(w, c, pf->col[k]);
		k++;
	}
	for (int g = 0; g < k; g += 4) {
		tl_status st;
		if (g + 4 <= k) {
			const tl_cfc *fg[4] = { &f[g], &f[g + 1], &f[g + 2], &f[g + 3] };
			const double *xg[4] = { pf->col[g], pf->col[g + 1], pf->col[g + 2],
						pf->col[g + 3] };
			double *yg[4] = { pf->col[g], pf->col[g + 1], pf->col[g + 2], pf->col[g + 3] };
			st = tl_cfc_apply4(fg, xg, yg, (size_t)ns, work, nwork4, &e);
		} else {
			st = TL_OK;
			for (int i = g; i < k && st == TL_OK; i++)
				st = tl_cfc_apply(&f[i], pf->col[i], pf->col[i], (size_t)ns, work,
						  nwork4, &e);
		}
		if (st != TL_OK)
			return;
	}
	pf->n = k;
}

/*
 * Channel name of the run into x (ns values; TL_ERR_RANGE when the run has
 * no such channel), filtered with its class unless raw - the same arithmetic as
 * tl_metrics_filter on that column, so the figures do not depend on which
 * path filtered it (pf: those filtered already, may be NULL).  work: nwork
 * doubles for tl_cfc_apply.
 */
static tl_status
fetch(const tl_impact *w, int raw, const prefilt *pf, const char *name, double *x, double *work,
      size_t nwork, tl_error *err)
{
	const int ns = tl_impact_nsamples(w);
	const int c = tl_impact_find_channel(w, name);
	const tl_channel *ch;
	tl_cfc f;
	tl_status st;

	for (int k = 0; pf && !raw && k < pf->n; k++)
		if (strcmp(pf->name[k], name) == 0) {
			memcpy(x, pf->col[k], (size_t)ns * sizeof *x);
			return TL_OK;
		}
	if (c < 0)   /* a figures-only run without a channel a figure reads */
		return tl_error_set(err, TL_ERR_RANGE, "metrics: the run has no channel %s", name);
	column(w, c, x);
	if (raw || (ch = tl_impact_channel(w, c))->cfc == 0)
		return TL_OK;
	st = tl_cfc_init(&f, ch->cfc, 1.0 / tl_impact_rate(w), err);
	if (st != TL_OK)
		return st;
	return tl_cfc_apply(&f, x, x, (size_t)ns, work, nwork, err);
}

/*
 * The classes of every channel at the run's rate, in channel order, as
 * tl_metrics_filter checks them (so a rate too low for a class fails with
 * the same message whichever channels the figures read); *nwork gets the
 * largest filter workspace.
 */
static tl_status
check_classes(const tl_impact *w, size_t *nwork, tl_error *err)
{
	const int nc = tl_impact_nchannels(w), ns = tl_impact_nsamples(w);

	*nwork = 0;
	for (int c = 0; c < nc; c++) {
		const tl_channel *ch = tl_impact_channel(w, c);
		tl_cfc f;
		tl_status st;
		size_t need;

		if (ch->cfc == 0)
			continue;
		st = tl_cfc_init(&f, ch->cfc, 1.0 / tl_impact_rate(w), err);
		if (st != TL_OK)
			return tl_error_set(err, st, "channel %s needs CFC %d: %s", ch->name, ch->cfc,
					    err ? err->text : "");
		need = tl_cfc_work_size(&f, (size_t)ns);
		if (need > *nwork)
			*nwork = need;
	}
	return TL_OK;
}

static void
pattern(const double *rot, int ns, double dt, tl_impact_metrics *m)
{
	int first = 0, second = 0;

	m->rot_pattern = TL_ROT_NONE;
	m->rot_first_t = NAN;
	for (int i = 0; i < ns; i++) {
		int s = rot[i] > TL_METRICS_ROT_THRESHOLD ? 1
			: rot[i] < -TL_METRICS_ROT_THRESHOLD ? -1 : 0;
		if (s == 0)
			continue;
		if (first == 0) {
			first = s;
			m->rot_first_t = i * dt;
		} else if (s != first) {
			second = s;
			break;
		}
	}
	if (first > 0)
		m->rot_pattern = second ? TL_ROT_RETRACTION_EXTENSION : TL_ROT_RETRACTION_ONLY;
	else if (first < 0)
		m->rot_pattern = second ? TL_ROT_EXTENSION_RETRACTION : TL_ROT_EXTENSION_ONLY;
}

/* 1 when the channel name is filtered by class (so a raw run cannot give its figures). */
static int
filtered_channel(const tl_impact *w, const char *name)
{
	int c = tl_impact_find_channel(w, name);

	return c >= 0 && tl_impact_channel(w, c)->cfc > 0;
}

/*
 * The 10-90 % rise of one acceleration channel (column x, unit m/s^2);
 * TL_ERR_UNDEFINED when the run gives it none (criteria.h: no positive
 * peak, or the channel starts above 10 % of it).
 */
#define RISE_PREFIX "rise slope: "   /* how tl_crit_rise's messages start */

static tl_status
rise(const double *x, int ns, double dt, double pulse_peak, const char *what, tl_rise *r,
     tl_error *err)
{
	tl_extrema e;
	tl_error e2;
	tl_status st = tl_crit_extrema(x, (size_t)ns, dt, &e, &e2);
	double floor_share = TL_METRICS_RISE_SHARE * pulse_peak;

	if (st != TL_OK)
		return tl_error_set(err, st, "%s: %s", what, e2.text);
	if (!(e.max > TL_METRICS_ACCEL_ROUNDOFF))
		return tl_error_set(err, TL_ERR_UNDEFINED,
				    "%s never rises above zero in this run (largest %.2g m/s^2 at "
				    "%.1f ms, round-off below %g): it has no peak, so no rise slope",
				    what, e.max, e.t_max * 1e3, TL_METRICS_ACCEL_ROUNDOFF);
	/* a largest value at the run's last sample is a rise the run cut short
	 * (reported as at the end), not noise, however small yet */
	if (!(e.max > floor_share) && e.t_max < (ns - 1.5) * dt)
		return tl_error_set(err, TL_ERR_UNDEFINED,
				    "%s never rises to a peak in this run (largest %.2g m/s^2 at "
				    "%.1f ms, under %g %% of the pulse's %.3g m/s^2; a pulse that "
				    "pushes the seat rearward, say): no rise slope",
				    what, e.max, e.t_max * 1e3, 100 * TL_METRICS_RISE_SHARE,
				    pulse_peak);
	st = tl_crit_rise(x, (size_t)ns, dt, r, &e2);
	if (st == TL_ERR_INVALID) {
		const char *why = e2.text;
		if (strncmp(why, RISE_PREFIX, strlen(RISE_PREFIX)) == 0)
			why += strlen(RISE_PREFIX);
		return tl_error_set(err, TL_ERR_UNDEFINED, "%s has no rise slope in this run (%s)",
				    what, why);
	}
	if (st != TL_OK)
		return tl_error_set(err, st, "%s: %s", what, e2.text);
	/* the steepest 10 ms: none (NaN, not an error) when the peak comes
	   within the first window, so no window fits before it */
	st = tl_crit_steepest(x, (size_t)ns, dt, TL_STEEP_WINDOW, r, &e2);
	if (st == TL_ERR_INVALID) {
		r->steep = r->t_steep = r->steep_window = NAN;
		st = TL_OK;
	}
	if (st != TL_OK)
		return tl_error_set(err, st, "%s: %s", what, e2.text);
	return TL_OK;
}

static void
rise_none(tl_rise *r)
{
	r->peak = r->t_peak = r->t10 = r->t90 = r->slope = NAN;
	r->slope_peak = r->steep = r->t_steep = r->steep_window = NAN;
}

static tl_status
compute(const tl_impact *w, int raw, tl_impact_metrics *m, tl_error *err)
{
	const int ns = tl_impact_nsamples(w);
	const double dt = 1.0 / tl_impact_rate(w);
	double *a, *t1, *fx, *my, *work, pulse_peak;
	size_t nwork = 0;
	prefilt pf;
	tl_extrema e;
	tl_status st = TL_OK;

	memset(m, 0, sizeof *m);
	m->filtered = !raw;
	if (ns < 2)
		return tl_error_set(err, TL_ERR_RANGE, "metrics: the run has no samples yet");
	/* only the channels the figures read, one column at a time (t1_ax,
	 * neck_fx and neck_my kept: two figures read each) and the filter's
	 * workspace, not a filtered copy of the run */
	if (!raw && (st = check_classes(w, &nwork, err)) != TL_OK)
		return st;
	/* with room for the prefiltered columns and their four workspaces */
	a = malloc(((4 + (size_t)NPRE) * (size_t)ns + 5 * nwork) * sizeof(double));
	if (a == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the metrics");
	t1 = a + ns;
	fx = t1 + ns;
	my = fx + ns;
	work = my + ns;
	pf.n = 0;
	if (!raw)
		prefilter(w, &pf, work + nwork, work + nwork + (size_t)NPRE * (size_t)ns, 4 * nwork);
/* a figure of channel name: computed unless the run is raw and name is filtered */
#define HAVE(name) (st == TL_OK && !(raw && filtered_channel(w, name)))
#define GET(name, x) fetch(w, raw, &pf, name, x, work, nwork, err)
#define EXT_IN(name, x)                                                              \
	((st = GET(name, x)) == TL_OK ? tl_crit_extrema(x, (size_t)ns, dt, &e, err) : st)
#define EXT(name) EXT_IN(name, a)
	rise_none(&m->t1_rise);
	rise_none(&m->t1_sled_rise);
	m->t1_az_max = m->neck_fx_max = m->neck_fx_min = m->neck_fz_max = NAN;
	m->neck_my_max = m->neck_my_min = NAN;
	m->nic.max = m->nic.t_max = NAN;
	m->nkm.max = NAN;
	/* the pulse's size: the floor of a T1 peak that is a response to it */
	{
		int c = tl_impact_find_channel(w, "sled_ax");
		tl_error e2;
		pulse_peak = 0;
		if (c >= 0) {
			column(w, c, a);
			if (tl_crit_extrema(a, (size_t)ns, dt, &e, &e2) == TL_OK)
				pulse_peak = fmax(e.max, -e.min);
		}
	}
	if (HAVE("t1_ax") && (st = GET("t1_ax", t1)) == TL_OK)
		st = rise(t1, ns, dt, pulse_peak, "T1 x-acceleration (T1 frame, CFC 60)",
			  &m->t1_rise, err);
	if (HAVE("t1_ax_sled") && (st = GET("t1_ax_sled", a)) == TL_OK)
		st = rise(a, ns, dt, pulse_peak, "T1 x-acceleration (along sled x, CFC 60)",
			  &m->t1_sled_rise, err);
	if (HAVE("t1_az") && (st = EXT("t1_az")) == TL_OK)
		m->t1_az_max = e.max;
	if (st == TL_OK && (st = EXT("c1_t1_dx")) == TL_OK) {
		m->c1t1_dx_max = e.max;
		m->c1t1_dx_t = e.t_max;
	}
	if (st == TL_OK && (st = EXT("c1_t1_vx")) == TL_OK) {
		m->c1t1_vx_max = e.max;
		m->c1t1_vx_t = e.t_max;
		m->c1t1_vx_min = e.min;
	}
	if (st == TL_OK && (st = EXT("c1_t1_dx_sled")) == TL_OK) {
		m->c1t1_sled_dx_max = e.max;
		m->c1t1_sled_dx_t = e.t_max;
	}
	if (st == TL_OK && (st = EXT("c1_t1_vx_sled")) == TL_OK) {
		m->c1t1_sled_vx_max = e.max;
		m->c1t1_sled_vx_t = e.t_max;
		m->c1t1_sled_vx_min = e.min;
	}
	/* T-HRC before the rotation: the rotation's loading-phase maximum reads it */
	if (HAVE("f_head_restraint") && (st = GET("f_head_restraint", a)) == TL_OK)
		st = tl_crit_thrc(a, (size_t)ns, dt, TL_THRC_THRESHOLD, &m->thrc, err);
	m->rot_max_loading = NAN;
	if (st == TL_OK && (st = EXT("head_torso_rotation")) == TL_OK) {
		m->rot_max = e.max;
		m->rot_max_t = e.t_max;
		m->rot_min = e.min;
		m->rot_min_t = e.t_min;
		pattern(a, ns, dt, m);
		/* the head-torso rotation of the loading phase, up to T-HRC end
		 * (the window of NIC): the whole run's maximum can come in the
		 * rebound, after the head has left the restraint (the default
		 * torso's 90 deg at 213 ms, doc/impact-comparison.md) */
		if (m->thrc.contact) {
			long n_end = (long)floor(m->thrc.t_end / dt) + 1;
			if (n_end > ns)
				n_end = ns;
			m->rot_max_loading = -HUGE_VAL;
			for (long i = 0; i < n_end; i++)
				if (a[i] > m->rot_max_loading)
					m->rot_max_loading = a[i];
		}
	}
	if (st == TL_OK && (st = EXT("torso_rot")) == TL_OK)
		m->torso_rot_max = e.max;
	if (st == TL_OK && (st = EXT("head_rot")) == TL_OK)
		m->head_rot_max = e.max;
	if (st == TL_OK && (st = EXT("backrest_rot")) == TL_OK)
		m->backrest_rot_max = e.max;
	if (st == TL_OK && (st = EXT("t1_x")) == TL_OK)
		m->t1_dx_min = e.min;
	if (st == TL_OK && (st = EXT("t1_z")) == TL_OK)
		m->t1_dz_max = e.max;
	if (HAVE("neck_fx") && (st = EXT_IN("neck_fx", fx)) == TL_OK) {
		m->neck_fx_max = e.max;
		m->neck_fx_min = e.min;
	}
	if (HAVE("neck_fz") && (st = EXT("neck_fz")) == TL_OK)
		m->neck_fz_max = e.max;
	if (HAVE("neck_my") && (st = EXT_IN("neck_my", my)) == TL_OK) {
		m->neck_my_max = e.max;
		m->neck_my_min = e.min;
	}
	/* t1 and, below, fx and my hold their filtered channels from above:
	 * every figure before these has succeeded (st) */
	if (HAVE("t1_ax") && HAVE("head_ax") && (st = GET("head_ax", a)) == TL_OK)
		st = tl_crit_nic(t1, a, (size_t)ns, dt, m->thrc.contact ? m->thrc.t_end : -1.0, NULL,
				 &m->nic, err);
	if (HAVE("neck_fx") && HAVE("neck_my"))
		st = tl_crit_nkm(fx, my, (size_t)ns, dt, NULL, NULL, NULL, &m->nkm, err);
	/* the rebound starts at T-HRC: none without it (raw: T-HRC is not computed) */
	if (st == TL_OK && m->thrc.contact && (st = GET("head_vx", a)) == TL_OK) {
		st = tl_crit_rebound(a, NULL, (size_t)ns, dt, m->thrc.t_start, &m->rebound, err);
		m->have_rebound = st == TL_OK;
	}
#undef EXT
#undef EXT_IN
#undef GET
#undef HAVE
	m->energy_error = tl_impact_get_info(w)->energy_error;
	free(a);
	return st;
}

tl_status
tl_metrics_compute(const tl_impact *w, tl_impact_metrics *m, tl_error *err)
{
	return compute(w, 0, m, err);
}

tl_status
tl_metrics_compute_raw(const tl_impact *w, tl_impact_metrics *m, tl_error *err)
{
	return compute(w, 1, m, err);
}

double
tl_metric_percent(double flex, double rigid)
{
	if (!(isfinite(flex) && isfinite(rigid)) || flex == 0.0 ||
	    fabs(flex) < TL_METRIC_PERCENT_FLOOR * fabs(rigid))
		return NAN;
	if (rigid != 0.0 && (rigid > 0.0) != (flex > 0.0))
		return NAN;
	return (rigid - flex) / flex * 100;
}

double
tl_metric_resolved(double v, double res)
{
	double q;

	if (isnan(v))
		return v;
	if (!(res > 0.0) || !isfinite(res))
		return v + 0.0;
	if (fabs(v) < res)
		return 0.0;
	q = pow(10.0, floor(log10(res)));   /* the decade of res */
	return round(v / q) * q + 0.0;      /* + 0.0: -0 is 0 */
}

/* ---- the table of figures (metrics.h) ---------------------------------- */

/* ms and mm in the table: the units the reports and the CSV use */

#define GETTER(fn, expr)                                                               \
	static double fn(const tl_impact_metrics *m) { return (expr); }
GETTER(g_t1_peak, m->t1_rise.peak)
GETTER(g_t1_peak_g, m->t1_rise.peak / TL_STANDARD_GRAVITY)
GETTER(g_t1_time, m->t1_rise.t_peak * 1e3)
GETTER(g_t1_slope, m->t1_rise.slope)
GETTER(g_t1s_peak, m->t1_sled_rise.peak)
GETTER(g_t1s_time, m->t1_sled_rise.t_peak * 1e3)
GETTER(g_t1s_slope, m->t1_sled_rise.slope)
GETTER(g_t1_slope_peak, m->t1_rise.slope_peak)
GETTER(g_t1_steep, m->t1_rise.steep)
GETTER(g_t1s_slope_peak, m->t1_sled_rise.slope_peak)
GETTER(g_t1s_steep, m->t1_sled_rise.steep)
GETTER(g_t1s_steep_t, m->t1_sled_rise.t_steep * 1e3)
GETTER(g_c1t1, m->c1t1_dx_max * 1e3)
GETTER(g_c1t1_t, m->c1t1_dx_t * 1e3)
GETTER(g_c1t1v, m->c1t1_vx_max)
GETTER(g_c1t1v_min, m->c1t1_vx_min)
GETTER(g_c1t1s, m->c1t1_sled_dx_max * 1e3)
GETTER(g_c1t1s_t, m->c1t1_sled_dx_t * 1e3)
GETTER(g_c1t1sv, m->c1t1_sled_vx_max)
GETTER(g_c1t1sv_min, m->c1t1_sled_vx_min)
GETTER(g_rot_max, m->rot_max)
GETTER(g_rot_min, m->rot_min)
GETTER(g_rot_max_loading, m->rot_max_loading)
GETTER(g_torso_rot, m->torso_rot_max)
GETTER(g_nic, m->nic.max)
GETTER(g_nkm, m->nkm.max)
GETTER(g_thrc_s, m->thrc.contact ? m->thrc.t_start * 1e3 : NAN)
GETTER(g_thrc_e, m->thrc.contact ? m->thrc.t_end * 1e3 : NAN)
GETTER(g_rebound, m->have_rebound ? m->rebound.velocity : NAN)
GETTER(g_fx_max, m->neck_fx_max)
GETTER(g_fx_min, m->neck_fx_min)
GETTER(g_fz_max, m->neck_fz_max)
GETTER(g_back, m->backrest_rot_max)
GETTER(g_t1dx, m->t1_dx_min * 1e3)
GETTER(g_t1dz, m->t1_dz_max * 1e3)
GETTER(g_energy, m->energy_error)
#undef GETTER

const tl_metric_def tl_metric_defs[] = {
	{ "t1_ax_peak", "m/s^2", "T1 x-acceleration peak (T1 frame, CFC 60)", g_t1_peak, 1,
	  TL_METRIC_PLAIN },
	{ "t1_ax_peak_g", "g", "  the same in g", g_t1_peak_g, 1, TL_METRIC_PLAIN },
	{ "t1_ax_peak_time", "ms", "  its time", g_t1_time, 0, TL_METRIC_TIME },
	{ "t1_ax_rise_slope", "m/s^3", "T1 x-acceleration rise slope (T1 frame, 10-90 %)",
	  g_t1_slope, 1, TL_METRIC_PLAIN },
	{ "t1_ax_slope_to_peak", "m/s^3", "  mean slope from 10 % of the peak to the peak",
	  g_t1_slope_peak, 1, TL_METRIC_PLAIN },
	{ "t1_ax_steepest_10ms", "m/s^3", "  steepest mean slope over 10 ms before the peak",
	  g_t1_steep, 1, TL_METRIC_PLAIN },
	{ "t1_ax_sled_peak", "m/s^2", "T1 acceleration along sled x, peak (CFC 60)", g_t1s_peak,
	  1, TL_METRIC_PLAIN },
	{ "t1_ax_sled_peak_time", "ms", "  its time", g_t1s_time, 0, TL_METRIC_TIME },
	{ "t1_ax_sled_rise_slope", "m/s^3", "T1 acceleration along sled x, rise slope (10-90 %)",
	  g_t1s_slope, 1, TL_METRIC_PLAIN },
	{ "t1_ax_sled_slope_to_peak", "m/s^3", "  mean slope from 10 % of the peak to the peak",
	  g_t1s_slope_peak, 1, TL_METRIC_PLAIN },
	{ "t1_ax_sled_steepest_10ms", "m/s^3", "  steepest mean slope over 10 ms before the peak",
	  g_t1s_steep, 1, TL_METRIC_PLAIN },
	{ "t1_ax_sled_steepest_time", "ms", "  its window's start", g_t1s_steep_t, 0,
	  TL_METRIC_TIME },
	{ "c1_t1_dx_sled_max", "mm", "C1-T1 displacement along sled x, max (+ rearward)",
	  g_c1t1s, 1, TL_METRIC_MM },
	{ "c1_t1_dx_sled_max_time", "ms", "  its time", g_c1t1s_t, 0, TL_METRIC_TIME },
	{ "c1_t1_vx_sled_max", "m/s", "C1-T1 velocity along sled x, max (+ rearward)", g_c1t1sv,
	  1, TL_METRIC_M_S },
	{ "c1_t1_vx_sled_min", "m/s", "C1-T1 velocity along sled x, min", g_c1t1sv_min, 1, TL_METRIC_M_S },
	{ "c1_t1_dx_max", "mm", "C1-T1 displacement in the T1 frame, max (+ rearward)", g_c1t1, 1,
	  TL_METRIC_MM },
	{ "c1_t1_dx_max_time", "ms", "  its time", g_c1t1_t, 0, TL_METRIC_TIME },
	{ "c1_t1_vx_max", "m/s", "C1-T1 velocity in the T1 frame, max (+ rearward)", g_c1t1v, 1,
	  TL_METRIC_M_S },
	{ "c1_t1_vx_min", "m/s", "C1-T1 velocity in the T1 frame, min", g_c1t1v_min, 1, TL_METRIC_M_S },
	{ "head_torso_rotation_max", "deg", "head-torso rotation, max (+ retraction/flexion)",
	  g_rot_max, 0, TL_METRIC_DEG },
	{ "head_torso_rot_max_thrc", "deg", "  its max up to T-HRC end (the loading phase)",
	  g_rot_max_loading, 0, TL_METRIC_DEG },
	{ "head_torso_rotation_min", "deg", "head-torso rotation, min (- extension)", g_rot_min,
	  0, TL_METRIC_DEG },
	{ "torso_rot_max", "deg", "upper torso (T1) rotation rearward, max", g_torso_rot, 0,
	  TL_METRIC_DEG },
	{ "nic_max", "m^2/s^2", "NIC max (to T-HRC end)", g_nic, 1, TL_METRIC_PLAIN },
	{ "nkm_max", "", "Nkm max", g_nkm, 1, TL_METRIC_PLAIN },
	{ "thrc_start", "ms", "T-HRC start (head-restraint contact)", g_thrc_s, 0, TL_METRIC_TIME },
	{ "thrc_end", "ms", "T-HRC end", g_thrc_e, 0, TL_METRIC_TIME },
	{ "rebound_velocity", "m/s", "head rebound velocity (forward, after contact)", g_rebound,
	  1, TL_METRIC_M_S },
	{ "neck_fx_max", "N", "upper-neck Fx max (CFC 600)", g_fx_max, 1, TL_METRIC_PLAIN },
	{ "neck_fx_min", "N", "upper-neck Fx min", g_fx_min, 1, TL_METRIC_PLAIN },
	{ "neck_fz_max", "N", "upper-neck Fz max tension", g_fz_max, 1, TL_METRIC_PLAIN },
	{ "backrest_rot_max", "deg", "backrest rotation max", g_back, 1, TL_METRIC_DEG },
	{ "t1_x_min", "mm", "T1 x displacement, sled frame, min (- rearward)", g_t1dx, 1, TL_METRIC_MM },
	{ "t1_z_max", "mm", "T1 z displacement, sled frame, max (+ up: ramping)", g_t1dz, 1,
	  TL_METRIC_MM },
	{ "energy_closure", "", "energy closure error / energy scale", g_energy, 0, TL_METRIC_PLAIN },
};
const size_t tl_metric_ndefs = sizeof tl_metric_defs / sizeof tl_metric_defs[0];
