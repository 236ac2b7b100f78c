/*
 * test_plot_text.c - text plots: known curves land on the cells the
 * documented mapping (canvas.h) gives, series are told apart, labels are
 * there, the ASCII fallback writes ASCII only; nice ticks and labels.
 */
#include "config.h"
#include "plot/canvas.h"
#include "plot/figure.h"
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NPTS 201

/* A figure of one panel with fixed ranges and the given curves. */
static tl_figure *
panel_figure(double x0, double x1, double y0, double y1, tl_panel **pp)
{
	tl_figure *fig = tl_figure_alloc("Known curves");
	tl_panel *p = tl_figure_add_panel(fig, "panel title", NULL);

	tl_axis_set(&p->x, "time", "s");
	tl_axis_set(&p->y, "height", "m");
	tl_axis_range(&p->x, x0, x1);
	tl_axis_range(&p->y, y0, y1);
	*pp = p;
	return fig;
}

static void
line_points(double x0, double x1, double ya, double yb, double *x, double *y)
{
	for (int i = 0; i < NPTS; i++) {
		x[i] = x0 + (x1 - x0) * i / (NPTS - 1);
		y[i] = ya + (yb - ya) * i / (NPTS - 1);
	}
}

/* Whether a cell shows series colour c. */
static int
is_series(const tl_canvas *c, int col, int row, int color)
{
	int attr;
	const char *s = tl_canvas_cell(c, col, row, &attr);
	return attr == TL_ATTR_SERIES + color && strcmp(s, " ") != 0;
}

/* Does any row of the canvas contain text? */
static int
canvas_has(const tl_canvas *c, const char *text)
{
	char buf[8192];

	for (int r = 0; r < tl_canvas_height(c); r++) {
		tl_canvas_row(c, r, buf, sizeof buf);
		if (strstr(buf, text))
			return 1;
	}
	return 0;
}

/* A horizontal line y = 0 in [-1, 1]: exactly the middle dot row, every column. */
static void
test_horizontal(tl_text_mode mode, const char *name)
{
	double x[NPTS], y[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, -1, 1, &p);
	tl_canvas_area a;
	int ok_row = 1, ok_other = 1, found = 0;

	line_points(0, 10, 0, 0, x, y);
	tl_panel_add_series(p, "zero", x, y, NPTS, 1, NULL);
	/* several heights: y = 0 is a dot row when H - 1 is even, else a tie rounded up */
	for (int h = 20; h < 24; h++) {
		tl_canvas *c = tl_canvas_alloc(60, h);
		tl_canvas_draw(c, fig, 0, mode, NULL);
		if (tl_canvas_area_of(c, 0, &a) == 0) {
			/* v = round((Yhi - 0)/(Yhi - Ylo) (H - 1)), lround: halves away from 0 */
			int v = (int)lround(0.5 * (a.height * a.dots_y - 1));
			int row = a.row + v / a.dots_y;
			found = 1;
			for (int col = a.col; col < a.col + a.width; col++) {
				if (!is_series(c, col, row, 0))
					ok_row = 0;
				for (int r = a.row; r < a.row + a.height; r++)
					if (r != row && is_series(c, col, r, 0))
						ok_other = 0;
			}
			if (mode == TL_TEXT_BRAILLE) {
				/* both dot columns of braille row v % 4: bits from the Unicode chart */
				static const unsigned bits[4] = { 0x01 | 0x08, 0x02 | 0x10, 0x04 | 0x20,
								  0x40 | 0x80 };
				unsigned cp = 0x2800 + bits[v % 4];
				char want[4] = { (char)(0xE0 | (cp >> 12)), (char)(0x80 | ((cp >> 6) & 0x3F)),
						 (char)(0x80 | (cp & 0x3F)), 0 };
				CHECK(strcmp(tl_canvas_cell(c, a.col + a.width / 2, row, NULL), want) == 0,
				      "%s: braille cell of the line is '%s', expected '%s'", name,
				      tl_canvas_cell(c, a.col + a.width / 2, row, NULL), want);
			}
			if (mode == TL_TEXT_ASCII)
				CHECK(strcmp(tl_canvas_cell(c, a.col + 3, row, NULL), "*") == 0,
				      "ascii: the first series is drawn with '*'");
			{
				int col, r;
				CHECK(tl_canvas_map(c, 0, 5.0, 0.0, &col, &r) == 0 && r == row,
				      "%s: tl_canvas_map(5, 0) gives row %d, expected %d", name, r, row);
			}
		}
		tl_canvas_free(c);
	}
	CHECK(found, "%s: the panel was drawn", name);
	CHECK(ok_row, "%s: the line y = 0 misses a cell of its row", name);
	CHECK(ok_other, "%s: the line y = 0 leaks into another row", name);
	tl_figure_free(fig);
}

