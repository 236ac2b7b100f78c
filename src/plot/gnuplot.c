/*
 * gnuplot.c - gnuplot scripts and data files (gnuplot.h; the safety rules
 * are listed there; the gnuplot process: gnuplot_run.c).
 *
 * Data file: one block per (panel, series, frame), in that order, blocks
 * separated by two blank lines so the script selects them with `index`; a
 * NaN point becomes one blank line (gnuplot lifts the pen); a block with no
 * point holds one "NaN NaN" line so the block count stays right.
 *
 * Script: noenhanced terminal, nine line styles (the palette of figure.c),
 * one multiplot per frame (a `do for` loop over frames for animations, with
 * fixed ranges so the axes stand still), marker lines as `set arrow` in
 * first/graph coordinates.
 */
#include "config.h"
#include "gnuplot.h"
#include "gnuplot_int.h"
#include "../core/fileio.h"
#include "../core/strbuf.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define EQUAL_ASPECT_XTICS 5 /* x ticks wanted on an equal-aspect (shape) panel */
/* side margins of the panels that are not equal-aspect, characters: room for
 * y tick labels of six characters and the y title, and the last x label */
#define GP_LMARGIN 10
#define GP_RMARGIN 4
/* a legend under the figure (TL_LEGEND_BELOW): each panel scaled in height
 * and the grid lifted by this fraction of the screen */
#define GP_BELOW_SCALE 0.94
#define GP_BELOW_OFFSET 0.04
/* a font-8 character as a fraction of a panel's width (a 900-pixel figure),
 * for keeping a horizontal marker's label off the vertical ones' labels */
#define GP_HLABEL_CHAR 0.0085
/* tl_gp_fit_height, pixels at the 10-point font: an equal-aspect cell's
 * width beyond its plot (y tick labels and title), its height beyond it
 * (panel title, x tick labels and title), a title line, a legend below */
#define GP_FIT_SIDES 92
#define GP_FIT_CELL 100
#define GP_FIT_LINE 18
#define GP_FIT_LEGEND 40
#define GP_VLABEL_CHARS 7   /* room for a vertical marker's label ("17.58") */

/* Append a quoted gnuplot string literal. */
static void
add_quoted(tl_strbuf *b, const char *text)
{
	size_t n = tl_gp_quote(NULL, 0, text);
	char *q = malloc(n + 1);

	if (q == NULL) {
		b->failed = 1;
		return;
	}
	tl_gp_quote(q, n + 1, text);
	tl_strbuf_addstr(b, q);
	free(q);
}

/* ---- quoting ---- */

/* An apostrophe of the text: the literal closes, "'" is joined, the next opens. */
#define QUOTE_PIECE "' . \"'\" . '"

size_t
tl_gp_quote(char *dst, size_t size, const char *text)
{
	size_t n = 0;
	const unsigned char *s = (const unsigned char *)(text ? text : "");

#define EMIT(ch)                                  \
	do {                                          \
		if (dst && n + 1 < size)                  \
			dst[n] = (char)(ch);                  \
		n++;                                      \
	} while (0)

	EMIT('\'');
	while (*s) {
		unsigned char ch = *s;
		if (ch == '\'' || ch == '`') {
			/*
			 * ' (and a backquote, which becomes one) ends the literal,
			 * joins "'" and opens the next: gnuplot 5.4 takes a doubled
			 * '' right after the opening quote, or after another '', for
			 * the string's end (the name 2'' foam, doubled, failed with
			 * "invalid or duplicate option"), so doubling cannot be used.
			 */
			for (const char *q = QUOTE_PIECE; *q; q++)
				EMIT(*q);
			s++;
		} else if (ch == '@') {
			EMIT('(');
			EMIT('a');
			EMIT('t');
			EMIT(')');
			s++;
		} else if (ch < 0x20 || ch == 0x7F) {
			EMIT(' ');
			s++;
		} else if (ch < 0x80) {
			EMIT(ch);
			s++;
		} else {
			int len = tl_utf8_len((const char *)s);
			if (len == 0) {
				EMIT('?');
				s++;
			} else {
				for (int i = 0; i < len; i++)
					EMIT(s[i]);
				s += len;
			}
		}
	}
	EMIT('\'');
#undef EMIT
	if (dst && size) {
		if (n < size) {
			dst[n] = '\0';
		} else {
			/* does not fit: an empty literal rather than a broken one */
			snprintf(dst, size, "%s", size >= 3 ? "''" : "");
		}
	}
	return n;
}

