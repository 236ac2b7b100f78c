/*
 * canvas_draw.c - a figure drawn into the character grid (canvas.h): the
 * layout of panels and legends, maps, a panel's titles, axes, ticks and
 * markers (the grid and its primitives: canvas.c; lines and marks in a plot
 * area: canvas_lines.c; shared: canvas_int.h).
 */
#include "config.h"
#include "canvas.h"
#include "canvas_int.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/*
 * Legend samples per dash (Unicode), three cells each, one string a cell.
 * Dotted is middle dots: the triple dash it was looked like the quadruple
 * dash '┈' of a horizontal marker line, and reference lines keep a style of
 * their own.  A series with a mark shows its glyph in the middle cell.
 */
static const char *const legend_sample[TL_FIG_NDASH][3] = {
	{ "─", "─", "─" }, { "╌", "╌", "╌" }, { "·", "·", "·" }, { "─", "·", "─" }
};

/* ---- layout ---- */

static void
choose_grid(const tl_figure *fig, int w, int h, int *rows, int *cols)
{
	int n = fig->npanels;
	double best = -1;

	if (fig->rows > 0 && fig->cols > 0 && fig->rows * fig->cols >= n) {
		*rows = fig->rows;
		*cols = fig->cols;
		return;
	}
	if (fig->rows > 0) {
		*rows = fig->rows;
		*cols = (n + fig->rows - 1) / fig->rows;
		return;
	}
	if (fig->cols > 0) {
		*cols = fig->cols;
		*rows = (n + fig->cols - 1) / fig->cols;
		return;
	}
	*rows = 1;
	*cols = n;
	for (int r = 1; r <= n; r++) {
		int cc = (n + r - 1) / r;
		double sw = (double)(w / cc) / TL_CANVAS_PANEL_MIN_W;
		double sh = (double)(h / r) / TL_CANVAS_PANEL_MIN_H;
		double score = sw < sh ? sw : sh;
		/* prefer a full grid: each empty slot costs a little */
		score -= 0.01 * (r * cc - n);
		if (score > best + 1e-12) {
			best = score;
			*rows = r;
			*cols = cc;
		}
	}
}

typedef struct legend_item {
	const tl_series *s;
} legend_item;

/* Cells the legend takes: per entry sample (3) + space + label, two spaces between. */
static int
legend_width(const tl_panel *p)
{
	int w = 0, n = 0;

	if (!p->legend)
		return 0;
	for (int k = 0; k < p->nseries; k++) {
		if (!p->series[k].label[0])
			continue;
		w += (n ? 2 : 0) + 4 + canvas_text_cells(p->series[k].label);
		n++;
	}
	return w;
}

static void
draw_legend(tl_canvas *c, const tl_panel *p, int col, int row, int maxw)
{
	int x = col, n = 0;

	for (int k = 0; k < p->nseries; k++) {
		const tl_series *s = &p->series[k];
		int color = s->color >= 0 && s->color <= TL_COLOR_MUTED ? s->color : 0;
		int attr = TL_ATTR_SERIES + color;
		if (!s->label[0])
			continue;
		if (n)
			x += 2;
		if (x + 4 > col + maxw)
			break;
		if (c->mode == TL_TEXT_ASCII) {
			char g[4] = { canvas_ascii_glyph[color], canvas_ascii_glyph[color], canvas_ascii_glyph[color], 0 };
			canvas_put_text(c, x, row, g, attr, 3);
		} else if (s->style == TL_STYLE_POINTS) {
			canvas_put_text(c, x, row, " \xe2\x80\xa2 ", attr, 3);   /* U+2022 bullet */
		} else {
			const char *const *ls = legend_sample[s->dash & 3];
			char mid[2] = { s->mark > 0 ? TL_FIG_MARKS[(s->mark - 1) % TL_FIG_NMARKS] : 0, 0 };
			canvas_put_text(c, x, row, ls[0], attr, 1);
			canvas_put_text(c, x + 1, row, mid[0] ? mid : ls[1], attr, 1);
			canvas_put_text(c, x + 2, row, ls[2], attr, 1);
		}
		x += 4;
		x += canvas_put_text(c, x, row, s->label, TL_ATTR_LABEL, col + maxw - x);
		n++;
	}
}