/* The diagonal y = x on [0,1]^2, ASCII: the dot of each column is the rounded line. */
static void
test_diagonal(void)
{
	double x[NPTS], y[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 1, 0, 1, &p);
	tl_canvas *c = tl_canvas_alloc(70, 24);
	tl_canvas_area a;
	int bad = 0, cols = 0;

	line_points(0, 1, 0, 1, x, y);
	tl_panel_add_series(p, "diagonal", x, y, NPTS, 1, NULL);
	tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, NULL);
	CHECK(tl_canvas_area_of(c, 0, &a) == 0, "diagonal: panel drawn");
	CHECK(a.width > a.height, "diagonal: x is the major axis (%d x %d)", a.width, a.height);
	for (int u = 0; u < a.width; u++) {
		double vexact = (a.height - 1) * (1.0 - (double)u / (a.width - 1));
		double frac = vexact - floor(vexact);
		int v = (int)lround(vexact);
		int hit = is_series(c, a.col + u, a.row + v, 0);
		if (fabs(frac - 0.5) < 1e-9)   /* a tie: either neighbour is right */
			hit = is_series(c, a.col + u, a.row + (int)floor(vexact), 0) ||
			      is_series(c, a.col + u, a.row + (int)ceil(vexact), 0);
		if (!hit)
			bad++;
		cols++;
	}
	CHECK(bad == 0, "diagonal: %d of %d columns miss the rounded line", bad, cols);
	CHECK(is_series(c, a.col, a.row + a.height - 1, 0), "diagonal starts bottom left");
	CHECK(is_series(c, a.col + a.width - 1, a.row, 0), "diagonal ends top right");
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* A marker line at x = 1.82 Hz on [0, 35]: its column is marked, labelled, in every mode. */
static void
test_marker(tl_text_mode mode, const char *name)
{
	double x[NPTS], y[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 35, 0, 2, &p);
	tl_canvas *c = tl_canvas_alloc(78, 30);
	tl_canvas_area a;
	const char *glyph = mode == TL_TEXT_ASCII ? "|" : "\xe2\x94\x82";   /* U+2502 */
	int u, col, marked = 0, attr;

	line_points(0, 35, 1.5, 1.5, x, y);
	tl_panel_add_series(p, "flat", x, y, NPTS, 1, NULL);
	tl_panel_add_marker(p, 1, 1.82, "1.82", NULL);
	tl_canvas_draw(c, fig, 0, mode, NULL);
	tl_canvas_area_of(c, 0, &a);
	u = (int)lround(1.82 / 35.0 * (a.width * a.dots_x - 1));
	col = a.col + u / a.dots_x;
	for (int r = a.row; r < a.row + a.height; r++) {
		const char *s = tl_canvas_cell(c, col, r, &attr);
		if (strcmp(s, glyph) == 0 && attr == TL_ATTR_MARKER)
			marked++;
	}
	/* every row but the one the flat curve crosses */
	CHECK(marked == a.height - 1, "%s: marker column %d has %d marked cells, expected %d",
	      name, col, marked, a.height - 1);
	CHECK(strcmp(tl_canvas_cell(c, col + 1, a.row + 2, NULL), " ") == 0,
	      "%s: the column right of the marker is blank", name);
	CHECK(canvas_has(c, "1.82"), "%s: the marker label is drawn", name);
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* Two series: distinct glyphs (ASCII), distinct attributes, distinct dash (Unicode). */
static void
test_two_series(void)
{
	double x[NPTS], y1[NPTS], y2[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, -1, 1, &p);
	tl_canvas *c = tl_canvas_alloc(60, 21);
	tl_canvas_area a;
	tl_series *s;
	int r1, r2, col, n1 = 0, n2 = 0, glyph_ok = 1;

	line_points(0, 10, 0.5, 0.5, x, y1);
	line_points(0, 10, -0.5, -0.5, x, y2);
	tl_panel_add_series(p, "upper", x, y1, NPTS, 1, NULL);
	s = tl_panel_add_series(p, "lower", x, y2, NPTS, 1, NULL);
	s->dash = 1;
	tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, NULL);
	tl_canvas_area_of(c, 0, &a);
	tl_canvas_map(c, 0, 5, 0.5, &col, &r1);
	tl_canvas_map(c, 0, 5, -0.5, &col, &r2);
	CHECK(r1 < r2, "upper above lower");
	for (int k = a.col; k < a.col + a.width; k++) {
		if (strcmp(tl_canvas_cell(c, k, r1, NULL), "*") != 0 || !is_series(c, k, r1, 0))
			glyph_ok = 0;
		if (strcmp(tl_canvas_cell(c, k, r2, NULL), "o") != 0 || !is_series(c, k, r2, 1))
			glyph_ok = 0;
	}
	CHECK(glyph_ok, "ascii: series 1 all '*' (colour 0), series 2 all 'o' (colour 1), solid");
	CHECK(canvas_has(c, "*** upper") && canvas_has(c, "ooo lower"),
	      "ascii legend shows each glyph with its label");
	tl_canvas_draw(c, fig, 0, TL_TEXT_BRAILLE, NULL);
	tl_canvas_area_of(c, 0, &a);
	tl_canvas_map(c, 0, 5, 0.5, &col, &r1);
	tl_canvas_map(c, 0, 5, -0.5, &col, &r2);
	for (int k = a.col; k < a.col + a.width; k++) {
		n1 += is_series(c, k, r1, 0);
		n2 += is_series(c, k, r2, 1);
	}
	CHECK(n1 == a.width, "braille: the solid series fills its row (%d of %d)", n1, a.width);
	/* dashed 5 on, 3 off (dots), 2 dots per cell: 5/8 of the dots, gaps of whole cells */
	CHECK(n2 < a.width && n2 > a.width / 2, "braille: the dashed series has gaps (%d of %d)",
	      n2, a.width);
	CHECK(canvas_has(c, "\xe2\x94\x80\xe2\x94\x80\xe2\x94\x80 upper"),
	      "braille legend: solid sample");
	CHECK(canvas_has(c, "\xe2\x95\x8c\xe2\x95\x8c\xe2\x95\x8c lower"),
	      "braille legend: dashed sample");
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/*
 * Dash styles stay distinct on a steep curve, the case of the impact's
 * rise (issue: with NO_COLOR its flexible, rigid and sled curves looked the
 * same in braille).  Each style alone on the same curve: of the cells the
 * solid curve lights, the share each style lights.  A dash must leave
 * gaps of whole cells, a dot must be sparse, and the two must differ.
 */
static double
lit_share(const double *x, const double *y, int n, int dash, tl_text_mode mode)
{
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, -1, 1, &p), *ref;
	tl_canvas *c = tl_canvas_alloc(60, 24), *cr = tl_canvas_alloc(60, 24);
	tl_series *s;
	int path = 0, lit = 0;

	s = tl_panel_add_series(p, "curve", x, y, n, 1, NULL);
	s->dash = dash;
	ref = panel_figure(0, 10, -1, 1, &p);
	tl_panel_add_series(p, "curve", x, y, n, 1, NULL);
	tl_canvas_draw(c, fig, 0, mode, NULL);
	tl_canvas_draw(cr, ref, 0, mode, NULL);
	for (int row = 0; row < 24; row++)
		for (int col = 0; col < 60; col++)
			if (is_series(cr, col, row, 0)) {
				path++;
				lit += is_series(c, col, row, 0);
			}
	tl_canvas_free(c);
	tl_canvas_free(cr);
	tl_figure_free(fig);
	tl_figure_free(ref);
	return path ? (double)lit / path : 0.0;
}