/* ---- formats ---- */

static const char *const format_ext[] = { "png", "svg", "pdf", "gif", "" };

const char *
tl_gp_extension(tl_gp_format fmt)
{
	return (unsigned)fmt <= TL_GP_WINDOW ? format_ext[fmt] : "";
}

int
tl_gp_format_from_path(const char *path, tl_gp_format *fmt)
{
	const char *dot = strrchr(path, '.');

	if (dot == NULL || strchr(dot, '/') != NULL)
		return -1;
	for (int f = TL_GP_PNG; f <= TL_GP_GIF; f++)
		if (strcasecmp(dot + 1, format_ext[f]) == 0) {
			*fmt = (tl_gp_format)f;
			return 0;
		}
	return -1;
}

/* ---- the script ---- */

static void
write_terminal(tl_strbuf *b, const tl_gp_opts *o, const tl_figure *fig, const char *name)
{
	const char *font = "font 'sans,10'";
	int delay;

	switch (o->format) {
	case TL_GP_PNG:
		tl_strbuf_addf(b, "set terminal pngcairo size %d,%d noenhanced %s\n", o->width,
			  o->height, font);
		break;
	case TL_GP_SVG:
		tl_strbuf_addf(b, "set terminal svg size %d,%d fixed noenhanced %s background "
			     "rgb 'white'\n", o->width, o->height, font);
		break;
	case TL_GP_PDF:
		tl_strbuf_addf(b, "set terminal pdfcairo size %.3f,%.3f noenhanced %s\n",
			  o->width / TL_GP_PDF_PX_PER_INCH, o->height / TL_GP_PDF_PX_PER_INCH, font);
		break;
	case TL_GP_GIF:
		/* delay in 1/100 s */
		delay = (int)lround(fig->frame_delay * 100);
		if (delay < 2)
			delay = 2;
		tl_strbuf_addf(b, "set terminal gif animate delay %d loop 0 optimize size %d,%d "
			     "noenhanced %s\n", delay, o->width, o->height, font);
		break;
	case TL_GP_WINDOW:
		tl_strbuf_addf(b,
			  "# an interactive terminal, whichever this gnuplot has\n"
			  "if (strstrt(GPVAL_TERMINALS, ' qt ') > 0) {\n"
			  "    set terminal qt size %d,%d noenhanced %s\n"
			  "} else if (strstrt(GPVAL_TERMINALS, ' wxt ') > 0) {\n"
			  "    set terminal wxt size %d,%d noenhanced %s\n"
			  "} else if (strstrt(GPVAL_TERMINALS, ' x11 ') > 0) {\n"
			  "    set terminal x11 size %d,%d noenhanced %s\n"
			  "} else {\n"
			  "    print 'this gnuplot has no window terminal (qt, wxt or x11)'\n"
			  "    exit status %d\n"
			  "}\n",
			  o->width, o->height, font, o->width, o->height, font, o->width, o->height,
			  font, TL_GP_EXIT_NO_WINDOW);
		return;
	}
	tl_strbuf_addf(b, "set output '%s.%s'\n", name, tl_gp_extension(o->format));
}

static const char *
key_position(tl_legend_pos pos)
{
	switch (pos) {
	case TL_LEGEND_TOP_RIGHT: return "top right";
	case TL_LEGEND_TOP_LEFT: return "top left";
	case TL_LEGEND_BOTTOM_RIGHT: return "bottom right";
	case TL_LEGEND_BOTTOM_LEFT: return "bottom left";
	/* a row: each sample before its name and a gap after it (width), so a
	 * sample reads as its own name's, not as the next one's */
	case TL_LEGEND_BELOW:
		return "at screen 0.5, screen 0.005 center bottom horizontal reverse Left width 3";
	}
	return "top right";
}

/* First block index of each series: base[panel][series] (flat). */
typedef struct block_map {
	int *base;     /* per series in panel order */
	int *empty;    /* 1: the series has no point in any frame */
	int zblock[TL_FIG_MAX_PANELS];   /* each panel's map block, -1: none */
} block_map;

/* The map's colours: viridis (van der Walt & Smith 2015) at five stops, readable in grey. */
#define GP_ZMAP_PALETTE \
	"set palette defined (0 '#440154', 0.25 '#3B528B', 0.5 '#21908C', 0.75 '#5DC963', " \
	"1 '#FDE725')\n"
