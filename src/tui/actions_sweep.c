/*
 * actions_sweep.c - the key handlers of the sweep (sweep.h): w on the main
 * screen (the selected cell) or the seat screen (the selected row), and
 * the keys of the sweep screen.  Leaving the screen stops a sweep running.
 */
#include "config.h"
#include "actions.h"
#include "figjob.h"
#include "../core/datapath.h"
#include "../core/fileio.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The shipped ranges (ranges.h TL_DEFAULT_RANGES), or NULL when not found (then +- 50 %). */
static tl_ranges *
read_ranges(void)
{
	char path[TL_PATH_MAX];
	tl_ranges *rg = malloc(sizeof *rg);
	tl_error err;

	if (rg == NULL)
		return NULL;
	if (tl_data_find("ranges", TL_DEFAULT_RANGES, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_ranges_read(path, rg, &err) != TL_OK) {
		free(rg);
		return NULL;
	}
	return rg;
}

/* Begin the sweep of r (low, high set) labelled label, on the screen (first: from where). */
static unsigned
begin(tui_app *app, const tl_range *r, const char *label)
{
	tl_error err;
	const tl_pulse *p;
	/* r and label may point into app->sweep, which tui_sweep_start frees first */
	tl_range range = *r;
	char lab[sizeof app->sweep.label];

	snprintf(lab, sizeof lab, "%s", label);
	if (tui_rear_inputs(app, &err) != 0 || (p = tui_rear_pulse(app)) == NULL) {
		tui_app_message(app, TUI_R_ERROR, "no sweep: %s", err.text);
		return TUI_REDRAW;
	}
	if (app->sweep_points == 0)
		app->sweep_points = TUI_SWEEP_POINTS;
	if (tui_sweep_start(&app->sweep, &range, lab, app->sweep_points, &app->model, &app->seat,
			    p, 1, tui_now(), &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "no sweep of %s: %s", lab, err.text);
		return TUI_REDRAW;
	}
	if (app->screen != TUI_SCREEN_SWEEP) {
		app->sweep_from = app->screen;
		app->screen = TUI_SCREEN_SWEEP;
		app->sweep_page = 0;
		app->sweep_modal = 0;
	}
	if (app->sweep_modal && !app->sweep.have_modal)
		app->sweep_modal = 0;
	app->sweep_fig_done = -1;   /* the figure is rebuilt */
	return TUI_REDRAW;
}

unsigned
tui_act_sweep(tui_app *app, int key)
{
	char addr[4 * TL_NAME_MAX + 64], label[64], from[TL_PATH_MAX + 64];
	const tl_param *p;
	tl_range r;
	tl_error err;
	tl_ranges *rg;
	double now;

	(void)key;
	if (app->screen == TUI_SCREEN_SEAT) {
		tui_seat_row rows[TUI_SEAT_MAX_ROWS];
		int n = tui_seat_rows(&app->seat, rows, TUI_SEAT_MAX_ROWS);
		const tui_seat_row *row;
		if (n == 0 || app->seat_row < 0 || app->seat_row >= n)
			return TUI_REDRAW;
		row = &rows[app->seat_row];
		p = row->p;
		if (row->zone >= 0)
			snprintf(addr, sizeof addr, "seat:zone %s.%s", app->seat.zone[row->zone].name,
				 p->key);
		else
			snprintf(addr, sizeof addr, "seat:%s.%s", tui_seat_row_section(&app->seat, row),
				 p->key);
		tui_seat_row_name(&app->seat, row, label, sizeof label);
	} else {
		const tui_column *col = &app->cols[app->col];
		const tl_segment *s = &app->model.seg[app->row];
		p = col->p;
		if (p->type != TL_PT_REAL) {
			tui_app_message(app, TUI_R_WARN, "w sweeps a number: %s is a switch", col->sym);
			return TUI_REDRAW;
		}
		snprintf(addr, sizeof addr, "model:segment %s.%s", s->name, p->key);
		snprintf(label, sizeof label, "%s(%s)", col->sym, col->joint ? s->joint : s->name);
	}
	if (tl_range_parse_address(addr, &r, &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "no sweep of %s: %s", label, err.text);
		return TUI_REDRAW;
	}
	if (tui_rear_inputs(app, &err) != 0) {
		tui_app_message(app, TUI_R_ERROR, "no sweep: %s", err.text);
		return TUI_REDRAW;
	}
	if (tl_range_get_in(&r, &app->seat, &app->model, tui_rear_pulse(app), &now, &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "no sweep of %s: %s", label, err.text);
		return TUI_REDRAW;
	}
	rg = read_ranges();
	if (tui_sweep_range(&r, now, p, rg, from, sizeof from, &err) != TL_OK) {
		free(rg);
		tui_app_message(app, TUI_R_ERROR, "no sweep: %s", err.text);
		return TUI_REDRAW;
	}
	free(rg);
	begin(app, &r, label);
	if (app->screen == TUI_SCREEN_SWEEP)
		snprintf(app->sweep.range_from, sizeof app->sweep.range_from, "%s", from);
	return TUI_REDRAW;
}

unsigned
tui_act_sweep_stop(tui_app *app, int key)
{
	(void)key;
	if (app->sweep.state == TUI_SWEEP_RUNNING) {
		tui_sweep_cancel(&app->sweep);
		tui_app_message(app, TUI_R_PLAIN, "sweep stopped at %d of %d points (w: again)",
				app->sweep.done, app->sweep.npoints);
	}
	return TUI_REDRAW;
}

/* Sweep the same value again (its range and where it came from kept). */
static unsigned
again(tui_app *app)
{
	char from[sizeof app->sweep.range_from];

	snprintf(from, sizeof from, "%s", app->sweep.range_from);
	begin(app, &app->sweep.range, app->sweep.label);
	snprintf(app->sweep.range_from, sizeof app->sweep.range_from, "%s", from);
	return TUI_REDRAW;
}

unsigned
tui_act_sweep_again(tui_app *app, int key)
{
	(void)key;
	return again(app);
}

unsigned
tui_act_sweep_points(tui_app *app, int key)
{
	int n = app->sweep_points ? app->sweep_points : TUI_SWEEP_POINTS;

	/* n - 1 intervals halved or doubled: the points before stay points of the grid */
	n = key == '-' ? (n - 1) / 2 + 1 : 2 * (n - 1) + 1;
	if (n < TUI_SWEEP_POINTS_MIN || n > TUI_SWEEP_POINTS_MAX) {
		tui_app_message(app, TUI_R_WARN, "%s points: from %d to %d", key == '-' ? "fewer" : "more",
				TUI_SWEEP_POINTS_MIN, TUI_SWEEP_POINTS_MAX);
		return TUI_REDRAW;
	}
	app->sweep_points = n;
	return again(app);
}

unsigned
tui_act_sweep_page(tui_app *app, int key)
{
	int n = tui_sweep_pages();

	if (app->sweep_modal)
		return TUI_REDRAW;
	app->sweep_page = (key == KEY_BTAB || key == 'N') ? (app->sweep_page + n - 1) % n
							  : (app->sweep_page + 1) % n;
	return TUI_REDRAW;
}

unsigned
tui_act_sweep_modal(tui_app *app, int key)
{
	(void)key;
	if (!app->sweep.have_modal) {
		tui_app_message(app, TUI_R_WARN, "no modes: %s",
				app->sweep.range.file == TL_RANGE_MODEL
					? app->sweep.modal_error
					: "a seat value does not change the linear model");
		return TUI_REDRAW;
	}
	app->sweep_modal = !app->sweep_modal;
	return TUI_REDRAW;
}

unsigned
tui_act_sweep_csv(tui_app *app, int key)
{
	char def[96];
	int n = 0;

	(void)key;
	if (app->sweep.done == 0) {
		tui_app_message(app, TUI_R_WARN, "no points yet to write");
		return TUI_REDRAW;
	}
	/* "k(T1)" -> sweep-k_T1.csv: one _ for each run of other characters, none at the end */
	n = snprintf(def, sizeof def, "sweep-");
	for (const char *c = app->sweep.label; *c && n < (int)sizeof def - 6; c++) {
		if (isalnum((unsigned char)*c) || *c == '-')
			def[n++] = *c;
		else if (def[n - 1] != '_' && def[n - 1] != '-')
			def[n++] = '_';
	}
	if (def[n - 1] == '_')
		n--;
	snprintf(def + n, sizeof def - n, ".csv");
	tui_input_start(app, TUI_IN_SWEEP_CSV, "Write the points to:", def);
	return TUI_REDRAW;
}

unsigned
tui_sweep_save_csv(tui_app *app, const char *path, int overwrite)
{
	tl_error err;

	if (tui_sweep_write_csv(&app->sweep, path, overwrite, &err) != TL_OK)
		tui_app_message(app, TUI_R_ERROR, "not written: %s", err.text);
	else
		tui_app_message(app, TUI_R_GOOD, "wrote %d points to %s", app->sweep.done, path);
	return TUI_REDRAW;
}

unsigned
tui_sweep_accept_csv(tui_app *app, const char *text)
{
	if (text[0] == '\0') {
		snprintf(app->in.error, sizeof app->in.error, "type a file name");
		return TUI_REDRAW;
	}
	app->in.active = 0;
	if (tl_file_exists(text)) {
		tui_ask_question(app, TUI_ASK_OVERWRITE_SWEEP, text,
				 "%.300s exists.  Replace it?  y: replace  n: keep it", text);
		return TUI_REDRAW;
	}
	return tui_sweep_save_csv(app, text, 0);
}

unsigned
tui_act_sweep_gnuplot(tui_app *app, int key)
{
	char title[128];
	tl_error err;
	tl_figure *fig = tui_sweep_figure(&app->sweep, app->sweep_page, app->sweep_modal,
					  app->have_targets ? &app->targets : NULL, title,
					  sizeof title, &err);

	(void)key;
	if (fig == NULL) {
		tui_app_message(app, TUI_R_ERROR, "%s", err.text);
		return TUI_REDRAW;
	}
	snprintf(fig->title, sizeof fig->title, "Sweep of %s: %s", app->sweep.label, title);
	tui_figjob_send(app, fig, "sweep");
	return TUI_REDRAW;
}

unsigned
tui_act_sweep_back(tui_app *app, int key)
{
	(void)key;
	if (app->sweep.state == TUI_SWEEP_RUNNING) {
		tui_sweep_cancel(&app->sweep);
		tui_app_message(app, TUI_R_PLAIN, "sweep stopped at %d of %d points", app->sweep.done,
				app->sweep.npoints);
	}
	app->screen = app->sweep_from;
	return TUI_REDRAW;
}