static void
test_dash_steep(void)
{
	static const char *const what[4] = { "solid", "dashed", "dotted", "dash-dot" };
	static const tl_text_mode modes[2] = { TL_TEXT_BRAILLE, TL_TEXT_BLOCK };
	double x[NPTS], y[NPTS];

	/* a pulse's rise and fall: up 2 in a tenth of the width, then down */
	for (int i = 0; i < NPTS; i++) {
		x[i] = 10.0 * i / (NPTS - 1);
		y[i] = -1 + 2 * exp(-pow((x[i] - 3) / 0.6, 2));
	}
	for (int m = 0; m < 2; m++) {
		double share[4];
		for (int d = 0; d < 4; d++) {
			share[d] = lit_share(x, y, NPTS, d, modes[m]);
			printf("  %s %s: %.0f %% of the solid curve's cells\n",
			       m ? "block" : "braille", what[d], 100 * share[d]);
		}
		CHECK(share[0] == 1.0, "%s: solid lights its own cells", what[0]);
		CHECK(share[1] >= 0.5 && share[1] <= 0.8, "%s: dashed lights %.0f %% of the cells "
		      "(a dash, then a gap of whole cells: 50-80 %%)", m ? "block" : "braille",
		      100 * share[1]);
		CHECK(share[2] <= 0.45, "%s: dotted lights %.0f %% of the cells (sparse: <= 45 %%)",
		      m ? "block" : "braille", 100 * share[2]);
		CHECK(share[3] >= 0.5 && share[3] <= 0.85,
		      "%s: dash-dot lights %.0f %% of the cells (50-85 %%)", m ? "block" : "braille",
		      100 * share[3]);
		CHECK(share[1] - share[2] >= 0.2, "%s: dashed (%.0f %%) and dotted (%.0f %%) differ",
		      m ? "block" : "braille", 100 * share[1], 100 * share[2]);
	}
}

