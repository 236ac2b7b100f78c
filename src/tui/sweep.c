/*
 * sweep.c - a one-value sweep stepped by the loop (sweep.h): the grid, the
 * impact runs of each point, the modal sweep, the figures and the CSV.
 * No curses here: the view (view_sweep.c) draws what this computes, and
 * the tests run it without a terminal.
 */
#include "config.h"
#include "sweep.h"
#include "../core/csv.h"
#include "../core/analysis.h"
#include "../core/fileio.h"
#include "../core/paper.h"
#include "../core/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const tl_torso torso_of[TUI_SWEEP_NTORSO] = { TL_TORSO_FLEXIBLE, TL_TORSO_RIGID };
static const char *const torso_name[TUI_SWEEP_NTORSO] = { "flexible", "rigid" };

/* ---- the range ---------------------------------------------------------------------- */

tl_status
tui_sweep_range(tl_range *r, double current, const tl_param *p, const tl_ranges *ranges,
		char *from, size_t size, tl_error *err)
{
	double lo, hi;

	/* a ranges file's range of this very value: as `sweep --vary ADDRESS` takes it */
	for (int i = 0; ranges && i < ranges->n; i++) {
		const tl_range *g = &ranges->r[i];
		if (g->file == r->file && g->nsections == 1 &&
		    strcmp(g->section[0], r->section[0]) == 0 && strcmp(g->key[0], r->key[0]) == 0) {
			r->low = g->low;
			r->high = g->high;
			r->scale = g->scale;
			snprintf(from, size, "%s of %s", g->name, tl_file_base_name(ranges->path));
			return TL_OK;
		}
	}
	if (!(current != 0) || !isfinite(current))
		return tl_error_set(err, TL_ERR_INVALID,
				    "%s is %g and has no documented range to sweep (a ranges file "
				    "gives one)", r->name, current);
	lo = current - TUI_SWEEP_SPAN * fabs(current);
	hi = current + TUI_SWEEP_SPAN * fabs(current);
	/* the bounds are validity limits: they only clip (sweep.h) */
	if (p && p->type == TL_PT_REAL) {
		if (lo < p->min)
			lo = p->min;
		if (hi > p->max)
			hi = p->max;
		if ((p->flags & TL_PF_MIN_OPEN) && lo <= p->min)
			lo = p->min + 1e-3 * (hi - p->min);
	}
	if (!(lo < hi))
		return tl_error_set(err, TL_ERR_INVALID, "%s: no room to sweep within its bounds",
				    r->name);
	r->low = lo;
	r->high = hi;
	snprintf(from, size, "+-%.0f %%: no range known", 100 * TUI_SWEEP_SPAN);
	return TL_OK;
}

/* ---- life cycle ----------------------------------------------------------------------- */

static void
run_free(tui_sweep *sw)
{
	tl_impact_free(sw->w);
	sw->w = NULL;
	if (sw->have_run_pulse)
		tl_pulse_done(&sw->run_pulse);
	sw->have_run_pulse = 0;
}

void
tui_sweep_free(tui_sweep *sw)
{
	run_free(sw);
	if (sw->have_pulse)
		tl_pulse_done(&sw->pulse);
	tl_study_done(&sw->study);
	free(sw->model);
	free(sw->seat);
	free(sw->run_model);
	free(sw->run_seat);
	free(sw->pt);
	memset(sw, 0, sizeof *sw);
}

