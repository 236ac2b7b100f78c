/*
 * actions.c - the key handlers (actions.h).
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

#define CTRL(c) ((c) & 0x1f)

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
	snprintf(what, sizeof what, "%s %s", s->joint, s->locked ? "locked" : "unlocked");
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
	tl_error err;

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
	if (tl_linfig_frf(a, app->model.name, &o, &fig, &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "FRF figure: %s", err.text);
		return TUI_REDRAW;
	}
	tui_figjob_send(app, fig, "frf");
	if (tl_linfig_modes(a, app->model.name, NULL, 0, TL_SHAPE_DEFAULT_SCALE, 1, &fig, &err) !=
	    TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "mode-shape figure: %s", err.text);
		return TUI_REDRAW;
	}
	tui_figjob_send(app, fig, "modes");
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

/* ---- files and leaving --------------------------------------------------------- */

void
tui_ask_question(tui_app *app, tui_ask_purpose purpose, const char *arg, const char *fmt, ...)
{
	va_list ap;

	app->ask.active = 1;
	app->ask.purpose = purpose;
	snprintf(app->ask.arg, sizeof app->ask.arg, "%s", arg ? arg : "");
	va_start(ap, fmt);
	vsnprintf(app->ask.question, sizeof app->ask.question, fmt, ap);
	va_end(ap);
}

unsigned
tui_act_open(tui_app *app, int key)
{
	(void)key;
	input_start(app, TUI_IN_OPEN, "Open model:", "");
	return TUI_REDRAW;
}

unsigned
tui_act_save(tui_app *app, int key)
{
	char def[TL_NAME_MAX + 16];

	(void)key;
	/* a lesson's model is not the student's file: a name of its own in the current directory */
	if (tui_course_active(app))
		snprintf(def, sizeof def, "%s-model.ini", app->course.name);
	else
		snprintf(def, sizeof def, "model.ini");
	input_start(app, TUI_IN_SAVE, "Save to:", app->model.path[0] ? app->model.path : def);
	return TUI_REDRAW;
}

unsigned
tui_act_save_seat(tui_app *app, int key)
{
	char def[TL_NAME_MAX + 16];

	(void)key;
	if (!app->have_seat) {
		tui_app_message(app, TUI_R_ERROR, "no seat to save");
		return TUI_REDRAW;
	}
	if (tui_course_active(app) && app->course.has_seat)
		snprintf(def, sizeof def, "%s-seat.ini", app->course.name);
	else
		snprintf(def, sizeof def, "seat.ini");
	input_start(app, TUI_IN_SAVE_SEAT, "Save the seat to:",
		    app->seat.path[0] && !(tui_course_active(app) && app->course.has_seat)
			    ? app->seat.path : def);
	return TUI_REDRAW;
}

unsigned
tui_act_quit(tui_app *app, int key)
{
	(void)key;
	if (tui_app_modified(app)) {
		tui_ask_question(app, TUI_ASK_QUIT, NULL,
			"There are unsaved edits.  Quit and lose them?  y: quit  n: stay  s: save first");
		return TUI_REDRAW;
	}
	return TUI_QUIT;
}

static unsigned asked(tui_app *app, tui_ask_purpose purpose, const char *arg);

/* The next step of "save first": the model's save, the seat's, then what was asked. */
static unsigned
carry_on(tui_app *app)
{
	char arg[TL_PATH_MAX];

	if (tui_app_model_modified(app))
		return tui_act_save(app, 's');
	if (tui_app_seat_modified(app))
		return tui_act_save_seat(app, 's');
	app->after_save.active = 0;
	snprintf(arg, sizeof arg, "%s", app->after_save.arg);
	return asked(app, app->after_save.purpose, arg);
}

/* Save the seat to path (overwrite: replace an existing file). */
static unsigned
seat_save_to(tui_app *app, const char *path, int overwrite)
{
	tl_error err;

	if (tl_seat_save(&app->seat, path, overwrite, &err) != TL_OK) {
		app->after_save.active = 0;
		tui_app_message(app, TUI_R_ERROR, "seat not saved: %s", err.text);
		return TUI_REDRAW;
	}
	if (tui_course_active(app) && app->course.has_seat) {
		app->course.seat_saved = app->seat;
	} else {
		snprintf(app->seat.path, sizeof app->seat.path, "%s", path);
		app->seat_file = app->seat;   /* reset and "modified" go by the file saved */
	}
	tui_app_message(app, TUI_R_GOOD, "saved the seat to %s", path);
	return app->after_save.active ? carry_on(app) : TUI_REDRAW;
}

