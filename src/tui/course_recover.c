/*
 * course_recover.c - a lesson in the recovery file (course.h): the header lines
 * that say which lesson, task and seat were open, and the lesson, its model
 * and seat values put back from them (the lesson itself: course.c).
 */
#include "config.h"
#include "course.h"
#include "actions.h"
#include "app.h"
#include "files.h"
#include "view.h"
#include "../lesson/expr.h"
#include "../core/paramref.h"
#include "../core/fileio.h"
#include "../core/strbuf.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RECOVERY_LESSON "; lesson = "
#define RECOVERY_TASK "; task = "
#define RECOVERY_START "; start = "
#define RECOVERY_SEAT "; seat = "
#define RECOVERY_START_SEAT "; start_seat = "
/* outside a lesson: the working seat's file and its values that differ from it */
#define RECOVERY_SEAT_FILE "; working_seat_file = "
#define RECOVERY_WORKING_SEAT "; working_seat = "

/* ---- recovery ------------------------------------------------------------------- */

static void
line_add(tl_strbuf *b, const char *tag, const char *name, double v)
{
	tl_strbuf_addf(b, "%s%s %.17g\n", tag, name, v);
}

/* Lines tag NAME VALUE for every parameter of `from` that differs in `to` (values of from). */
static void
model_diff(tl_strbuf *b, const char *tag, const tl_model *from, const tl_model *to)
{
	tl_paramref refs[TL_MAX_SEGMENTS * 32 + 64];
	int n = tl_paramref_list(from, NULL, refs, (int)(sizeof refs / sizeof refs[0]));
	char name[3 * TL_NAME_MAX];

	/* the model's keys and its segments' (the editable state; paramref.h names them) */
	for (int i = 0; i < n && i < (int)(sizeof refs / sizeof refs[0]); i++) {
		double a, z;
		if (refs[i].kind != TL_PREF_MODEL && refs[i].kind != TL_PREF_SEGMENT)
			continue;
		if (refs[i].kind == TL_PREF_SEGMENT && refs[i].index >= to->nseg)
			continue;
		a = tl_paramref_get(&refs[i], from, NULL, NULL);
		z = tl_paramref_get(&refs[i], to, NULL, NULL);
		if (a != z) {
			tl_paramref_name(&refs[i], from, NULL, name, sizeof name);
			line_add(b, tag, name, a);
		}
	}
}

static void
seat_diff(tl_strbuf *b, const char *tag, const tl_seat *from, const tl_seat *to)
{
	tui_seat_row rows[TUI_SEAT_MAX_ROWS];
	int n = tui_seat_rows(from, rows, TUI_SEAT_MAX_ROWS);
	char name[3 * TL_NAME_MAX];

	for (int i = 0; i < n; i++) {
		double a = tl_expr_seat_value(from, rows[i].zone, rows[i].p);
		if (a != tl_expr_seat_value(to, rows[i].zone, rows[i].p)) {
			tui_seat_row_name(from, &rows[i], name, sizeof name);
			line_add(b, tag, name, a);
		}
	}
}

char *
tui_course_recovery_header(const tui_app *app, const char **origin)
{
	const tui_course *c = &app->course;
	tl_strbuf b = { 0 };

	*origin = NULL;
	if (c->l == NULL) {
		/* the working seat's unsaved edits, beside the model's */
		if (!tui_app_seat_modified(app))
			return NULL;
		tl_strbuf_addf(&b, RECOVERY_SEAT_FILE "%s\n", app->seat.path);
		seat_diff(&b, RECOVERY_WORKING_SEAT, &app->seat, &app->seat_file);
		return tl_strbuf_take(&b);
	}
	*origin = tl_lesson_model_path(c->l);
	tl_strbuf_addf(&b, RECOVERY_LESSON "%s\n" RECOVERY_TASK "%d\n", c->path, c->task + 1);
	/* the task began from `pre`: its values where the model differs now */
	model_diff(&b, RECOVERY_START, &c->pre, &app->model);
	if (c->has_seat) {
		tl_seat origin_seat;
		/* the lesson's own seat is the run's at its start: what the edits differ from */
		origin_seat = c->seat0;
		seat_diff(&b, RECOVERY_SEAT, &app->seat, &origin_seat);
		seat_diff(&b, RECOVERY_START_SEAT, &c->pre_seat, &app->seat);
	}
	return tl_strbuf_take(&b);
}

