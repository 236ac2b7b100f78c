/*
 * rear.c - the rear impact stepped by the loop (rear.h).
 */
#include "config.h"
#include "rear.h"
#include "app.h"
#include "../core/datapath.h"
#include "../plot/impactfig.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const tl_torso torso_of[TUI_REAR_NRUNS] = { TL_TORSO_FLEXIBLE, TL_TORSO_RIGID };
static const char *const label_of[TUI_REAR_NRUNS] = { "flexible torso", "rigid torso" };

static void
run_free(tui_rear_run *r)
{
	tl_impact_free(r->w);
	tl_run_history_done(&r->hist);
	memset(r, 0, sizeof *r);
}

void
tui_rear_done(tui_rear *r)
{
	for (int k = 0; k < TUI_REAR_NRUNS; k++) {
		run_free(&r->shown[k]);
		run_free(&r->next[k]);
	}
	tl_figure_free(r->fig);
	r->fig = NULL;
	if (r->loaded)
		tl_pulse_done(&r->pulse);
	r->loaded = 0;
	r->have = r->running = 0;
}

int
tui_rear_seat(tui_app *app, tl_error *err)
{
	char path[TL_PATH_MAX];

	if (app->have_seat)
		return 0;
	if (tl_data_find("seats", TL_DEFAULT_SEAT, NULL, path, sizeof path, err) != TL_OK ||
	    tl_seat_read(path, &app->seat, err) != TL_OK)
		return -1;
	app->seat_file = app->seat;
	app->have_seat = 1;
	tui_history_attach_seat(&app->hist, &app->seat);
	return 0;
}

const tl_pulse *
tui_rear_pulse(const tui_app *app)
{
	if (tui_course_active(app) && tl_lesson_pulse(app->course.l))
		return tl_lesson_pulse(app->course.l);
	return app->rear.loaded ? &app->rear.pulse : NULL;
}

/* The shipped pulse, once. */
static tl_status
load_inputs(tui_rear *r, tl_error *err)
{
	tl_status st;

	if (r->loaded)
		return TL_OK;
	tl_pulse_init(&r->pulse);
	st = tl_data_find("pulses", TL_DEFAULT_PULSE, NULL, r->pulse_path, sizeof r->pulse_path,
			  err);
	if (st == TL_OK)
		st = tl_pulse_read(r->pulse_path, &r->pulse, err);
	if (st != TL_OK) {
		tl_pulse_done(&r->pulse);
		return st;
	}
	r->loaded = 1;
	return TL_OK;
}

int
tui_rear_begin(tui_app *app)
{
	tui_rear *r = &app->rear;
	tl_error err;

	if (load_inputs(r, &err) != TL_OK || tui_rear_seat(app, &err) != 0) {
		tui_app_message(app, TUI_R_ERROR, "rear impact: %s", err.text);
		return -1;
	}
	for (int k = 0; k < TUI_REAR_NRUNS; k++)
		run_free(&r->next[k]);
	tui_state_get(&r->next_for, &app->model);
	r->seat = app->seat;
	r->run_pulse = tui_rear_pulse(app);
	r->running = 1;
	r->cur = TUI_REAR_FLEXIBLE;
	r->started = tui_now();
	r->message[0] = '\0';
	return 0;
}

int
tui_rear_inputs(tui_app *app, tl_error *err)
{
	if (load_inputs(&app->rear, err) != TL_OK || tui_rear_seat(app, err) != 0)
		return -1;
	return 0;
}

static double
pulse_accel(const void *ctx, double t)
{
	return tl_pulse_accel(ctx, t);
}

static tl_status
make_figure(const tui_rear_run *runs, tl_figure **fig, tl_error *err)
{
	tl_history h[TUI_REAR_NRUNS];
	const tl_hist_channel panel = TL_HIST_T1_AX;

	for (int k = 0; k < TUI_REAR_NRUNS; k++)
		h[k] = runs[k].hist.h;   /* plot impact's histories (impactrun.h) */
	return tl_impact_figure(h, TUI_REAR_NRUNS, &panel, 1,
				"Rear impact: T1 acceleration along sled x, flexible vs rigid torso "
				"(CFC 60)", fig, err);
}

