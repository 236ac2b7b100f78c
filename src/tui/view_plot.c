/*
 * view_plot.c - the two plot views of the main screen, drawn by the text
 * canvas of src/plot (canvas.h) and copied cell by cell into the screen,
 * each canvas attribute mapped to a role (term.h):
 *
 *   FRF     |H(f)| of the selected channel over 0.5-35 Hz (results.h), log
 *           frequency axis, with the targets' frequencies as marker lines;
 *   shape   the selected mode as the chain of joints, animated:
 *           r_k(phi) = r0_k + s Re(d_k e^{i phi}), d_k = G_k x (the complex
 *           shape of modal.h through tl_shape_chain, linfig.h), phi over one
 *           cycle in TUI_SHAPE_FRAMES frames shown TUI_SHAPE_PERIOD seconds
 *           per cycle, whatever the mode's frequency (slow motion); s makes
 *           the largest displacement TUI_SHAPE_SCALE of the chain length (a
 *           shape has no amplitude of its own; the figures' default,
 *           TL_SHAPE_DEFAULT_SCALE, moves the chain by a cell or two on a
 *           screen, too little to see the shape).
 *
 * The figures are allocated when a model is opened (their sizes depend on
 * the number of segments and targets) and the canvases when the layout
 * changes; after an edit only their numbers are rewritten in place.
 */
#include "config.h"
#include "view.h"
#include "../plot/canvas.h"
#include "../plot/figure.h"
#include "../plot/linfig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Largest displacement drawn, fraction of the chain length (see above). */
#define TUI_SHAPE_SCALE 0.3
/* Extra room around the chain's swept area, fraction of its height. */
#define SHAPE_PAD 0.06

struct tui_plots {
	int nseg, npts, ntargets;
	tl_figure *frf;       /* panel 0: series 0 = |H| */
	tl_figure *shape;     /* panel 0: series 0 = posture (static), 1 = mode (frames) */
	tl_canvas *cv_frf, *cv_shape;
	tl_canvas *cv_fig;    /* other figures (the impact screen's) */
	/* what the figures and canvases hold now */
	unsigned frf_gen, shape_gen;
	int shape_mode, frf_drawn_mode;
	int text_mode_frf, text_mode_shape;
	int frf_ready, shape_ready;
	int frf_w, frf_h;     /* the size cv_frf was drawn at */
	int shape_has_mode;
};

void
tui_plots_free(struct tui_plots *p)
{
	if (p == NULL)
		return;
	tl_figure_free(p->frf);
	tl_figure_free(p->shape);
	tl_canvas_free(p->cv_frf);
	tl_canvas_free(p->cv_shape);
	tl_canvas_free(p->cv_fig);
	free(p);
}