/* Walk the leading comment block of text: each line with tag, its value (cut at the line's end). */
typedef void (*tag_fn)(void *ctx, const char *value);

static void
each_tag(const char *text, const char *tag, tag_fn fn, void *ctx)
{
	size_t tl = strlen(tag);

	for (const char *p = text; p && *p == ';';) {
		const char *e = strchr(p, '\n');
		size_t n = e ? (size_t)(e - p) : strlen(p);
		if (n > tl && strncmp(p, tag, tl) == 0) {
			char v[TL_PATH_MAX];
			size_t k = n - tl < sizeof v - 1 ? n - tl : sizeof v - 1;
			memcpy(v, p + tl, k);
			v[k] = '\0';
			fn(ctx, v);
		}
		p = e ? e + 1 : NULL;
	}
}

struct first_ctx {
	char *out;
	size_t size;
	int found;
};

static void
first_value(void *ctx, const char *v)
{
	struct first_ctx *f = ctx;
	if (!f->found)
		snprintf(f->out, f->size, "%s", v);
	f->found = 1;
}

int
tui_course_recovery_lesson(const char *path, char *lesson, size_t size, int *task)
{
	char *text, tbuf[32];
	size_t len;
	tl_error err;
	struct first_ctx f = { lesson, size, 0 }, g = { tbuf, sizeof tbuf, 0 };

	if (tl_file_read_regular(path, &text, &len, &err) != TL_OK)
		return 0;
	each_tag(text, RECOVERY_LESSON, first_value, &f);
	each_tag(text, RECOVERY_TASK, first_value, &g);
	free(text);
	*task = g.found ? atoi(tbuf) : 1;
	return f.found && lesson[0];
}

/* "NAME VALUE" of a start/seat line, split. */
static int
split_value(const char *v, char *name, size_t size, double *x)
{
	const char *sp = strrchr(v, ' ');
	size_t n;

	if (sp == NULL || tl_parse_real(sp + 1, x) != 0)
		return -1;
	n = (size_t)(sp - v);
	if (n >= size)
		return -1;
	memcpy(name, v, n);
	name[n] = '\0';
	return 0;
}

/*
 * One recorded value (NAME VALUE, the names model_diff and seat_diff wrote)
 * set on the model or the seat of ctx, read by the one parser of names
 * (paramref.h): a model context takes the model's and its segments' names,
 * a seat context the seat.* ones; anything else counts as bad.
 */
struct value_ctx {
	tl_model *m;
	tl_seat *s;
	int bad;
};

static void
set_value(void *ctx, const char *v)
{
	struct value_ctx *vc = ctx;
	char name[3 * TL_NAME_MAX];
	tl_paramref ref;
	double x;
	int ok;

	ok = split_value(v, name, sizeof name, &x) == 0 &&
	     (vc->m != NULL || strncmp(name, "seat.", 5) == 0) &&
	     tl_paramref_parse(name, vc->m, vc->s, &ref, NULL) == TL_OK &&
	     (vc->m == NULL || ref.kind == TL_PREF_MODEL || ref.kind == TL_PREF_SEGMENT);
	if (!ok) {
		vc->bad++;
		return;
	}
	tl_paramref_set(&ref, vc->m, vc->s, NULL, x);
}