/* Save to path (overwrite: replace an existing file). */
static unsigned
save_to(tui_app *app, const char *path, int overwrite)
{
	tl_error err;

	if (tl_model_save(&app->model, path, overwrite, &err) != TL_OK) {
		app->after_save.active = 0;
		tui_app_message(app, TUI_R_ERROR, "not saved: %s", err.text);
		return TUI_REDRAW;
	}
	snprintf(app->model.path, sizeof app->model.path, "%s", path);
	app->file = app->model;
	tui_recovery_remove();   /* nothing unsaved is left */
	if (tui_course_seat_modified(app)) {
		/* a model file holds no seat: the lesson's seat edits stay while it is open */
		app->course.seat_saved = app->seat;
		tui_app_message(app, TUI_R_GOOD,
				"saved %s (the seat's edits are not part of a model file)", path);
	} else {
		tui_app_message(app, TUI_R_GOOD, "saved %s", path);
	}
	return app->after_save.active ? carry_on(app) : TUI_REDRAW;
}

static unsigned
open_model(tui_app *app, const char *name)
{
	tl_error err;

	if (tui_app_open(app, name, &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "not opened: %s", err.text);
		return TUI_REDRAW;
	}
	if (app->msg[0] == '\0')
		tui_app_message(app, TUI_R_GOOD, "opened %s", app->model.path);
	return TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
}

/* ---- typing ------------------------------------------------------------------------ */

unsigned
tui_act_in_accept(tui_app *app, int key)
{
	tui_input *in = &app->in;
	char text[TUI_INPUT_MAX];

	(void)key;
	snprintf(text, sizeof text, "%s", in->buf);
	/* trim blanks */
	{
		char *s = text, *e;
		while (*s == ' ')
			s++;
		memmove(text, s, strlen(s) + 1);
		e = text + strlen(text);
		while (e > text && e[-1] == ' ')
			*--e = '\0';
	}
	switch (in->purpose) {
	case TUI_IN_VALUE: {
		const tui_column *col = &app->cols[app->col];
		double v, before = tui_column_value(col, &app->model.seg[app->row]);
		char what[TUI_WHAT_MAX];
		tl_error err;
		if (text[0] == '\0') {
			in->active = 0;
			return TUI_REDRAW;
		}
		if (tl_parse_real(text, &v) != 0) {
			snprintf(in->error, sizeof in->error, "'%.40s' is not a number", text);
			return TUI_REDRAW;
		}
		if (tui_edit_set(&app->model, app->row, col, v, &err) != TL_OK) {
			snprintf(in->error, sizeof in->error, "%s", err.text);
			return TUI_REDRAW;
		}
		in->active = 0;
		tui_edit_describe(what, sizeof what, &app->model, app->row, col, before, v);
		return edited(app, what);
	}
	case TUI_IN_OPEN:
		if (text[0] == '\0') {
			in->active = 0;
			return TUI_REDRAW;
		}
		in->active = 0;
		if (tui_app_model_modified(app)) {   /* the seat stays open with another model */
			tui_ask_question(app, TUI_ASK_OPEN, text,
				"Open %.200s and lose the unsaved edits?  y: open  n: stay  s: save first",
				text);
			return TUI_REDRAW;
		}
		return open_model(app, text);
	case TUI_IN_SEAT:
		return tui_seat_accept(app, text);
	case TUI_IN_SAVE:
		if (text[0] == '\0') {
			snprintf(in->error, sizeof in->error, "type a file name");
			return TUI_REDRAW;
		}
		in->active = 0;
		/* the file the model was opened from (or last saved to) is replaced without asking */
		if (tl_file_same(text, app->model.path))
			return save_to(app, text, 1);
		if (tl_file_exists(text)) {
			tui_ask_question(app, TUI_ASK_OVERWRITE, text, "%.300s exists.  Replace it?  y: replace  n: keep it", text);
			return TUI_REDRAW;
		}
		return save_to(app, text, 0);
	case TUI_IN_SAVE_SEAT:
		if (text[0] == '\0') {
			snprintf(in->error, sizeof in->error, "type a file name");
			return TUI_REDRAW;
		}
		in->active = 0;
		/* the seat's own file (not a lesson's seat: that is saved to a file of the student's) */
		if (!(tui_course_active(app) && app->course.has_seat) &&
		    tl_file_same(text, app->seat.path))
			return seat_save_to(app, text, 1);
		if (tl_file_exists(text)) {
			tui_ask_question(app, TUI_ASK_OVERWRITE_SEAT, text,
				"%.300s exists.  Replace it with the seat?  y: replace  n: keep it", text);
			return TUI_REDRAW;
		}
		return seat_save_to(app, text, 0);
	case TUI_IN_SWEEP_CSV:
		return tui_sweep_accept_csv(app, text);
	}
	in->active = 0;
	return TUI_REDRAW;
}

