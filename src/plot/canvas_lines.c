/*
 * canvas_lines.c - a panel's plot area on the canvas's dot grid (canvas.h):
 * data to dots, clipped lines with dash patterns, point marks, a series
 * (the grid: canvas.c; the figure laid out and drawn: canvas_draw.c).
 *
 * Lines are Bresenham lines (Bresenham 1965, IBM Syst. J. 4:25) on the dot
 * grid after Liang-Barsky clipping (Liang & Barsky 1984, ACM TOG 3:1) of the
 * segment to the plot area.
 */
#include "config.h"
#include "canvas.h"
#include "canvas_int.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ASCII glyph of each colour (the last: muted). */
const char canvas_ascii_glyph[TL_FIG_NCOLORS + 1] = { '*', 'o', '+', 'x', '#', '@', '%', '&', '.' };

/*
 * Dash patterns in dots along the curve: on, off, on, off ... (0-terminated);
 * index = tl_series.dash.  A cell is 2 x 4 dots (braille) or 2 x 2 (blocks),
 * and a steep curve crosses a braille cell in 4 dots: the gaps are longer
 * than a cell on any slope, so the styles differ by the cells they light
 * (tests/test_plot_text.c test_dash_steep: on the rise of a pulse solid
 * lights every cell of its path, dashed and dash-dot about 70 %, dotted
 * about 30 %).  Shorter patterns (5/3, 1/2) blurred into the same cells.
 */
static const int dash_pattern[4][5] = {
	{ 1, 0, 0, 0, 0 },     /* solid */
	{ 12, 8, 0, 0, 0 },    /* dashed */
	{ 1, 8, 0, 0, 0 },     /* dotted */
	{ 12, 5, 1, 5, 0 }     /* dash-dot */
};

/* ---- a panel's plot area ---- */

/* Continuous dot coordinates of a data point; 0, or -1 when it cannot be drawn. */
int
canvas_to_dots(const plot_area *a, double x, double y, double *fu, double *fv)
{
	if (!isfinite(x) || !isfinite(y))
		return -1;
	if (a->xlog) {
		if (!(x > 0))
			return -1;
		x = log10(x);
	}
	if (a->ylog) {
		if (!(y > 0))
			return -1;
		y = log10(y);
	}
	*fu = (x - a->xlo) / (a->xhi - a->xlo) * (a->W - 1);
	*fv = (a->yhi - y) / (a->yhi - a->ylo) * (a->H - 1);
	return 0;
}

/* Liang-Barsky: clip the segment to [0, W-1] x [0, H-1]; 0 if something is left. */
static int
clip_segment(const plot_area *a, double *u0, double *v0, double *u1, double *v1)
{
	double t0 = 0, t1 = 1;
	double du = *u1 - *u0, dv = *v1 - *v0;
	double p[4] = { -du, du, -dv, dv };
	double q[4] = { *u0, (a->W - 1) - *u0, *v0, (a->H - 1) - *v0 };

	for (int i = 0; i < 4; i++) {
		if (p[i] == 0) {
			if (q[i] < 0)
				return -1;
			continue;
		}
		double r = q[i] / p[i];
		if (p[i] < 0) {
			if (r > t1)
				return -1;
			if (r > t0)
				t0 = r;
		} else {
			if (r < t0)
				return -1;
			if (r < t1)
				t1 = r;
		}
	}
	*u1 = *u0 + t1 * du;
	*v1 = *v0 + t1 * dv;
	*u0 = *u0 + t0 * du;
	*v0 = *v0 + t0 * dv;
	return 0;
}

typedef struct pen {
	int attr;
	char glyph;
	const int *pattern;    /* on/off lengths, 0-terminated */
	int seg, left;         /* current pattern segment and dots left in it */
} pen;

static void
pen_init(pen *p, int attr, char glyph, int dash, tl_text_mode mode)
{
	p->attr = attr;
	p->glyph = glyph;
	/* one dot per cell in ASCII: gaps would break the curve, glyphs tell series apart */
	p->pattern = dash_pattern[mode == TL_TEXT_ASCII ? 0 : (dash & 3)];
	p->seg = 0;
	p->left = p->pattern[0];
}

/* Whether the pen draws its next dot (and advance the pattern). */
static int
pen_step(pen *p)
{
	int on = (p->seg % 2) == 0;

	if (p->pattern[1] == 0)
		return 1;
	if (--p->left <= 0) {
		p->seg++;
		if (p->pattern[p->seg] == 0)
			p->seg = 0;
		p->left = p->pattern[p->seg];
	}
	return on;
}

static void
dot_in_area(tl_canvas *c, const plot_area *a, int u, int v, pen *p, int force)
{
	if (u < 0 || v < 0 || u >= a->W || v >= a->H)
		return;
	if (force || pen_step(p))
		canvas_put_dot(c, a->col * c->dx + u, a->row * c->dy + v, p->attr, p->glyph);
}