/*
 * Every series of a panel distinct without colour (NO_COLOR): eight series
 * of one colour with the panel's styles in turn (tl_series_nth_style), and a
 * horizontal reference line.  The legend's samples differ pairwise and none
 * is the reference line's glyph; a series with a mark shows its glyph on
 * its own curve's row; the (dash, mark) pairs stay unique for 16 series.
 */
static void
test_distinct_styles(void)
{
	enum { NS = 8 };
	double x[NPTS], y[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, 0, NS, &p);
	tl_canvas *c = tl_canvas_alloc(120, 40);
	char row[8192], sample[NS][32];
	int nsample = 0;

	for (int k = 0; k < NS; k++) {
		char lab[8];
		tl_series *s;
		snprintf(lab, sizeof lab, "S%d", k);
		line_points(0, 10, k + 0.5, k + 0.5, x, y);
		s = tl_panel_add_series(p, lab, x, y, NPTS, 1, NULL);
		s->color = 0;
		tl_series_nth_style(s, k);
	}
	tl_panel_add_marker(p, 0, 0.25, "", NULL);
	CHECK(tl_canvas_draw(c, fig, 0, TL_TEXT_BRAILLE, NULL) == TL_OK, "styles: drawn");
	for (int r = 0; r < tl_canvas_height(c) && nsample == 0; r++) {
		char *e;
		tl_canvas_row(c, r, row, sizeof row);
		if (strstr(row, " S0") == NULL || strstr(row, " S7") == NULL)
			continue;
		/* entries "SAMPLE Sk" two blanks apart: the sample is the text before " Sk" */
		for (int k = 0; k < NS; k++) {
			char lab[8];
			snprintf(lab, sizeof lab, " S%d", k);
			e = strstr(row, lab);
			if (e == NULL)
				break;
			char *b = e;
			while (b > row && b[-1] != ' ')
				b--;
			snprintf(sample[nsample], sizeof sample[nsample], "%.*s", (int)(e - b), b);
			nsample++;
		}
	}
	CHECK(nsample == NS, "styles: the legend row holds all %d entries (%d)", NS, nsample);
	for (int i = 0; i < nsample; i++) {
		CHECK(strstr(sample[i], "\xe2\x94\x88") == NULL,
		      "styles: S%d's sample '%s' is the reference line's glyph", i, sample[i]);
		for (int j = 0; j < i; j++)
			CHECK(strcmp(sample[i], sample[j]) != 0, "styles: S%d and S%d share the sample '%s'",
			      j, i, sample[i]);
	}
	for (int k = 0; k < NS; k++) {
		const tl_series *s = &p->series[k];
		int col, r;
		char g[2] = { s->mark > 0 ? TL_FIG_MARKS[s->mark - 1] : 0, 0 };
		if (!s->mark)
			continue;
		CHECK(tl_canvas_map(c, 0, 5.0, k + 0.5, &col, &r) == 0, "styles: S%d maps", k);
		tl_canvas_row(c, r, row, sizeof row);
		CHECK(strstr(row, g) != NULL, "styles: S%d's mark '%s' is not on its row: %s", k, g, row);
	}
	for (int i = 0; i < 16; i++)
		for (int j = 0; j < i; j++) {
			tl_series a, b;
			tl_series_nth_style(&a, i);
			tl_series_nth_style(&b, j);
			CHECK(a.dash != b.dash || a.mark != b.mark, "styles: series %d and %d alike", j, i);
		}
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* Titles, axis titles and tick labels appear. */
static void
test_labels(void)
{
	double x[NPTS], y[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, -1, 1, &p);
	tl_canvas *c = tl_canvas_alloc(78, 22);

	line_points(0, 10, -1, 1, x, y);
	tl_panel_add_series(p, "ramp", x, y, NPTS, 1, NULL);
	snprintf(fig->note, sizeof fig->note, "the note line");
	tl_canvas_draw(c, fig, 0, TL_TEXT_BRAILLE, NULL);
	CHECK(canvas_has(c, "Known curves"), "figure title");
	CHECK(canvas_has(c, "panel title"), "panel title");
	CHECK(canvas_has(c, "time [s]"), "x-axis title with unit");
	CHECK(canvas_has(c, "height [m]"), "y-axis title with unit");
	CHECK(canvas_has(c, "the note line"), "note");
	/* a note wider than the canvas is wrapped at blanks, not cut (plot modes --text's footnote) */
	snprintf(fig->note, sizeof fig->note, "%s",
		 "real part of the complex shape (largest joint rotation 1, real); drawn at 15 % of "
		 "the chain length or 20 deg at most");
	tl_canvas_draw(c, fig, 0, TL_TEXT_BRAILLE, NULL);
	CHECK(canvas_has(c, "real part of the complex shape"), "a long note: its start");
	CHECK(canvas_has(c, "or 20 deg at most"), "a long note: its end is drawn, on a row of its own");
	CHECK(canvas_has(c, "known curves") || canvas_has(c, "Known curves"),
	      "a long note: the title is still there");
	CHECK(canvas_has(c, "10"), "x tick label 10");
	CHECK(canvas_has(c, "-1.0\xe2\x94\xa4"), "y tick label -1.0 at a tick");
	{
		char buf[64];
		size_t need = tl_canvas_row(c, 0, buf, 8);
		CHECK(need > 8 && strlen(buf) < 8, "tl_canvas_row reports the length it needs");
	}
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/*
 * Narrow panels: a title too long is cut after a whole part ("mode 1:
 * 1.00 Hz", not "mode 1: 1.00 Hz, ze"), and a legend the figure wants
 * below the panels gets a row of its own, whole, where a panel's header
 * had cut it.
 */
static void
test_narrow_titles_and_legend(void)
{
	double x[NPTS], y[NPTS], y2[NPTS];
	tl_figure *fig = tl_figure_alloc("Mode shapes: a long figure title, with parts");
	tl_canvas *c = tl_canvas_alloc(78, 22);
	char row[512];
	int legend_rows = 0;

	line_points(0, 10, -1, 1, x, y);
	line_points(0, 10, 1, -1, x, y2);
	for (int k = 0; k < 4; k++) {
		char t[64];
		tl_panel *p;
		snprintf(t, sizeof t, "mode %d: %d.00 Hz, zeta 0.147", k + 1, k + 1);
		p = tl_figure_add_panel(fig, t, NULL);
		tl_axis_set(&p->x, "x forward", "m");
		tl_axis_set(&p->y, "z up", "m");
		tl_panel_add_series(p, "posture", x, y, NPTS, 1, NULL);
		tl_panel_add_series(p, "mode shape", x, y2, NPTS, 1, NULL);
		p->legend = k == 0;
		p->legend_pos = TL_LEGEND_BELOW;
	}
	fig->rows = 1;
	fig->cols = 4;
	tl_canvas_draw(c, fig, 0, TL_TEXT_BRAILLE, NULL);
	CHECK(canvas_has(c, "mode 1: 1.00 Hz "), "a panel title cut after a whole part");
	CHECK(!canvas_has(c, "Hz, z"), "no title cut inside its last part");
	for (int r = 0; r < tl_canvas_height(c); r++) {
		tl_canvas_row(c, r, row, sizeof row);
		if (strstr(row, "posture"))
			legend_rows++;
		if (strstr(row, "posture"))
			CHECK(strstr(row, "mode shape") != NULL, "the legend row is whole: '%s'", row);
	}
	CHECK(legend_rows == 1, "one legend row, got %d", legend_rows);
	tl_canvas_row(c, tl_canvas_height(c) - 1, row, sizeof row);
	CHECK(strstr(row, "mode shape") != NULL, "the legend is on the bottom row: '%s'", row);
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* ASCII mode: only bytes below 0x80, whatever the labels hold. */
static void
test_ascii_only(void)
{
	double x[NPTS], y[NPTS];
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, -1, 1, &p);
	tl_canvas *c = tl_canvas_alloc(78, 22);
	char buf[8192];
	int high = 0, ctrl = 0;

	tl_fig_text(fig->title, "z\xce\xb6 caf\xc3\xa9 \xe2\x94\x82 bad\xff\x80 tab\tnl\n");
	tl_fig_text(p->title, "\xe2\x9c\x93 check");
	line_points(0, 10, -1, 1, x, y);
	tl_panel_add_series(p, "\xce\xb6 ramp", x, y, NPTS, 1, NULL);
	tl_panel_add_marker(p, 1, 4.0, "\xce\xb6=4", NULL);
	tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, NULL);
	for (int r = 0; r < 22; r++) {
		tl_canvas_row(c, r, buf, sizeof buf);
		for (const unsigned char *s = (const unsigned char *)buf; *s; s++) {
			if (*s >= 0x80)
				high++;
			if (*s < 0x20 || *s == 0x7F)
				ctrl++;
		}
	}
	CHECK(high == 0, "ascii mode wrote %d bytes >= 0x80", high);
	CHECK(ctrl == 0, "ascii mode wrote %d control bytes", ctrl);
	CHECK(canvas_has(c, "z? caf? ? bad?? tab nl"), "non-ASCII characters become '?'");
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* Log axes: a decade in the middle of [1, 100] maps to the middle dot column. */
static void
test_log(void)
{
	double x[2] = { 1, 100 }, y[2] = { 1, 1000 };
	tl_panel *p;
	tl_figure *fig = panel_figure(1, 100, 1, 1000, &p);
	tl_canvas *c = tl_canvas_alloc(61, 25);
	tl_canvas_area a;
	int col, row;

	p->x.log = p->y.log = 1;
	tl_panel_add_series(p, "power", x, y, 2, 1, NULL);
	tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, NULL);
	tl_canvas_area_of(c, 0, &a);
	CHECK(tl_canvas_map(c, 0, 10, 10, &col, &row) == 0, "log: (10, 10) inside");
	CHECK(col == a.col + (int)lround(0.5 * (a.width - 1)), "log: x = 10 at mid column");
	CHECK(row == a.row + (int)lround((3 - 1.0) / 3 * (a.height - 1)),
	      "log: y = 10 at a third of the way up");
	tl_canvas_map(c, 0, 10, pow(10, 1.5), &col, &row);
	CHECK(is_series(c, col, row, 0), "log: the line y = x^1.5 passes through (10, 31.6)");
	CHECK(tl_canvas_map(c, 0, -1, 10, &col, &row) == -1, "log: x <= 0 has no cell");
	CHECK(canvas_has(c, "100"), "log tick label");
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* Equal aspect: a data unit is as long across as up (cells twice as tall). */
static void
test_equal_aspect(void)
{
	double x[5] = { 0, 1, 1, 0, 0 }, y[5] = { 0, 0, 1, 1, 0 };
	tl_figure *fig = tl_figure_alloc(NULL);
	tl_panel *p = tl_figure_add_panel(fig, "square", NULL);
	tl_canvas *c = tl_canvas_alloc(60, 24);
	tl_canvas_area a;

	p->equal_aspect = 1;
	tl_panel_add_series(p, NULL, x, y, 5, 1, NULL);
	tl_canvas_draw(c, fig, 0, TL_TEXT_BRAILLE, NULL);
	tl_canvas_area_of(c, 0, &a);
	CHECK_REL("equal aspect: x units per cell width / y units per cell width",
		  ((a.xhi - a.xlo) / a.width) / ((a.yhi - a.ylo) / (a.height * TL_CANVAS_CELL_ASPECT)),
		  1.0, 1e-12);
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* Animation frames: frame f shows the point of frame f. */
static void
test_frames(void)
{
	double x[3] = { 1, 5, 9 }, y[3] = { 0.5, 0.5, 0.5 };
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, 0, 1, &p);
	tl_canvas *c = tl_canvas_alloc(50, 20);
	tl_series *s;
	tl_error err;
	int col, row;
	const char *titles[3] = { "t = 0", "t = 1", "t = 2" };

	s = tl_panel_add_series(p, "dot", x, y, 1, 3, NULL);
	s->style = TL_STYLE_POINTS;
	CHECK(tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, &err) == TL_ERR_INVALID,
	      "a 3-frame series in a 1-frame figure is refused");
	tl_figure_set_frames(fig, 3, titles, 0.1, NULL);
	for (int f = 0; f < 3; f++) {
		char want[64];
		CHECK(tl_canvas_draw(c, fig, f, TL_TEXT_ASCII, &err) == TL_OK, "frame %d drawn", f);
		tl_canvas_map(c, 0, x[f], 0.5, &col, &row);
		CHECK(is_series(c, col, row, 0), "frame %d: its point at x = %g", f, x[f]);
		tl_canvas_map(c, 0, x[(f + 1) % 3], 0.5, &col, &row);
		CHECK(!is_series(c, col, row, 0), "frame %d: not the next frame's point", f);
		snprintf(want, sizeof want, "Known curves - t = %d", f);
		CHECK(canvas_has(c, want), "frame %d title", f);
	}
	CHECK(tl_canvas_draw(c, fig, 3, TL_TEXT_ASCII, &err) == TL_ERR_RANGE, "frame 3 of 3 refused");
	tl_canvas_free(c);
	tl_figure_free(fig);
}

/* NaN lifts the pen: no dots between two pieces. */
static void
test_pen_up(void)
{
	double x[4] = { 0, 4, 6, 10 }, y[4] = { 0.5, 0.5, 0.5, 0.5 };
	double xb[5] = { 0, 4, NAN, 6, 10 }, yb[5] = { 0.5, 0.5, NAN, 0.5, 0.5 };
	tl_panel *p;
	tl_figure *fig = panel_figure(0, 10, 0, 1, &p);
	tl_canvas *c = tl_canvas_alloc(50, 20);
	int col, row;

	(void)x;
	(void)y;
	tl_panel_add_series(p, NULL, xb, yb, 5, 1, NULL);
	tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, NULL);
	tl_canvas_map(c, 0, 5, 0.5, &col, &row);
	CHECK(!is_series(c, col, row, 0), "NaN breaks the line (x = 5 is blank)");
	tl_canvas_map(c, 0, 2, 0.5, &col, &row);
	CHECK(is_series(c, col, row, 0), "the first piece is drawn");
	tl_canvas_map(c, 0, 8, 0.5, &col, &row);
	CHECK(is_series(c, col, row, 0), "the second piece is drawn");
	tl_canvas_free(c);
	tl_figure_free(fig);
}

