/*
 * view.c - drawing helpers, the title bar, the status line, the question
 * box and the "too small" screen (view.h); the loop (loop.c) puts a whole
 * screen together from them and the other views.
 */
#include "config.h"
#include "view.h"
#include "../core/fileio.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const sym_utf8[TUI_NSYMS] = {
	"\xce\xb6",          /* U+03B6 zeta */
	"\xe2\x88\x82",      /* U+2202 partial */
	"\xce\x94",          /* U+0394 Delta */
	"\xe2\x86\x92",      /* U+2192 arrow */
	"\xe2\x96\xb8",      /* U+25B8 small right triangle */
	"\xe2\x94\x82",      /* U+2502 light vertical */
	"\xe2\x96\x8f",      /* U+258F left one-eighth block */
	"\xc2\xb2",          /* U+00B2 superscript two */
	"\xe2\x80\xa6",      /* U+2026 horizontal ellipsis */
};
static const char *const sym_ascii[TUI_NSYMS] = { "z", "d", "D", "->", ">", "|", "_", "^2", "~" };

const char *
tui_sym(const tui_app *app, tui_symbol s)
{
	return app->utf8 ? sym_utf8[s] : sym_ascii[s];
}

int
tui_cells(const char *s)
{
	int n = 0;

	for (; *s; s++)
		if (((unsigned char)*s & 0xc0) != 0x80)
			n++;
	return n;
}

void
tui_clear(const tui_rect *r, attr_t a)
{
	for (int y = 0; y < r->h; y++) {
		move(r->y + y, r->x);
		attrset(a);
		for (int x = 0; x < r->w; x++)
			addch(' ');
	}
	attrset(A_NORMAL);
}

int
tui_put(const tui_rect *r, int row, int col, attr_t a, const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	int room = r->w - col, n = 0;
	size_t bytes = 0;

	if (row < 0 || row >= r->h || col < 0 || room <= 0)
		return 0;
	/* how many bytes make the first `room` characters; control characters stop */
	while (p[bytes] && n < room) {
		size_t len = 1;
		if (p[bytes] < 0x20 || p[bytes] == 0x7f)
			break;
		if (p[bytes] >= 0x80)
			while ((p[bytes + len] & 0xc0) == 0x80)
				len++;
		bytes += len;
		n++;
	}
	attrset(a);
	mvaddnstr(r->y + row, r->x + col, s, (int)bytes);
	attrset(A_NORMAL);
	return n;
}

int
tui_put_cut(const tui_rect *r, int row, int col, attr_t a, const char *s, int width,
	    const char *more)
{
	char buf[1024];
	int room = width < r->w - col ? width : r->w - col, mw = tui_cells(more), n = 0;
	size_t bytes = 0, blank = 0;
	int blank_cells = 0;

	if (room <= 0)
		return 0;
	if (tui_cells(s) <= room)
		return tui_put(r, row, col, a, s);
	if (room <= mw)
		return tui_put(r, row, col, a, more);
	/* the bytes of the first room - mw characters, and the last blank among them */
	while (s[bytes] && n < room - mw) {
		size_t len = 1;
		while (((unsigned char)s[bytes + len] & 0xc0) == 0x80)
			len++;
		if (s[bytes] == ' ') {
			blank = bytes;
			blank_cells = n;
		}
		bytes += len;
		n++;
	}
	if (blank_cells > (room - mw) / 2)
		bytes = blank;
	while (bytes > 0 && (s[bytes - 1] == ' ' || s[bytes - 1] == '(' || s[bytes - 1] == ','))
		bytes--;
	if (bytes >= sizeof buf - 8)
		bytes = sizeof buf - 8;
	memcpy(buf, s, bytes);
	snprintf(buf + bytes, sizeof buf - bytes, "%s", more);
	return tui_put(r, row, col, a, buf);
}

int
tui_putf(const tui_rect *r, int row, int col, attr_t a, const char *fmt, ...)
{
	char buf[1024];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	return tui_put(r, row, col, a, buf);
}