/* The modes over a finer grid of the same range (sweep.h). */
static void
modal_sweep(tui_sweep *sw)
{
	tl_analysis *a = malloc(sizeof *a);
	tl_model *m = malloc(sizeof *m);
	tl_error err;

	sw->have_modal = 0;
	sw->modal_error[0] = '\0';
	if (a == NULL || m == NULL) {
		snprintf(sw->modal_error, sizeof sw->modal_error, "out of memory");
		goto out;
	}
	sw->nmodal = TUI_SWEEP_MODAL_POINTS;
	sw->nmodes = 0;
	for (int k = 0; k < TUI_SWEEP_MODES; k++)
		for (int i = 0; i < sw->nmodal; i++)
			sw->fn[k][i] = sw->zeta[k][i] = NAN;
	for (int i = 0; i < sw->nmodal; i++) {
		double v = sw->range.scale == TL_SCALE_LOG
				   ? tl_scale_at(TL_SCALE_LOG, sw->range.low, sw->range.high,
						 (double)i / (sw->nmodal - 1))
				   : sw->range.low + i * (sw->range.high - sw->range.low) /
							     (sw->nmodal - 1);
		int osc = 0;
		sw->modal_x[i] = v;
		*m = *sw->model;
		if (tl_range_set_in(&sw->range, NULL, m, NULL, v, &err) != TL_OK ||
		    tl_model_validate(m, &err) != TL_OK ||
		    tl_analysis_run(m, TL_GRAVITY_MODEL, a, &err) != TL_OK) {
			if (!sw->modal_error[0])
				snprintf(sw->modal_error, sizeof sw->modal_error, "at %g: %s", v,
					 err.text);
			continue;
		}
		/* oscillatory modes in ascending order (tl_damped: sorted by |lambda|) */
		for (int j = 0; j < a->dmp.nmodes && osc < TUI_SWEEP_MODES; j++) {
			const tl_damped_mode *md = &a->dmp.mode[j];
			if (md->kind != TL_ROOT_OSCILLATORY)
				continue;
			sw->fn[osc][i] = md->fn;
			sw->zeta[osc][i] = md->zeta;
			osc++;
		}
		if (osc > sw->nmodes)
			sw->nmodes = osc;
	}
	sw->have_modal = 1;
out:
	free(a);
	free(m);
}

tl_status
tui_sweep_start(tui_sweep *sw, const tl_range *r, const char *label, int npoints,
		const tl_model *m, const tl_seat *seat, const tl_pulse *p, int with_modes,
		double now, tl_error *err)
{
	tl_status st;
	double v;

	tui_sweep_free(sw);
	if (npoints < TUI_SWEEP_POINTS_MIN)
		npoints = TUI_SWEEP_POINTS_MIN;
	if (npoints > TUI_SWEEP_POINTS_MAX)
		npoints = TUI_SWEEP_POINTS_MAX;
	sw->range = *r;
	snprintf(sw->label, sizeof sw->label, "%s", label);
	snprintf(sw->unit, sizeof sw->unit, "%s", tl_range_unit(r));
	sw->model = malloc(sizeof *sw->model);
	sw->seat = malloc(sizeof *sw->seat);
	sw->run_model = malloc(sizeof *sw->run_model);
	sw->run_seat = malloc(sizeof *sw->run_seat);
	sw->pt = calloc((size_t)npoints, sizeof *sw->pt);
	if (!sw->model || !sw->seat || !sw->run_model || !sw->run_seat || !sw->pt) {
		tui_sweep_free(sw);
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the sweep");
	}
	*sw->model = *m;
	*sw->seat = *seat;
	tl_pulse_init(&sw->pulse);
	if ((st = tl_pulse_copy(&sw->pulse, p, err)) != TL_OK) {
		tui_sweep_free(sw);
		return st;
	}
	sw->have_pulse = 1;
	if ((st = tl_range_get_in(r, sw->seat, sw->model, &sw->pulse, &v, err)) != TL_OK) {
		tui_sweep_free(sw);
		return st;
	}
	sw->current = v;
	/* the grid of `sweep --vary NAME=LOW:HIGH:N` (study.h) */
	tl_study_init(&sw->study, TL_DESIGN_GRID);
	if ((st = tl_study_add(&sw->study, r, r->low, r->high, npoints, err)) != TL_OK ||
	    (st = tl_study_build(&sw->study, err)) != TL_OK) {
		tui_sweep_free(sw);
		return st;
	}
	sw->npoints = npoints;
	for (int i = 0; i < npoints; i++)
		sw->pt[i].value = tl_study_point(&sw->study, i)[0];
	if (with_modes && r->file == TL_RANGE_MODEL)
		modal_sweep(sw);
	sw->done = 0;
	sw->torso = 0;
	sw->started = now;
	sw->state = TUI_SWEEP_RUNNING;
	return TL_OK;
}

void
tui_sweep_cancel(tui_sweep *sw)
{
	if (sw->state != TUI_SWEEP_RUNNING)
		return;
	run_free(sw);
	sw->state = TUI_SWEEP_CANCELLED;
}

double
tui_sweep_progress(const tui_sweep *sw)
{
	double part = 0;

	if (sw->npoints <= 0)
		return 0;
	if (sw->state != TUI_SWEEP_RUNNING)
		return (double)sw->done / sw->npoints;
	if (sw->w) {
		double dur = (tl_impact_capacity(sw->w) - 1) / tl_impact_rate(sw->w);
		part = dur > 0 ? tl_impact_time(sw->w) / dur : 0;
		if (part > 1)
			part = 1;
	}
	return (sw->done + (sw->torso + part) / TUI_SWEEP_NTORSO) / sw->npoints;
}

