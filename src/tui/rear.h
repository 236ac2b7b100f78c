/*
 * rear.h - the rear impact from the screen: the model as it is on screen
 * (edits included) in the working seat (app.h: the default seat, seat.h
 * TL_DEFAULT_SEAT, as the seat screen left it; in a lesson with a @seat the
 * lesson's) under the default pulse (pulse.h TL_DEFAULT_PULSE, the paper's
 * 16 km/h Euro NCAP type; in a lesson with a @pulse the lesson's), run with a flexible and with a rigid torso (impact.h; the same
 * runs as `torsolab compare`), stepped by the loop so the screen shows the
 * progress, then the metrics of each (metrics.h: CFC-filtered channels,
 * criteria) and the histories for the plot of T1's acceleration: those of
 * `torsolab plot impact` (plot/impactrun.h, the same quantity under the
 * same "Fig. 14a" title: along the sled's x axis).
 *
 * A refresh computes into a second pair of runs and replaces the shown one
 * only when both finish, so the last results stay on screen meanwhile (and
 * after a failure, with its message).  The results remember the editable
 * state, the seat and the pulse they were computed for: after an edit they are marked out of date
 * and opening the screen again (or r on it) refreshes them.  Each loop turn
 * integrates for at most TUI_REAR_SLICE seconds, then draws.
 */
#ifndef TL_TUI_REAR_H
#define TL_TUI_REAR_H

#include "edit.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/pulse.h"
#include "../core/seat.h"
#include "../plot/figure.h"
#include "../plot/impactrun.h"

struct tui_app;

/* Longest run of integrator steps between two redraws, s. */
#define TUI_REAR_SLICE 0.015

enum { TUI_REAR_FLEXIBLE, TUI_REAR_RIGID, TUI_REAR_NRUNS };

typedef struct tui_rear_run {
	tl_impact *w;                 /* the finished (or running) integration */
	tl_impact_metrics m;
	tl_run_history hist;          /* the histories of the figure (plot/impactrun.h) */
} tui_rear_run;

typedef struct tui_rear {
	int loaded;                   /* the default pulse read */
	tl_pulse pulse;
	char pulse_path[TL_PATH_MAX];
	tl_seat seat;                 /* the seat of the refresh running (or last run) */
	const tl_pulse *run_pulse;    /* the pulse of the refresh running */
	tl_seat shown_seat;           /* the seat of the results shown */
	const void *shown_pulse;      /* which pulse they were run under (compared, never read) */
	char shown_names[2 * TL_TITLE_MAX + 4];   /* "PULSE; SEAT" of the results shown */

	int have;                     /* shown[] hold results */
	tui_rear_run shown[TUI_REAR_NRUNS];
	tui_state shown_for;          /* the editable state they were computed for */
	tl_figure *fig;               /* T1 x-acceleration, both runs (impactfig.h) */
	double elapsed;               /* s, of the last refresh */

	int running;                  /* a refresh in progress */
	int cur;                      /* its run: TUI_REAR_FLEXIBLE, then RIGID */
	tui_rear_run next[TUI_REAR_NRUNS];
	tui_state next_for;
	double started;               /* s */

	char message[TL_ERROR_MAX];   /* why the last refresh failed ("" when it did not) */
} tui_rear;

/* Begin a refresh for the model on screen; 0, or -1 with the reason in the status line. */
int tui_rear_begin(struct tui_app *app);

/* Integrate for one slice; returns TUI_REDRAW. */
unsigned tui_rear_step(struct tui_app *app);

/* 1 when the shown results belong to another state of the model than the one on screen. */
int tui_rear_outdated(const struct tui_app *app);

/* Progress of the refresh, 0..1. */
double tui_rear_progress(const struct tui_app *app);

/* A new figure of the shown results (for gnuplot); NULL with err. */
tl_figure *tui_rear_figure(const struct tui_app *app, tl_error *err);

/* Stop a refresh in progress (the results shown stay). */
void tui_rear_cancel(struct tui_app *app);

/* The pulse a refresh would use now: the lesson's, else the default (NULL before it is read). */
const tl_pulse *tui_rear_pulse(const struct tui_app *app);

/*
 * The working seat (app.h), read from the default seat file when first
 * needed (and from then on part of the undo history); -1 with err when it
 * cannot be read.
 */
int tui_rear_seat(struct tui_app *app, tl_error *err);

/*
 * The working seat and the default pulse read (as tui_rear_begin reads
 * them), for a run outside this screen (the sweep, sweep.h); -1 with err.
 */
int tui_rear_inputs(struct tui_app *app, tl_error *err);

/* Release everything. */
void tui_rear_done(tui_rear *r);

#endif