void
tui_progress_bar(const tui_app *app, int filled, char bar[TUI_BAR_SIZE])
{
	int b = 0;

	for (int i = 0; i < TUI_BAR_W; i++) {
		const char *c = i < filled ? (app->utf8 ? "\xe2\x96\x88" : "#")
					   : (app->utf8 ? "\xe2\x96\x91" : ".");
		size_t n = strlen(c);
		memcpy(bar + b, c, n);
		b += (int)n;
	}
	bar[b] = '\0';
}

void
tui_fmt_num(char *buf, size_t size, double v, int width)
{
	for (int digits = 4; digits >= 1; digits--) {
		snprintf(buf, size, "%.*g", digits, v);
		if ((int)strlen(buf) <= width)
			return;
	}
}

/* ---- title bar -------------------------------------------------------------- */

void
tui_view_title(tui_app *app)
{
	const tui_rect *r = &app->lay.title;
	const tl_model *m = &app->model;
	const char *sep = tui_sym(app, TUI_SYM_SEP);
	attr_t t = tui_attr(TUI_R_TITLE);
	char right[96];
	int x = 0;

	tui_clear(r, t);
	x += tui_put(r, 0, x, t | A_BOLD, " torsolab ");
	if (tui_course_active(app)) {
		/* a lesson: its name, its task and the task's state on the right */
		const tui_course *c = &app->course;
		const char *state = c->dirty ? "..." : tui_course_state_name(c->res.state);
		char kg[32];
		int w, wk;
		x += tui_putf(r, 0, x, t, "%s lesson %s", sep, c->name);
		if (tui_app_modified(app))
			x += tui_put(r, 0, x, t | A_BOLD, " [modified]");
		x += tui_putf(r, 0, x, t, " %s ", sep);
		snprintf(right, sizeof right, " task %d/%d: %s ", c->task + 1, tl_lesson_ntasks(c->l),
			 state);
		w = tui_cells(right);
		/*
		 * the linearisation in force, as outside a lesson (short form):
		 * tasks switch it and texts send the student here to read it
		 */
		snprintf(kg, sizeof kg, " Kg %s %s", tui_gravity_stiffness_on(m) ? "on" : "off", sep);
		wk = w + tui_cells(kg) < r->w - x ? tui_cells(kg) : 0;
		tui_put_cut(r, 0, x, t, tl_lesson_title(c->l), r->w - x - wk - (w < r->w ? w : 0),
			    tui_sym(app, TUI_SYM_MORE));
		if (w < r->w) {
			attr_t sa = c->dirty ? t : tui_attr(tui_course_state_role(c->res.state)) |
							   A_REVERSE | A_BOLD;
			tui_clear(&(tui_rect){ r->y, r->x + r->w - w - wk, 1, w + wk }, t);
			if (wk > 0)
				tui_put(r, 0, r->w - w - wk, t, kg);
			tui_put(r, 0, r->w - w, sa, right);
		}
		return;
	}
	x += tui_putf(r, 0, x, t, "%s %s", sep, m->path[0] ? tl_file_base_name(m->path) : "(new model)");
	if (tui_app_modified(app))
		x += tui_put(r, 0, x, t | A_BOLD, " [modified]");
	x += tui_putf(r, 0, x, t, " %s ", sep);
	right[0] = '\0';
	if (app->res.valid) {
		const tl_analysis *a = tui_results_analysis(&app->res);
		/* the linearisation in force, long form first, then shorter ones so
		 * that it shows at 80 columns too (the model name gives way) */
		const char *kg = tui_gravity_stiffness_on(m) ? "on" : "off";
		const char *why = tui_gravity_stiffness_on(m) ? "" : m->gravity > 0 ? " (eq. 1)" : "";
		snprintf(right, sizeof right, " %s gravity stiffness %s%s %s %d dof ", sep, kg, why,
			 sep, a->lin.n);
		if (x + tui_cells(m->name) + tui_cells(right) >= r->w)
			snprintf(right, sizeof right, " %s Kg %s %s %d dof ", sep, kg, sep, a->lin.n);
		if (tui_cells(right) >= r->w)
			right[0] = '\0';
	}
	/* the name in the room the right part leaves, cut visibly */
	tui_put_cut(r, 0, x, t, m->name, r->w - x - tui_cells(right), tui_sym(app, TUI_SYM_MORE));
	if (right[0]) {
		int w = tui_cells(right);
		tui_clear(&(tui_rect){ r->y, r->x + r->w - w, 1, w }, t);
		tui_put(r, 0, r->w - w, t, right);
	}
}