/* A Bresenham line between continuous dot coordinates (already clipped). */
static void
dot_line(tl_canvas *c, const plot_area *a, double fu0, double fv0, double fu1, double fv1,
	 pen *p, int skip_first)
{
	int u0 = (int)lround(fu0), v0 = (int)lround(fv0);
	int u1 = (int)lround(fu1), v1 = (int)lround(fv1);
	int du = abs(u1 - u0), dv = -abs(v1 - v0);
	int su = u0 < u1 ? 1 : -1, sv = v0 < v1 ? 1 : -1;
	int e = du + dv;
	int first = 1;

	for (;;) {
		if (!(first && skip_first))
			dot_in_area(c, a, u0, v0, p, 0);
		first = 0;
		if (u0 == u1 && v0 == v1)
			break;
		int e2 = 2 * e;
		if (e2 >= dv) {
			e += dv;
			u0 += su;
		}
		if (e2 <= du) {
			e += du;
			v0 += sv;
		}
	}
}

/* A point mark: one glyph in ASCII, a 2 x 2 dot square otherwise. */
static void
point_mark(tl_canvas *c, const plot_area *a, double fu, double fv, pen *p)
{
	int u = (int)lround(fu), v = (int)lround(fv);

	if (u < 0 || v < 0 || u >= a->W || v >= a->H)
		return;
	dot_in_area(c, a, u, v, p, 1);
	if (c->mode != TL_TEXT_ASCII) {
		dot_in_area(c, a, u + 1 < a->W ? u + 1 : u - 1, v, p, 1);
		dot_in_area(c, a, u, v + 1 < a->H ? v + 1 : v - 1, p, 1);
		dot_in_area(c, a, u + 1 < a->W ? u + 1 : u - 1, v + 1 < a->H ? v + 1 : v - 1, p,
			    1);
	}
}

void
canvas_draw_series(tl_canvas *c, const plot_area *a, const tl_series *s, int frame)
{
	int f = s->nframes > 1 ? frame : 0;
	const double *x = s->x + (size_t)f * (size_t)s->n;
	const double *y = s->y + (size_t)f * (size_t)s->n;
	int color = s->color >= 0 && s->color <= TL_COLOR_MUTED ? s->color : 0;
	int have_prev = 0, drew = 0;   /* drew: the previous segment ended at (pu, pv) */
	double pu = 0, pv = 0;
	pen p;

	pen_init(&p, TL_ATTR_SERIES + color, canvas_ascii_glyph[color], s->dash, c->mode);
	for (int i = 0; i < s->n; i++) {
		double fu, fv, nu, nv;
		if (canvas_to_dots(a, x[i], y[i], &fu, &fv) != 0) {
			have_prev = drew = 0;
			continue;
		}
		if (s->style != TL_STYLE_POINTS) {
			if (have_prev) {
				double u0 = pu, v0 = pv, u1 = fu, v1 = fv;
				int clipped;
				if (clip_segment(a, &u0, &v0, &u1, &v1) == 0) {
					/* the joint dot was drawn by the previous segment */
					dot_line(c, a, u0, v0, u1, v1, &p, drew && u0 == pu && v0 == pv);
					clipped = u1 != fu || v1 != fv;
					drew = !clipped;
				} else {
					drew = 0;
				}
			} else if (i + 1 >= s->n || canvas_to_dots(a, x[i + 1], y[i + 1], &nu, &nv) != 0) {
				/* an isolated point of a line series still shows */
				if (fu >= 0 && fv >= 0 && fu <= a->W - 1 && fv <= a->H - 1)
					dot_in_area(c, a, (int)lround(fu), (int)lround(fv), &p, 1);
			}
		}
		if (s->style != TL_STYLE_LINES)
			point_mark(c, a, fu, fv, &p);
		pu = fu;
		pv = fv;
		have_prev = 1;
	}
}

/*
 * Marks every MARK_SPACING cells across the plot, the first MARK_FIRST + 3 (m - 1)
 * cells in: series with different marks put theirs in different columns, so
 * curves that run together still show each glyph.  A mark goes in the cell
 * of the first data point at or past its column.
 */
#define MARK_SPACING 12
#define MARK_FIRST 2

void
canvas_draw_marks(tl_canvas *c, const plot_area *a, const tl_series *s, int frame)
{
	int f = s->nframes > 1 ? frame : 0;
	const double *x = s->x + (size_t)f * (size_t)s->n;
	const double *y = s->y + (size_t)f * (size_t)s->n;
	int color = s->color >= 0 && s->color <= TL_COLOR_MUTED ? s->color : 0;
	int next;
	char g[2];

	if (s->mark <= 0 || c->mode == TL_TEXT_ASCII || s->style == TL_STYLE_POINTS)
		return;
	g[0] = TL_FIG_MARKS[(s->mark - 1) % TL_FIG_NMARKS];
	g[1] = '\0';
	next = (MARK_FIRST + 3 * (s->mark - 1)) % MARK_SPACING;
	for (int i = 0; i < s->n; i++) {
		double fu, fv;
		int col;
		if (canvas_to_dots(a, x[i], y[i], &fu, &fv) != 0 || fu < 0 || fv < 0 ||
		    fu > a->W - 1 || fv > a->H - 1)
			continue;
		col = (int)lround(fu) / c->dx;
		if (col < next)
			continue;
		canvas_put_text(c, a->col + col, a->row + (int)lround(fv) / c->dy, g,
				TL_ATTR_SERIES + color, 1);
		next = col + MARK_SPACING;
	}
}