/* Figures for the current model (sizes: points of the grid, segments, targets). */
int
tui_plots_prepare(tui_app *app, tl_error *err)
{
	struct tui_plots *p = app->plots;
	int npts = tl_frf_grid_count(&app->res.grid);
	int nt = app->have_targets ? app->targets.nmodes : 0;
	int np = app->model.nseg + 1;
	double *zeros = NULL;
	tl_panel *pan;
	tl_series *s;

	if (nt > TL_FIG_MAX_MARKERS)
		nt = TL_FIG_MAX_MARKERS;
	if (p && p->nseg == app->model.nseg && p->npts == npts && p->ntargets == nt) {
		p->frf_ready = p->shape_ready = 0;
		return 0;
	}
	tui_plots_free(p);
	app->plots = p = calloc(1, sizeof *p);
	if (p == NULL)
		goto nomem;
	p->nseg = app->model.nseg;
	p->npts = npts;
	p->ntargets = nt;
	zeros = calloc((size_t)(npts > np * TUI_SHAPE_FRAMES ? npts : np * TUI_SHAPE_FRAMES),
		       sizeof *zeros);
	if (zeros == NULL)
		goto nomem;

	/* the FRF: no titles or axis titles (the view's header line says what it is) */
	p->frf = tl_figure_alloc(NULL);
	if (p->frf == NULL || (pan = tl_figure_add_panel(p->frf, NULL, err)) == NULL)
		goto fail;
	pan->legend = 0;
	pan->x.log = 1;
	tl_axis_range(&pan->x, app->res.grid.f0, app->res.grid.f1);
	if ((s = tl_panel_add_series(pan, "", zeros, zeros, npts, 1, err)) == NULL)
		goto fail;
	s->color = 0;
	for (int k = 0; k < nt; k++) {
		char label[16];
		snprintf(label, sizeof label, "%.3g", app->targets.mode[k].f);
		if (tl_panel_add_marker(pan, 1, app->targets.mode[k].f, label, err) == NULL)
			goto fail;
	}

	/* the chain: posture (muted, static) and the mode (animated) */
	p->shape = tl_figure_alloc(NULL);
	if (p->shape == NULL || (pan = tl_figure_add_panel(p->shape, NULL, err)) == NULL)
		goto fail;
	pan->legend = 0;
	pan->equal_aspect = 1;
	if ((s = tl_panel_add_series(pan, "", zeros, zeros, np, 1, err)) == NULL)
		goto fail;
	s->color = TL_COLOR_MUTED;
	s->style = TL_STYLE_LINESPOINTS;
	s->dash = 1;
	if ((s = tl_panel_add_series(pan, "", zeros, zeros, np, TUI_SHAPE_FRAMES, err)) == NULL)
		goto fail;
	s->color = 0;
	s->style = TL_STYLE_LINESPOINTS;
	if (tl_figure_set_frames(p->shape, TUI_SHAPE_FRAMES, NULL,
				 TUI_SHAPE_PERIOD / TUI_SHAPE_FRAMES, err) != TL_OK)
		goto fail;
	free(zeros);
	return 0;
nomem:
	tl_error_set(err, TL_ERR_NOMEM, "out of memory for the plots");
fail:
	free(zeros);
	tui_plots_free(app->plots);
	app->plots = NULL;
	return -1;
}

void
tui_plots_forget(struct tui_plots *p)
{
	if (p)
		p->frf_ready = p->shape_ready = 0;
}

/* A canvas of w x h, reusing c when it has that size. */
static tl_canvas *
canvas_sized(tl_canvas *c, int w, int h)
{
	if (c && tl_canvas_width(c) == w && tl_canvas_height(c) == h)
		return c;
	tl_canvas_free(c);
	return (w > 0 && h > 0) ? tl_canvas_alloc(w, h) : NULL;
}

static attr_t
cell_attr(int a)
{
	switch (a) {
	case TL_ATTR_PLAIN: return A_NORMAL;
	case TL_ATTR_TITLE: return tui_attr(TUI_R_HEADER);
	case TL_ATTR_LABEL: return tui_attr(TUI_R_AXIS);
	case TL_ATTR_AXIS: return tui_attr(TUI_R_AXIS);
	case TL_ATTR_MARKER: return tui_attr(TUI_R_MARKER);
	default:
		if (a >= TL_ATTR_SERIES && a <= TL_ATTR_SERIES + TL_COLOR_MUTED)
			return tui_attr((tui_role)(TUI_R_SERIES + (a - TL_ATTR_SERIES)));
		return A_NORMAL;
	}
}

/* Copy a canvas to row y0, column x0 of the screen. */
static void
blit(const tl_canvas *c, int y0, int x0)
{
	int w = tl_canvas_width(c), h = tl_canvas_height(c);

	for (int row = 0; row < h; row++)
		for (int col = 0; col < w; col++) {
			int a;
			const char *s = tl_canvas_cell(c, col, row, &a);
			if (s[0] == '\0' || (s[0] == ' ' && s[1] == '\0'))
				continue;
			attrset(cell_attr(a));
			mvaddstr(y0 + row, x0 + col, s);
		}
	attrset(A_NORMAL);
}

static int
selected_mode(const tui_app *app)
{
	if (app->mode_row < 0 || app->mode_row >= app->res.nrows)
		return -1;
	return app->res.row[app->mode_row].mode;
}

/* ---- FRF -------------------------------------------------------------------- */

static void
frf_fill(tui_app *app, struct tui_plots *p)
{
	tl_panel *pan = &p->frf->panel[0];
	tl_series *s = &pan->series[0];
	for (int i = 0; i < p->npts && i < app->res.npts; i++) {
		s->x[i] = app->res.f[i];
		s->y[i] = app->res.mag[i];
	}
	/* y from the data (tl_panel_range): small resonances stay visible; the
	 * tick labels say where zero is */
	pan->y.fixed = 0;
}