#define GP_ZMAP_RMARGIN 16   /* characters right of a map: its colour box and label */

static int
series_has_points(const tl_series *s)
{
	size_t total = (size_t)s->n * (size_t)s->nframes;

	for (size_t i = 0; i < total; i++)
		if (isfinite(s->x[i]) && isfinite(s->y[i]))
			return 1;
	return 0;
}

static void
write_range(tl_strbuf *b, const char *axis, double lo, double hi)
{
	tl_strbuf_addf(b, "set %srange [%.10g:%.10g]\n", axis, lo, hi);
}

/* Where x = v lies across panel p, 0 (left) .. 1 (right); -1 when not drawn. */
static double
x_fraction(const tl_panel *p, double v)
{
	double lo, hi;

	tl_panel_range(p, 0, -1, &lo, &hi);
	if (!isfinite(v) || (p->x.log && v <= 0))
		return -1;
	if (p->x.log) {
		v = log10(v);
		lo = log10(lo);
		hi = log10(hi);
	}
	return (v - lo) / (hi - lo);
}

/*
 * The placement of a horizontal marker's label (after "set label '...'"):
 * the labels of vertical markers sit under the panel's top edge, right of
 * their lines, so this one goes above its line at the left end when no
 * vertical label is within its width there, else at the right end, else
 * below its line at the left end.
 */
static void
write_hlabel_place(tl_strbuf *b, const tl_panel *p, const tl_marker *mk)
{
	double width = 3 * GP_HLABEL_CHAR;
	int left_free = 1, right_free = 1;

	for (const unsigned char *c = (const unsigned char *)mk->label; *c; c++)
		if ((*c & 0xC0) != 0x80)
			width += GP_HLABEL_CHAR;
	for (int k = 0; k < p->nmarkers; k++) {
		const tl_marker *v = &p->marker[k];
		double f;
		if (!v->vertical || !v->label[0])
			continue;
		f = x_fraction(p, v->value);
		if (f < 0 || f > 1)
			continue;
		/* a vertical label runs right of its line */
		if (f < width)
			left_free = 0;
		if (f + GP_VLABEL_CHARS * GP_HLABEL_CHAR > 1 - width)
			right_free = 0;
	}
	if (left_free)
		tl_strbuf_addf(b, " at graph 0, first %.10g offset 0.3,0.6 left", mk->value);
	else if (right_free)
		tl_strbuf_addf(b, " at graph 1, first %.10g offset -0.3,0.6 right", mk->value);
	else
		tl_strbuf_addf(b, " at graph 0, first %.10g offset 0.3,-0.6 left", mk->value);
	tl_strbuf_addf(b, " front tc rgb '#555555' font ',8'\n");
}

