/*
 * lesson_text.c - a lesson's text (lesson_int.h): lines parsed into literal
 * text and fill-ins ("{EXPR}", "{EXPR:FMT}", "{{" and "}}" for braces),
 * blocks (paragraphs, list items, preformatted lines), and their rendering
 * on a live state: every fill-in evaluated and formatted, paragraphs
 * wrapped to a width (in code points of UTF-8).
 */
#include "config.h"
#include "lesson_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void
lesson_text_done(text *t)
{
	for (int i = 0; i < t->nblocks; i++) {
		for (int j = 0; j < t->b[i].nlines; j++) {
			free(t->b[i].lines[j].src);
			free(t->b[i].lines[j].ph);
		}
		free(t->b[i].lines);
	}
	free(t->b);
	memset(t, 0, sizeof *t);
}

/* A fill-in format: [W].N(f|g|e) or [W]d, W and N at most two digits. */
static int
valid_format(const char *f)
{
	size_t i = 0;

	if (f[0] == '\0')
		return 1;
	while (isdigit((unsigned char)f[i]))
		i++;
	if (i > 2)
		return 0;
	if (f[i] == 'd')
		return f[i + 1] == '\0';
	if (f[i] != '.' || !isdigit((unsigned char)f[i + 1]))
		return 0;
	size_t j = i + 1;
	while (isdigit((unsigned char)f[j]))
		j++;
	if (j - i - 1 > 2)
		return 0;
	return (f[j] == 'f' || f[j] == 'g' || f[j] == 'e') && f[j + 1] == '\0';
}

/* Parse the fill-ins of one line of text into tl. */
tl_status
lesson_parse_fill_ins(lparser *p, const char *src, tline *tl)
{
	int cap = 0;
	tl_status st;

	memset(tl, 0, sizeof *tl);
	tl->line = p->line;
	tl->src = strdup(src);
	if (tl->src == NULL)
		return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
	for (size_t i = 0; tl->src[i]; i++) {
		const char *s = tl->src, *end;
		fill_in ph;
		if (s[i] == '}') {
			if (s[i + 1] == '}') {
				i++;
				continue;
			}
			return lesson_parse_error(p, TL_ERR_SYNTAX, "a lone '}' in the text (write '}}' for a brace)");
		}
		if (s[i] != '{')
			continue;
		if (s[i + 1] == '{') {
			i++;
			continue;
		}
		memset(&ph, 0, sizeof ph);
		ph.start = i;
		st = tl_expr_parse(&p->l->pool, s + i + 1, &p->l->model_file, p->file, p->line,
				   &ph.root, &end, p->err);
		if (st != TL_OK)
			return st;
		if (*end == ':') {
			size_t k = 0;
			end++;
			while (*end && *end != '}' && k + 1 < sizeof ph.fmt)
				ph.fmt[k++] = *end++;
			ph.fmt[k] = '\0';
			if (*end != '}' || !valid_format(ph.fmt))
				return lesson_parse_error(p, TL_ERR_SYNTAX,
					    "fill-in format after ':' is [W].Nf, [W].Ng, [W].Ne or [W]d");
		}
		if (*end != '}')
			return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, p->line,
					   "expected '}' to close the fill-in, found '%.12s'", end);
		ph.end = (size_t)(end - s) + 1;
		if (lesson_grow((void **)&tl->ph, &cap, tl->nph, sizeof *tl->ph) != 0)
			return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
		tl->ph[tl->nph++] = ph;
		i = ph.end - 1;
	}
	return TL_OK;
}

tl_status
lesson_text_add(lparser *p, text *t, const char *line)
{
	bkind kind = (line[0] == ' ' || line[0] == '\t') ? B_PRE
		     : (line[0] == '-' && line[1] == ' ') ? B_ITEM : B_PARA;
	block *b;
	tl_status st;

	/* an indented line right after a list item continues it (as in Markdown) */
	if (kind == B_PRE && t->open && t->b[t->nblocks - 1].kind == B_ITEM) {
		kind = B_PARA;
		while (*line == ' ' || *line == '\t')
			line++;
	}

	if (!t->open || kind == B_ITEM || (kind == B_PRE) != (t->b[t->nblocks - 1].kind == B_PRE)) {
		if (lesson_grow((void **)&t->b, &t->cap, t->nblocks, sizeof *t->b) != 0)
			return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
		b = &t->b[t->nblocks++];
		memset(b, 0, sizeof *b);
		b->kind = kind;
		b->gap = !t->open;
		t->open = 1;
	}
	b = &t->b[t->nblocks - 1];
	if (lesson_grow((void **)&b->lines, &b->cap, b->nlines, sizeof *b->lines) != 0)
		return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
	st = lesson_parse_fill_ins(p, kind == B_ITEM ? line + 2 : line, &b->lines[b->nlines]);
	if (st != TL_OK) {
		free(b->lines[b->nlines].src);
		free(b->lines[b->nlines].ph);
		return st;
	}
	b->nlines++;
	return TL_OK;
}

