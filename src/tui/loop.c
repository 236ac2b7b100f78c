/*
 * loop.c - the application's event loop (loop.h): signals, resize,
 * recompute, redraw (the dispatch of a whole screen to its views) and the
 * dispatch of a key through the key table.  Nothing else in src/tui/
 * calls into this file: the handlers and views it calls change or read the
 * state through app.h and return what must happen.
 */
#include "config.h"
#include "loop.h"
#include "actions.h"
#include "figjob.h"
#include "files.h"
#include "view.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

/* Longest wait for a key, ms: the loop looks at signals at least this often. */
#define TUI_MAX_WAIT_MS 250

/* Keys that still act on a terminal too small to draw on. */
static int
acts_when_small(const tui_key *k)
{
	return k->handler == tui_act_quit || k->handler == tui_act_resize ||
	       k->handler == tui_act_redraw || (k->ctx & TUI_CTX_QUESTIONS);
}

void
tui_loop_key(tui_app *app, int key)
{
	unsigned ctx = tui_app_context(app);
	const tui_key *k = tui_key_find(key, ctx);

	if (key != KEY_RESIZE)
		app->msg[0] = '\0';
	if (app->lay.too_small && (k == NULL || !acts_when_small(k)))
		return;   /* nothing else acts on a screen that cannot be seen */
	if (k)
		app->pending |= k->handler(app, key);
	else if (ctx & TUI_CTX_INPUT)
		app->pending |= tui_act_in_insert(app, key);
	else if (key != 27) {   /* Esc with nothing to cancel: quiet */
		const char *name = keyname(key);
		tui_app_message(app, TUI_R_PLAIN, "%s: no such key here (? lists the keys)",
				name ? name : "?");
		app->pending |= TUI_REDRAW;
	}
	if (app->pending & TUI_QUIT)
		app->quit = 1;
}

/* Step 5: every view of the current screen into stdscr (no refresh). */
static void
draw_screen(tui_app *app)
{
	erase();
	if (app->lay.too_small) {
		tui_view_too_small(app);
		return;
	}
	tui_view_title(app);
	switch (app->screen) {
	case TUI_SCREEN_HELP:
		tui_view_help(app);
		break;
	case TUI_SCREEN_IDENT:
		tui_view_ident(app);
		break;
	case TUI_SCREEN_IMPACT:
		tui_view_impact(app);
		break;
	case TUI_SCREEN_LESSONS:
		tui_view_lessons(app);
		break;
	case TUI_SCREEN_SEAT:
		tui_view_seat(app);
		break;
	case TUI_SCREEN_SWEEP:
		tui_view_sweep(app);
		break;
	case TUI_SCREEN_MAIN:
	default:
		tui_view_params(app);
		tui_view_modes(app);
		if (app->lay.shape.w > 0 && app->lay.shape.h > 0)
			tui_view_shape(app);
		if (app->lay.frf.w > 0 && app->lay.frf.h > 0)
			tui_view_frf(app);
		if (tui_course_active(app)) {
			tui_view_lesson_task(app);
			tui_view_lesson_text(app);
		}
		break;
	}
	tui_view_status(app);
	if (app->ask.active)
		tui_view_ask(app);
}

/* The mode row to show after a recompute: keep it, else the first paired mode. */
static void
fix_mode_row(tui_app *app)
{
	const tui_results *r = &app->res;

	if (app->mode_row >= 0 && app->mode_row < r->nrows && r->row[app->mode_row].mode >= 0)
		return;
	app->mode_row = -1;
	for (int i = 0; i < r->nrows && app->mode_row < 0; i++)
		if (r->row[i].mode >= 0 && r->row[i].target >= 0)
			app->mode_row = i;
	for (int i = 0; i < r->nrows && app->mode_row < 0; i++)
		if (r->row[i].mode >= 0)
			app->mode_row = i;
}

static void
lay_out(tui_app *app)
{
	int h, w;

	getmaxyx(stdscr, h, w);
	if (tui_course_active(app)) {
		tui_layout_lesson(&app->lay, h, w, app->model.nseg, app->res.nrows,
				  app->course.show_plots);
		tui_course_relayout(app);
	} else {
		tui_layout_compute(&app->lay, h, w, app->model.nseg, app->res.nrows);
	}
}

