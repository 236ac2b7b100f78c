/*
 * view_params.c - the parameter table: one row per segment (its lower
 * joint's k, c and lock, its own m and J, and on wider screens the core's
 * other editable parameters; edit.h), the selected cell, values changed since
 * the file, and the edit line under the table: the selected parameter's
 * value, unit, bounds and help from the core table, or the value being
 * typed with the reason it was refused; the parameter by its canonical name
 * (core/paramref.h: T6.stiffness, the name lessons and sweep --vary read).
 */
#include "config.h"
#include "view.h"
#include "../core/paramref.h"

#include <stdio.h>
#include <string.h>

/* Widths (cells) of the parts of a row. */
#define MARK_W 1
#define VALUE_W_MIN 6
#define VALUE_W_MAX 9
#define LOCK_W 4

typedef struct widths {
	int joint, seg, value;
} widths;

static int
column_width(const tui_column *c, const widths *w)
{
	return c->p->type == TL_PT_BOOL ? LOCK_W : w->value;
}

/* Width of the row without the segment name, for the first n columns. */
static int
fixed_width(const tui_app *app, const widths *w, int n)
{
	int fixed = MARK_W + w->joint + 1;

	for (int c = 0; c < n; c++)
		fixed += 1 + column_width(&app->cols[c], w);
	return fixed;
}

/*
 * Widths for a table total cells wide, and how many columns it shows: the
 * main ones always (values narrowed, then names cut, to fit), further
 * editable parameters while they fit beside the full names.
 */
static int
choose_widths(const tui_app *app, int total, widths *w)
{
	const tl_model *m = &app->model;
	int shown = app->ncols < app->ncols_required ? app->ncols : app->ncols_required;

	w->joint = 3;
	w->seg = 7;
	for (int s = 0; s < m->nseg; s++) {
		int j = (int)strlen(m->seg[s].joint), g = (int)strlen(m->seg[s].name);
		if (j > w->joint)
			w->joint = j;
		if (g > w->seg)
			w->seg = g;
	}
	if (w->joint > 6)
		w->joint = 6;
	for (w->value = VALUE_W_MAX; w->value > VALUE_W_MIN; w->value--)
		if (fixed_width(app, w, shown) + w->seg <= total)
			break;
	while (shown < app->ncols &&
	       fixed_width(app, w, shown + 1) + w->seg <= total)
		shown++;
	if (fixed_width(app, w, shown) + w->seg > total)
		w->seg = total - fixed_width(app, w, shown);
	if (w->seg < 4)
		w->seg = 4;
	return shown;
}

/* A bound in the man page's spelling: %g without the exponent's sign and zeros (1e+09 -> 1e9). */
static void
bound_text(double v, char out[32])
{
	char buf[24], *e;   /* %g of a double: 13 characters at most */

	snprintf(buf, sizeof buf, "%g", v);
	e = strchr(buf, 'e');
	if (e == NULL) {
		snprintf(out, 32, "%s", buf);
		return;
	}
	{
		const char *d = e + 1;
		int neg = *d == '-';
		if (*d == '+' || *d == '-')
			d++;
		while (*d == '0' && d[1] != '\0')
			d++;
		*e = '\0';
		snprintf(out, 32, "%se%s%s", buf, neg ? "-" : "", d);
	}
}

/* The edit line: the selected parameter, or the value being typed. */
static void
edit_line(tui_app *app, const tui_rect *r, int row)
{
	const tui_column *c = &app->cols[app->col];
	const tl_segment *s = &app->model.seg[app->row];
	const tl_param *p = c->p;
	tl_paramref ref = tl_paramref_of_model(app->row, p);
	char name[3 * TL_NAME_MAX];   /* the canonical name, as lessons and sweep write it */
	attr_t dim = tui_attr(TUI_R_DIM);
	int x = 0;

	tl_paramref_name(&ref, &app->model, NULL, name, sizeof name);

	if (app->in.active && app->in.purpose == TUI_IN_VALUE) {
		const tui_input *in = &app->in;
		attr_t ia = tui_attr(TUI_R_INPUT);
		char shown[TUI_INPUT_MAX + 8];
		x += tui_putf(r, row, 0, tui_attr(TUI_R_CURSOR_ROW), "%s%s%s%s = ", name,
			      p->unit[0] ? " [" : "", p->unit, p->unit[0] ? "]" : "");
		snprintf(shown, sizeof shown, "%.*s", in->cur, in->buf);
		x += tui_put(r, row, x, ia, shown);
		{
			char here[8] = " ";
			if (in->cur < in->len) {
				here[0] = in->buf[in->cur];
				here[1] = '\0';
			}
			x += tui_put(r, row, x, ia ^ A_REVERSE, here);
		}
		if (in->cur + 1 < in->len)
			x += tui_put(r, row, x, ia, in->buf + in->cur + 1);
		x += 1;
		if (in->error[0])
			tui_put(r, row, x, tui_attr(TUI_R_ERROR), in->error);
		else
			tui_put(r, row, x, dim, "Enter sets, Esc cancels");
		return;
	}
	if (p->type == TL_PT_BOOL) {
		int allows = tui_course_allows(app, app->row, p);
		x += tui_putf(r, row, 0, A_NORMAL, "%s = %s", name,
			      tui_column_value(c, s) != 0 ? "yes" : "no");
		if (allows >= 0)
			x += tui_put(r, row, x, tui_attr(allows ? TUI_R_GOOD : TUI_R_DIM),
				     allows ? " [task: yours]" : " [task: keep]");
		x += tui_put(r, row, x, A_NORMAL, ": ");
		tui_putf(r, row, x, dim, "%s (Space toggles)", p->help);
		return;
	}
	x += tui_putf(r, row, 0, A_NORMAL, "%s = %.6g%s%s", name, tui_column_value(c, s),
		      p->unit[0] ? " " : "", p->unit);
	{
		/* in a lesson: whether the task lets this value change */
		int allows = tui_course_allows(app, app->row, p);
		if (allows >= 0)
			x += tui_put(r, row, x, tui_attr(allows ? TUI_R_GOOD : TUI_R_DIM),
				     allows ? " [task: yours]" : " [task: keep]");
	}
	{
		/* the bounds as torsolab-model(5) writes them ("0 to 1e9"), then the
		 * help, cut with the ellipsis where the line ends */
		char lo[32], hi[32], text[TL_ERROR_MAX];
		bound_text(p->min, lo);
		bound_text(p->max, hi);
		snprintf(text, sizeof text, "%s%s to %s: %s", (p->flags & TL_PF_MIN_OPEN) ? ">" : "",
			 lo, hi, p->help);
		tui_put_cut(r, row, x + 2, dim, text, r->w - x - 2, tui_sym(app, TUI_SYM_MORE));
	}
}