/* "save first" given up: what was asked is not done. */
static void
save_abandoned(tui_app *app)
{
	if (!app->after_save.active)
		return;
	app->after_save.active = 0;
	tui_app_message(app, TUI_R_WARN, "not saved: nothing else done (the edits are still here)");
}

unsigned
tui_act_in_cancel(tui_app *app, int key)
{
	(void)key;
	app->in.active = 0;
	if (app->in.purpose == TUI_IN_SAVE || app->in.purpose == TUI_IN_SAVE_SEAT)
		save_abandoned(app);
	return TUI_REDRAW;
}

/* Byte length of the UTF-8 character ending at offset at (>= 1). */
static int
char_before(const tui_input *in, int at)
{
	int n = 1;
	while (at - n > 0 && ((unsigned char)in->buf[at - n] & 0xc0) == 0x80)
		n++;
	return n;
}

static int
char_at(const tui_input *in, int at)
{
	int n = 1;
	while (at + n < in->len && ((unsigned char)in->buf[at + n] & 0xc0) == 0x80)
		n++;
	return n;
}

unsigned
tui_act_in_edit(tui_app *app, int key)
{
	tui_input *in = &app->in;
	int n;

	in->error[0] = '\0';
	switch (key) {
	case KEY_BACKSPACE: case 127: case CTRL('h'):
		if (in->cur == 0)
			break;
		n = char_before(in, in->cur);
		memmove(in->buf + in->cur - n, in->buf + in->cur, (size_t)(in->len - in->cur + 1));
		in->cur -= n;
		in->len -= n;
		break;
	case KEY_DC:
		if (in->cur >= in->len)
			break;
		n = char_at(in, in->cur);
		memmove(in->buf + in->cur, in->buf + in->cur + n, (size_t)(in->len - in->cur - n + 1));
		in->len -= n;
		break;
	case KEY_LEFT:
		if (in->cur > 0)
			in->cur -= char_before(in, in->cur);
		break;
	case KEY_RIGHT:
		if (in->cur < in->len)
			in->cur += char_at(in, in->cur);
		break;
	case KEY_HOME: case CTRL('a'):
		in->cur = 0;
		break;
	case KEY_END: case CTRL('e'):
		in->cur = in->len;
		break;
	case CTRL('u'):
		in->buf[0] = '\0';
		in->len = in->cur = 0;
		break;
	}
	return TUI_REDRAW;
}

unsigned
tui_act_in_insert(tui_app *app, int key)
{
	tui_input *in = &app->in;

	if (key < 0x20 || key > 0xff || key == 0x7f || in->len + 1 >= TUI_INPUT_MAX)
		return 0;
	memmove(in->buf + in->cur + 1, in->buf + in->cur, (size_t)(in->len - in->cur + 1));
	in->buf[in->cur++] = (char)key;
	in->len++;
	in->error[0] = '\0';
	return TUI_REDRAW;
}

/* ---- questions ------------------------------------------------------------------------ */

unsigned
tui_act_yes(tui_app *app, int key)
{
	tui_ask *q = &app->ask;
	char arg[TL_PATH_MAX];

	(void)key;
	q->active = 0;
	snprintf(arg, sizeof arg, "%s", q->arg);
	return asked(app, q->purpose, arg);
}

