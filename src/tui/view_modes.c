/*
 * view_modes.c - the mode table: every oscillatory (and unstable) damped
 * mode of the chain, f_n = |lambda|/2pi and zeta = -Re lambda/|lambda|
 * (modal.h), beside the target it is paired with by the rule `torsolab
 * modes` uses (results.h; a mode without one says why: below the band, a
 * joint's own unreported mode, spare), the published model's frequency for
 * that target when the model names one (the paper's Table 3; on wide
 * enough screens), the frequency error 100 (f_model - f_target) / f_target, and the sensitivity of each
 * mode to the selected parameter, d f_n / d p by first-order perturbation
 * of the damped eigenproblem (tl_sens_damped; Hz per file unit of p).  On
 * wider screens also the change for a +1 % step, p df/dp / 100, and
 * d zeta / d p.  Targets no model mode reaches get rows of their own;
 * overdamped (real) roots are summed up on the last line.
 */
#include "config.h"
#include "view.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* Frequency errors within this fraction of the target are shown as good. */
#define TUI_GOOD_FREQ_ERROR 0.05

/* Widths of the optional columns, and the table width that turns them on. */
#define WIDE_STEP_W 9
#define PAPER_W 7   /* the published model's frequency (Table 3): " %6.2f" */
#define WIDE_DZETA_W 10

/*
 * Long on purpose: one table drawn row by row with its optional columns; each
 * kind of row (mode, divergence, mechanism, unpaired) says its own reason.
 */