/* A panel's titles, log scales and ticks, aspect and margins, fixed ranges. */
static void
write_axes(tl_strbuf *b, const tl_panel *p, int animated)
{
	char title[2 * TL_FIG_TEXT_MAX + 4];

	tl_strbuf_addf(b, "set title ");
	add_quoted(b, p->title);
	tl_axis_title(&p->x, title, sizeof title);
	tl_strbuf_addf(b, "\nset xlabel ");
	add_quoted(b, title);
	tl_axis_title(&p->y, title, sizeof title);
	tl_strbuf_addf(b, "\nset ylabel ");
	add_quoted(b, title);
	tl_strbuf_addf(b, "\n");
	if (p->x.log)
		tl_strbuf_addf(b, "set logscale x\n");
	if (p->y.log)
		tl_strbuf_addf(b, "set logscale y\n");
	/* log axes: the renderers' own ticks (1, 2, 5 per decade over a short span),
	 * not gnuplot's decades alone */
	for (int ax = 0; ax < 2; ax++) {
		const tl_axis *a = ax == 0 ? &p->x : &p->y;
		double lo, hi, t[32], step;
		int nt;
		if (!a->log)
			continue;
		tl_panel_range(p, ax, -1, &lo, &hi);
		nt = tl_axis_ticks(lo, hi, 1, 8, t, 32, &step);
		if (nt < 2)
			continue;
		tl_strbuf_addf(b, "set %ctics (", ax == 0 ? 'x' : 'y');
		for (int k = 0; k < nt; k++)
			tl_strbuf_addf(b, "%s\"%g\" %.10g", k ? ", " : "", t[k], t[k]);
		tl_strbuf_addf(b, ")\n");
	}
	for (int ax = 0; ax < 2; ax++) {
		/* a category axis: its names at 1, 2, ... */
		const tl_axis *a = ax == 0 ? &p->x : &p->y;
		if (a->ncat <= 0)
			continue;
		tl_strbuf_addf(b, "set %ctics (", ax == 0 ? 'x' : 'y');
		for (int k = 0; k < a->ncat; k++) {
			tl_strbuf_addf(b, "%s", k ? ", " : "");
			add_quoted(b, a->cat[k]);
			tl_strbuf_addf(b, " %d", k + 1);
		}
		tl_strbuf_addf(b, ")\n");
	}
	if (p->equal_aspect) {
		/* narrow panels: about EQUAL_ASPECT_XTICS x ticks, so labels do not collide */
		double lo, hi, t[16], step;
		tl_strbuf_addf(b, "set size ratio -1\n");
		tl_panel_range(p, 0, -1, &lo, &hi);
		if (!p->x.log && tl_axis_ticks(lo, hi, 0, EQUAL_ASPECT_XTICS, t, 16, &step) > 0 &&
		    step > 0)
			tl_strbuf_addf(b, "set xtics %.10g\n", step);
	} else {
		if (!p->x.log)
			tl_strbuf_addf(b, "set xtics autofreq\n");
		/* fixed side margins (characters): stacked panels share their x
		 * alignment, so marker lines line up from panel to panel */
		int lm = GP_LMARGIN;
		/* a category y axis: room for its longest name (and the tick) */
		for (int k = 0; k < p->y.ncat; k++)
			if ((int)strlen(p->y.cat[k]) + 3 > lm)
				lm = (int)strlen(p->y.cat[k]) + 3;
		tl_strbuf_addf(b, "set lmargin %d\nset rmargin %d\n", lm, GP_RMARGIN);
	}
	if (p->x.fixed || animated) {
		double lo, hi;
		tl_panel_range(p, 0, -1, &lo, &hi);
		write_range(b, "x", lo, hi);
	}
	if (p->y.fixed || animated) {
		double lo, hi;
		tl_panel_range(p, 1, -1, &lo, &hi);
		write_range(b, "y", lo, hi);
	}
}

/* A panel's marker lines (arrows) and their labels, close vertical labels staggered. */
static void
write_markers(tl_strbuf *b, const tl_panel *p)
{
	int nvert = 0, row = 0;
	double prev_f = 0;

	for (int k = 0; k < p->nmarkers; k++) {
		const tl_marker *mk = &p->marker[k];
		if (!isfinite(mk->value) || ((mk->vertical ? p->x.log : p->y.log) && mk->value <= 0))
			continue;
		if (mk->vertical)
			tl_strbuf_addf(b, "set arrow from first %.10g, graph 0 to first %.10g, graph 1 "
				     "nohead back lc rgb '#999999' lw 1 dt 2\n", mk->value, mk->value);
		else
			tl_strbuf_addf(b, "set arrow from graph 0, first %.10g to graph 1, first %.10g "
				     "nohead back lc rgb '#999999' lw 1 dt 2\n", mk->value, mk->value);
		if (mk->label[0]) {
			tl_strbuf_addf(b, "set label ");
			add_quoted(b, mk->label);
			if (mk->vertical) {
				/* one line lower than the previous label when the lines are
				 * close, else in the top line (off horizontal markers) */
				double f = x_fraction(p, mk->value);
				if (nvert && fabs(f - prev_f) < GP_VLABEL_CHARS * GP_HLABEL_CHAR)
					row = !row;
				else
					row = 0;
				prev_f = f;
				nvert++;
				tl_strbuf_addf(b, " at first %.10g, graph 1 offset 0.3,%.1f left front "
					     "tc rgb '#555555' font ',8'\n", mk->value,
					  -0.9 - 1.1 * row);
			}
			else
				write_hlabel_place(b, p, mk);
		}
	}
}