/* Widen one range so a data unit is as long across as up (cells CELL_ASPECT tall). */
static void
equal_aspect(plot_area *a)
{
	double sx = (a->xhi - a->xlo) / a->width;
	double sy = (a->yhi - a->ylo) / (a->height * TL_CANVAS_CELL_ASPECT);

	if (sx > sy) {
		double half = 0.5 * sx * a->height * TL_CANVAS_CELL_ASPECT;
		double mid = 0.5 * (a->ylo + a->yhi);
		a->ylo = mid - half;
		a->yhi = mid + half;
	} else {
		double half = 0.5 * sy * a->width;
		double mid = 0.5 * (a->xlo + a->xhi);
		a->xlo = mid - half;
		a->xhi = mid + half;
	}
}

#define ZKEY_ROWS 3          /* most rows of a map's key */
#define ZKEY_MAX 512

/*
 * A map's key: "digit: LABEL [UNIT] 0 12.1  1 12.5 ... 9 15.8 (to 16.2)",
 * each digit followed by the low end of its tenth of the scale, wrapped
 * into at most ZKEY_ROWS rows of width w at item boundaries.  Returns the rows.
 */
static int
zmap_key(const tl_zmap *m, int w, char rows[ZKEY_ROWS][ZKEY_MAX])
{
	char item[TL_ZMAP_LEVELS + 2][2 * TL_FIG_TEXT_MAX + 8];
	int nitems = 0, nrows = 0, len = 0;
	double dz = (m->zhi - m->zlo) / TL_ZMAP_LEVELS;

	snprintf(item[nitems++], sizeof item[0], "digit = %.200s%s%.40s%s from:", m->label,
		 m->unit[0] ? " [" : "", m->unit, m->unit[0] ? "]" : "");
	for (int k = 0; k < TL_ZMAP_LEVELS; k++)
		snprintf(item[nitems++], sizeof item[0], "%d %.4g", k, m->zlo + k * dz);
	snprintf(item[nitems++], sizeof item[0], "(to %.4g)", m->zhi);
	for (int k = 0; k < ZKEY_ROWS; k++)
		rows[k][0] = '\0';
	for (int i = 0; i < nitems; i++) {
		int n = canvas_text_cells(item[i]);
		if (len > 0 && len + 2 + n > w) {
			if (nrows + 1 >= ZKEY_ROWS)
				break;
			nrows++;
			len = 0;
		}
		if (len > 0) {
			strncat(rows[nrows], "  ", ZKEY_MAX - strlen(rows[nrows]) - 1);
			len += 2;
		}
		strncat(rows[nrows], item[i], ZKEY_MAX - strlen(rows[nrows]) - 1);
		len += n;
	}
	return nrows + 1;
}

/* The index of the grid value nearest v (v ascending, n >= 2), or -1 beyond half a step. */
static int
nearest_node(const double *v, int n, double x)
{
	double half = 0.5 * (v[n - 1] - v[0]) / (n - 1);
	int best = 0;

	for (int i = 1; i < n; i++)
		if (fabs(v[i] - x) < fabs(v[best] - x))
			best = i;
	return fabs(v[best] - x) <= half * (1 + 1e-9) ? best : -1;
}

/* The map's digits into the plot area: weak cells, so the series drawn after it
 * (a contour, an optimum) replace them where they pass. */
static void
draw_zmap(tl_canvas *c, const plot_area *a, const tl_zmap *m)
{
	if (a->xlog || a->ylog)
		return;
	if (m->grid) {
		for (int row = a->row; row < a->row + a->height; row++)
			for (int col = a->col; col < a->col + a->width; col++) {
				/* the cell's centre, in data units (the inverse of to_dots) */
				double u = (col - a->col) * c->dx + 0.5 * (c->dx - 1);
				double v = (row - a->row) * c->dy + 0.5 * (c->dy - 1);
				double x = a->xlo + u / (a->W > 1 ? a->W - 1 : 1) * (a->xhi - a->xlo);
				double y = a->yhi - v / (a->H > 1 ? a->H - 1 : 1) * (a->yhi - a->ylo);
				int i = nearest_node(m->x, m->nx, x), j = nearest_node(m->y, m->ny, y);
				int k = i >= 0 && j >= 0 ? tl_zmap_level(m, m->z[(size_t)j * m->nx + i]) : -1;
				if (k >= 0)
					canvas_put_weak(c, col, row, (uint32_t)('0' + k),
						 TL_ATTR_SERIES + k * TL_FIG_NCOLORS / TL_ZMAP_LEVELS);
			}
		return;
	}
	for (int q = 0; q < m->n; q++) {
		double fu, fv;
		int k = tl_zmap_level(m, m->z[q]);
		if (k < 0 || canvas_to_dots(a, m->x[q], m->y[q], &fu, &fv) != 0)
			continue;
		int u = (int)lround(fu), v = (int)lround(fv);
		if (u < 0 || v < 0 || u >= a->W || v >= a->H)
			continue;
		canvas_put_weak(c, a->col + u / c->dx, a->row + v / c->dy, (uint32_t)('0' + k),
			 TL_ATTR_SERIES + k * TL_FIG_NCOLORS / TL_ZMAP_LEVELS);
	}
}

