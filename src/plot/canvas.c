/*
 * canvas.c - the character grid of the text renderer of figures (canvas.h):
 * cells, UTF-8, the drawing primitives (the figure drawn: canvas_draw.c).
 *
 * A cell is blank, text (titles, labels, axes: drawn over everything), a
 * weak glyph (marker lines: series dots replace it) or dots (the 2 x 4 braille
 * or 2 x 2 quadrant bits of the series that crossed it; in ASCII one glyph).
 */
#include "config.h"
#include "canvas.h"
#include "canvas_int.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Quadrant block characters by bit pattern TL=1, TR=2, BL=4, BR=8. */
static const uint32_t quadrant_cp[16] = {
	0x20,   0x2598, 0x259D, 0x2580, 0x2596, 0x258C, 0x259E, 0x259B,
	0x2597, 0x259A, 0x2590, 0x259C, 0x2584, 0x2599, 0x259F, 0x2588
};

/* Braille dot bits by (column 0..1, row 0..3), Unicode 3.0 chart U+2800. */
static const unsigned char braille_bit[2][4] = {
	{ 0x01, 0x02, 0x04, 0x40 },
	{ 0x08, 0x10, 0x20, 0x80 }
};

static void
encode_utf8(uint32_t cp, char *out)
{
	if (cp < 0x80) {
		out[0] = (char)cp;
		out[1] = '\0';
	} else if (cp < 0x800) {
		out[0] = (char)(0xC0 | (cp >> 6));
		out[1] = (char)(0x80 | (cp & 0x3F));
		out[2] = '\0';
	} else if (cp < 0x10000) {
		out[0] = (char)(0xE0 | (cp >> 12));
		out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
		out[2] = (char)(0x80 | (cp & 0x3F));
		out[3] = '\0';
	} else {
		out[0] = (char)(0xF0 | (cp >> 18));
		out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
		out[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
		out[3] = (char)(0x80 | (cp & 0x3F));
		out[4] = '\0';
	}
}

/*
 * Decode one UTF-8 character at s (s[0] != 0) into *cp; returns its length.
 * Malformed sequences decode as U+FFFD, one byte at a time.
 */
static int
decode_utf8(const char *s, uint32_t *cp)
{
	const unsigned char *u = (const unsigned char *)s;
	int len, i;
	uint32_t v;

	if (u[0] < 0x80) {
		*cp = u[0];
		return 1;
	}
	if ((u[0] & 0xE0) == 0xC0) {
		len = 2;
		v = u[0] & 0x1F;
	} else if ((u[0] & 0xF0) == 0xE0) {
		len = 3;
		v = u[0] & 0x0F;
	} else if ((u[0] & 0xF8) == 0xF0) {
		len = 4;
		v = u[0] & 0x07;
	} else {
		*cp = 0xFFFD;
		return 1;
	}
	for (i = 1; i < len; i++) {
		if ((u[i] & 0xC0) != 0x80) {
			*cp = 0xFFFD;
			return 1;
		}
		v = (v << 6) | (u[i] & 0x3F);
	}
	/* overlong forms, surrogates and values past U+10FFFF are malformed */
	if ((len == 2 && v < 0x80) || (len == 3 && v < 0x800) || (len == 4 && v < 0x10000) ||
	    (v >= 0xD800 && v <= 0xDFFF) || v > 0x10FFFF) {
		*cp = 0xFFFD;
		return 1;
	}
	*cp = v;
	return len;
}

/* The character a label's code point is shown as in this mode. */
static uint32_t
printable(uint32_t cp, tl_text_mode mode)
{
	if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0))
		return ' ';
	if (mode == TL_TEXT_ASCII && cp >= 0x80)
		return '?';
	return cp;
}

/* Number of cells a text takes (one per character). */
int
canvas_text_cells(const char *s)
{
	int n = 0;
	uint32_t cp;

	while (*s) {
		s += decode_utf8(s, &cp);
		n++;
	}
	return n;
}

