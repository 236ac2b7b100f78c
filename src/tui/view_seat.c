/*
 * view_seat.c - the seat screen: the working seat's editable parameters
 * (seatedit.h: section, key, value in the seat file's unit, unit), those
 * changed since the seat file marked, in a lesson those the task lets
 * change underlined, and the selected parameter's bounds and help from the
 * core table; in a lesson the task's state on the last line, so a seat
 * study is checked live on this screen too.
 */
#include "config.h"
#include "view.h"
#include "../core/fileio.h"

#include <stdio.h>
#include <string.h>

#define SECTION_W 15
#define KEY_W 19
#define VALUE_W 11
#define UNIT_W 10

void
tui_view_seat(tui_app *app)
{
	const tui_rect *r = &app->lay.body;
	tui_seat_row rows[TUI_SEAT_MAX_ROWS];
	int n = tui_seat_rows(&app->seat, rows, TUI_SEAT_MAX_ROWS);
	int lesson = tui_course_active(app), nrows = r->h - 3 - lesson, y;
	attr_t head = tui_attr(TUI_R_HEADER), dim = tui_attr(TUI_R_DIM);

	if (!app->have_seat) {
		tui_put(r, 0, 1, tui_attr(TUI_R_ERROR), "no seat");
		return;
	}
	{
		/* the seat file's name, or the lesson's: `s` saves it (keys.c) */
		char line[sizeof app->seat.name + TL_PATH_MAX + 64];
		if (lesson && app->course.has_seat)
			snprintf(line, sizeof line, "The lesson's seat: %s", app->seat.name);
		else
			snprintf(line, sizeof line, "Seat %s: %s", tl_file_base_name(app->seat.path),
				 app->seat.name);
		tui_put_cut(r, 0, 1, head, line, r->w - 1, tui_sym(app, TUI_SYM_MORE));
	}
	tui_putf(r, 1, 1, head, "%-*s %-*s %*s %-*s", SECTION_W, "section", KEY_W, "key", VALUE_W,
		 "value", UNIT_W, "unit");
	if (nrows < 1)
		nrows = 1;
	if (app->seat_row >= n)
		app->seat_row = n - 1;
	if (app->seat_row < app->seat_top)
		app->seat_top = app->seat_row;
	if (app->seat_row >= app->seat_top + nrows)
		app->seat_top = app->seat_row - nrows + 1;
	for (y = 0; y < nrows && app->seat_top + y < n; y++) {
		int i = app->seat_top + y, sel = i == app->seat_row, allows, x = 0;
		const tui_seat_row *row = &rows[i];
		double v = tui_seat_value(&app->seat, row);
		int changed = v != tui_seat_value(&app->seat_file, row);
		attr_t ra = sel ? tui_attr(TUI_R_CURSOR_ROW) : A_NORMAL, va = ra;
		char num[32];
		allows = tui_course_allows_seat(app, row->zone, row->p);
		if (changed)
			va = tui_attr(TUI_R_WARN);
		if (allows == 1)
			va |= A_UNDERLINE | (changed ? 0 : tui_attr(TUI_R_GOOD));
		if (sel)
			va = tui_attr(TUI_R_SELECT) | (allows == 1 ? A_UNDERLINE : 0);
		if (row->p->type == TL_PT_BOOL)
			snprintf(num, sizeof num, "%s", v != 0 ? "yes" : "no");
		else
			tui_fmt_num(num, sizeof num, v, VALUE_W);
		x += tui_put(r, 2 + y, x, ra, sel ? tui_sym(app, TUI_SYM_MARK) : " ");
		x += tui_putf(r, 2 + y, x, ra, "%-*.*s %-*.*s ", SECTION_W, SECTION_W,
			      tui_seat_row_section(&app->seat, row), KEY_W, KEY_W, row->p->key);
		x += tui_putf(r, 2 + y, x, va, "%*s", VALUE_W, num);
		x += tui_putf(r, 2 + y, x, ra, " %-*.*s ", UNIT_W, UNIT_W, row->p->unit);
		tui_put_cut(r, 2 + y, x, dim, row->p->help, r->w - x, tui_sym(app, TUI_SYM_MORE));
	}
	/* the selected parameter: bounds and help, or the reason a typed value was refused */
	if (n > 0) {
		const tui_seat_row *row = &rows[app->seat_row];
		const tl_param *p = row->p;
		int ey = r->h - 1 - lesson, allows = tui_course_allows_seat(app, row->zone, p), x;
		char name[3 * TL_NAME_MAX];
		tui_seat_row_name(&app->seat, row, name, sizeof name);
		x = tui_putf(r, ey, 1, A_NORMAL, "%s = %.6g%s%s", name, tui_seat_value(&app->seat, row),
			     p->unit[0] ? " " : "", p->unit);
		if (allows >= 0)
			x += tui_put(r, ey, 1 + x, tui_attr(allows ? TUI_R_GOOD : TUI_R_DIM),
				     allows ? "  [the task lets you change it]" : "  [not this task's]");
		if (p->type == TL_PT_REAL)
			tui_putf(r, ey, 1 + x, dim, "  %s%g..%g", (p->flags & TL_PF_MIN_OPEN) ? ">" : "",
				 p->min, p->max);
	}
	if (lesson) {
		const tui_course *c = &app->course;
		char first[TL_ERROR_MAX];
		const char *nl = strchr(c->res.feedback, '\n');
		size_t len = nl ? (size_t)(nl - c->res.feedback) : strlen(c->res.feedback);
		int x;
		if (len >= sizeof first)
			len = sizeof first - 1;
		memcpy(first, c->res.feedback, len);
		first[len] = '\0';
		x = tui_putf(r, r->h - 1, 1, tui_attr(TUI_R_HEADER), "Task %d of %d ", c->task + 1,
			     tl_lesson_ntasks(c->l));
		if (c->dirty)
			x += tui_put(r, r->h - 1, 1 + x, tui_attr(TUI_R_WARN),
				     c->slow ? "updating (the impact runs)..." : "updating...");
		else
			x += tui_putf(r, r->h - 1, 1 + x,
				      tui_attr(tui_course_state_role(c->res.state)) | A_REVERSE, " %s ",
				      tui_course_state_name(c->res.state));
		if (!c->dirty)
			tui_putf(r, r->h - 1, 2 + x, A_NORMAL, "%s", first);
	}
}