/* A panel's plot command: the map's block, then each series that has points. */
static void
write_plot(tl_strbuf *b, const tl_panel *p, const int *base, const int *empty, int zblock,
	   const char *name)
{
	int any = 0;

	if (p->zmap && zblock >= 0) {
		tl_strbuf_addf(b, "plot '%s.dat' index %d using 1:2:3 %s notitle", name, zblock,
			       p->zmap->grid ? "with image" : "with points pt 7 ps 1.3 lc palette");
		any = 1;
	}
	for (int k = 0; k < p->nseries; k++) {
		const tl_series *s = &p->series[k];
		const char *with = s->style == TL_STYLE_POINTS ? "points"
				 : s->style == TL_STYLE_LINESPOINTS ? "linespoints" : "lines";
		int ls = (s->color >= 0 && s->color <= TL_COLOR_MUTED ? s->color : 0) + 1;
		if (empty[k])
			continue;
		tl_strbuf_addf(b, "%s", any ? ", \\\n     " : "plot ");
		if (s->nframes > 1)
			tl_strbuf_addf(b, "'%s.dat' index (%d + tl_frame) ", name, base[k]);
		else
			tl_strbuf_addf(b, "'%s.dat' index %d ", name, base[k]);
		/* a mark (a fifth series and on): points along the line, as the text plot */
		if (s->mark > 0 && s->style == TL_STYLE_LINES)
			with = "linespoints";
		tl_strbuf_addf(b, "using 1:2 with %s ls %d dt %d ", with, ls, (s->dash & 3) + 1);
		if (s->mark > 0 && s->style == TL_STYLE_LINES) {
			/* gnuplot's point types nearest the text glyphs "ox+#@%": open
			 * circle, cross, plus, open square, filled circle, open diamond */
			static const int pt[TL_FIG_NMARKS] = { 6, 2, 1, 4, 7, 12 };
			tl_strbuf_addf(b, "pt %d pi -40 ", pt[(s->mark - 1) % TL_FIG_NMARKS]);
		}
		/* over a map, points are rings: the map's colour shows inside them */
		if (p->zmap && s->style != TL_STYLE_LINES)
			tl_strbuf_addf(b, "pt 6 ps 2.5 lw 2.5 ");
		if (s->label[0]) {
			tl_strbuf_addf(b, "title ");
			add_quoted(b, s->label);
		} else {
			tl_strbuf_addf(b, "notitle");
		}
		any = 1;
	}
	if (!any) {
		/* nothing to draw: an empty frame with the axes */
		tl_strbuf_addf(b, "set key off\nplot NaN notitle");
	}
}

/* One panel's gnuplot commands, in the order gnuplot needs them. */
static void
write_panel(tl_strbuf *b, const tl_figure *fig, int i, const int *base, const int *empty,
	    int zblock, const char *name, int animated)
{
	const tl_panel *p = &fig->panel[i];
	int labelled = 0;

	tl_strbuf_addf(b, "# panel %d\n", i + 1);
	tl_strbuf_addf(b, "unset arrow\nunset label\nunset logscale\nset size noratio\n"
		     "set autoscale\nset lmargin -1\nset rmargin -1\nset xtics autofreq\n"
		     "set ytics autofreq\n");
	write_axes(b, p, animated);
	for (int k = 0; k < p->nseries; k++)
		if (p->series[k].label[0] && !empty[k])
			labelled = 1;
	if (p->legend && labelled)
		tl_strbuf_addf(b, "set key %s samplen 2\n", key_position(p->legend_pos));
	else
		tl_strbuf_addf(b, "unset key\n");
	write_markers(b, p);
	if (p->zmap && zblock >= 0) {
		char cb[2 * TL_FIG_TEXT_MAX + 4];
		snprintf(cb, sizeof cb, "%s%s%s%s", p->zmap->label, p->zmap->unit[0] ? " [" : "",
			 p->zmap->unit, p->zmap->unit[0] ? "]" : "");
		tl_strbuf_addf(b, GP_ZMAP_PALETTE);
		tl_strbuf_addf(b, "set cbrange [%.10g:%.10g]\nset colorbox\nset cblabel ",
			       p->zmap->zlo, p->zmap->zhi);
		add_quoted(b, cb);
		tl_strbuf_addf(b, "\nset rmargin %d\n", GP_ZMAP_RMARGIN);
		if (!p->x.fixed && !animated) {
			double lo, hi;
			/* the grid's cells fill the frame (tl_panel_range): no autoscale widening */
			tl_panel_range(p, 0, -1, &lo, &hi);
			write_range(b, "x", lo, hi);
			tl_panel_range(p, 1, -1, &lo, &hi);
			write_range(b, "y", lo, hi);
		}
	}
	if (i == 0 && fig->note[0] && fig->npanels == 1) {
		/* a single panel has no multiplot title line for the note: a screen label */
		tl_strbuf_addf(b, "set label ");
		add_quoted(b, fig->note);
		tl_strbuf_addf(b, " at screen 0.01, screen 0.02 left front font ',8'\n");
	}
	write_plot(b, p, base, empty, zblock, name);
	tl_strbuf_addf(b, "\n");
}