#define MAX_TICKS 32
#define LEGEND_BELOW_MIN_ROWS 8   /* rows the panels keep before a legend row is taken */
#define PLOT_MIN_ROWS 6     /* rows of plot area worth giving up labels for */
#define TICK_LABEL_MAX 24

/*
 * The plot area's columns and ranges (a: row and height set) and the y tick
 * labels: their count, or -1 when the plot has no room.  *ylw: their width.
 */
static int
fit_y_labels(plot_area *a, const tl_panel *p, int x0, int w, int *ylw, double *yt,
	     char ylab[][TICK_LABEL_MAX], double *ystep)
{
	int nyt = 0;

	double rx0, rx1, ry0, ry1;
	tl_panel_range(p, 0, -1, &rx0, &rx1);
	tl_panel_range(p, 1, -1, &ry0, &ry1);
	if (a->xlog) {
		rx0 = log10(rx0);
		rx1 = log10(rx1);
	}
	if (a->ylog) {
		ry0 = log10(ry0);
		ry1 = log10(ry1);
	}
	/*
	 * The y tick labels set the plot width, and on an equal-aspect
	 * panel the width sets the y range and so the labels: iterate
	 * until the label width settles (two or three passes).
	 */
	for (int pass = 0; pass < 4; pass++) {
		int target = a->height / 3 < 2 ? 2 : a->height / 3 > 10 ? 10 : a->height / 3;
		int neww = 0;
		a->col = x0 + (*ylw) + 1;
		a->width = w - (*ylw) - 2;   /* one column of right margin for the last x label */
		if (a->width < 4)
			return -1;
		a->xlo = rx0;
		a->xhi = rx1;
		a->ylo = ry0;
		a->yhi = ry1;
		if (p->equal_aspect && !a->xlog && !a->ylog)
			equal_aspect(a);
		if (p->y.ncat > 0) {
			/* a category axis: its names at 1, 2, ... (inside the range) */
			nyt = 0;
			*ystep = 1;
			for (int i = 1; i <= p->y.ncat && nyt < MAX_TICKS; i++)
				if (i >= a->ylo && i <= a->yhi) {
					yt[nyt] = i;
					snprintf(ylab[nyt++], TICK_LABEL_MAX, "%s", p->y.cat[i - 1]);
				}
		} else {
			nyt = tl_axis_ticks(a->ylog ? pow(10, a->ylo) : a->ylo,
					    a->ylog ? pow(10, a->yhi) : a->yhi, a->ylog, target, yt,
					    MAX_TICKS, ystep);
			for (int i = 0; i < nyt; i++)
				tl_axis_tick_label(yt[i], *ystep, a->ylog, ylab[i], TICK_LABEL_MAX);
		}
		for (int i = 0; i < nyt; i++)
			if ((int)strlen(ylab[i]) > neww)
				neww = (int)strlen(ylab[i]);
		if (neww <= (*ylw) && (pass > 0 || neww == (*ylw)))
			break;
		(*ylw) = neww;
	}
	if ((*ylw) > a->col - 1 - x0)
		(*ylw) = a->col - 1 - x0;   /* labels never reach into the next panel */
	for (int i = 0; i < nyt; i++)
		ylab[i][(*ylw) < TICK_LABEL_MAX ? (*ylw) : TICK_LABEL_MAX - 1] = '\0';
	return nyt;
}