/* ---- stepping ---------------------------------------------------------------------------- */

static double
pulse_accel(const void *ctx, double t)
{
	return tl_pulse_accel(ctx, t);
}

/* Point `done` failed (why; the torso running, as sweep's status column names it). */
static void
point_failed(tui_sweep *sw, const char *why, int torso)
{
	tui_sweep_point *pt = &sw->pt[sw->done];

	pt->ok = 0;
	if (torso >= 0)
		snprintf(pt->why, sizeof pt->why, "%s: %s", torso_name[torso], why);
	else
		snprintf(pt->why, sizeof pt->why, "%s", why);
	sw->nfailed++;
}

/* Point `done` is over (ok or not): on to the next, or the end. */
static void
point_end(tui_sweep *sw, double t)
{
	run_free(sw);
	sw->done++;
	sw->torso = 0;
	if (sw->done == sw->npoints) {
		sw->state = TUI_SWEEP_DONE;
		sw->elapsed = t - sw->started;
	}
}

int
tui_sweep_step(tui_sweep *sw, double slice, double (*now)(void))
{
	double t0 = now();
	tl_error err;

	while (sw->state == TUI_SWEEP_RUNNING && now() - t0 < slice) {
		tui_sweep_point *pt = &sw->pt[sw->done];
		if (sw->w == NULL) {
			tl_impact_opts o;
			if (sw->torso == 0) {
				/* the point's inputs, as `sweep`'s run_point makes them */
				*sw->run_model = *sw->model;
				*sw->run_seat = *sw->seat;
				tl_pulse_init(&sw->run_pulse);
				sw->have_run_pulse = 1;
				pt->ok = 1;
				pt->why[0] = '\0';
				if (tl_pulse_copy(&sw->run_pulse, &sw->pulse, &err) != TL_OK ||
				    tl_study_apply(&sw->study, sw->done, sw->run_seat, sw->run_model,
						   &sw->run_pulse, &err) != TL_OK) {
					point_failed(sw, err.text, -1);
					point_end(sw, now());
					return 1;
				}
			}
			tl_impact_opts_default(&o);
			o.torso = torso_of[sw->torso];
			if (tl_impact_alloc(sw->run_model, sw->run_seat, &o, &sw->w, &err) != TL_OK ||
			    tl_impact_start(sw->w, pulse_accel, &sw->run_pulse, &err) != TL_OK) {
				point_failed(sw, err.text, sw->torso);
				point_end(sw, now());
				return 1;
			}
			continue;
		}
		if (!tl_impact_finished(sw->w)) {
			if (tl_impact_step(sw->w, &err) != TL_OK) {
				point_failed(sw, err.text, sw->torso);
				point_end(sw, now());
				return 1;
			}
			continue;
		}
		if (tl_metrics_compute(sw->w, &pt->m[sw->torso], &err) != TL_OK) {
			point_failed(sw, err.text, sw->torso);
			point_end(sw, now());
			return 1;
		}
		tl_impact_free(sw->w);
		sw->w = NULL;
		if (++sw->torso < TUI_SWEEP_NTORSO)
			continue;
		point_end(sw, now());
		return 1;
	}
	return 0;
}

/* ---- figures ------------------------------------------------------------------------------ */

#define MM 1e3

typedef struct quantity {
	const char *title, *unit;
	double (*get)(const tl_impact_metrics *m);   /* one torso's, in unit */
	int ratio;        /* 1: rigid vs flexible per cent (one series) */
	int paper[2];     /* paper.h figures drawn as horizontal lines, or -1 */
} quantity;

static double q_t1_sled(const tl_impact_metrics *m) { return m->t1_sled_rise.peak / TL_STANDARD_GRAVITY; }
static double q_c1t1(const tl_impact_metrics *m) { return m->c1t1_sled_dx_max * MM; }
static double q_nic(const tl_impact_metrics *m) { return m->nic.max; }

/* page 0: the quantities the paper gives figures for, and NIC */
static const quantity page0[] = {
	{ "T1 peak, sled x", "g", q_t1_sled, 0, { -1, -1 } },
	{ "rigid vs flexible: T1 peak, slope", "%", q_t1_sled, 1,
	  { TL_PAPER_T1_PEAK, TL_PAPER_T1_SLOPE } },
	{ "C1-T1 displacement max, sled x", "mm", q_c1t1, 0,
	  { TL_PAPER_C1T1_FLEXIBLE, TL_PAPER_C1T1_RIGID } },
	{ "NIC max", "m^2/s^2", q_nic, 0, { -1, -1 } },
};
#define PAGE0_N ((int)(sizeof page0 / sizeof page0[0]))
#define PER_PAGE 4