void
tui_view_frf(tui_app *app)
{
	const tui_rect *r = &app->lay.frf;
	struct tui_plots *p = app->plots;
	const char *unit;
	char title[160];
	tl_error err;
	int x;

	if (r->h < 3 || p == NULL)
		return;
	tui_channel_name(app->res.channel, app->res.exc, &app->model, title, sizeof title, &unit);
	x = tui_putf(r, 0, 1, tui_attr(TUI_R_HEADER), "FRF: %s%s%s%s", title,
		     unit[0] ? " [" : "", unit, unit[0] ? "]" : "");
	x += tui_putf(r, 0, 1 + x, tui_attr(TUI_R_DIM), ", %s platform, f [Hz]",
		      tl_excitation_name(app->res.exc));
	if (p->ntargets > 0)
		tui_put(r, 0, 2 + x, tui_attr(TUI_R_MARKER), "| targets");
	if (!app->res.frf_valid) {
		/* wrapped: the panel is narrow at 80 columns and the reason is the whole content */
		tui_wrap(app->res.frf_why[0] ? app->res.frf_why : app->res.error, r->w - 2, r, 1, 1,
			 tui_attr(TUI_R_ERROR));
		return;
	}
	p->cv_frf = canvas_sized(p->cv_frf, r->w, r->h - 1);
	if (p->cv_frf == NULL)
		return;
	/* a new size is a new, blank canvas: draw again (its address says nothing,
	 * malloc may hand back the one just freed) */
	if (!p->frf_ready || p->frf_w != r->w || p->frf_h != r->h - 1 ||
	    p->frf_gen != app->res.gen || p->text_mode_frf != app->text_mode) {
		frf_fill(app, p);
		if (tl_canvas_draw(p->cv_frf, p->frf, 0, (tl_text_mode)app->text_mode, &err) != TL_OK) {
			tui_put(r, 1, 1, tui_attr(TUI_R_ERROR), err.text);
			return;
		}
		p->frf_gen = app->res.gen;
		p->text_mode_frf = app->text_mode;
		p->frf_w = r->w;
		p->frf_h = r->h - 1;
		p->frf_ready = 1;
	}
	blit(p->cv_frf, r->y + 1, r->x);
}

/* ---- mode shape --------------------------------------------------------------- */

/* Fill the chain's frames for damped mode i of a; returns 0, or -1 when nothing to show. */
static int
shape_fill(struct tui_plots *p, const tl_analysis *a, int i)
{
	tl_panel *pan = &p->shape->panel[0];
	tl_series *rest = &pan->series[0], *mode = &pan->series[1];
	const tl_linear *lin = &a->lin;
	int np = lin->nseg + 1;
	double zlo = INFINITY, zhi = -INFINITY, xlo = INFINITY, xhi = -INFINITY, pad;

	if (np != rest->n)
		return -1;
	for (int k = 0; k < np; k++) {
		rest->x[k] = lin->point[k].x;
		rest->y[k] = lin->point[k].z;
	}
	for (int f = 0; f < TUI_SHAPE_FRAMES; f++)
		tl_shape_chain(lin, &a->dmp.mode[i], 2 * M_PI * f / TUI_SHAPE_FRAMES,
			       TUI_SHAPE_SCALE, mode->x + f * np, mode->y + f * np);
	/* still axes: the range swept over the whole cycle */
	for (int k = 0; k < np * TUI_SHAPE_FRAMES; k++) {
		xlo = fmin(xlo, mode->x[k]);
		xhi = fmax(xhi, mode->x[k]);
		zlo = fmin(zlo, mode->y[k]);
		zhi = fmax(zhi, mode->y[k]);
	}
	for (int k = 0; k < np; k++) {
		xlo = fmin(xlo, rest->x[k]);
		xhi = fmax(xhi, rest->x[k]);
		zlo = fmin(zlo, rest->y[k]);
		zhi = fmax(zhi, rest->y[k]);
	}
	pad = SHAPE_PAD * (zhi - zlo);
	if (!(pad > 0))
		pad = 0.05;
	tl_axis_range(&pan->x, xlo - pad, xhi + pad);
	tl_axis_range(&pan->y, zlo - pad, zhi + pad);
	return 0;
}

