/*
 * actions_files.c - the key handlers of files and leaving (open, save, the
 * seat's save, quit), of the input line (typing, accept, cancel) and of the
 * questions (yes, no, save first) (actions.h; the other handlers: actions.c).
 */
#include "config.h"
#include "actions.h"
#include "figjob.h"
#include "files.h"
#include "view.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/seat_write.h"
#include "../plot/canvas.h"
#include "../plot/linfig.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CTRL(c) ((c) & 0x1f)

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
	tui_input_start(app, TUI_IN_OPEN, "Open model:", "");
	return TUI_REDRAW;
}

unsigned
tui_act_save(tui_app *app, int key)
{
	char def[TL_PATH_MAX];

	(void)key;
	/* a lesson's model is not the student's file: a name of its own in the current
	 * directory; nor is a shipped model (every user's default): its name, here */
	if (tui_course_active(app))
		snprintf(def, sizeof def, "%s-model.ini", app->course.name);
	else if (app->model.path[0] && tl_data_is_shipped(app->model.path))
		snprintf(def, sizeof def, "%s", tl_file_base_name(app->model.path));
	else if (app->model.path[0])
		snprintf(def, sizeof def, "%s", app->model.path);
	else
		snprintf(def, sizeof def, "model.ini");
	tui_input_start(app, TUI_IN_SAVE, "Save to:", def);
	return TUI_REDRAW;
}

unsigned
tui_act_save_seat(tui_app *app, int key)
{
	char def[TL_PATH_MAX];

	(void)key;
	if (!app->have_seat) {
		tui_app_message(app, TUI_R_ERROR, "no seat to save");
		return TUI_REDRAW;
	}
	if (tui_course_active(app) && app->course.has_seat)
		snprintf(def, sizeof def, "%s-seat.ini", app->course.name);
	else if (app->seat.path[0] && tl_data_is_shipped(app->seat.path))
		snprintf(def, sizeof def, "%s", tl_file_base_name(app->seat.path));
	else if (app->seat.path[0])
		snprintf(def, sizeof def, "%s", app->seat.path);
	else
		snprintf(def, sizeof def, "seat.ini");
	tui_input_start(app, TUI_IN_SAVE_SEAT, "Save the seat to:", def);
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

/*
 * The typed number of a value's entry: 1 with *v; 0 when there is none to
 * take -- an empty entry closes the line, a non-number says so under it.
 */
static int
entry_number(tui_input *in, const char *text, double *v)
{
	if (text[0] == '\0') {
		in->active = 0;
		return 0;
	}
	if (tl_parse_real(text, v) != 0) {
		snprintf(in->error, sizeof in->error, "'%.40s' is not a number", text);
		return 0;
	}
	return 1;
}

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
	/* a file name's ~/ is the home directory, as a shell would read it */
	if ((in->purpose == TUI_IN_OPEN || in->purpose == TUI_IN_SAVE ||
	     in->purpose == TUI_IN_SAVE_SEAT || in->purpose == TUI_IN_SWEEP_CSV) &&
	    strncmp(text, "~/", 2) == 0) {
		const char *home = getenv("HOME");
		char full[TUI_INPUT_MAX];
		if (home && home[0] == '/' &&
		    (size_t)snprintf(full, sizeof full, "%s%s", home, text + 1) < sizeof full)
			snprintf(text, sizeof text, "%s", full);
	}
	switch (in->purpose) {
	case TUI_IN_VALUE: {
		const tui_column *col = &app->cols[app->col];
		double v, before = tui_column_value(col, &app->model.seg[app->row]);
		char what[TUI_WHAT_MAX];
		tl_error err;
		if (!entry_number(in, text, &v))
			return TUI_REDRAW;
		if (tui_edit_set(&app->model, app->row, col, v, &err) != TL_OK) {
			snprintf(in->error, sizeof in->error, "%s", err.text);
			return TUI_REDRAW;
		}
		in->active = 0;
		tui_edit_describe(what, sizeof what, &app->model, app->row, col, before, v);
		return tui_edited(app, what);
	}
	case TUI_IN_GRAVITY: {
		double v, before = app->model.gravity;
		char what[TUI_WHAT_MAX];
		tl_error err;
		if (!entry_number(in, text, &v))
			return TUI_REDRAW;
		if (tui_edit_gravity_value(&app->model, v, &err) != TL_OK) {
			snprintf(in->error, sizeof in->error, "%s", err.text);
			return TUI_REDRAW;
		}
		in->active = 0;
		snprintf(what, sizeof what, "gravity %.4g -> %.4g m/s^2%s", before, v,
			 v > 0.0 || before == 0.0 ? "" : " (off)");
		return tui_edited(app, what);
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
		/* a shipped file is every user's default: asked, even when it was opened */
		if (tl_data_is_shipped(text)) {
			tui_ask_question(app, TUI_ASK_OVERWRITE, text,
				"%.300s is shipped data, every user's default.  Replace it?  y: replace  "
				"n: keep it", text);
			return TUI_REDRAW;
		}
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
		if (tl_data_is_shipped(text)) {
			tui_ask_question(app, TUI_ASK_OVERWRITE_SEAT, text,
				"%.300s is shipped data, every user's default.  Replace it with the "
				"seat?  y: replace  n: keep it", text);
			return TUI_REDRAW;
		}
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