static void
test_ticks(void)
{
	double t[32], step;
	char lab[32];
	int n;

	n = tl_axis_ticks(0, 35, 0, 5, t, 32, &step);
	CHECK(n == 4 && t[0] == 0 && t[3] == 30 && step == 10, "ticks of [0, 35]: 0 10 20 30");
	n = tl_axis_ticks(-1.08, 1.08, 0, 5, t, 32, &step);
	CHECK(n == 5 && step == 0.5 && t[2] == 0.0 && !signbit(t[2]), "ticks of [-1.08, 1.08]");
	n = tl_axis_ticks(0.45, 38, 1, 5, t, 32, &step);
	CHECK(n == 6 && t[0] == 0.5 && t[1] == 1 && t[5] == 20, "log ticks of [0.45, 38]: 0.5 1 2 5 10 20");
	n = tl_axis_ticks(1e-3, 1e6, 1, 5, t, 32, &step);
	CHECK(n >= 3 && n <= 6, "log ticks of 9 decades are thinned (%d)", n);
	n = tl_axis_ticks(0.31, 0.33, 0, 2, t, 32, &step);
	CHECK(n >= 2, "a narrow range still has two ticks (%d)", n);
	tl_axis_tick_label(0.25, 0.25, 0, lab, sizeof lab);
	CHECK(strcmp(lab, "0.25") == 0, "label 0.25: '%s'", lab);
	tl_axis_tick_label(-1e-17, 0.5, 0, lab, sizeof lab);
	CHECK(strcmp(lab, "0.0") == 0, "label of -1e-17 at step 0.5: '%s'", lab);
	tl_axis_tick_label(100, 50, 0, lab, sizeof lab);
	CHECK(strcmp(lab, "100") == 0, "label 100: '%s'", lab);
	tl_axis_tick_label(0.001, 0, 1, lab, sizeof lab);
	CHECK(strcmp(lab, "0.001") == 0, "log label 0.001: '%s'", lab);
}