/* ---- status line ------------------------------------------------------------ */

/* The line being typed, with a cursor, from column x of row 0 of r. */
static int
draw_input(tui_app *app, const tui_rect *r, int x)
{
	const tui_input *in = &app->in;
	attr_t ia = tui_attr(TUI_R_INPUT);
	int room = r->w - x - 1, start = 0, cur_cells, n;
	char head[TUI_INPUT_MAX];

	/* keep the cursor in view: drop characters from the left */
	memcpy(head, in->buf, (size_t)in->cur);
	head[in->cur] = '\0';
	cur_cells = tui_cells(head);
	while (cur_cells - start >= room && start < in->len)
		start++;
	{
		/* byte offset of character `start` */
		int b = 0, c = 0;
		while (c < start && b < in->len) {
			b++;
			while (b < in->len && ((unsigned char)in->buf[b] & 0xc0) == 0x80)
				b++;
			c++;
		}
		n = tui_put(r, 0, x, ia, in->buf + b);
	}
	{
		/* the cursor cell, drawn reversed */
		int cx = x + cur_cells - start;
		char here[8] = " ";
		if (in->cur < in->len) {
			int len = 1;
			while (in->cur + len < in->len &&
			       ((unsigned char)in->buf[in->cur + len] & 0xc0) == 0x80)
				len++;
			memcpy(here, in->buf + in->cur, (size_t)len);
			here[len] = '\0';
		}
		tui_put(r, 0, cx, ia ^ A_REVERSE, here);
		if (cx + 1 > x + n)
			n = cx + 1 - x;
	}
	return n;
}

/* Most screen lines a status message takes when it is wider than the screen. */
#define STATUS_MAX_LINES 4

/*
 * A message on the status line, " text ", in attribute a; one wider than the
 * line is wrapped over the rows above it (at most STATUS_MAX_LINES, each
 * padded full width) so it is read whole; the next key takes it away.
 */
static void
status_message(tui_app *app, const char *text, attr_t a)
{
	const tui_rect *r = &app->lay.status;
	int width = r->w - 2, n;

	if (tui_cells(text) + 2 <= r->w || width < 10) {
		tui_putf(r, 0, 0, a, " %s ", text);
		return;
	}
	n = tui_wrap(text, width, NULL, 0, 0, 0);
	if (n > STATUS_MAX_LINES)
		n = STATUS_MAX_LINES;
	if (n > r->y + 1)
		n = r->y + 1;
	{
		tui_rect all = { r->y - (n - 1), r->x, n, r->w };
		tui_clear(&all, a);
		tui_wrap(text, width, &all, 0, 1, a);
	}
}

