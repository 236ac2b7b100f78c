/*
 * actions.c - the key handlers (actions.h): moving, editing, what is shown,
 * figures, identification, the rear impact (files, typing and questions:
 * actions_files.c).
 */
#include "config.h"
#include "actions.h"
#include "figjob.h"
#include "files.h"
#include "view.h"
#include "../core/fileio.h"
#include "../core/seat_write.h"
#include "../plot/canvas.h"
#include "../plot/linfig.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* ---- moving ----------------------------------------------------------------- */

unsigned
tui_act_up(tui_app *app, int key)
{
	(void)key;
	if (app->row > 0)
		app->row--;
	return TUI_REDRAW;
}

unsigned
tui_act_down(tui_app *app, int key)
{
	(void)key;
	if (app->row + 1 < app->model.nseg)
		app->row++;
	return TUI_REDRAW;
}

unsigned
tui_act_left(tui_app *app, int key)
{
	(void)key;
	if (app->col > 0)
		app->col--;
	return TUI_REDRAW;
}

unsigned
tui_act_right(tui_app *app, int key)
{
	(void)key;
	if (app->col + 1 < (app->ncols_shown > 0 ? app->ncols_shown : app->ncols))
		app->col++;
	return TUI_REDRAW;
}

/* The next row of the mode table (in direction dir) that has a model mode. */
static unsigned
mode_step(tui_app *app, int dir)
{
	int n = app->res.nrows;

	for (int k = 1; k <= n; k++) {
		int i = ((app->mode_row + dir * k) % n + n) % n;
		if (app->res.row[i].mode >= 0) {
			app->mode_row = i;
			break;
		}
	}
	return TUI_REDRAW;
}

unsigned
tui_act_mode_next(tui_app *app, int key)
{
	(void)key;
	return app->res.nrows ? mode_step(app, 1) : TUI_REDRAW;
}

unsigned
tui_act_mode_prev(tui_app *app, int key)
{
	(void)key;
	return app->res.nrows ? mode_step(app, -1) : TUI_REDRAW;
}

/* ---- editing ------------------------------------------------------------------ */

unsigned
tui_edited(tui_app *app, const char *what)
{
	tui_history_record(&app->hist, &app->model, what);
	tui_app_message(app, TUI_R_PLAIN, "%s", what);
	return TUI_RECOMPUTE | TUI_REDRAW;
}

static unsigned
edited(tui_app *app, const char *what)
{
	return tui_edited(app, what);
}

unsigned
tui_act_nudge(tui_app *app, int key)
{
	const tui_column *col = &app->cols[app->col];
	double before = tui_column_value(col, &app->model.seg[app->row]), step;
	char what[TUI_WHAT_MAX];
	tl_error err;

	switch (key) {
	case '+': case '=': step = TUI_NUDGE_SMALL; break;
	case '-': step = -TUI_NUDGE_SMALL; break;
	case KEY_PPAGE: case '*': step = TUI_NUDGE_LARGE; break;
	default: step = -TUI_NUDGE_LARGE; break;
	}
	if (tui_edit_nudge(&app->model, app->row, col, step, &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "%s", err.text);
		return TUI_REDRAW;
	}
	tui_edit_describe(what, sizeof what, &app->model, app->row, col, before,
			  tui_column_value(col, &app->model.seg[app->row]));
	return edited(app, what);
}

static void
input_start(tui_app *app, tui_input_purpose purpose, const char *prompt, const char *text)
{
	tui_input *in = &app->in;

	in->active = 1;
	in->purpose = purpose;
	snprintf(in->prompt, sizeof in->prompt, "%s", prompt);
	snprintf(in->buf, sizeof in->buf, "%s", text ? text : "");
	in->len = (int)strlen(in->buf);
	in->cur = in->len;
	in->error[0] = '\0';
}

void
tui_input_start(tui_app *app, tui_input_purpose purpose, const char *prompt, const char *text)
{
	input_start(app, purpose, prompt, text);
}

unsigned
tui_act_lock(tui_app *app, int key)
{
	char what[TUI_WHAT_MAX];
	tl_segment *s = &app->model.seg[app->row];

	(void)key;
	s->locked = !s->locked;
	tui_edit_describe_param(what, sizeof what, &app->model, app->row,
				tl_params_find(tl_segment_params, tl_segment_nparams, "locked"),
				!s->locked, s->locked);
	return edited(app, what);
}

unsigned
tui_act_value(tui_app *app, int key)
{
	const tui_column *col = &app->cols[app->col];

	if (col->p->type == TL_PT_BOOL)
		return tui_act_lock(app, key);
	input_start(app, TUI_IN_VALUE, "", "");
	return TUI_REDRAW;
}