static void
choose_layout(const tl_figure *fig, int *rows, int *cols)
{
	int n = fig->npanels;

	if (fig->rows > 0 && fig->cols > 0 && fig->rows * fig->cols >= n) {
		*rows = fig->rows;
		*cols = fig->cols;
	} else if (fig->rows > 0) {
		*rows = fig->rows;
		*cols = (n + fig->rows - 1) / fig->rows;
	} else if (fig->cols > 0) {
		*cols = fig->cols;
		*rows = (n + fig->cols - 1) / fig->cols;
	} else if (n <= 3) {
		*rows = n;   /* stacked: panels share the x axis of a response */
		*cols = 1;
	} else {
		*rows = n <= 4 ? 2 : n <= 6 ? 2 : n <= 9 ? 3 : 4;
		*cols = (n + *rows - 1) / *rows;
	}
}

void
tl_gp_size(const tl_figure *fig, int *width, int *height)
{
	*width = fig != NULL && fig->px_width > 0 ? fig->px_width : TL_GP_DEFAULT_WIDTH;
	*height = fig != NULL && fig->px_height > 0 ? fig->px_height : TL_GP_DEFAULT_HEIGHT;
}

int
tl_gp_fit_height(const tl_figure *fig, int width, int height)
{
	int rows, cols, below = 0;
	double aspect = 0, need;

	if (fig == NULL || fig->npanels < 1)
		return height;
	choose_layout(fig, &rows, &cols);
	for (int i = 0; i < fig->npanels; i++) {
		const tl_panel *p = &fig->panel[i];
		double x0, x1, y0, y1;
		if (!p->equal_aspect || p->x.log || p->y.log)
			return height;
		tl_panel_range(p, 0, -1, &x0, &x1);
		tl_panel_range(p, 1, -1, &y0, &y1);
		if ((y1 - y0) / (x1 - x0) > aspect)
			aspect = (y1 - y0) / (x1 - x0);
		below |= p->legend && p->legend_pos == TL_LEGEND_BELOW;
	}
	need = rows * ((double)width / cols - GP_FIT_SIDES) * aspect + rows * GP_FIT_CELL +
	       (fig->title[0] ? GP_FIT_LINE : 0) + (fig->note[0] ? GP_FIT_LINE : 0) +
	       (below ? GP_FIT_LEGEND : 0) + GP_FIT_LINE;
	if (!(need < height))
		return height;
	return need > TL_GP_MIN_SIZE ? (int)ceil(need) : TL_GP_MIN_SIZE;
}