void
tui_view_status(tui_app *app)
{
	const tui_rect *r = &app->lay.status;
	attr_t sa = tui_attr(TUI_R_STATUS), ka = tui_attr(TUI_R_KEY);
	unsigned ctx = tui_app_context(app);
	int x = 0;

	tui_clear(r, sa);
	if (app->ask.active) {
		x += tui_put(r, 0, 0, tui_attr(TUI_R_WARN) | A_REVERSE, " answer: ");
		if (app->msg[0]) {   /* a key that is not an answer: say so, the question stays */
			tui_putf(r, 0, x, sa, " %s", app->msg);
			return;
		}
	} else if (app->in.active && app->in.purpose != TUI_IN_VALUE) {
		x += tui_putf(r, 0, 0, sa | A_BOLD, " %s ", app->in.prompt);
		x += draw_input(app, r, x);
		x += tui_put(r, 0, x, sa, " ");
		if (app->in.error[0]) {
			x += tui_put(r, 0, x, tui_attr(TUI_R_ERROR) | A_REVERSE, app->in.error);
			return;
		}
	} else if (app->in.active && app->in.error[0]) {
		/* the reason a typed value was refused, in full (the edit line may cut it) */
		status_message(app, app->in.error, tui_attr(TUI_R_ERROR) | A_REVERSE);
		return;
	} else if (app->msg[0]) {
		attr_t ma = app->msg_role == TUI_R_PLAIN ? sa : tui_attr(app->msg_role) | A_REVERSE;
		status_message(app, app->msg, ma);
		return;
	}
	/*
	 * the keys of this context with a status entry: priority 1 first, then
	 * 2 and 3 while they fit, shown in table order
	 */
	{
		unsigned char chosen[256] = { 0 };
		int used = x;
		for (int prio = 1; prio <= 3; prio++)
			for (size_t i = 0; i < tui_nkeys && i < sizeof chosen; i++) {
				const tui_key *k = &tui_keys[i];
				int w;
				if (!(k->ctx & ctx) || k->skey == NULL || k->hidden || k->sprio != prio)
					continue;
				w = 1 + tui_cells(k->skey) + 1 + tui_cells(k->slabel) + 1;
				if (used + w > r->w)
					continue;
				used += w;
				chosen[i] = 1;
			}
		for (size_t i = 0; i < tui_nkeys && i < sizeof chosen; i++) {
			const tui_key *k = &tui_keys[i];
			if (!chosen[i])
				continue;
			x += tui_putf(r, 0, x, ka, " %s", k->skey);
			x += tui_putf(r, 0, x, sa, " %s ", k->slabel);
		}
	}
}

/* ---- a question ------------------------------------------------------------- */

/*
 * The end of the line that starts at line when text is wrapped to width
 * cells (UTF-8: a cell per character): after the last whole word that fits,
 * or at width when one word is longer; the blanks after it are the caller's
 * to skip.
 */
static const char *
wrap_end(const char *line, int width)
{
	const char *brk = NULL, *q = line;
	int cells = 0;

	while (*q && cells < width) {
		if (*q == ' ')
			brk = q;
		q++;
		while (((unsigned char)*q & 0xc0) == 0x80)
			q++;
		cells++;
	}
	if (*q && *q != ' ' && brk && brk > line)
		q = brk;
	return q;
}

int
tui_wrap(const char *text, int width, const tui_rect *r, int row0, int col, attr_t a)
{
	const char *p = text;
	int lines = 0;

	while (*p) {
		const char *line = p, *q = wrap_end(p, width);
		if (r) {
			char buf[512];
			size_t n = (size_t)(q - line) < sizeof buf - 1 ? (size_t)(q - line) : sizeof buf - 1;
			memcpy(buf, line, n);
			buf[n] = '\0';
			tui_put(r, row0 + lines, col, a, buf);
		}
		lines++;
		p = q;
		while (*p == ' ')
			p++;
	}
	return lines;
}

/*
 * A row of the question's box: text (n bytes) from column 2, the rest of
 * the row blank, every cell in the box's attribute (so no row is left
 * unpadded whatever was drawn under the box).
 */
static void
ask_row(const tui_rect *box, int row, const char *text, size_t n, attr_t a)
{
	char buf[TL_ERROR_MAX + 8];

	if (n > sizeof buf - 8)
		n = sizeof buf - 8;
	memcpy(buf, "  ", 2);
	memcpy(buf + 2, text, n);
	buf[n + 2] = '\0';
	tui_clear(&(tui_rect){ box->y + row, box->x, 1, box->w }, a);
	tui_put(box, row, 0, a, buf);
}

/*
 * The answers of a question ("y: quit  n: stay  s: save first", items two
 * blanks apart) laid out in lines of at most width cells, an item never
 * split; with r, drawn from row0.  Returns the number of lines.
 */