void
tui_loop_turn(tui_app *app)
{
	unsigned p = app->pending;

	app->pending = 0;
	if (p & TUI_RESIZE)
		lay_out(app);
	if (p & TUI_RECOMPUTE) {
		double t0 = tui_now();
		int rows = app->res.nrows;
		tl_status st = tui_results_compute(&app->res, &app->model,
						   app->have_targets ? &app->targets : NULL);
		if (st != TL_OK)
			tui_app_message(app, TUI_R_ERROR, "%s (the results shown are from before)",
					app->res.error);
		else if (app->res.pair_change[0]) {
			/* after the edit's own message, which stays first */
			char edit[sizeof app->msg];
			snprintf(edit, sizeof edit, "%s", app->msg);
			tui_app_message(app, TUI_R_WARN, "%s%s%s", edit, edit[0] ? " -- " : "",
					app->res.pair_change);
		}
		fix_mode_row(app);
		if (app->res.nrows != rows)
			lay_out(app);   /* the mode table changed length */
		tui_course_changed(app);
		/* a lesson's check before the next key: at once unless it is slow (course.h) */
		if (tui_course_due(app) && !app->course.slow)
			tui_course_evaluate(app);
		app->recompute_s = tui_now() - t0;
		p |= TUI_REDRAW;
	}
	if (p & TUI_REDRAW) {
		double t0 = tui_now();
		draw_screen(app);
		wnoutrefresh(stdscr);
		doupdate();
		app->draw_s = tui_now() - t0;
	}
}

/* SIGINT, SIGTERM, SIGHUP, SIGQUIT ... (term.h): keep the edits, give the terminal back, end. */
static void
on_signal(tui_app *app, int sig)
{
	char path[TL_PATH_MAX], reason[64];
	tl_error err;
	/* the working seat's edits go with the model's, as header lines (course.h) */
	int modified = tui_app_modified(app), kept = 0;

	if (modified) {
		const char *origin = NULL;
		char *header = tui_course_recovery_header(app, &origin);
		snprintf(reason, sizeof reason, "on %s", tui_signal_name(sig));
		kept = tui_recovery_write(&app->model, origin ? origin : app->file.path, reason,
					  header, path, sizeof path, &err) == TL_OK;
		free(header);
	}
	tui_term_restore();
	if (modified && kept)
		fprintf(stderr, "torsolab: %s: unsaved edits kept in %s (the next start offers them)\n",
			tui_signal_name(sig), path);
	else if (modified)
		fprintf(stderr, "torsolab: %s: the unsaved edits could not be kept: %s\n",
			tui_signal_name(sig), err.text);
	tui_app_free(app);
	tui_term_exit_signal(sig);
}

/* Advance the animation when a frame is due; ms until the next one (-1: none). */
static int
animation_tick(tui_app *app)
{
	const double dt = TUI_SHAPE_PERIOD / TUI_SHAPE_FRAMES;
	double now = tui_now(), wait;

	if (!app->animate || app->screen != TUI_SCREEN_MAIN || app->lay.too_small ||
	    app->lay.shape.w <= 0 || app->lay.shape.h <= 0)
		return -1;
	if (now >= app->next_frame) {
		app->frame = (app->frame + 1) % TUI_SHAPE_FRAMES;
		app->next_frame += dt;
		if (app->next_frame < now)
			app->next_frame = now + dt;   /* fell behind: do not race to catch up */
		app->pending |= TUI_REDRAW;
	}
	wait = app->next_frame - now;
	return wait > 0 ? (int)(1000 * wait) + 1 : 0;
}

int
tui_loop_run(tui_app *app)
{
	app->pending |= TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
	app->next_frame = tui_now();
	for (;;) {
		int sig = tui_term_signal(), wait, key;
		if (sig)
			on_signal(app, sig);
		wait = animation_tick(app);
		app->pending |= tui_figjob_poll(app);
		if (app->ident.phase == TUI_IDENT_RUNNING)
			app->pending |= tui_ident_step(app);
		if (app->rear.running)
			app->pending |= tui_rear_step(app);
		if (app->sweep.state == TUI_SWEEP_RUNNING) {
			tui_sweep_step(&app->sweep, TUI_SWEEP_SLICE, tui_now);
			app->pending |= TUI_REDRAW;   /* the progress moves */
		}
		tui_loop_turn(app);
		if (app->quit)
			return 0;
		if (wait < 0 || wait > TUI_MAX_WAIT_MS)
			wait = TUI_MAX_WAIT_MS;
		if (app->ident.phase == TUI_IDENT_RUNNING || app->rear.running ||
		    app->sweep.state == TUI_SWEEP_RUNNING || tui_course_due(app))
			wait = 0;   /* look at the keys, then go on computing */
		timeout(wait);
		errno = 0;
		key = getch();
		if (key == ERR) {
			/* no key waits: a slow lesson's pending evaluation runs now */
			if (tui_course_due(app))
				app->pending |= tui_course_work(app);
			continue;   /* a timeout (animation) or a signal */
		}
		tui_loop_key(app, key);
	}
}