void
tui_view_modes(tui_app *app)
{
	const tui_rect *r = &app->lay.modes;
	const tl_analysis *a = tui_results_analysis(&app->res);
	const tui_results *res = &app->res;
	const tui_column *col = &app->cols[app->col];
	const tl_segment *seg = &app->model.seg[app->row];
	const char *z = tui_sym(app, TUI_SYM_ZETA), *d = tui_sym(app, TUI_SYM_PARTIAL);
	attr_t head = tui_attr(TUI_R_HEADER), dim = tui_attr(TUI_R_DIM);
	double dfn[TL_MAX_ROOTS], dzeta[TL_MAX_ROOTS], pval;
	int nrows = r->h - 2, x, sens_ok, locked, wide_step, wide_dzeta, base_w, paper;
	char hd[64];

	if (r->h < 2)
		return;
	if (a == NULL) {
		tui_put(r, 0, 1, tui_attr(TUI_R_ERROR), res->error[0] ? res->error : "no results");
		return;
	}
	locked = col->joint && seg->locked;
	sens_ok = col->sens >= 0 && !locked;
	if (sens_ok)
		tl_sens_damped(&a->lin, &a->dmp, (tl_sens_param)col->sens, app->row, NULL, dfn,
			       dzeta);
	pval = tui_column_value(col, seg);

	/* header; the published model's column comes before the optional ones */
	base_w = 1 + 2 + 8 + 6 + 7 + 6 + 8 + 10;
	paper = app->have_reference && r->w >= base_w + PAPER_W;
	if (paper)
		base_w += PAPER_W;
	/* then d zeta / dp, then the +1 % step (which d f / dp already gives) */
	wide_dzeta = r->w >= base_w + WIDE_DZETA_W;
	wide_step = r->w >= base_w + WIDE_DZETA_W + WIDE_STEP_W;
	x = tui_putf(r, 0, 0, head, "%3s %7s %5s %6s %5s", "#", "f_n Hz", z, "exp Hz", z);
	if (paper)
		x += tui_putf(r, 0, x, head, " %6s", "paper");
	x += tui_putf(r, 0, x, head, " %7s", "err %");
	snprintf(hd, sizeof hd, "%sf/%s%s", d, d, col->sym);
	x += tui_putf(r, 0, x, head, " %9s", col->sens >= 0 ? hd : "");
	if (wide_step) {
		snprintf(hd, sizeof hd, "%sf(+1%%)", tui_sym(app, TUI_SYM_DELTA));
		x += tui_putf(r, 0, x, head, " %8s", col->sens >= 0 ? hd : "");
	}
	if (wide_dzeta) {
		snprintf(hd, sizeof hd, "%s%s/%s%s", d, z, d, col->sym);
		x += tui_putf(r, 0, x, head, " %9s", col->sens >= 0 ? hd : "");
	}

	/* keep the selected row in view */
	if (app->mode_row < app->modes_top)
		app->modes_top = app->mode_row;
	if (app->mode_row >= app->modes_top + nrows)
		app->modes_top = app->mode_row - nrows + 1;
	if (app->modes_top > res->nrows - nrows)
		app->modes_top = res->nrows - nrows > 0 ? res->nrows - nrows : 0;

	for (int i = 0; i < nrows && app->modes_top + i < res->nrows; i++) {
		int k = app->modes_top + i, y = 1 + i, sel = k == app->mode_row;
		const tui_mode_row *row = &res->row[k];
		const tl_damped_mode *md = row->mode >= 0 ? &a->dmp.mode[row->mode] : NULL;
		const tl_target_mode *t = row->target >= 0 ? &app->targets.mode[row->target] : NULL;
		attr_t ra = sel ? tui_attr(TUI_R_SELECT) : A_NORMAL;

		if (md && md->kind == TL_ROOT_UNSTABLE)
			ra = sel ? tui_attr(TUI_R_SELECT) : tui_attr(TUI_R_ERROR);
		x = 0;
		x += tui_put(r, y, x, ra, sel ? tui_sym(app, TUI_SYM_MARK) : " ");
		if (md && row->number > 0) {
			/* an undamped mode's zeta is round-off of either sign: shown as 0.000, not -0.000 */
			double zeta_shown = fabs(md->zeta) < 5e-4 ? 0.0 : md->zeta;
			x += tui_putf(r, y, x, ra, "%2d %7.3f %5.3f", row->number, md->fn, zeta_shown);
		} else if (md && md->kind == TL_ROOT_UNSTABLE) {
			/* a divergence: no frequency or damping ratio to show */
			x += tui_putf(r, y, x, ra, "%2s %-13s", "!", "buckles");
		} else if (md) {
			/* a root that is not an oscillation (a mechanism) */
			x += tui_putf(r, y, x, ra, "%2s %7.3f %5.3f", "!", md->fn, md->zeta);
		} else {
			x += tui_putf(r, y, x, dim, "%2s %7s %5s", "", "-", "-");
		}
		if (t) {
			x += tui_putf(r, y, x, ra, " %6.2f %5.3f", t->f, t->zeta);
			if (paper)
				x += tui_putf(r, y, x, dim, " %6.2f",
					      app->reference.mode[row->target].f);
			if (md) {
				double e = (md->fn - t->f) / t->f;
				attr_t ea = sel ? ra
					    : fabs(e) <= TUI_GOOD_FREQ_ERROR ? tui_attr(TUI_R_GOOD)
									 : tui_attr(TUI_R_WARN);
				x += tui_putf(r, y, x, ea, " %+7.1f", 100 * e);
			} else {
				x += tui_putf(r, y, x, dim, " %7s", "no mode");
			}
		} else {
			/* why this mode has no target (the pairing rule's reason) */
			char why[16] = "-";
			int w = -1;
			if (md && md->kind == TL_ROOT_UNSTABLE &&
			    (w = tl_linear_weakest_joint(&a->lin, NULL, NULL)) >= 0)
				snprintf(why, sizeof why, "%.4s k<mgh",
					 app->model.seg[a->lin.joint_of_dof[w]].joint);
			else if (md && md->kind == TL_ROOT_UNSTABLE)
				snprintf(why, sizeof why, "the chain");
			else if (md && md->kind == TL_ROOT_ZERO)
				snprintf(why, sizeof why, "mechanism");   /* nothing holds it: k = 0 */
			else if (md && md->kind == TL_ROOT_OVERDAMPED)
				snprintf(why, sizeof why, "overdamped");
			else if (md && app->have_targets && row->reason == TL_PAIR_BELOW_BAND)
				snprintf(why, sizeof why, "below band");
			else if (md && app->have_targets && row->reason == TL_PAIR_UNREPORTED &&
				 row->dominant >= 0)
				snprintf(why, sizeof why, "%.4s own", app->model.seg[row->dominant].joint);
			else if (md && app->have_targets && row->reason == TL_PAIR_SPARE &&
				 md->kind == TL_ROOT_OSCILLATORY)
				snprintf(why, sizeof why, "spare");
			x += tui_putf(r, y, x, dim, " %-12s %7s", why, "");
			if (paper)
				x += tui_putf(r, y, x, dim, " %6s", "");
		}
		if (md && col->sens >= 0) {
			if (!sens_ok) {
				x += tui_putf(r, y, x, dim, " %9s", "locked");
			} else {
				x += tui_putf(r, y, x, ra, " %+9.2e", dfn[row->mode]);
				if (wide_step)
					x += tui_putf(r, y, x, ra, " %+8.4f", 0.01 * pval * dfn[row->mode]);
				if (wide_dzeta)
					x += tui_putf(r, y, x, ra, " %+9.2e", dzeta[row->mode]);
			}
		}
	}

	/* the last line: stale results, or the overdamped roots */
	{
		int y = r->h - 1;
		if (res->stale) {
			tui_putf(r, y, 1, tui_attr(TUI_R_WARN), "stale (last edit failed): %s", res->error);
		} else if (!res->by_rule) {
			tui_putf(r, y, 1, tui_attr(TUI_R_WARN), "paired in order: %s", res->pair_note);
		} else if (res->noverdamped > 0 || res->npartner > 0) {
			x = 0;
			if (res->noverdamped > 0) {
				x += tui_put(r, y, 1, dim, "overdamped:");
				for (int i = 0; i < res->noverdamped; i++)
					x += tui_putf(r, y, 1 + x, dim, " %.3g", res->overdamped_fn[i]);
				x += tui_put(r, y, 1 + x, dim, " Hz");
			}
			/* the buckling pair's other root: it decays, it is no vibration */
			for (int i = 0; i < res->npartner; i++)
				x += tui_putf(r, y, 1 + x, dim, "%sthe buckling pair's decaying root: %.3g Hz",
					      x ? "; " : "", res->partner_fn[i]);
		} else if (!app->have_targets) {
			tui_put(r, y, 1, dim, tui_course_active(app) ? "no targets in this lesson"
								     : "no targets file named by the model");
		}
	}
}