int
tui_sweep_pages(void)
{
	return 1 + (int)((tl_metric_ndefs + PER_PAGE - 1) / PER_PAGE);
}

/* One panel's common parts: the x axis, the value on screen. */
static int
panel_x(tl_panel *pn, const tui_sweep *sw, tl_error *err)
{
	double lo = sw->range.low, hi = sw->range.high;

	/* the value now may lie outside the documented range: keep its line in view */
	if (sw->current < lo)
		lo = sw->current - 0.02 * (hi - sw->current);
	if (sw->current > hi)
		hi = sw->current + 0.02 * (sw->current - lo);
	tl_axis_set(&pn->x, sw->label, sw->unit);
	/* a log-uniform range is swept in geometric steps: a log axis spaces them evenly */
	pn->x.log = sw->range.scale == TL_SCALE_LOG && lo > 0;
	tl_axis_range(&pn->x, lo, hi);
	pn->legend = 0;   /* the screen's header says which line is which */
	return tl_panel_add_marker(pn, 1, sw->current, "now", err) ? 0 : -1;
}

/* The points done: x and y of torso t by get (or the per cent, ratio). */
static int
series_of(const tui_sweep *sw, double (*get)(const tl_impact_metrics *), int t, int ratio,
	  double *x, double *y)
{
	int n = 0;

	for (int i = 0; i < sw->done; i++) {
		const tui_sweep_point *pt = &sw->pt[i];
		double v = NAN;
		if (pt->ok)
			v = ratio ? tl_metric_percent(get(&pt->m[TUI_SWEEP_FLEXIBLE]),
						      get(&pt->m[TUI_SWEEP_RIGID]))
				  : get(&pt->m[t]);
		if (!isfinite(v))
			continue;   /* a failed run or a figure it has not: no point */
		x[n] = pt->value;
		y[n] = v;
		n++;
	}
	return n;
}

/* color also picks the dash: the curves differ without colour too */
static int
add_series(tl_panel *pn, const char *label, const double *x, const double *y, int n, int color,
	   tl_error *err)
{
	tl_series *s;

	if (n == 0)
		return 0;
	s = tl_panel_add_series(pn, label, x, y, n, 1, err);
	if (s == NULL)
		return -1;
	s->style = TL_STYLE_LINESPOINTS;
	s->color = color;
	s->dash = color % 2;
	return 0;
}

static double slope_ratio(const tl_impact_metrics *m) { return m->t1_sled_rise.slope; }

static int
impact_panel(tl_figure *fig, const tui_sweep *sw, const char *title, const char *unit,
	     double (*get)(const tl_impact_metrics *), int ratio, const int *paper, double *x,
	     double *y, tl_error *err)
{
	tl_panel *pn = tl_figure_add_panel(fig, title, err);
	int n;

	if (pn == NULL || panel_x(pn, sw, err) != 0)
		return -1;
	tl_axis_set(&pn->y, NULL, unit);
	if (ratio) {
		n = series_of(sw, get, 0, 1, x, y);
		/* colours of their own, and a legend in the panel: not the two torsos */
		if (add_series(pn, "peak", x, y, n, 2, err) != 0)
			return -1;
		n = series_of(sw, slope_ratio, 0, 1, x, y);
		if (add_series(pn, "slope", x, y, n, 3, err) != 0)
			return -1;
		pn->legend = 1;
	} else {
		for (int t = 0; t < TUI_SWEEP_NTORSO; t++) {
			n = series_of(sw, get, t, 0, x, y);
			if (add_series(pn, torso_name[t], x, y, n, t, err) != 0)
				return -1;
		}
		if (fig->npanels == 1) {   /* the torsos' colours, once for the figure */
			pn->legend = 1;
			pn->legend_pos = TL_LEGEND_BELOW;
		}
	}
	for (int k = 0; k < 2; k++)
		if (paper && paper[k] >= 0) {
			const tl_paper_figure *f = &tl_paper_figures[paper[k]];
			char lab[48];
			snprintf(lab, sizeof lab, "paper %g", f->value);
			if (tl_panel_add_marker(pn, 0, f->value, lab, err) == NULL)
				return -1;
		}
	return 0;
}