/* s to a question that offers it (keys.c: TUI_CTX_ASK_SAVE): save, then carry on with what was asked */
unsigned
tui_act_save_first(tui_app *app, int key)
{
	tui_ask *q = &app->ask;

	(void)key;
	q->active = 0;
	app->after_save.active = 1;
	app->after_save.purpose = q->purpose;
	snprintf(app->after_save.arg, sizeof app->after_save.arg, "%s", q->arg);
	return carry_on(app);
}

/* Do what a question asked (its "yes"). */
static unsigned
asked(tui_app *app, tui_ask_purpose purpose, const char *arg)
{
	switch (purpose) {
	case TUI_ASK_QUIT:
		return TUI_QUIT;
	case TUI_ASK_OVERWRITE:
		return save_to(app, arg, 1);
	case TUI_ASK_OVERWRITE_SEAT:
		return seat_save_to(app, arg, 1);
	case TUI_ASK_OVERWRITE_SWEEP:
		return tui_sweep_save_csv(app, arg, 1);
	case TUI_ASK_OPEN:
		return open_model(app, arg);
	case TUI_ASK_LESSON: {
		tl_error err;
		if (tui_course_open(app, arg, &err) != TL_OK)
			tui_app_message(app, TUI_R_ERROR, "lesson not opened: %s", err.text);
		return TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
	}
	case TUI_ASK_LEAVE:
		return tui_course_leave(app);
	case TUI_ASK_RECOVER: {
		static tl_model rec, orig;   /* 16 kB each: not on the stack */
		char origin[TL_PATH_MAX], when[64], lesson[TL_PATH_MAX];
		tl_error err;
		int task;
		if (tui_course_recovery_lesson(arg, lesson, sizeof lesson, &task)) {
			/* a lesson's edits: back into the lesson, in the same task */
			if (tui_course_recover(app, arg, &err) != TL_OK) {
				tui_app_message(app, TUI_R_ERROR, "recovery file not loaded: %s",
						err.text);
				return TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
			}
			tui_recovery_remove();
			tui_app_message(app, TUI_R_WARN, "recovered the unsaved work of lesson %s, task %d",
					app->course.name, app->course.task + 1);
			return TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
		}
		if (tui_recovery_read(arg, &rec, origin, sizeof origin, when, sizeof when, &err) !=
		    TL_OK) {
			tui_app_message(app, TUI_R_ERROR, "recovery file not loaded: %s", err.text);
			return TUI_REDRAW;
		}
		/* the file the edits started from, for reset and "modified" */
		if (!(origin[0] && tui_model_open(origin, &orig, &err) == TL_OK))
			orig = rec;
		tui_app_take(app, &rec, &orig);
		switch (tui_recovery_seat(app, arg, &err)) {
		case 1:
			tui_recovery_remove();
			tui_app_message(app, TUI_R_WARN,
					"recovered the unsaved edits of the seat and of %s (s saves the "
					"model; S, then s, the seat)",
					origin[0] ? origin : arg);
			break;
		case 0:
			tui_recovery_remove();
			tui_app_message(app, TUI_R_WARN, "recovered the unsaved edits of %s (s saves them)",
					origin[0] ? origin : arg);
			break;
		default:   /* the model's edits are back; the file stays for the seat's */
			tui_app_message(app, TUI_R_ERROR,
					"recovered the model's edits; the seat's not: %s (the recovery "
					"file is kept)", err.text);
			break;
		}
		return TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
	}
	}
	return TUI_REDRAW;
}

unsigned
tui_act_no(tui_app *app, int key)
{
	tui_ask *q = &app->ask;

	q->active = 0;
	if (q->purpose == TUI_ASK_OVERWRITE || q->purpose == TUI_ASK_OVERWRITE_SEAT)
		save_abandoned(app);
	if (q->purpose == TUI_ASK_RECOVER) {
		if (key == 'n' || key == 'N') {
			tui_recovery_remove();
			tui_app_message(app, TUI_R_PLAIN, "recovery file deleted");
		} else {
			tui_app_message(app, TUI_R_PLAIN, "recovery file kept: %s", q->arg);
		}
	}
	return TUI_REDRAW;
}