unsigned
tui_act_gravity(tui_app *app, int key)
{
	(void)key;
	tui_edit_gravity(&app->model, &app->file, !tui_gravity_stiffness_on(&app->model));
	return edited(app, tui_gravity_stiffness_on(&app->model)
				   ? "gravity stiffness on (full Hessian)"
				   : "gravity stiffness off (the paper's eq. 1)");
}

unsigned
tui_act_gravity_value(tui_app *app, int key)
{
	char now[32];

	(void)key;
	/* the value as it stands, to edit or replace (Ctrl-U clears it) */
	snprintf(now, sizeof now, "%.6g", app->model.gravity);
	input_start(app, TUI_IN_GRAVITY, "gravity [m/s^2]:", now);
	return TUI_REDRAW;
}

unsigned
tui_act_reset(tui_app *app, int key)
{
	tui_state st;

	(void)key;
	if (tui_state_same(&app->model, &app->file)) {
		tui_app_message(app, TUI_R_PLAIN, "nothing to reset: the values are the file's");
		return TUI_REDRAW;
	}
	tui_state_get(&st, &app->file);
	tui_state_put(&st, &app->model);
	return edited(app, "reset to the file (u undoes it)");
}

unsigned
tui_act_undo(tui_app *app, int key)
{
	char what[TUI_WHAT_MAX];

	(void)key;
	if (tui_history_undo(&app->hist, &app->model, what, sizeof what) != 0) {
		tui_app_message(app, TUI_R_PLAIN, "nothing to undo");
		return TUI_REDRAW;
	}
	tui_app_message(app, TUI_R_PLAIN, "undone: %s", what);
	return TUI_RECOMPUTE | TUI_REDRAW;
}

unsigned
tui_act_redo(tui_app *app, int key)
{
	char what[TUI_WHAT_MAX];

	(void)key;
	if (tui_history_redo(&app->hist, &app->model, what, sizeof what) != 0) {
		tui_app_message(app, TUI_R_PLAIN, "nothing to redo");
		return TUI_REDRAW;
	}
	tui_app_message(app, TUI_R_PLAIN, "redone: %s", what);
	return TUI_RECOMPUTE | TUI_REDRAW;
}

/* ---- what is shown -------------------------------------------------------------- */

unsigned
tui_act_channel(tui_app *app, int key)
{
	(void)key;
	app->res.channel = (tui_channel)((app->res.channel + 1) % TUI_NCHANNELS);
	if (tui_results_frf(&app->res, &app->model) != TL_OK)
		tui_app_message(app, TUI_R_ERROR, "%s", app->res.error);
	return TUI_REDRAW;
}

unsigned
tui_act_excitation(tui_app *app, int key)
{
	(void)key;
	app->res.exc = app->res.exc == TL_EXCITE_Z ? TL_EXCITE_X : TL_EXCITE_Z;
	if (tui_results_frf(&app->res, &app->model) != TL_OK)
		tui_app_message(app, TUI_R_ERROR, "%s", app->res.error);
	return TUI_REDRAW;
}

unsigned
tui_act_animate(tui_app *app, int key)
{
	(void)key;
	app->animate = !app->animate;
	app->next_frame = tui_now();
	tui_app_message(app, TUI_R_PLAIN, app->animate ? "animation resumed (a pauses it)"
						       : "animation paused (a resumes it)");
	return TUI_REDRAW;
}

unsigned
tui_act_chars(tui_app *app, int key)
{
	static const char *const names[] = { "braille", "block", "ASCII" };

	(void)key;
	app->text_mode = (app->text_mode + 1) % 3;
	if (!app->utf8)
		app->text_mode = TL_TEXT_ASCII;   /* the terminal cannot show the others */
	tui_app_message(app, TUI_R_PLAIN, "plots in %s characters%s", names[app->text_mode],
			app->utf8 ? "" : " (the terminal is not UTF-8)");
	return TUI_REDRAW;
}

unsigned
tui_act_help(tui_app *app, int key)
{
	(void)key;
	app->help_from = app->screen;
	app->screen = TUI_SCREEN_HELP;
	app->help_top = 0;
	return TUI_REDRAW;
}

unsigned
tui_act_help_close(tui_app *app, int key)
{
	(void)key;
	app->screen = app->help_from;
	return TUI_REDRAW;
}

unsigned
tui_act_help_scroll(tui_app *app, int key)
{
	int page = app->lay.body.h - 2;

	switch (key) {
	case KEY_UP: case 'k': app->help_top--; break;
	case KEY_DOWN: case 'j': app->help_top++; break;
	case KEY_PPAGE: app->help_top -= page; break;
	case KEY_NPAGE: app->help_top += page; break;
	case KEY_HOME: app->help_top = 0; break;
	case KEY_END: app->help_top = tui_help_lines(app); break;
	}
	if (app->help_top < 0)
		app->help_top = 0;
	return TUI_REDRAW;   /* the view clamps the bottom */
}