/* The marker lines (weak: series draw over them), and their labels above the plot. */
static void
draw_markers(tl_canvas *c, const plot_area *a, const tl_panel *p, int has_mlabel, int x0)
{
	const int unicode = c->mode != TL_TEXT_ASCII;

	for (int k = 0; k < p->nmarkers; k++) {
		const tl_marker *mk = &p->marker[k];
		double fu, fv;
		if (mk->vertical) {
			if (canvas_to_dots(a, mk->value, a->ylog ? pow(10, a->ylo) : a->ylo, &fu, &fv) != 0)
				continue;
			int u = (int)lround(fu);
			if (u < 0 || u >= a->W)
				continue;
			int col = a->col + u / c->dx;
			for (int r = a->row; r < a->row + a->height; r++)
				canvas_put_weak(c, col, r, unicode ? 0x2502 : '|', TL_ATTR_MARKER);
			if (has_mlabel && mk->label[0]) {
				int n = canvas_text_cells(mk->label);
				int start = col - n / 2;
				int free_run = 1;
				if (start < a->col)
					start = a->col;
				if (start + n > a->col + a->width)
					start = a->col + a->width - n;
				for (int i = start - 1; i <= start + n; i++) {
					int attr;
					const char *s = tl_canvas_cell(c, i, a->row - 1, &attr);
					if (s[0] && strcmp(s, " ") != 0)
						free_run = 0;
				}
				if (free_run && start >= x0)
					canvas_put_text(c, start, a->row - 1, mk->label, TL_ATTR_MARKER, n);
			}
		} else {
			if (canvas_to_dots(a, a->xlog ? pow(10, a->xlo) : a->xlo, mk->value, &fu, &fv) != 0)
				continue;
			int v = (int)lround(fv);
			if (v < 0 || v >= a->H)
				continue;
			int r = a->row + v / c->dy;
			for (int col = a->col; col < a->col + a->width; col++)
				/* dotted: '─' is the first series' legend sample */
				canvas_put_weak(c, col, r, unicode ? 0x2508 : '.', TL_ATTR_MARKER);
		}
	}
}

/* The axis lines and the y ticks with their labels (ylw wide). */
static void
draw_y_axis(tl_canvas *c, const plot_area *a, int nyt, const double *yt,
	    char ylab[][TICK_LABEL_MAX], int ylw)
{
	const int unicode = c->mode != TL_TEXT_ASCII;

	for (int r = a->row; r < a->row + a->height; r++)
		canvas_put_char(c, a->col - 1, r, unicode ? 0x2502 : '|', TL_ATTR_AXIS);
	for (int col = a->col; col < a->col + a->width; col++)
		canvas_put_char(c, col, a->row + a->height, unicode ? 0x2500 : '-', TL_ATTR_AXIS);
	canvas_put_char(c, a->col - 1, a->row + a->height, unicode ? 0x2514 : '+', TL_ATTR_AXIS);
	{
		int last_row = -1;
		for (int i = 0; i < nyt; i++) {
			double fu, fv;
			double yv = a->ylog ? yt[i] : yt[i];
			if (canvas_to_dots(a, a->xlog ? pow(10, a->xlo) : a->xlo, yv, &fu, &fv) != 0)
				continue;
			int v = (int)lround(fv);
			if (v < 0 || v >= a->H)
				continue;
			int r = a->row + v / c->dy;
			if (r == last_row)
				continue;
			last_row = r;
			canvas_put_char(c, a->col - 1, r, unicode ? 0x2524 : '+', TL_ATTR_AXIS);
			canvas_put_text(c, a->col - 1 - (int)strlen(ylab[i]), r, ylab[i], TL_ATTR_LABEL,
				 ylw);
		}
	}
}