static tl_status
build_script(const tl_figure *fig, const tl_gp_opts *o, const char *name, const block_map *bm,
	     tl_strbuf *b)
{
	int rows, cols, animated = fig->nframes > 1;
	int window_anim = animated && o->format == TL_GP_WINDOW;
	int still_frames = animated && o->format != TL_GP_GIF && o->format != TL_GP_WINDOW;
	int si = 0;

	choose_layout(fig, &rows, &cols);
	tl_strbuf_addf(b,
		  "# torsolab figure for gnuplot 5.  The data are in '%s.dat', one block\n"
		  "# per panel, series and frame, selected with 'index'.  Restyle freely and\n"
		  "# rerun with 'gnuplot %s.gp' in this directory.\n"
		  "set encoding utf8\n", name, name);
	write_terminal(b, o, fig, name);
	tl_strbuf_addf(b, "set termoption noenhanced\n");
	for (int c = 0; c <= TL_COLOR_MUTED; c++)
		tl_strbuf_addf(b, "set style line %d lc rgb '#%06X' lw %s pt 7 ps 0.6\n", c + 1,
			  tl_fig_palette[c], c == TL_COLOR_MUTED ? "1.5" : "2");
	tl_strbuf_addf(b, "set grid back lc rgb '#dddddd' lw 1 dt 1\n");
	if (animated && fig->frame_title) {
		tl_strbuf_addf(b, "array tl_frame_title[%d]\n", fig->nframes);
		for (int f = 0; f < fig->nframes; f++) {
			tl_strbuf_addf(b, "tl_frame_title[%d] = ", f + 1);
			add_quoted(b, fig->frame_title[f]);
			tl_strbuf_addf(b, "\n");
		}
	}
	if (animated && !still_frames)
		tl_strbuf_addf(b, "do for [tl_frame = 0:%d] {\n", fig->nframes - 1);
	else
		tl_strbuf_addf(b, "tl_frame = 0   # a still of the first frame\n");
	tl_strbuf_addf(b, "set multiplot layout %d,%d", rows, cols);
	{
		/* a legend under the figure: lift the panels to make room for it */
		int below = 0;
		for (int i = 0; i < fig->npanels; i++)
			below |= fig->panel[i].legend && fig->panel[i].legend_pos == TL_LEGEND_BELOW;
		if (below)
			tl_strbuf_addf(b, " scale 1,%.3f offset 0,%.3f", GP_BELOW_SCALE,
				       GP_BELOW_OFFSET / rows);
	}
	if (fig->title[0] || fig->note[0] || (animated && fig->frame_title)) {
		tl_strbuf_addf(b, " title ");
		add_quoted(b, fig->title);
		if (animated && fig->frame_title)
			tl_strbuf_addf(b, " . '  ' . tl_frame_title[tl_frame + 1]");
		if (fig->note[0] && fig->npanels > 1) {
			tl_strbuf_addf(b, " . \"\\n\" . ");
			add_quoted(b, fig->note);
		}
	}
	tl_strbuf_addf(b, "\n");
	for (int i = 0; i < fig->npanels; i++) {
		write_panel(b, fig, i, bm->base + si, bm->empty + si, bm->zblock[i], name, animated);
		si += fig->panel[i].nseries;
	}
	tl_strbuf_addf(b, "unset multiplot\n");
	if (window_anim)
		tl_strbuf_addf(b, "pause %.3f\n", fig->frame_delay > 0 ? fig->frame_delay : 0.05);
	if (animated && !still_frames)
		tl_strbuf_addf(b, "}\n");
	if (o->format == TL_GP_WINDOW)
		tl_strbuf_addf(b, "pause mouse close\n");
	else
		tl_strbuf_addf(b, "unset output\n");
	return b->failed ? TL_ERR_NOMEM : TL_OK;
}

static tl_status
build_data(const tl_figure *fig, block_map *bm, tl_strbuf *b)
{
	int nser = 0, block = 0, si = 0;

	for (int i = 0; i < fig->npanels; i++)
		nser += fig->panel[i].nseries;
	bm->base = calloc((size_t)(nser ? nser : 1), sizeof(int));
	bm->empty = calloc((size_t)(nser ? nser : 1), sizeof(int));
	if (bm->base == NULL || bm->empty == NULL)
		return TL_ERR_NOMEM;
	tl_strbuf_addf(b, "# torsolab figure data: x y, one block per panel, series and frame\n");
	for (int i = 0; i < fig->npanels; i++) {
		const tl_panel *p = &fig->panel[i];
		for (int k = 0; k < p->nseries; k++, si++) {
			const tl_series *s = &p->series[k];
			if (!series_has_points(s)) {
				bm->empty[si] = 1;
				bm->base[si] = -1;
				continue;
			}
			bm->base[si] = block;
			for (int f = 0; f < s->nframes; f++) {
				const double *x = s->x + (size_t)f * (size_t)s->n;
				const double *y = s->y + (size_t)f * (size_t)s->n;
				int lines = 0, blank = 1;
				tl_strbuf_addf(b, "# block %d: panel %d, series %d, frame %d\n", block, i + 1,
					  k + 1, f);
				for (int j = 0; j < s->n; j++) {
					if (!isfinite(x[j]) || !isfinite(y[j])) {
						if (!blank)
							tl_strbuf_addf(b, "\n");
						blank = 1;
						continue;
					}
					tl_strbuf_addf(b, "%.10g %.10g\n", x[j], y[j]);
					lines++;
					blank = 0;
				}
				if (lines == 0)
					tl_strbuf_addf(b, "NaN NaN\n");
				tl_strbuf_addf(b, blank && lines ? "\n" : "\n\n");
				block++;
			}
		}
		bm->zblock[i] = -1;
		if (p->zmap) {
			const tl_zmap *m = p->zmap;
			bm->zblock[i] = block;
			tl_strbuf_addf(b, "# block %d: panel %d, map x y z (%s)\n", block, i + 1,
				       m->grid ? "grid, one row of x per y" : "points");
			if (m->grid) {
				for (int j = 0; j < m->ny; j++) {
					for (int q = 0; q < m->nx; q++) {
						double z = m->z[(size_t)j * m->nx + q];
						if (isfinite(z))
							tl_strbuf_addf(b, "%.10g %.10g %.10g\n", m->x[q], m->y[j], z);
						else
							tl_strbuf_addf(b, "%.10g %.10g NaN\n", m->x[q], m->y[j]);
					}
					tl_strbuf_addf(b, "\n");
				}
			} else {
				int lines = 0;
				for (int q = 0; q < m->n; q++)
					if (isfinite(m->x[q]) && isfinite(m->y[q]) && isfinite(m->z[q])) {
						tl_strbuf_addf(b, "%.10g %.10g %.10g\n", m->x[q], m->y[q], m->z[q]);
						lines++;
					}
				if (lines == 0)
					tl_strbuf_addf(b, "NaN NaN NaN\n");
			}
			tl_strbuf_addf(b, "\n\n");
			block++;
		}
	}
	return b->failed ? TL_ERR_NOMEM : TL_OK;
}