static void
format_value(double v, const char *fmt, char *buf, size_t size)
{
	int width = atoi(fmt), prec = 4;
	char conv = 'g';
	const char *dot = strchr(fmt, '.');

	if (fmt[0] && fmt[strlen(fmt) - 1] == 'd') {
		prec = 0;
		conv = 'f';
	} else if (dot) {
		prec = atoi(dot + 1);
		conv = fmt[strlen(fmt) - 1];
	}
	if (conv == 'f')
		snprintf(buf, size, "%*.*f", width, prec, v);
	else if (conv == 'e')
		snprintf(buf, size, "%*.*e", width, prec, v);
	else
		snprintf(buf, size, "%*.*g", width, prec, v);
	/*
	 * No "-0", "-0.00" or "-0e+00": a rounded zero has no sign.  Its minus
	 * becomes the pad of a field with a width (the columns stay aligned),
	 * and goes without one.  Any other minus is the value's and stays.
	 */
	{
		char *m = strchr(buf, '-');
		if (m && (m == buf || m[-1] == ' ')) {
			size_t digits = strcspn(m + 1, "eE");
			if (strspn(m + 1, "0.") >= digits) {
				*m = ' ';
				if (m == buf && width == 0)
					memmove(buf, buf + 1, strlen(buf));
			}
		}
	}
}

/* Fill one line's fill-ins into b; the first failure goes to err. */
static void
fill_line(const tl_lesson_run *run, const tline *tl, tl_expr_state *s, int with_base, tl_strbuf *b,
	  tl_status *st, tl_error *err)
{
	tl_expr_ctx c = lesson_expr_ctx(run, s, with_base);
	size_t pos = 0;
	const char *src = tl->src;

	for (int k = 0; k <= tl->nph; k++) {
		size_t upto = k < tl->nph ? tl->ph[k].start : strlen(src);
		/* literal text, with {{ and }} unescaped */
		for (size_t i = pos; i < upto; i++) {
			tl_strbuf_add(b, &src[i], 1);
			if ((src[i] == '{' || src[i] == '}') && src[i + 1] == src[i])
				i++;
		}
		if (k == tl->nph)
			break;
		{
			double v;
			tl_error e2;
			char num[64];
			if (tl_expr_eval(&c, tl->ph[k].root, &v, &e2) == TL_OK) {
				format_value(v, tl->ph[k].fmt, num, sizeof num);
				tl_strbuf_addstr(b, num);
			} else {
				tl_strbuf_addstr(b, "n/a");
				if (*st == TL_OK)
					*st = tl_error_at(err, e2.status, run->l->path, tl->line,
							  "%.*s: %s",
							  (int)(tl->ph[k].end - tl->ph[k].start),
							  src + tl->ph[k].start, e2.text);
			}
		}
		pos = tl->ph[k].end;
	}
}

/* Logical text of t: one line per paragraph or item, pre lines as is, blank lines between. */
static void
fill_text(const tl_lesson_run *run, const text *t, tl_expr_state *s, int with_base, tl_strbuf *b,
	  tl_status *st, tl_error *err)
{
	for (int i = 0; i < t->nblocks; i++) {
		const block *bl = &t->b[i];
		if (i > 0 && bl->gap)
			tl_strbuf_addstr(b, "\n");
		if (bl->kind == B_ITEM)
			tl_strbuf_addstr(b, "- ");
		for (int j = 0; j < bl->nlines; j++) {
			if (j > 0)
				tl_strbuf_addstr(b, bl->kind == B_PRE ? "\n" : " ");
			fill_line(run, &bl->lines[j], s, with_base, b, st, err);
		}
		tl_strbuf_addstr(b, "\n");
	}
}