/* The x ticks and their labels under the axis, left to right without overlap. */
static void
draw_x_ticks(tl_canvas *c, const plot_area *a, int x0, int w)
{
	const int unicode = c->mode != TL_TEXT_ASCII;
	char xlab[MAX_TICKS][TICK_LABEL_MAX];
	double xt[MAX_TICKS], xstep;
	int nxt;

	int target = a->width / 9 < 2 ? 2 : a->width / 9;
	int next_free = x0;
	double lo = a->xlog ? pow(10, a->xlo) : a->xlo, hi = a->xlog ? pow(10, a->xhi) : a->xhi;
	nxt = tl_axis_ticks(lo, hi, a->xlog, target, xt, MAX_TICKS, &xstep);
	for (int i = 0; i < nxt; i++) {
		double fu, fv;
		if (canvas_to_dots(a, xt[i], a->ylog ? pow(10, a->ylo) : a->ylo, &fu, &fv) != 0)
			continue;
		int u = (int)lround(fu);
		if (u < 0 || u >= a->W)
			continue;
		int col = a->col + u / c->dx;
		tl_axis_tick_label(xt[i], xstep, a->xlog, xlab[i], TICK_LABEL_MAX);
		int n = (int)strlen(xlab[i]);
		int start = col - (n - 1) / 2;
		if (start + n > x0 + w)
			start = x0 + w - n;
		if (start < next_free)
			continue;
		canvas_put_char(c, col, a->row + a->height, unicode ? 0x252C : '+', TL_ATTR_AXIS);
		canvas_put_text(c, start, a->row + a->height + 1, xlab[i], TL_ATTR_LABEL, n);
		next_free = start + n + 1;
	}
}

/* The x title under the tick labels, or (merged) at the right end of their row. */
static void
draw_x_title(tl_canvas *c, const plot_area *a, int x0, int w, const char *xtitle,
	     int xtitle_merged)
{
	if (xtitle[0] && !xtitle_merged) {
		canvas_put_centred(c, a->col, a->row + a->height + 2, a->width, xtitle, TL_ATTR_LABEL);
	} else if (xtitle_merged) {
		/* at the right end of the tick-label row, if those cells are free */
		int n = canvas_text_cells(xtitle), start = x0 + w - 1 - n, free_run = 1;
		for (int i = start - 1; i < x0 + w - 1 && start >= a->col; i++)
			if (strcmp(tl_canvas_cell(c, i, a->row + a->height + 1, NULL), " ") != 0)
				free_run = 0;
		if (free_run && start >= a->col)
			canvas_put_text(c, start, a->row + a->height + 1, xtitle, TL_ATTR_LABEL, n);
	}
}

/* Panel index drawn: its plot area, for tl_canvas_area_of and tl_canvas_map. */
static void
record_area(tl_canvas *c, const plot_area *a, int index)
{
	c->drawn[index] = 1;
	c->area[index].col = a->col;
	c->area[index].row = a->row;
	c->area[index].width = a->width;
	c->area[index].height = a->height;
	c->area[index].dots_x = c->dx;
	c->area[index].dots_y = c->dy;
	c->area[index].xlog = a->xlog;
	c->area[index].ylog = a->ylog;
	c->area[index].xlo = a->xlog ? pow(10, a->xlo) : a->xlo;
	c->area[index].xhi = a->xlog ? pow(10, a->xhi) : a->xhi;
	c->area[index].ylo = a->ylog ? pow(10, a->ylo) : a->ylo;
	c->area[index].yhi = a->ylog ? pow(10, a->yhi) : a->yhi;
}

/*
 * One panel into [x0, x0 + w) x [y0, y0 + h): the row budget (its titles,
 * legend, marker labels and map key), then the plot area's layers.
 */