tl_canvas *
tl_canvas_alloc(int width, int height)
{
	tl_canvas *c;

	if (width < 1 || height < 1 || width > TL_CANVAS_MAX || height > TL_CANVAS_MAX)
		return NULL;
	c = calloc(1, sizeof *c);
	if (c == NULL)
		return NULL;
	c->cell = calloc((size_t)width * (size_t)height, sizeof *c->cell);
	if (c->cell == NULL) {
		free(c);
		return NULL;
	}
	c->w = width;
	c->h = height;
	c->dx = c->dy = 1;
	tl_canvas_clear(c);
	return c;
}

void
tl_canvas_free(tl_canvas *c)
{
	if (c == NULL)
		return;
	free(c->cell);
	free(c);
}

int
tl_canvas_width(const tl_canvas *c)
{
	return c->w;
}

int
tl_canvas_height(const tl_canvas *c)
{
	return c->h;
}

void
tl_canvas_clear(tl_canvas *c)
{
	for (int i = 0; i < c->w * c->h; i++) {
		c->cell[i].s[0] = ' ';
		c->cell[i].s[1] = '\0';
		c->cell[i].attr = TL_ATTR_PLAIN;
		c->cell[i].kind = K_BLANK;
		c->cell[i].bits = 0;
	}
	c->nareas = 0;
}

const char *
tl_canvas_cell(const tl_canvas *c, int col, int row, int *attr)
{
	if (col < 0 || row < 0 || col >= c->w || row >= c->h) {
		if (attr)
			*attr = TL_ATTR_PLAIN;
		return "";
	}
	if (attr)
		*attr = c->cell[row * c->w + col].attr;
	return c->cell[row * c->w + col].s;
}

size_t
tl_canvas_row(const tl_canvas *c, int row, char *buf, size_t size)
{
	size_t need = 0, used = 0;
	int last = -1, full = 0;

	if (size)
		buf[0] = '\0';
	if (row < 0 || row >= c->h)
		return 0;
	for (int col = 0; col < c->w; col++)
		if (strcmp(c->cell[row * c->w + col].s, " ") != 0)
			last = col;
	for (int col = 0; col <= last; col++) {
		const char *s = c->cell[row * c->w + col].s;
		size_t n = strlen(s);
		need += n;
		if (!full && size && used + n < size) {
			memcpy(buf + used, s, n);
			used += n;
			buf[used] = '\0';
		} else {
			full = 1;
		}
	}
	return need;
}

/* ---- drawing primitives ---- */

static tl_cell *
cell_at(tl_canvas *c, int col, int row)
{
	if (col < 0 || row < 0 || col >= c->w || row >= c->h)
		return NULL;
	return &c->cell[row * c->w + col];
}

/* Strong text: one character, over anything. */
void
canvas_put_char(tl_canvas *c, int col, int row, uint32_t cp, int attr)
{
	tl_cell *k = cell_at(c, col, row);

	if (k == NULL)
		return;
	encode_utf8(printable(cp, c->mode), k->s);
	k->attr = (unsigned char)attr;
	k->kind = K_TEXT;
	k->bits = 0;
}

/* A marker glyph: only on blank or weak cells, and dots may replace it. */
void
canvas_put_weak(tl_canvas *c, int col, int row, uint32_t cp, int attr)
{
	tl_cell *k = cell_at(c, col, row);

	if (k == NULL || (k->kind != K_BLANK && k->kind != K_WEAK))
		return;
	encode_utf8(cp, k->s);
	k->attr = (unsigned char)attr;
	k->kind = K_WEAK;
}

/* Text from col, at most maxcells characters; returns the cells used. */
int
canvas_put_text(tl_canvas *c, int col, int row, const char *s, int attr, int maxcells)
{
	int n = 0;
	uint32_t cp;

	while (*s && n < maxcells) {
		s += decode_utf8(s, &cp);
		canvas_put_char(c, col + n, row, cp, attr);
		n++;
	}
	return n;
}

/*
 * Text centred in [col, col + width).  A text too long is cut after its
 * last part that fits -- before a ", ", "; ", " (" or " - " -- rather than
 * in the middle of a word or a number ("mode 1: 1.00 Hz", not
 * "mode 1: 1.00 Hz, z").  Without such a place a paper-figure title drops
 * its "Fig. " ("14a: T1 x-acceleration", the panel's number kept), and what
 * still does not fit is cut at its last blank that leaves room for a "~"
 * saying so; a single word too long is cut at the width.
 */
