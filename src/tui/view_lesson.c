/*
 * view_lesson.c - the lessons menu (number and title of every lesson the
 * lessons directory holds, tl_lesson_list, and the selected one's learning
 * objectives where there is room) and, with a lesson open, its
 * two panels (course.h): the task panel (task number, its state - open,
 * met, rule broken - the goals as the last check found them, the change
 * rule, the hint a wrong try brought) and the text panel (the lesson's
 * text and the task's, filled from the live model, scrolled).
 */
#include "config.h"
#include "view.h"

#include <stdio.h>
#include <string.h>

/* ---- the menu ----------------------------------------------------------------- */

void
tui_view_lessons(tui_app *app)
{
	const tui_rect *r = &app->lay.body;
	static const char footer[] =
		"Enter opens the lesson with its own model; X leaves it and opens again the model "
		"file you had.  Each task is checked live as you edit; c checks your answer and "
		"brings a hint, A shows the solution.";
	tui_course *c = &app->course;
	attr_t head = tui_attr(TUI_R_HEADER), dim = tui_attr(TUI_R_DIM);
	/* the footer whole, at the panel's bottom; the list gets the rest */
	int nfoot = tui_wrap(footer, r->w - 2, NULL, 0, 0, 0);
	int rows = r->h - 3 - nfoot, y;

	tui_putf(r, 0, 1, head, "Lessons%s%s", c->dir[0] ? " in " : "", c->dir);
	if (c->menu_error[0]) {
		tui_wrap(c->menu_error, r->w - 2, r, 2, 1, tui_attr(TUI_R_ERROR));
		return;
	}
	if (rows < 1)
		rows = 1;
	if (c->menu_sel < c->menu_top)
		c->menu_top = c->menu_sel;
	if (c->menu_sel >= c->menu_top + rows)
		c->menu_top = c->menu_sel - rows + 1;
	for (y = 0; y < rows && c->menu_top + y < c->nentries; y++) {
		int i = c->menu_top + y, sel = i == c->menu_sel, x = 0;
		const tl_lesson_entry *e = &c->entry[i];
		int open = c->l && strcmp(e->path, c->path) == 0;
		attr_t a = sel ? tui_attr(TUI_R_SELECT) : A_NORMAL;
		x += tui_put(r, 2 + y, x, sel ? tui_attr(TUI_R_CURSOR_ROW) : A_NORMAL,
			     sel ? tui_sym(app, TUI_SYM_MARK) : " ");
		if (e->number >= 0)
			x += tui_putf(r, 2 + y, x, a, "%3d  ", e->number);
		else
			x += tui_put(r, 2 + y, x, a, "     ");
		x += tui_putf(r, 2 + y, x, a, "%s", e->title[0] ? e->title : e->name);
		if (open)
			tui_put(r, 2 + y, x + 1, tui_attr(TUI_R_GOOD), "(open)");
	}
	/* the selected lesson's learning objectives under the list, the items that fit */
	if (c->menu_sel >= 0 && c->menu_sel < c->nentries && c->entry[c->menu_sel].objectives[0]) {
		const char *o = c->entry[c->menu_sel].objectives;
		int row = 2 + y + 1, end = r->h - nfoot - 1, wo = r->w - 6;
		if (row + 1 < end && wo > 10) {
			tui_put(r, row++, 1, head, "Learning objectives:");
			while (*o) {
				char item[TL_OBJECTIVE_MAX];
				const char *e = strchr(o, '\n');
				size_t n = e ? (size_t)(e - o) : strlen(o);
				if (n >= sizeof item)
					n = sizeof item - 1;
				memcpy(item, o, n);
				item[n] = '\0';
				int lines = tui_wrap(item, wo, NULL, 0, 0, 0);
				if (row + lines > end)
					break;
				tui_put(r, row, 2, A_NORMAL, "-");
				row += tui_wrap(item, wo, r, row, 4, A_NORMAL);
				o += n + (e != NULL);
			}
		}
	}
	tui_wrap(footer, r->w - 2, r, r->h - nfoot, 1, dim);
}

/* ---- the task panel --------------------------------------------------------------- */

/* One line of the check's feedback, coloured by its verdict. */
static tui_role
feedback_role(const char *line)
{
	if (strncmp(line, "ok:", 3) == 0)
		return TUI_R_GOOD;
	if (strncmp(line, "no:", 3) == 0)
		return TUI_R_PLAIN;
	if (strncmp(line, "??", 2) == 0)
		return TUI_R_WARN;
	return TUI_R_ERROR;   /* the change rule's line */
}

/*
 * The line of text at p into buf, cut to size - 1 bytes (the rest of a
 * longer line comes as the next one); returns where the next line starts.
 */
static const char *
take_line(const char *p, char *buf, size_t size)
{
	const char *e = strchr(p, '\n');
	size_t n = e ? (size_t)(e - p) : strlen(p);

	if (n >= size)
		n = size - 1;
	memcpy(buf, p, n);
	buf[n] = '\0';
	p += n;
	return *p == '\n' ? p + 1 : p;
}