static void
draw_panel(tl_canvas *c, const tl_panel *p, int frame, int x0, int y0, int w, int h,
	   int index)
{
	char ytitle[2 * TL_FIG_TEXT_MAX + 4], xtitle[2 * TL_FIG_TEXT_MAX + 4];
	char ylab[MAX_TICKS][TICK_LABEL_MAX];
	double yt[MAX_TICKS], ystep;
	int row = y0, bottom = y0 + h;   /* rows [row, bottom) still free */
	int lw = legend_width(p), ytw, nyt, ylw = 0, has_mlabel = 0, xtitle_merged = 0;
	int zrows = 0;
	char zkey[ZKEY_ROWS][ZKEY_MAX];
	plot_area a;

	if (h < 1 || w < 1)
		return;
	if (c->legend_below == index)
		lw = 0;   /* on the figure's bottom row instead */
	tl_axis_title(&p->y, ytitle, sizeof ytitle);
	tl_axis_title(&p->x, xtitle, sizeof xtitle);
	ytw = canvas_text_cells(ytitle);
	if (p->zmap)
		zrows = zmap_key(p->zmap, w - 1, zkey);
	for (int k = 0; k < p->nmarkers; k++)
		if (p->marker[k].vertical && p->marker[k].label[0])
			has_mlabel = 1;
	/*
	 * Row budget: title, y title and legend (one row, or two when they do
	 * not fit side by side), marker labels, plot, axis, tick labels, x
	 * title.  When the plot would get fewer than PLOT_MIN_ROWS rows, give
	 * up in turn the marker labels, the second header row, and the x-title
	 * row (the x title then goes at the right end of the tick-label row
	 * when there is room).
	 */
	{
		int title_rows = p->title[0] ? 1 : 0;
		int header_rows = (ytw || lw) ? ((ytw && lw && ytw + 2 + lw > w - 1) ? 2 : 1) : 0;
		int xtitle_row = xtitle[0] ? 1 : 0;
		for (;;) {
			int plot_rows = h - title_rows - header_rows - has_mlabel - 2 - xtitle_row - zrows;
			if (plot_rows >= PLOT_MIN_ROWS)
				break;
			if (zrows > 1)
				zrows = 1;   /* the key's first row: the label and the low digits */
			else if (has_mlabel)
				has_mlabel = 0;
			else if (header_rows == 2)
				header_rows = 1;
			else if (xtitle_row)
				xtitle_row = 0;
			else
				break;
		}
		xtitle_merged = xtitle[0] && !xtitle_row;
		if (title_rows)
			canvas_put_centred(c, x0, row++, w - 1, p->title, TL_ATTR_TITLE);
		if (header_rows == 2) {
			canvas_put_text(c, x0, row++, ytitle, TL_ATTR_LABEL, w - 1);
			draw_legend(c, p, x0 + (lw < w - 1 ? w - 1 - lw : 0), row++, w - 1);
		} else if (header_rows == 1) {
			canvas_put_text(c, x0, row, ytitle, TL_ATTR_LABEL, w - 1);
			if (lw) {
				int lx = x0 + w - 1 - lw;   /* a blank column before the next panel */
				if (lx < x0 + ytw + 2)
					lx = x0 + ytw + 2;
				draw_legend(c, p, lx, row, x0 + w - 1 - lx);
			}
			row++;
		}
		if (has_mlabel)
			row++;   /* the marker label row */
		bottom -= 2 + xtitle_row;   /* the x axis line, the tick labels, the x title */
		/* a map's key under everything else of the panel */
		for (int k = 0; k < zrows && bottom > row; k++)
			canvas_put_text(c, x0, y0 + h - zrows + k, zkey[k], TL_ATTR_LABEL, w - 1);
		bottom -= zrows;
	}

	a.row = row;
	a.height = bottom - row;
	a.xlog = p->x.log;
	a.ylog = p->y.log;
	if (a.height < 2)
		return;
	if ((nyt = fit_y_labels(&a, p, x0, w, &ylw, yt, ylab, &ystep)) < 0)
		return;
	a.W = a.width * c->dx;
	a.H = a.height * c->dy;

	/* a map first: marker lines show where it leaves cells blank, series draw over it */
	if (p->zmap)
		draw_zmap(c, &a, p->zmap);
	/* marker lines (weak: series draw over them) */
	draw_markers(c, &a, p, has_mlabel, x0);

	for (int k = 0; k < p->nseries; k++)
		canvas_draw_series(c, &a, &p->series[k], frame);
	/* marks last: no later curve's dots cover them */
	for (int k = 0; k < p->nseries; k++)
		canvas_draw_marks(c, &a, &p->series[k], frame);

	/* axes */
	draw_y_axis(c, &a, nyt, yt, ylab, ylw);
	draw_x_ticks(c, &a, x0, w);
	draw_x_title(c, &a, x0, w, xtitle, xtitle_merged);
	record_area(c, &a, index);
}

