/*
 * sweep.h - a sweep of one parameter from the screen (the w key): the
 * selected model value (a joint's k or c, a segment's mass, ...) or seat
 * value across its documented range, as `torsolab sweep --torso both
 * --vary NAME=LOW:HIGH:N` runs it, stepped by the loop so the keys stay
 * live; and, for a model value, the linear modes over a finer grid.
 *
 * Why stepped by the loop and not a thread.  The impact has a steppable
 * API (impact.h: alloc, start, step, finished), and the application
 * already runs the rear impact and the identification that way (rear.h,
 * ident.h): each loop turn integrates for at most TUI_SWEEP_SLICE seconds,
 * then reads the keys with a zero timeout.  So the core stays without
 * threads, nothing is shared between two threads (no lock, no race to
 * test for), a cancel is freeing the workspace at once (no thread to join
 * or to interrupt inside a step), and the signal and terminal handling of
 * the loop (loop.c, term.h) apply unchanged.  The cost: the sweep uses one
 * core, and a key waits at most one slice (15 ms) plus one settling solve.
 *
 * What runs.  The values are the grid of core/study.h (tl_study_add,
 * tl_study_build: low + l (high - low) / (n - 1)), applied by
 * tl_study_apply to copies of the model on screen (edits included), the
 * working seat and the pulse the rear-impact screen uses (rear.h); each
 * point is run with a flexible and a rigid torso with the default options
 * (tl_impact_opts_default: the options `sweep` uses by default) and
 * measured by tl_metrics_compute: the steps of tl_study_impact, which
 * `torsolab sweep` calls, one after the other.  The CSV written by
 * tui_sweep_write_csv has the columns and the number formats of the sweep
 * file (torsolab(1), SWEEP FILES), so its rows can be compared with the
 * command's (tests/tui_sweep.sh does).
 *
 * The range.  A ranges file's range of that very value (file, one
 * section, key: the ranges the CLI's --vary NAME would take;
 * data/ranges/paper-seat.ini when it is found), else the value +- 50 %
 * (TUI_SWEEP_SPAN), cut to the parameter's bounds (params.h): the bounds
 * themselves are validity limits (a stiffness from 0 to 1e9 N m/rad), far
 * wider than anything physical, so they only clip.
 *
 * The modes (a model value only).  On a grid of TUI_SWEEP_MODAL_POINTS
 * values over the same range, the linear analysis of the model with that
 * value (tl_analysis_run, as the main screen's mode table: the model's
 * gravity and its gravity-stiffness switch): the undamped natural
 * frequency f_n and damping ratio of every oscillatory mode in ascending
 * order.  Exact at every grid point (no interpolation), and cheap (a few
 * 6 x 6 eigenproblems), so it is computed at once.
 */
#ifndef TL_TUI_SWEEP_H
#define TL_TUI_SWEEP_H

#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/model.h"
#include "../core/pulse.h"
#include "../core/ranges.h"
#include "../core/seat.h"
#include "../core/study.h"
#include "../core/targets.h"
#include "../plot/figure.h"

/* Longest run of integrator steps between two looks at the keys, s. */
#define TUI_SWEEP_SLICE 0.015
/* Points of the impact sweep: the first sweep's, the fewest and the most (+ and -). */
#define TUI_SWEEP_POINTS 11
#define TUI_SWEEP_POINTS_MIN 3
#define TUI_SWEEP_POINTS_MAX 321
/* Points of the modal sweep. */
#define TUI_SWEEP_MODAL_POINTS 101
/* Without a documented range: the value +- this fraction of it. */
#define TUI_SWEEP_SPAN 0.5
/* Oscillatory modes kept by the modal sweep. */
#define TUI_SWEEP_MODES 8

enum { TUI_SWEEP_FLEXIBLE, TUI_SWEEP_RIGID, TUI_SWEEP_NTORSO };

typedef struct tui_sweep_point {
	double value;                         /* file units */
	int ok;                               /* both torsos ran */
	tl_impact_metrics m[TUI_SWEEP_NTORSO];
	char why[TL_ERROR_MAX + 16];          /* the failure, as sweep's status column */
} tui_sweep_point;

typedef enum tui_sweep_state {
	TUI_SWEEP_NONE,        /* nothing set up */
	TUI_SWEEP_RUNNING,
	TUI_SWEEP_DONE,
	TUI_SWEEP_CANCELLED    /* stopped: the points done so far are kept */
} tui_sweep_state;