void
tui_view_shape(tui_app *app)
{
	const tui_rect *r = &app->lay.shape;
	struct tui_plots *p = app->plots;
	const tl_analysis *a = tui_results_analysis(&app->res);
	int i = selected_mode(app), x, unstable;
	tl_error err;

	if (r->h < 4 || r->w < 10 || p == NULL)
		return;
	if (a == NULL || i < 0) {
		tui_put(r, 0, 1, tui_attr(TUI_R_DIM), "no mode selected");
		return;
	}
	{
		const tl_damped_mode *md = &a->dmp.mode[i];
		int num = app->res.row[app->mode_row].number;
		if (num > 0)
			x = tui_putf(r, 0, 1, tui_attr(TUI_R_HEADER), "mode %d: %.3f Hz %s %.3f", num,
				     md->fn, tui_sym(app, TUI_SYM_ZETA), md->zeta);
		else if (md->kind == TL_ROOT_UNSTABLE)
			x = tui_putf(r, 0, 1, tui_attr(TUI_R_ERROR), "buckling: grows as e^(%.2f t)",
				     creal(md->lambda));
		else
			x = tui_putf(r, 0, 1, tui_attr(TUI_R_ERROR), "%s root: %.3f Hz",
				     tl_root_kind_name(md->kind), md->fn);
		if (!app->animate && md->kind != TL_ROOT_UNSTABLE)
			tui_put(r, 0, 2 + x, tui_attr(TUI_R_DIM), "(paused)");
	}
	p->cv_shape = canvas_sized(p->cv_shape, r->w - 1, r->h - 2);
	if (p->cv_shape == NULL)
		return;
	if (!p->shape_ready || p->shape_gen != app->res.gen || p->shape_mode != i) {
		if (shape_fill(p, a, i) != 0)
			return;
		p->shape_gen = app->res.gen;
		p->shape_mode = i;
		p->shape_ready = 1;
	}
	/* a buckling root does not vibrate: the shape it falls in, still */
	unstable = a->dmp.mode[i].kind == TL_ROOT_UNSTABLE;
	if (tl_canvas_draw(p->cv_shape, p->shape, unstable ? 0 : app->frame % TUI_SHAPE_FRAMES,
			   (tl_text_mode)app->text_mode, &err) != TL_OK) {
		tui_put(r, 1, 1, tui_attr(TUI_R_ERROR), err.text);
		return;
	}
	blit(p->cv_shape, r->y + 1, r->x + 1);
	{
		/* the short form where the panel is narrow (80 columns), then cut
		 * with the ellipsis rather than mid-word */
		char line[96];
		int room = r->w - 2;
		snprintf(line, sizeof line, unstable ? "x forward, z up [m]; not a vibration"
						     : "x forward, z up [m]; %.1f s per cycle",
			 TUI_SHAPE_PERIOD);
		if (tui_cells(line) > room)
			snprintf(line, sizeof line, unstable ? "x fwd, z up [m]; no vibration"
							     : "x fwd, z up [m]; %.1f s/cycle",
				 TUI_SHAPE_PERIOD);
		tui_put_cut(r, r->h - 1, 1, tui_attr(TUI_R_DIM), line, room,
			    tui_sym(app, TUI_SYM_MORE));
	}
}

/* ---- any figure ------------------------------------------------------------------- */

void
tui_view_figure(tui_app *app, const tl_figure *fig, const tui_rect *r)
{
	struct tui_plots *p = app->plots;
	tl_error err;

	if (p == NULL || r->w < 10 || r->h < 3)
		return;
	p->cv_fig = canvas_sized(p->cv_fig, r->w, r->h);
	if (p->cv_fig == NULL)
		return;
	if (tl_canvas_draw(p->cv_fig, fig, 0, (tl_text_mode)app->text_mode, &err) != TL_OK) {
		tui_put(r, 0, 1, tui_attr(TUI_R_ERROR), err.text);
		return;
	}
	blit(p->cv_fig, r->y, r->x);
}