static tl_figure *
modal_figure(const tui_sweep *sw, const tl_targets *targets, tl_error *err)
{
	tl_figure *fig = tl_figure_alloc(NULL);
	double y[TUI_SWEEP_MODAL_POINTS];

	if (fig == NULL) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory for the figure");
		return NULL;
	}
	fig->rows = 1;
	fig->cols = 2;
	for (int q = 0; q < 2; q++) {
		tl_panel *pn = tl_figure_add_panel(fig, q ? "damping ratio" : "natural frequency f_n",
						   err);
		if (pn == NULL || panel_x(pn, sw, err) != 0)
			goto fail;
		tl_axis_set(&pn->y, NULL, q ? "" : "Hz");
		pn->y.log = q == 0;   /* 0.2 to 20 Hz: each mode legible, as the FRF's axis */
		for (int k = 0; k < sw->nmodes; k++) {
			char lab[16];
			tl_series *s;
			for (int i = 0; i < sw->nmodal; i++)
				y[i] = q ? sw->zeta[k][i] : sw->fn[k][i];
			snprintf(lab, sizeof lab, "mode %d", k + 1);
			s = tl_panel_add_series(pn, lab, sw->modal_x, y, sw->nmodal, 1, err);
			if (s == NULL)
				goto fail;
			s->color = k % TL_FIG_NCOLORS;
			tl_series_nth_style(s, k);
		}
		pn->legend = q == 0;
		pn->legend_pos = TL_LEGEND_BELOW;
		/* the targets (Kitazaki & Griffin's modes): where the model is fitted to */
		for (int k = 0; targets && k < targets->nmodes && k + 1 < TL_FIG_MAX_MARKERS; k++) {
			char lab[24];
			double v = q ? targets->mode[k].zeta : targets->mode[k].f;
			snprintf(lab, sizeof lab, "target %d", targets->mode[k].number);
			if (isfinite(v) && tl_panel_add_marker(pn, 0, v, lab, err) == NULL)
				goto fail;
		}
	}
	return fig;
fail:
	tl_figure_free(fig);
	return NULL;
}

tl_figure *
tui_sweep_figure(const tui_sweep *sw, int page, int modal, const tl_targets *targets,
		 char *title, size_t size, tl_error *err)
{
	tl_figure *fig;
	double *x, *y;

	if (modal) {
		if (!sw->have_modal) {
			tl_error_set(err, TL_ERR_INVALID, "no modal sweep: %s",
				     sw->range.file == TL_RANGE_MODEL ? sw->modal_error
								     : "the modes do not depend on the seat");
			return NULL;
		}
		snprintf(title, size, "modes, exact at %d values", sw->nmodal);
		return modal_figure(sw, targets, err);
	}
	if (page < 0 || page >= tui_sweep_pages())
		page = 0;
	fig = tl_figure_alloc(NULL);
	x = malloc((size_t)(sw->npoints + 1) * sizeof *x);
	y = malloc((size_t)(sw->npoints + 1) * sizeof *y);
	if (fig == NULL || x == NULL || y == NULL) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory for the figure");
		goto fail;
	}
	fig->rows = 2;
	fig->cols = 2;
	if (page == 0) {
		snprintf(title, size, "page 1/%d: the paper's quantities, NIC", tui_sweep_pages());
		for (int i = 0; i < PAGE0_N; i++)
			if (impact_panel(fig, sw, page0[i].title, page0[i].unit, page0[i].get,
					 page0[i].ratio, page0[i].paper, x, y, err) != 0)
				goto fail;
	} else {
		size_t first = (size_t)(page - 1) * PER_PAGE;
		snprintf(title, size, "page %d/%d: metrics %zu-%zu of %zu",
			 page + 1, tui_sweep_pages(), first + 1,
			 first + PER_PAGE < tl_metric_ndefs ? first + PER_PAGE : tl_metric_ndefs,
			 tl_metric_ndefs);
		for (size_t r = first; r < first + PER_PAGE && r < tl_metric_ndefs; r++) {
			static const int c1t1[2] = { TL_PAPER_C1T1_FLEXIBLE, TL_PAPER_C1T1_RIGID };
			const tl_metric_def *d = &tl_metric_defs[r];
			int on_paper = strcmp(d->name, "c1_t1_dx_sled_max") == 0;
			if (impact_panel(fig, sw, d->name, d->unit, d->get, 0, on_paper ? c1t1 : NULL,
					 x, y, err) != 0)
				goto fail;
		}
	}
	free(x);
	free(y);
	return fig;