static int
ask_hints(const char *hints, int width, const tui_rect *r, int row0, attr_t a)
{
	char line[TL_ERROR_MAX];
	int lines = 0, len = 0, cells = 0;
	const char *p = hints;

	line[0] = '\0';
	while (*p) {
		const char *e = strstr(p, "  ");
		size_t n = e ? (size_t)(e - p) : strlen(p);
		char item[TL_ERROR_MAX];
		int ic;
		if (n >= sizeof item)
			n = sizeof item - 1;
		memcpy(item, p, n);
		item[n] = '\0';
		ic = tui_cells(item);
		if (len > 0 && cells + 3 + ic > width) {
			if (r)
				ask_row(r, row0 + lines, line, (size_t)len, a);
			lines++;
			len = cells = 0;
		}
		len += snprintf(line + len, sizeof line - (size_t)len, "%s%s", len ? "   " : "", item);
		if (len >= (int)sizeof line)
			len = (int)sizeof line - 1;
		cells += (cells ? 3 : 0) + ic;
		p += n;
		while (*p == ' ')
			p++;
	}
	if (len > 0) {
		if (r)
			ask_row(r, row0 + lines, line, (size_t)len, a);
		lines++;
	}
	return lines;
}

/* The body's lines wrapped to width, each drawn as a whole padded row of box (r NULL: counted). */
static int
ask_body(const char *body, size_t blen, int width, const tui_rect *r, int row0, attr_t a)
{
	char text[TL_ERROR_MAX];
	const char *p = text;
	int lines = 0;

	if (blen >= sizeof text)
		blen = sizeof text - 1;
	memcpy(text, body, blen);
	text[blen] = '\0';
	while (*p) {
		const char *line = p, *q = wrap_end(p, width);
		if (r)
			ask_row(r, row0 + lines, line, (size_t)(q - line), a);
		lines++;
		p = q;
		while (*p == ' ')
			p++;
	}
	return lines;
}

/*
 * The question in a box: its text wrapped inside the box with two blank
 * columns either side, then its answers (the text after "  y: ", see
 * tui_ask_question) on lines of their own, each answer whole; a blank row
 * above and below.  Every row of the box is drawn full width.
 */
void
tui_view_ask(tui_app *app)
{
	const char *q = app->ask.question, *hints = strstr(q, "  y: ");
	size_t blen = hints ? (size_t)(hints - q) : strlen(q);
	int w = app->lay.cols - 8, h, nbody, nhints;
	tui_rect box;
	attr_t ba = tui_attr(TUI_R_WARN) | A_REVERSE;

	if (w > 72)
		w = 72;
	if (w < 24)
		w = app->lay.cols;
	if (hints)
		hints += 2;
	nbody = ask_body(q, blen, w - 4, NULL, 0, 0);
	nhints = hints ? ask_hints(hints, w - 4, NULL, 0, 0) : 0;
	h = 1 + nbody + (nhints ? 1 + nhints : 0) + 1;
	if (h > app->lay.lines - 1)
		h = app->lay.lines - 1;
	box.w = w;
	box.h = h;
	box.x = (app->lay.cols - w) / 2;
	box.y = (app->lay.lines - 1 - h) / 2;
	if (box.y < 0)
		box.y = 0;
	for (int y = 0; y < h; y++)
		ask_row(&box, y, "", 0, ba);
	ask_body(q, blen, w - 4, &box, 1, ba);
	if (nhints)   /* the answers stay in view: from the bottom up when the box is cut */
		ask_hints(hints, w - 4, &box, h - 1 - nhints > 0 ? h - 1 - nhints : 0, ba | A_BOLD);
}

/* ---- too small ---------------------------------------------------------------- */

void
tui_view_too_small(tui_app *app)
{
	tui_rect all = { 0, 0, app->lay.lines, app->lay.cols };
	char line[128];
	int n, row = all.h / 2;

	tui_clear(&all, A_NORMAL);
	n = snprintf(line, sizeof line, "terminal too small: %dx%d, needs %dx%d", app->lay.cols,
		     app->lay.lines, TUI_MIN_COLS, TUI_MIN_LINES);
	tui_put(&all, row > 0 ? row - 1 : 0, n < all.w ? (all.w - n) / 2 : 0,
		tui_attr(TUI_R_WARN), line);
	n = snprintf(line, sizeof line, "enlarge the window, or q to quit");
	tui_put(&all, row, n < all.w ? (all.w - n) / 2 : 0, A_NORMAL, line);
	if (app->ask.active)
		tui_view_ask(app);
}