void
canvas_put_centred(tl_canvas *c, int col, int row, int width, const char *s, int attr)
{
	static const char *const seps[] = { ", ", "; ", " (", " - " };
	char cut[2 * TL_FIG_TEXT_MAX + 8];
	int n = canvas_text_cells(s);
	int start;

	if (n > width && strncmp(s, "Fig. ", 5) == 0 && strchr(s, ':') != NULL) {
		s += 5;
		n = canvas_text_cells(s);
	}
	if (n > width && strlen(s) < sizeof cut) {
		size_t best = 0;
		for (size_t k = 0; k < sizeof seps / sizeof seps[0]; k++)
			for (const char *q = strstr(s, seps[k]); q; q = strstr(q + 1, seps[k])) {
				size_t len = (size_t)(q - s);
				memcpy(cut, s, len);
				cut[len] = '\0';
				if (canvas_text_cells(cut) <= width && len > best)
					best = len;
			}
		if (best > 0) {
			memcpy(cut, s, best);
			cut[best] = '\0';
			s = cut;
			n = canvas_text_cells(s);
		} else {
			/* the last blank before which the text and a "~" fit */
			for (const char *q = strchr(s, ' '); q; q = strchr(q + 1, ' ')) {
				size_t len = (size_t)(q - s);
				memcpy(cut, s, len);
				cut[len] = '\0';
				if (canvas_text_cells(cut) + 1 <= width && len > best)
					best = len;
			}
			if (best > 0) {
				memcpy(cut, s, best);
				cut[best] = '~';
				cut[best + 1] = '\0';
				s = cut;
				n = canvas_text_cells(s);
			}
		}
	}
	start = n < width ? col + (width - n) / 2 : col;
	canvas_put_text(c, start, row, s, attr, width);
}

/* Most rows a figure's note takes; a longer one is cut on its last row. */
#define NOTE_MAX_ROWS 3

/*
 * The figure's note wrapped at blanks into rows of at most width cells (a
 * word longer than the width is cut), at most NOTE_MAX_ROWS rows and no
 * more than room; drawn ending at row bottom - 1 when c is not NULL.
 * Returns the rows it takes.
 */
int
canvas_put_note(tl_canvas *c, int width, int bottom, int room, const char *s, int attr)
{
	const char *start[NOTE_MAX_ROWS];
	int cells[NOTE_MAX_ROWS], n = 0;
	const char *p = s;

	if (room > NOTE_MAX_ROWS)
		room = NOTE_MAX_ROWS;
	while (*p && n < room) {
		const char *q = p, *brk = NULL;
		int w = 0, wbrk = 0;
		uint32_t cp;
		while (*q && w < width) {
			if (*q == ' ') {
				brk = q;
				wbrk = w;
			}
			q += decode_utf8(q, &cp);
			w++;
		}
		if (*q && *q != ' ' && brk && n + 1 < room) {
			q = brk;
			w = wbrk;
		}
		start[n] = p;
		cells[n++] = w;
		p = q;
		while (*p == ' ')
			p++;
	}
	if (c)
		for (int i = 0; i < n; i++)
			canvas_put_text(c, 0, bottom - n + i, start[i], attr, cells[i]);
	return n;
}

/* One dot at canvas dot coordinates (U, V). */
void
canvas_put_dot(tl_canvas *c, int U, int V, int attr, char glyph)
{
	tl_cell *k = cell_at(c, U / c->dx, V / c->dy);
	int bu = U % c->dx, bv = V % c->dy;

	if (k == NULL || k->kind == K_TEXT)
		return;
	if (k->kind != K_DOTS) {
		k->kind = K_DOTS;
		k->bits = 0;
	}
	k->attr = (unsigned char)attr;
	switch (c->mode) {
	case TL_TEXT_BRAILLE:
		k->bits |= braille_bit[bu][bv];
		encode_utf8(0x2800u + k->bits, k->s);
		break;
	case TL_TEXT_BLOCK:
		k->bits |= (unsigned char)(1u << (bu + 2 * bv));
		encode_utf8(quadrant_cp[k->bits], k->s);
		break;
	case TL_TEXT_ASCII:
		k->s[0] = glyph;
		k->s[1] = '\0';
		break;
	}
}