void
tui_view_params(tui_app *app)
{
	const tui_rect *r = &app->lay.params;
	const tl_model *m = &app->model;
	attr_t head = tui_attr(TUI_R_HEADER);
	int nrows = r->h - 2, x;
	widths w;

	if (r->h < 3 || m->nseg == 0)
		return;
	app->ncols_shown = choose_widths(app, r->w, &w);
	if (app->col >= app->ncols_shown)
		app->col = app->ncols_shown - 1;   /* the terminal got narrower */
	/* keep the selected row in view */
	if (app->row < app->params_top)
		app->params_top = app->row;
	if (app->row >= app->params_top + nrows)
		app->params_top = app->row - nrows + 1;
	if (app->params_top > m->nseg - nrows)
		app->params_top = m->nseg - nrows > 0 ? m->nseg - nrows : 0;

	x = MARK_W;
	x += tui_putf(r, 0, x, head, "%-*s ", w.joint, "jnt");
	x += tui_putf(r, 0, x, head, "%-*.*s", w.seg, w.seg, "segment");
	for (int c = 0; c < app->ncols_shown; c++) {
		int cw = column_width(&app->cols[c], &w);
		/* a header longer than its values ("back_depth") ends in the ellipsis, not cut */
		int hw = tui_cells(app->cols[c].sym);
		if (hw <= cw)
			x += tui_putf(r, 0, x, head, " %*s", cw, app->cols[c].sym);
		else {
			tui_put_cut(r, 0, x + 1, head, app->cols[c].sym, cw, tui_sym(app, TUI_SYM_MORE));
			x += 1 + cw;
		}
	}

	for (int i = 0; i < nrows && app->params_top + i < m->nseg; i++) {
		int s = app->params_top + i, sel = s == app->row;
		const tl_segment *seg = &m->seg[s];
		attr_t ra = sel ? tui_attr(TUI_R_CURSOR_ROW) : A_NORMAL;
		x = 0;
		x += tui_put(r, 1 + i, x, ra, sel ? tui_sym(app, TUI_SYM_MARK) : " ");
		x += tui_putf(r, 1 + i, x, ra, "%-*.*s ", w.joint, w.joint, seg->joint);
		x += tui_putf(r, 1 + i, x, ra, "%-*.*s", w.seg, w.seg, seg->name);
		for (int c = 0; c < app->ncols_shown; c++) {
			const tui_column *col = &app->cols[c];
			int cw = column_width(col, &w);
			double v = tui_column_value(col, seg);
			int changed = s < app->file.nseg &&
				      v != tui_column_value(col, &app->file.seg[s]);
			char num[32];
			attr_t a = ra;
			int allows;
			if (col->p->type == TL_PT_BOOL)
				snprintf(num, sizeof num, "%s", v != 0 ? "yes" : "no");
			else
				tui_fmt_num(num, sizeof num, v, cw);
			allows = tui_course_allows(app, s, col->p);
			if (changed)
				a = tui_attr(TUI_R_WARN);
			if (allows == 1)   /* the task lets this one change */
				a |= A_UNDERLINE | (changed ? 0 : tui_attr(TUI_R_GOOD));
			if (sel && c == app->col)
				a = tui_attr(TUI_R_SELECT) | (allows == 1 ? A_UNDERLINE : 0);
			x += tui_put(r, 1 + i, x, ra, " ");
			x += tui_putf(r, 1 + i, x, a, "%*s", cw, num);
		}
	}
	edit_line(app, r, r->h - 1);
}