void
tui_view_lesson_task(tui_app *app)
{
	const tui_rect *r = &app->lay.ltask;
	tui_course *c = &app->course;
	const tl_task_result *res = &c->res;
	const char *change;
	int w = r->w - 2, y = 0, x, nhint = 0;
	char line[TL_ERROR_MAX + 64];
	int show_hint = c->hint_text && res->state != TL_TASK_MET;
	tui_rect top = *r;   /* what comes before the hint */

	if (r->h <= 0 || r->w <= 0 || c->l == NULL)
		return;
	/*
	 * The hint asked for is shown whole: on a short panel the lines before
	 * it (the title, the goals, the rule) give way to it, never the hint.
	 */
	if (show_hint) {
		for (const char *p = c->hint_text; *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : "")
			nhint++;
		if (top.h - nhint < 1)
			top.h = 1;
		else
			top.h -= nhint;
	}
	change = tl_lesson_task_change(c->l, c->task);
	x = tui_putf(r, y, 1, tui_attr(TUI_R_HEADER), "Task %d of %d ", c->task + 1,
		     tl_lesson_ntasks(c->l));
	if (c->dirty)
		tui_put(r, y, 1 + x, tui_attr(TUI_R_WARN),
			c->slow ? "updating (the impact runs)..." : "updating...");
	else
		tui_putf(r, y, 1 + x, tui_attr(tui_course_state_role(res->state)) | A_REVERSE, " %s ",
			 tui_course_state_name(res->state));
	y++;
	if (c->title && y < top.h)
		y += tui_wrap(c->title, w, &top, y, 1, A_BOLD);
	/* the goals as the last check found them */
	for (const char *p = res->feedback; *p && y < top.h;) {
		p = take_line(p, line, sizeof line);
		y += tui_wrap(line, w, &top, y, 1, tui_attr(feedback_role(line)));
	}
	if (res->prediction[0] && y < top.h) {
		/*
		 * A prediction too long for the rows left (the rule and the tries
		 * keep theirs) gives way: an open question is named in one line,
		 * or not at all; the text panel shows it whole under the task's
		 * text.
		 */
		int after = (change[0] != 0) + (res->tries > 0 && res->state != TL_TASK_MET);
		snprintf(line, sizeof line, "%s%s", res->prediction, res->predicted ? "" : "  (p)");
		if (y + tui_wrap(line, w, NULL, 0, 0, 0) + after > top.h)
			snprintf(line, sizeof line, "%s", res->predicted ? "" : "(p) predict first: see text");
		if (line[0] && y + 1 + after <= top.h)
			y += tui_wrap(line, w, &top, y, 1, tui_attr(tui_course_prediction_role(res)));
	}
	if (change[0] && y < top.h) {
		snprintf(line, sizeof line, "change only: %s", change);
		y += tui_wrap(line, w, &top, y, 1, tui_attr(TUI_R_DIM));
	}
	if (res->tries > 0 && res->state != TL_TASK_MET && y < top.h)
		y += tui_putf(&top, y, 1, tui_attr(TUI_R_DIM), "wrong tries: %d", res->tries) > 0;
	if (y > top.h)
		y = top.h;
	if (show_hint && y < r->h) {
		char hint[TL_ERROR_MAX * 2];
		const char *p = c->hint_text;
		x = tui_putf(r, y, 1, tui_attr(TUI_R_WARN) | A_BOLD, "Hint %d: ", c->hint + 1);
		/* the hint is laid out already (narrower by its label): its lines after the label */
		while (*p && y < r->h) {
			p = take_line(p, hint, sizeof hint);
			tui_put(r, y, 1 + x, tui_attr(TUI_R_WARN), hint);
			y++;
		}
	}
	if (res->state == TL_TASK_MET && y < r->h)
		tui_wrap(c->task + 1 < tl_lesson_ntasks(c->l) ? "] next task" : "the last task is met",
			 w, r, y, 1, tui_attr(TUI_R_GOOD));
	else if (res->state != TL_TASK_MET && y < r->h)
		tui_wrap("c check  A show me", w, r, y, 1, tui_attr(TUI_R_DIM));
}

/* ---- the text panel ------------------------------------------------------------------ */

void
tui_view_lesson_text(tui_app *app)
{
	const tui_rect *r = &app->lay.ltext;
	tui_course *c = &app->course;
	char buf[1024];

	if (r->h <= 0 || r->w <= 0 || c->l == NULL)
		return;
	if (c->doc.s == NULL || c->nlines == 0) {
		tui_put(r, 0, 1, tui_attr(TUI_R_DIM), "the lesson's text comes with the first check...");
		return;
	}
	if (c->top > c->nlines - r->h)
		c->top = c->nlines - r->h;
	if (c->top < 0)
		c->top = 0;
	for (int y = 0; y < r->h && c->top + y < c->nlines; y++) {
		const tui_course_line *ln = &c->line[c->top + y];
		size_t n = (size_t)ln->len < sizeof buf - 1 ? (size_t)ln->len : sizeof buf - 1;
		memcpy(buf, c->doc.s + ln->off, n);
		buf[n] = '\0';
		/*
		 * paragraphs are wrapped to the panel; a preformatted line (an
		 * equation, a table) wider than it is cut with the ellipsis, so a
		 * formula never shows cut short as if whole (the last column is the
		 * scroll marks')
		 */
		tui_put_cut(r, y, 1, tui_attr(ln->role) | (ln->bold ? A_BOLD : 0), buf, r->w - 2,
			    tui_sym(app, TUI_SYM_MORE));
	}
	/* more above or below: a mark in the last column */
	if (c->top > 0)
		tui_put(r, 0, r->w - 1, tui_attr(TUI_R_DIM), app->utf8 ? "\xe2\x96\xb2" : "^");
	if (c->top + r->h < c->nlines)
		tui_put(r, r->h - 1, r->w - 1, tui_attr(TUI_R_DIM), app->utf8 ? "\xe2\x96\xbc" : "v");
}