int
tui_recovery_seat(tui_app *app, const char *path, tl_error *err)
{
	static tl_seat file;   /* not on the stack */
	char *text, seat_path[TL_PATH_MAX];
	struct first_ctx f = { seat_path, sizeof seat_path, 0 };
	size_t len;

	if (tl_file_read_regular(path, &text, &len, err) != TL_OK)
		return -1;
	each_tag(text, RECOVERY_SEAT_FILE, first_value, &f);
	if (!f.found || seat_path[0] == '\0') {
		free(text);
		return 0;
	}
	if (tl_seat_read(seat_path, &file, err) != TL_OK) {
		free(text);
		return -1;
	}
	{
		struct value_ctx cur = { NULL, &app->seat, 0 };
		app->seat = file;
		each_tag(text, RECOVERY_WORKING_SEAT, set_value, &cur);
		free(text);
		if (cur.bad) {
			app->seat = app->seat_file;
			tl_error_set(err, TL_ERR_INVALID, "%s: %d seat values it names are not %s's",
				     path, cur.bad, seat_path);
			return -1;
		}
	}
	app->seat_file = file;
	app->have_seat = 1;
	tui_history_attach_seat(&app->hist, &app->seat);
	return 1;
}

tl_status
tui_course_recover(tui_app *app, const char *path, tl_error *err)
{
	static tl_model rec, pre;   /* not on the stack */
	tui_course *c = &app->course;
	char lesson[TL_PATH_MAX], origin[TL_PATH_MAX], when[64], *text;
	size_t len;
	int task;
	tl_status st;

	if (!tui_course_recovery_lesson(path, lesson, sizeof lesson, &task))
		return tl_error_set(err, TL_ERR_INVALID, "%s: names no lesson", path);
	st = tui_recovery_read(path, &rec, origin, sizeof origin, when, sizeof when, err);
	if (st != TL_OK)
		return st;
	st = tl_file_read_regular(path, &text, &len, err);
	if (st != TL_OK)
		return st;
	st = tui_course_open(app, lesson, err);
	if (st != TL_OK) {
		free(text);
		return st;
	}
	rec.path[0] = '\0';
	if (rec.nseg != app->model.nseg) {
		free(text);
		return tl_error_set(err, TL_ERR_INVALID,
				    "%s: its model has %d segments, the lesson's %d", path, rec.nseg,
				    app->model.nseg);
	}
	if (task < 1 || task > tl_lesson_ntasks(c->l))
		task = 1;
	{
		struct value_ctx mc = { &pre, NULL, 0 };
		struct value_ctx cur = { NULL, &app->seat, 0 }, start = { NULL, &c->pre_seat, 0 };
		tl_error e2;
		/* the task's starting state: the edits, less what changed since it began */
		pre = rec;
		each_tag(text, RECOVERY_START, set_value, &mc);
		if (c->has_seat) {
			each_tag(text, RECOVERY_SEAT, set_value, &cur);
			c->pre_seat = app->seat;
			each_tag(text, RECOVERY_START_SEAT, set_value, &start);
			tl_lesson_set_seat(c->run, &c->pre_seat);
		}
		c->pre = pre;
		if (tl_lesson_begin_task(c->run, task - 1, &pre, TL_GRAVITY_MODEL, &e2) != TL_OK) {
			free(text);
			return tl_error_set(err, TL_ERR_INVALID, "%s: task %d: %s", path, task,
					    e2.text);
		}
		if (c->has_seat)
			tl_lesson_set_seat(c->run, &app->seat);
	}
	free(text);
	c->task = task - 1;
	c->hint = -1;
	/* the task began from c->pre (task 1 from the lesson's start: kept); earlier ones: unknown */
	tui_state_get(&c->task_start[c->task], &c->pre);
	if (c->has_seat)
		c->task_start[c->task].nseat =
			tui_seat_values_get(&c->pre_seat, c->task_start[c->task].seat, TUI_SEAT_MAX_ROWS);
	c->task_begun[c->task] = 1;
	snprintf(rec.path, sizeof rec.path, "%s", "");
	app->model = rec;
	tui_history_record(&app->hist, &app->model, "the recovered edits");
	c->fresh = 1;
	c->scroll_task = 1;
	c->dirty = 1;
	app->pending |= TUI_RESIZE | TUI_RECOMPUTE | TUI_REDRAW;
	return TL_OK;
}