static void
test_api(void)
{
	tl_canvas *c = tl_canvas_alloc(0, 5);
	int attr = 99;

	CHECK(c == NULL, "a 0-wide canvas is refused");
	CHECK(tl_canvas_alloc(TL_CANVAS_MAX + 1, 5) == NULL, "an over-wide canvas is refused");
	c = tl_canvas_alloc(10, 3);
	CHECK(strcmp(tl_canvas_cell(c, 10, 0, &attr), "") == 0 && attr == TL_ATTR_PLAIN,
	      "a cell outside is empty");
	CHECK(strcmp(tl_canvas_cell(c, 0, 0, &attr), " ") == 0, "a fresh cell is blank");
	{
		tl_figure *fig = tl_figure_alloc("x");
		tl_error err;
		CHECK(tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, &err) == TL_ERR_INVALID,
		      "a figure without panels is refused");
		tl_figure_free(fig);
	}
	tl_canvas_free(c);
	tl_canvas_free(NULL);
	tl_figure_free(NULL);
}

int
main(void)
{
	test_horizontal(TL_TEXT_ASCII, "ascii");
	test_horizontal(TL_TEXT_BRAILLE, "braille");
	test_horizontal(TL_TEXT_BLOCK, "block");
	test_diagonal();
	test_marker(TL_TEXT_ASCII, "ascii");
	test_marker(TL_TEXT_BRAILLE, "braille");
	test_two_series();
	test_dash_steep();
	test_distinct_styles();
	test_labels();
	test_narrow_titles_and_legend();
	test_ascii_only();
	test_log();
	test_equal_aspect();
	test_frames();
	test_pen_up();
	test_ticks();
	test_api();
	return check_done("test_plot_text");
}