static void
failed(tui_app *app, const tl_error *err)
{
	tui_rear *r = &app->rear;

	if (snprintf(r->message, sizeof r->message, "%s torso: %s", r->cur ? "rigid" : "flexible",
		     err->text) >= (int)sizeof r->message)
		r->message[sizeof r->message - 1] = '\0';   /* cut: the start says enough */
	for (int k = 0; k < TUI_REAR_NRUNS; k++)
		run_free(&r->next[k]);
	r->running = 0;
	tui_app_message(app, TUI_R_ERROR, "rear impact, %s", r->message);
}

unsigned
tui_rear_step(tui_app *app)
{
	tui_rear *r = &app->rear;
	double t0 = tui_now();
	tl_error err;

	if (!r->running)
		return 0;
	while (tui_now() - t0 < TUI_REAR_SLICE) {
		tui_rear_run *run = &r->next[r->cur];
		if (run->w == NULL) {
			tl_impact_opts o;
			tl_impact_opts_default(&o);
			o.torso = torso_of[r->cur];
			if (tl_impact_alloc(&app->model, &r->seat, &o, &run->w, &err) != TL_OK ||
			    tl_impact_start(run->w, pulse_accel, r->run_pulse, &err) != TL_OK) {
				failed(app, &err);
				return TUI_REDRAW;
			}
			continue;
		}
		if (!tl_impact_finished(run->w)) {
			if (tl_impact_step(run->w, &err) != TL_OK) {
				failed(app, &err);
				return TUI_REDRAW;
			}
			continue;
		}
		if (tl_metrics_compute(run->w, &run->m, &err) != TL_OK ||
		    tl_run_history_fill(&run->hist, run->w, label_of[r->cur], &err) != TL_OK) {
			failed(app, &err);
			return TUI_REDRAW;
		}
		if (r->cur + 1 < TUI_REAR_NRUNS) {
			r->cur++;
			continue;
		}
		/* both finished: show them */
		{
			tl_figure *fig;
			if (make_figure(r->next, &fig, &err) != TL_OK) {
				failed(app, &err);
				return TUI_REDRAW;
			}
			fig->title[0] = '\0';   /* the screen's header says it; rows are few */
			tl_figure_free(r->fig);
			r->fig = fig;
		}
		for (int k = 0; k < TUI_REAR_NRUNS; k++) {
			run_free(&r->shown[k]);
			r->shown[k] = r->next[k];
			memset(&r->next[k], 0, sizeof r->next[k]);
		}
		r->shown_for = r->next_for;
		r->shown_seat = r->seat;
		r->shown_pulse = r->run_pulse;
		snprintf(r->shown_names, sizeof r->shown_names, "%s; %s", r->run_pulse->name,
			 r->seat.name);
		r->have = 1;
		r->running = 0;
		r->elapsed = tui_now() - r->started;
		break;
	}
	return TUI_REDRAW;
}

int
tui_rear_outdated(const tui_app *app)
{
	const tui_rear *r = &app->rear;

	return !r->have || !tui_state_matches(&r->shown_for, &app->model) ||
	       (app->have_seat && !tui_seat_same(&r->shown_seat, &app->seat)) ||
	       r->shown_pulse != (const void *)tui_rear_pulse(app);
}

void
tui_rear_cancel(tui_app *app)
{
	tui_rear *r = &app->rear;

	for (int k = 0; k < TUI_REAR_NRUNS; k++)
		run_free(&r->next[k]);
	r->running = 0;
}

double
tui_rear_progress(const tui_app *app)
{
	const tui_rear *r = &app->rear;
	const tl_impact *w = r->next[r->cur].w;
	double dur, part = 0;

	if (!r->running)
		return r->have ? 1.0 : 0.0;
	if (w) {
		dur = (tl_impact_capacity(w) - 1) / tl_impact_rate(w);
		part = dur > 0 ? tl_impact_time(w) / dur : 0;
		if (part > 1)
			part = 1;
	}
	return (r->cur + part) / TUI_REAR_NRUNS;
}

tl_figure *
tui_rear_figure(const tui_app *app, tl_error *err)
{
	tl_figure *fig = NULL;

	if (!app->rear.have) {
		tl_error_set(err, TL_ERR_INVALID, "no impact results yet (r runs it)");
		return NULL;
	}
	if (make_figure(app->rear.shown, &fig, err) != TL_OK)
		return NULL;
	return fig;
}