/* Display width of n bytes of UTF-8 text (code points). */
static int
width_of(const char *s, size_t n)
{
	int w = 0;

	for (size_t i = 0; i < n; i++)
		w += ((unsigned char)s[i] & 0xc0) != 0x80;
	return w;
}

char *
tl_lesson_wrap(const char *textin, int width)
{
	tl_strbuf b = { 0 };
	const char *p = textin;

	while (*p) {
		const char *e = strchr(p, '\n');
		size_t n = e ? (size_t)(e - p) : strlen(p);
		if (width <= 0 || n == 0 || p[0] == ' ' || p[0] == '\t' || width_of(p, n) <= width) {
			tl_strbuf_add(&b, p, n);
			tl_strbuf_addstr(&b, "\n");
		} else {
			int indent = (p[0] == '-' && p[1] == ' ') ? 2 : 0, col = 0;
			const char *q = p, *end = p + n;
			while (q < end) {
				const char *w = q;
				while (w < end && *w != ' ')
					w++;
				int ww = width_of(q, (size_t)(w - q));
				if (col > indent && col + 1 + ww > width) {
					tl_strbuf_addstr(&b, "\n");
					for (int i = 0; i < indent; i++)
						tl_strbuf_addstr(&b, " ");
					col = indent;
				} else if (col > 0) {
					tl_strbuf_addstr(&b, " ");
					col++;
				}
				tl_strbuf_add(&b, q, (size_t)(w - q));
				col += ww;
				q = w;
				while (q < end && *q == ' ')
					q++;
			}
			tl_strbuf_addstr(&b, "\n");
		}
		p += n;
		if (*p == '\n')
			p++;
	}
	return tl_strbuf_take(&b);
}

static tl_status
finish_render(tl_strbuf *b, int width, char **out, tl_status st, tl_error *err)
{
	if (b->failed) {
		tl_strbuf_done(b);
		*out = NULL;
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	}
	*out = tl_lesson_wrap(tl_strbuf_str(b), width);
	tl_strbuf_done(b);
	if (*out == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	return st;
}

tl_status
tl_lesson_render(tl_lesson_run *run, tl_lesson_part part, int t, int width, char **out,
		 tl_error *err)
{
	const tl_lesson *l = run->l;
	tl_strbuf b = { 0 };
	tl_status st = TL_OK;

	*out = NULL;
	if (part == TL_PART_INTRO) {
		/* what the student will be able to do, first, as a list (@objective) */
		if (l->nobjectives > 0) {
			tl_strbuf_addstr(&b, "Learning objectives:\n");
			for (int i = 0; i < l->nobjectives; i++) {
				tl_strbuf_addstr(&b, "- ");
				tl_strbuf_addstr(&b, l->objective[i]);
				tl_strbuf_addstr(&b, "\n");
			}
			if (l->intro.nblocks > 0)
				tl_strbuf_addstr(&b, "\n");
		}
		fill_text(run, &l->intro, run->cur, 0, &b, &st, err);
	} else {
		if (t < 0 || t >= l->ntasks)
			return tl_error_set(err, TL_ERR_RANGE, "no task %d (the lesson has %d)", t + 1,
					    l->ntasks);
		if (part == TL_PART_TITLE) {
			fill_line(run, &l->task[t].title, run->cur, 1, &b, &st, err);
			tl_strbuf_addstr(&b, "\n");
		} else if (part == TL_PART_TASK) {
			fill_text(run, &l->task[t].body, run->cur, 1, &b, &st, err);
		} else if (part == TL_PART_DONE) {
			fill_text(run, &l->task[t].done, run->cur, 1, &b, &st, err);
		} else {
			tl_strbuf_done(&b);
			return tl_error_set(err, TL_ERR_RANGE, "use tl_lesson_render_hint for hints");
		}
	}
	return finish_render(&b, width, out, st, err);
}

tl_status
tl_lesson_render_hint(tl_lesson_run *run, int t, int index, int width, char **out,
		      tl_error *err)
{
	const tl_lesson *l = run->l;
	tl_strbuf b = { 0 };
	tl_status st = TL_OK;

	*out = NULL;
	if (t < 0 || t >= l->ntasks || index < 0 || index >= l->task[t].nhints)
		return tl_error_set(err, TL_ERR_RANGE, "no hint %d of task %d", index + 1, t + 1);
	fill_text(run, &l->task[t].hints[index], run->cur, 1, &b, &st, err);
	return finish_render(&b, width, out, st, err);
}