typedef struct tui_sweep {
	tui_sweep_state state;
	tl_range range;               /* the address (FILE:SECTION.KEY) and the range swept */
	char label[64];               /* "k(T1)", "seat backrest.mass" */
	char unit[32];                /* file unit */
	char range_from[TL_PATH_MAX + 64];   /* where the range comes from, a phrase */
	double current;               /* the value on screen, file units */
	tl_model *model;              /* the inputs, copied at the start */
	tl_seat *seat;
	tl_pulse pulse;
	int have_pulse;
	tl_study study;               /* the grid */
	int npoints;
	tui_sweep_point *pt;          /* npoints */
	int done;                     /* points finished */
	int torso;                    /* the torso running at point `done` */
	tl_impact *w;                 /* the run in progress, or NULL */
	tl_model *run_model;          /* point `done`'s inputs */
	tl_seat *run_seat;
	tl_pulse run_pulse;
	int have_run_pulse;
	double started, elapsed;      /* s (the caller's clock) */
	long nfailed;
	/* the modes: model values only */
	int have_modal;
	int nmodal, nmodes;
	double modal_x[TUI_SWEEP_MODAL_POINTS];
	double fn[TUI_SWEEP_MODES][TUI_SWEEP_MODAL_POINTS];     /* Hz, NaN: no such mode */
	double zeta[TUI_SWEEP_MODES][TUI_SWEEP_MODAL_POINTS];
	char modal_error[TL_ERROR_MAX + 40];   /* a value whose analysis failed */
} tui_sweep;

/*
 * The range of a value: r an address (tl_range_parse_address) whose value
 * is `current` (file units) and whose table entry is p (its bounds); the
 * ranges ranges (or NULL).  Sets r->low, r->high and from (a phrase: "k_T1
 * of paper-seat.ini", "the value +- 50 %").  TL_ERR_INVALID when no range
 * can be made (a value of 0 with no documented range).
 */
tl_status tui_sweep_range(tl_range *r, double current, const tl_param *p, const tl_ranges *ranges,
			  char *from, size_t size, tl_error *err);

/*
 * Set up a sweep of r (low, high set) over npoints values with copies of
 * the model, the seat and the pulse; label names the value on screen.
 * With a model value and with_modes, the modal sweep is computed too.
 * Starts at time now.  Any sweep before is freed.  Errors: the value
 * cannot be read or set (TL_ERR_INVALID), TL_ERR_NOMEM.
 */
tl_status tui_sweep_start(tui_sweep *sw, const tl_range *r, const char *label, int npoints,
			  const tl_model *m, const tl_seat *seat, const tl_pulse *p, int with_modes,
			  double now, tl_error *err);

/*
 * Run for at most slice seconds of the clock now() (integrator steps; a
 * run's settling solve and its metrics are not cut).  Returns 1 when a
 * point finished (the plot has a point more), 0 otherwise.  A failed run
 * is a point with ok = 0 and its reason, not an error: the sweep goes on,
 * as `sweep` writes a failed run's row.
 */
int tui_sweep_step(tui_sweep *sw, double slice, double (*now)(void));

/* Progress, 0..1. */
double tui_sweep_progress(const tui_sweep *sw);

/* Stop a sweep in progress; the points done stay (state CANCELLED). */
void tui_sweep_cancel(tui_sweep *sw);

/* Release everything (safe on a zeroed or freed sweep). */
void tui_sweep_free(tui_sweep *sw);

/*
 * The figure of page `page` (0 .. tui_sweep_pages() - 1) of the impact
 * sweep: page 0 the paper's quantities (T1 peak along sled x, rigid vs
 * flexible T1 peak and slope in per cent, C1-T1 displacement, NIC) with
 * the paper's figures as horizontal lines (core/paper.h), the next pages
 * every metric of `sweep` (metrics.h tl_metric_defs) four to a page; in
 * each panel the flexible and rigid torso against the value, the value on
 * screen a vertical line.  modal: the mode frequencies and damping ratios
 * instead (targets, when not NULL, as horizontal lines).  *title gets the
 * page's name.  NULL with err on failure.
 */
int tui_sweep_pages(void);
tl_figure *tui_sweep_figure(const tui_sweep *sw, int page, int modal, const tl_targets *targets,
			    char *title, size_t size, tl_error *err);

/*
 * Write the points done as a sweep CSV (the columns of `torsolab sweep
 * --torso both`, a header of "# " lines naming the command that gives the
 * same rows), atomically; overwrite as tl_file_write_atomic.
 */
tl_status tui_sweep_write_csv(const tui_sweep *sw, const char *path, int overwrite,
			      tl_error *err);

#endif