fail:
	tl_figure_free(fig);
	free(x);
	free(y);
	return NULL;
}

/* ---- the CSV (core/csv.h's writer rules) ------------------------------------------------------ */

static void
num(FILE *fp, double v)
{
	fputc(',', fp);
	if (!isnan(v))
		fprintf(fp, "%.10g", v);
}

/* One row as cli/cmd_sweep.c format_row writes it with --torso both. */
static void
write_row(FILE *fp, long run, const tui_sweep_point *pt)
{
	char v[40];

	tl_csv_real_exact(pt->value, v, sizeof v);
	fprintf(fp, "%ld,%s", run, v);
	for (int t = 0; t < TUI_SWEEP_NTORSO; t++) {
		const tl_impact_metrics *m = &pt->m[t];
		for (size_t r = 0; r < tl_metric_ndefs; r++)
			num(fp, pt->ok ? tl_metric_defs[r].get(m) : NAN);
		fputc(',', fp);
		if (pt->ok)
			tl_csv_put_text(fp, tl_rot_pattern_name(m->rot_pattern));
		fprintf(fp, ",%s", pt->ok && m->nkm.max > 0 ? tl_nkm_case_names[m->nkm.which] : "");
	}
	if (pt->ok) {
		tl_paper_distance d;
		tl_paper_distance_of(&pt->m[TUI_SWEEP_FLEXIBLE], &pt->m[TUI_SWEEP_RIGID], NULL, &d);
		num(fp, d.peak);
		num(fp, d.slope);
		num(fp, d.c1f);
		num(fp, d.c1r);
		fprintf(fp, ",%d", d.patterns);
		num(fp, d.distance);
		fprintf(fp, ",%d,ok\n", d.accept);
	} else {
		char one[sizeof pt->why];
		snprintf(one, sizeof one, "%s", pt->why);
		for (char *c = one; *c; c++)
			if (*c == '\n' || *c == '\r')
				*c = ' ';
		fputs(",,,,,,,,", fp);
		tl_csv_put_text(fp, one);
		fputc('\n', fp);
	}
}

tl_status
tui_sweep_write_csv(const tui_sweep *sw, const char *path, int overwrite, tl_error *err)
{
	char *text = NULL, lo[40], line[4 * TL_RANGE_TEXT_MAX];
	size_t size = 0;
	FILE *fp;
	tl_status st;

	if (sw->npoints == 0)
		return tl_error_set(err, TL_ERR_INVALID, "no sweep to write");
	fp = open_memstream(&text, &size);
	if (fp == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the CSV");
	fprintf(fp, "# torsolab %s application sweep: the rows of the command below "
		"(torsolab(1), SWEEP FILES), for the model and seat on screen\n", PACKAGE_VERSION);
	tl_study_format_vary(&sw->range, sw->npoints, line, sizeof line);
	fprintf(fp, "# command: torsolab sweep --design grid --torso both --vary '%s'\n", line);
	tl_study_format_value(&sw->range, line, sizeof line);
	fprintf(fp, "# value %s (%s); on screen ", line, sw->label);
	tl_csv_real_exact(sw->current, lo, sizeof lo);
	fprintf(fp, "%s\n", lo);
	fprintf(fp, "# points: %d of %d%s\n", sw->done, sw->npoints,
		sw->state == TUI_SWEEP_DONE	   ? ""
		: sw->state == TUI_SWEEP_RUNNING ? " (written while the sweep ran)"
						 : " (stopped before the end)");
	fputs("run,", fp);
	tl_csv_put_text(fp, sw->range.name);
	for (int t = 0; t < TUI_SWEEP_NTORSO; t++) {
		for (size_t r = 0; r < tl_metric_ndefs; r++)
			fprintf(fp, ",%s.%s", torso_name[t], tl_metric_defs[r].name);
		fprintf(fp, ",%s.head_torso_rotation_pattern,%s.nkm_case", torso_name[t],
			torso_name[t]);
	}
	fputs(",paper.t1_peak_points,paper.t1_slope_points,paper.c1_t1_flexible_mm,"
	      "paper.c1_t1_rigid_mm,paper.patterns,paper.distance,paper.accept,status\n", fp);
	for (int i = 0; i < sw->done; i++)
		write_row(fp, i, &sw->pt[i]);
	if (fclose(fp) != 0) {
		free(text);
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the CSV");
	}
	st = tl_file_write_atomic(path, text, size, overwrite, err);
	free(text);
	return st;
}