static int
plain_name(const char *name)
{
	if (name == NULL || !name[0] || name[0] == '.')
		return 0;
	for (const char *p = name; *p; p++)
		if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
		      (*p >= '0' && *p <= '9') || *p == '.' || *p == '_' || *p == '-'))
			return 0;
	return 1;
}

tl_status
gp_check_opts(const tl_gp_opts *o, tl_error *err)
{
	if ((unsigned)o->format > TL_GP_WINDOW)
		return tl_error_set(err, TL_ERR_RANGE, "unknown figure format");
	if (o->width < TL_GP_MIN_SIZE || o->width > TL_GP_MAX_SIZE || o->height < TL_GP_MIN_SIZE ||
	    o->height > TL_GP_MAX_SIZE)
		return tl_error_set(err, TL_ERR_RANGE,
				    "figure size %dx%d pixels is outside %d..%d", o->width,
				    o->height, TL_GP_MIN_SIZE, TL_GP_MAX_SIZE);
	return TL_OK;
}

tl_status
tl_gp_write(const tl_figure *fig, const tl_gp_opts *o, const char *dir, const char *name,
	    int overwrite, char *script_path, char *data_path, size_t size, tl_error *err)
{
	char spath[TL_GP_PATH_MAX], dpath[TL_GP_PATH_MAX];
	tl_strbuf script = { 0 }, data = { 0 };
	block_map bm;
	tl_status st;

	memset(&bm, 0, sizeof bm);
	st = tl_figure_check(fig, err);
	if (st != TL_OK)
		return st;
	st = gp_check_opts(o, err);
	if (st != TL_OK)
		return st;
	if (!plain_name(name))
		return tl_error_set(err, TL_ERR_RANGE, "'%s' is not a plain file name", name);
	if ((size_t)snprintf(spath, sizeof spath, "%s/%s.gp", dir, name) >= sizeof spath ||
	    (size_t)snprintf(dpath, sizeof dpath, "%s/%s.dat", dir, name) >= sizeof dpath)
		return tl_error_set(err, TL_ERR_RANGE, "%s: directory name too long", dir);
	if (!overwrite) {
		if (tl_file_present(spath))
			return tl_error_at(err, TL_ERR_IO, spath, 0, "%s", TL_FILE_EXISTS_TEXT);
		if (tl_file_present(dpath))
			return tl_error_at(err, TL_ERR_IO, dpath, 0, "%s", TL_FILE_EXISTS_TEXT);
	}
	st = build_data(fig, &bm, &data);
	if (st == TL_OK)
		st = build_script(fig, o, name, &bm, &script);
	if (st != TL_OK) {
		tl_error_set(err, st, "out of memory");
	} else {
		st = tl_file_write_atomic(dpath, tl_strbuf_str(&data), data.len, overwrite, err);
		if (st == TL_OK)
			st = tl_file_write_atomic(spath, tl_strbuf_str(&script), script.len, overwrite,
						  err);
	}
	free(bm.base);
	free(bm.empty);
	tl_strbuf_done(&script);
	tl_strbuf_done(&data);
	if (st != TL_OK)
		return st;
	if (script_path && size)
		snprintf(script_path, size, "%s", spath);
	if (data_path && size)
		snprintf(data_path, size, "%s", dpath);
	return TL_OK;
}