unsigned
tui_act_redraw(tui_app *app, int key)
{
	(void)key;
	tui_plots_forget(app->plots);
	clearok(curscr, TRUE);
	return TUI_REDRAW;
}

unsigned
tui_act_resize(tui_app *app, int key)
{
	(void)app;
	(void)key;
	return TUI_RESIZE | TUI_REDRAW;
}

/* ---- figures to gnuplot ------------------------------------------------------- */

unsigned
tui_act_gnuplot(tui_app *app, int key)
{
	const tl_analysis *a = tui_results_analysis(&app->res);
	tl_linfig_frf_opts o;
	int points[2], np = 0;
	tl_figure *fig;
	tl_error err, ferr;
	tl_status st;

	(void)key;
	if (a == NULL) {
		tui_app_message(app, TUI_R_ERROR, "no results to plot");
		return TUI_REDRAW;
	}
	if (tl_linear_find_point(&a->lin, "T1") >= 0)
		points[np++] = tl_linear_find_point(&a->lin, "T1");
	points[np++] = tl_linear_cg_point(&a->lin, a->lin.nseg - 1);
	memset(&o, 0, sizeof o);
	o.exc = app->res.exc;
	o.grid = app->res.grid;
	o.points = points;
	o.npoints = np;
	o.logx = 1;
	o.targets = app->have_targets ? &app->targets : NULL;
	/* a buckled posture has no FRF (tl_analysis_steady) but its mode shapes
	 * show how it buckles: the shapes still go, the reason stays said */
	st = tl_linfig_frf(a, app->model.name, &o, &fig, &ferr);
	if (st == TL_OK)
		tui_figjob_send(app, fig, "frf");
	else if (st != TL_ERR_UNDEFINED) {
		tui_app_message(app, TUI_R_ERROR, "FRF figure: %s", ferr.text);
		return TUI_REDRAW;
	}
	if (tl_linfig_modes(a, app->model.name, NULL, 0, TL_SHAPE_DEFAULT_SCALE, 1, &fig, &err) !=
	    TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "mode-shape figure: %s", err.text);
		return TUI_REDRAW;
	}
	{
		char note[TL_ERROR_MAX + 16] = "";
		if (st != TL_OK)
			snprintf(note, sizeof note, "no FRF figure: %s", ferr.text);
		tui_figjob_send_note(app, fig, "modes", st != TL_OK ? note : NULL);
	}
	return TUI_REDRAW;
}

/* ---- identification ---------------------------------------------------------------- */

unsigned
tui_act_ident(tui_app *app, int key)
{
	(void)key;
	if (tui_ident_begin(app) != 0)
		return TUI_REDRAW;
	app->screen = TUI_SCREEN_IDENT;
	return TUI_REDRAW;
}

unsigned
tui_act_ident_accept(tui_app *app, int key)
{
	(void)key;
	if (app->ident.phase == TUI_IDENT_RUNNING) {
		tui_app_message(app, TUI_R_PLAIN, "the fit is still running (Esc stops it)");
		return TUI_REDRAW;
	}
	if (app->ident.phase != TUI_IDENT_DONE) {
		tui_ident_close(app);
		return TUI_REDRAW;
	}
	return tui_ident_accept(app);
}

unsigned
tui_act_ident_reject(tui_app *app, int key)
{
	(void)key;
	tui_ident_close(app);
	return TUI_REDRAW;
}

/* ---- rear impact ------------------------------------------------------------------- */

unsigned
tui_act_impact(tui_app *app, int key)
{
	(void)key;
	app->screen = TUI_SCREEN_IMPACT;
	if (!app->rear.running && tui_rear_outdated(app))
		tui_rear_begin(app);
	return TUI_REDRAW;
}

unsigned
tui_act_impact_rerun(tui_app *app, int key)
{
	(void)key;
	if (!app->rear.running)
		tui_rear_begin(app);
	return TUI_REDRAW;
}

unsigned
tui_act_impact_gnuplot(tui_app *app, int key)
{
	tl_error err;
	tl_figure *fig = tui_rear_figure(app, &err);

	(void)key;
	if (fig == NULL) {
		tui_app_message(app, TUI_R_ERROR, "%s", err.text);
		return TUI_REDRAW;
	}
	tui_figjob_send(app, fig, "impact");
	return TUI_REDRAW;
}

unsigned
tui_act_impact_back(tui_app *app, int key)
{
	(void)key;
	app->screen = TUI_SCREEN_MAIN;
	return TUI_REDRAW;
}
