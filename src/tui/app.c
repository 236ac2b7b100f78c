/*
 * app.c - the application state and the helpers the views and the
 * handlers share (app.h): allocation, opening a model, the status
 * message, "modified", the key context, the clock.  The loop is loop.c.
 */
#include "config.h"
#include "app.h"
#include "figjob.h"
#include "files.h"
#include "view.h"
#include "../plot/canvas.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double
tui_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

tui_app *
tui_app_alloc(void)
{
	tui_app *app = calloc(1, sizeof *app);

	if (app == NULL)
		return NULL;
	tui_results_init(&app->res);
	app->ncols = tui_columns(app->cols, TUI_MAX_COLUMNS);
	app->ncols_required = TUI_MAIN_COLUMNS;
	app->animate = 1;
	app->mode_row = -1;
	app->text_mode = TL_TEXT_ASCII;
	app->msg_role = TUI_R_PLAIN;
	return app;
}

void
tui_app_free(tui_app *app)
{
	if (app == NULL)
		return;
	tui_figjob_end_all(app);
	tui_course_done(app);
	tui_ident_done(&app->ident);
	tui_rear_done(&app->rear);
	tui_sweep_free(&app->sweep);
	tl_figure_free(app->sweep_fig);
	tui_plots_free(app->plots);
	free(app);
}

void
tui_app_message(tui_app *app, tui_role role, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(app->msg, sizeof app->msg, fmt, ap);
	va_end(ap);
	app->msg_role = role;
}

int
tui_app_model_modified(const tui_app *app)
{
	return !tui_state_same(&app->model, &app->file) || tui_course_seat_modified(app);
}

int
tui_app_seat_modified(const tui_app *app)
{
	if (tui_course_active(app) && app->course.has_seat)
		return 0;   /* the lesson's seat: part of the model's edits */
	return app->have_seat && !tui_seat_same(&app->seat, &app->seat_file);
}

int
tui_app_modified(const tui_app *app)
{
	return tui_app_model_modified(app) || tui_app_seat_modified(app);
}

void
tui_app_take(tui_app *app, const tl_model *edited, const tl_model *file)
{
	char why[TL_ERROR_MAX];
	tl_error err;

	tui_course_close(app);   /* a new model ends the lesson that was open */
	app->model = *edited;
	app->file = *file;
	app->have_targets = tui_targets_load(&app->model, &app->targets, why, sizeof why) == 1;
	if (why[0])
		tui_app_message(app, TUI_R_WARN, "%s", why);
	/* beside the targets only, mode for mode: the paper's Table 3 beside Table 1 */
	app->have_reference = app->have_targets &&
			      tui_reference_load(&app->model, &app->reference, why, sizeof why) == 1 &&
			      app->reference.nmodes == app->targets.nmodes;
	tui_history_reset(&app->hist, &app->model, app->have_seat ? &app->seat : NULL);
	app->row = app->col = 0;
	app->params_top = app->modes_top = 0;
	app->mode_row = -1;
	app->res.valid = 0;
	app->res.stale = 0;
	if (tui_plots_prepare(app, &err) != 0)
		tui_app_message(app, TUI_R_ERROR, "%s", err.text);
	app->pending |= TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
}

tl_status
tui_app_open(tui_app *app, const char *name, tl_error *err)
{
	static tl_model m;   /* 16 kB: not on the stack */
	tl_status st;

	st = tui_model_open(name, &m, err);
	if (st != TL_OK)
		return st;
	tui_app_take(app, &m, &m);
	return TL_OK;
}

unsigned
tui_app_context(const tui_app *app)
{
	if (app->ask.active) {
		switch (app->ask.purpose) {
		case TUI_ASK_RECOVER:
			return TUI_CTX_ASK | TUI_CTX_ASK_RECOVER;
		case TUI_ASK_QUIT:
		case TUI_ASK_OPEN:
		case TUI_ASK_LESSON:
		case TUI_ASK_LEAVE:
			return TUI_CTX_ASK | TUI_CTX_ASK_NO | TUI_CTX_ASK_SAVE;
		case TUI_ASK_OVERWRITE:
		case TUI_ASK_OVERWRITE_SEAT:
		case TUI_ASK_OVERWRITE_SWEEP:
			break;
		}
		return TUI_CTX_ASK | TUI_CTX_ASK_NO;
	}
	if (app->in.active)
		return TUI_CTX_INPUT;
	switch (app->screen) {
	case TUI_SCREEN_HELP: return TUI_CTX_HELP;
	case TUI_SCREEN_IMPACT: return TUI_CTX_IMPACT;
	case TUI_SCREEN_SWEEP: return TUI_CTX_SWEEP;
	case TUI_SCREEN_IDENT: return TUI_CTX_IDENT;
	case TUI_SCREEN_LESSONS: return TUI_CTX_MENU;
	case TUI_SCREEN_SEAT:
		return TUI_CTX_SEAT | (tui_course_active(app) ? TUI_CTX_LESSON : 0);
	case TUI_SCREEN_MAIN:
	default: return TUI_CTX_MAIN | (tui_course_active(app) ? TUI_CTX_LESSON : 0);
	}
}