tl_status
tl_canvas_draw(tl_canvas *c, const tl_figure *fig, int frame, tl_text_mode mode, tl_error *err)
{
	int rows, cols, top = 0, bottom = c->h;
	tl_status st = tl_figure_check(fig, err);

	if (st != TL_OK)
		return st;
	if (frame < 0 || frame >= fig->nframes)
		return tl_error_set(err, TL_ERR_RANGE, "frame %d of a figure with %d", frame,
				    fig->nframes);
	tl_canvas_clear(c);
	c->mode = mode;
	c->dx = mode == TL_TEXT_ASCII ? 1 : 2;
	c->dy = mode == TL_TEXT_BRAILLE ? 4 : mode == TL_TEXT_BLOCK ? 2 : 1;
	c->nareas = fig->npanels;
	memset(c->drawn, 0, sizeof c->drawn);
	if (fig->title[0] || (fig->frame_title && fig->frame_title[frame][0])) {
		char t[2 * TL_FIG_TEXT_MAX + 8];
		if (fig->frame_title && fig->frame_title[frame][0])
			snprintf(t, sizeof t, "%s%s%s", fig->title, fig->title[0] ? " - " : "",
				 fig->frame_title[frame]);
		else
			snprintf(t, sizeof t, "%s", fig->title);
		canvas_put_centred(c, 0, top++, c->w, t, TL_ATTR_TITLE);
	}
	if (fig->note[0] && bottom - top > 2) {
		/* the note whole when it fits in a few rows: wrapped, not cut at the width */
		int rows_n = canvas_put_note(c, c->w, bottom, (bottom - top - 2) / 4 > 0 ? (bottom - top - 2) / 4 : 1,
				      fig->note, TL_ATTR_LABEL);
		bottom -= rows_n;
	}
	/* a legend the figure wants below the panels gets a row there when it
	 * fits; so does one too wide for its panel's header (a grid of narrow
	 * panels on a 78-column pipe), which would otherwise be cut */
	c->legend_below = -1;
	choose_grid(fig, c->w, bottom - top, &rows, &cols);
	for (int i = 0; i < fig->npanels && c->legend_below < 0; i++) {
		const tl_panel *p = &fig->panel[i];
		int lw = legend_width(p);
		int too_wide = cols > 0 && lw > c->w / cols - 1;
		if (p->legend && (p->legend_pos == TL_LEGEND_BELOW || too_wide) && lw > 0 &&
		    lw <= c->w && bottom - top > LEGEND_BELOW_MIN_ROWS) {
			c->legend_below = i;
			draw_legend(c, p, (c->w - lw) / 2, --bottom, lw);
		}
	}
	choose_grid(fig, c->w, bottom - top, &rows, &cols);
	for (int i = 0; i < fig->npanels; i++) {
		int r = i / cols, k = i % cols;
		int x0 = k * c->w / cols, x1 = (k + 1) * c->w / cols;
		int y0 = top + r * (bottom - top) / rows, y1 = top + (r + 1) * (bottom - top) / rows;
		draw_panel(c, &fig->panel[i], frame, x0, y0, x1 - x0, y1 - y0, i);
	}
	return TL_OK;
}

int
tl_canvas_area_of(const tl_canvas *c, int i, tl_canvas_area *area)
{
	if (i < 0 || i >= c->nareas || !c->drawn[i])
		return -1;
	*area = c->area[i];
	return 0;
}

int
tl_canvas_map(const tl_canvas *c, int i, double x, double y, int *col, int *row)
{
	tl_canvas_area ar;
	plot_area a;
	double fu, fv;
	int u, v;

	if (tl_canvas_area_of(c, i, &ar) != 0)
		return -1;
	a.col = ar.col;
	a.row = ar.row;
	a.width = ar.width;
	a.height = ar.height;
	a.W = ar.width * ar.dots_x;
	a.H = ar.height * ar.dots_y;
	a.xlog = ar.xlog;
	a.ylog = ar.ylog;
	a.xlo = ar.xlog ? log10(ar.xlo) : ar.xlo;
	a.xhi = ar.xlog ? log10(ar.xhi) : ar.xhi;
	a.ylo = ar.ylog ? log10(ar.ylo) : ar.ylo;
	a.yhi = ar.ylog ? log10(ar.yhi) : ar.yhi;
	if (canvas_to_dots(&a, x, y, &fu, &fv) != 0)
		return -1;
	u = (int)lround(fu);
	v = (int)lround(fv);
	if (u < 0 || v < 0 || u >= a.W || v >= a.H)
		return -1;
	*col = a.col + u / ar.dots_x;
	*row = a.row + v / ar.dots_y;
	return 0;
}
