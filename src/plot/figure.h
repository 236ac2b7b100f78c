/*
 * figure.h - the description of a figure, shared by the two renderers:
 * text into a character grid (canvas.h) and gnuplot (gnuplot.h).
 *
 * A figure is a grid of panels; a panel has an x and a y axis (label, unit,
 * linear or log10, a fixed range or one taken from the data), series of
 * (x, y) points drawn as lines and/or points, and marker lines (a vertical
 * line at x = value, such as a target frequency, or a horizontal one at
 * y = value) with an optional short label.  A NaN in x or y lifts the pen:
 * one series can hold several polylines (a chain and a seat outline).
 *
 * Animation: a series may hold nframes blocks of n points each (frame f is
 * x[f n .. f n + n - 1]); a static series (nframes = 1) appears in every
 * frame.  The figure's frame count is the largest over its series, and every
 * animated series must have that count (tl_figure_check).  Frame f may have
 * its own title.
 *
 * Values are in the units the axis labels state: the figure builders convert
 * SI to display units (ms, mm, g, deg) once, here at the edge.  Text from
 * user files (model names, joint names) is stored as given; the gnuplot
 * writer escapes it and the text renderer drops control characters.
 *
 * Memory: a figure and everything in it is owned by the figure; series data
 * are copied in.  tl_figure_free(NULL) is a no-op.
 */
#ifndef TL_FIGURE_H
#define TL_FIGURE_H

#include <stddef.h>
#include "../core/status.h"

#define TL_FIG_TEXT_MAX 256      /* titles, labels, units, legend entries (bytes) */
#define TL_FIG_MAX_PANELS 12
#define TL_FIG_MAX_MARKERS 16
#define TL_FIG_MAX_POINTS 10000000 /* points per series over all frames */

/* How a series is drawn. */
typedef enum tl_series_style {
	TL_STYLE_LINES,        /* polyline */
	TL_STYLE_POINTS,       /* a mark at each point */
	TL_STYLE_LINESPOINTS   /* both */
} tl_series_style;

/*
 * Colours are indices into one palette (tl_fig_palette): the TUI maps them to
 * colour pairs, gnuplot to RGB.  TL_COLOR_MUTED is for reference drawings
 * (an undeformed chain, a seat outline).
 */
#define TL_FIG_NCOLORS 8
#define TL_COLOR_MUTED TL_FIG_NCOLORS

typedef struct tl_series {
	char label[TL_FIG_TEXT_MAX];  /* legend entry; "" keeps it out of the legend */
	int n;                        /* points per frame */
	int nframes;                  /* 1: static */
	double *x, *y;                /* n * nframes values each, owned */
	tl_series_style style;
	int color;                    /* 0 .. TL_FIG_NCOLORS-1, or TL_COLOR_MUTED */
	int dash;                     /* 0 solid, 1 dashed, 2 dotted, 3 dash-dot */
	int mark;                     /* 0 none; m > 0: TL_FIG_MARKS[m - 1] every few cells of
				       * a text plot (gnuplot: points), for series the four
				       * dashes alone cannot tell apart (tl_series_nth_style) */
} tl_series;

/* Dash patterns, and the glyphs of tl_series.mark (ASCII: one cell wide on any terminal). */
#define TL_FIG_NDASH 4
#define TL_FIG_MARKS "ox+#@%"
#define TL_FIG_NMARKS 6

#define TL_FIG_MAX_CATS 40       /* named positions of a category axis */
#define TL_FIG_CAT_MAX 32        /* bytes of one name */

typedef struct tl_axis {
	char label[TL_FIG_TEXT_MAX];  /* "frequency" */
	char unit[TL_FIG_TEXT_MAX];   /* "Hz" ("" for dimensionless) */
	int log;                      /* 1: log10 scale; values <= 0 are not drawn */
	int fixed;                    /* 1: [min, max] as given; 0: from the data */
	double min, max;
	/* a category axis (ncat > 0): the ticks are 1, 2, ..., ncat, labelled
	 * cat[0], cat[1], ... (a tornado's values), instead of numbers */
	int ncat;
	char cat[TL_FIG_MAX_CATS][TL_FIG_CAT_MAX];
} tl_axis;

typedef struct tl_marker {
	int vertical;                 /* 1: the line x = value; 0: y = value */
	double value;
	char label[TL_FIG_TEXT_MAX];  /* short, drawn at the line's end ("" for none) */
} tl_marker;

/* Where gnuplot puts a panel's legend (the text renderer gives it a row). */
typedef enum tl_legend_pos {
	TL_LEGEND_TOP_RIGHT,
	TL_LEGEND_TOP_LEFT,
	TL_LEGEND_BOTTOM_RIGHT,
	TL_LEGEND_BOTTOM_LEFT,
	TL_LEGEND_BELOW                /* at the bottom of the figure, outside the panels */
} tl_legend_pos;

/*
 * A map of a quantity z over the panel's x and y (a metric over two varied
 * values): a grid (z at every pair of nx x values and ny y values, each in
 * ascending order, equally spaced; z[j nx + i] at (x[i], y[j]); NaN where
 * there is none) or scattered points (n of them, z[k] at (x[k], y[k])).
 * The renderers colour it on one scale from zlo to zhi: gnuplot as an image
 * (grid) or points coloured by a palette, with a colour box; the text
 * renderer as one digit per cell, 0 for the lowest tenth of the scale to 9
 * for the highest (TL_ZMAP_LEVELS), with a key row of the digits' values.
 * Contours, optima and such are ordinary series and markers drawn over it.
 * A panel's grid map widens the autoscaled ranges by half a grid step, so
 * every node's cell is whole.
 */
#define TL_ZMAP_LEVELS 10

typedef struct tl_zmap {
	int grid;                     /* 1: a grid; 0: scattered points */
	int nx, ny;                   /* grid: values of x and of y */
	int n;                        /* points (grid: nx ny) */
	double *x, *y, *z;            /* owned: grid x nx, y ny, z nx ny; points n each */
	double zlo, zhi;              /* the scale: the finite z's extent (zlo < zhi) */
	char label[TL_FIG_TEXT_MAX];  /* what z is ("flexible.nic_max") */
	char unit[TL_FIG_TEXT_MAX];
} tl_zmap;

typedef struct tl_panel {
	char title[TL_FIG_TEXT_MAX];
	tl_axis x, y;
	int equal_aspect;             /* 1: one x unit as long as one y unit (shapes) */
	int legend;                   /* 1: show the legend (series with labels) */
	tl_legend_pos legend_pos;
	int nseries, cap;
	tl_series *series;            /* owned, nseries used */
	int nmarkers;
	tl_marker marker[TL_FIG_MAX_MARKERS];
	tl_zmap *zmap;                /* owned; NULL: none */
} tl_panel;

typedef struct tl_figure {
	char title[TL_FIG_TEXT_MAX];
	char note[TL_FIG_TEXT_MAX];   /* one line under the figure: what is drawn, scaling */
	int rows, cols;               /* panel grid; 0, 0: the renderer chooses */
	int npanels;
	tl_panel panel[TL_FIG_MAX_PANELS];
	int nframes;                  /* 1 for a still figure */
	char **frame_title;           /* NULL or nframes owned strings (appended to title) */
	double frame_delay;           /* animation: seconds per frame */
	/* the pixel size its builder laid it out for (0: the renderer's default),
	 * so every face that renders it (plot -o, the application's G) draws the
	 * same picture: tl_gp_size */
	int px_width, px_height;
} tl_figure;

/* The palette as RGB (0xRRGGBB), TL_FIG_NCOLORS + 1 entries (the last: muted). */
extern const unsigned tl_fig_palette[TL_FIG_NCOLORS + 1];

/* A new empty figure (title may be NULL).  NULL when out of memory. */
tl_figure *tl_figure_alloc(const char *title);
void tl_figure_free(tl_figure *fig);

/* Copy text into a field of TL_FIG_TEXT_MAX bytes (truncated at a UTF-8 boundary). */
void tl_fig_text(char *dst, const char *src);

/*
 * Append a panel; returns it, or NULL (and err: TL_ERR_RANGE) when the figure
 * is full.  Axes start autoscaled, linear, unlabelled; legend on.
 */
tl_panel *tl_figure_add_panel(tl_figure *fig, const char *title, tl_error *err);

/* Set an axis' label and unit (either may be NULL: unchanged). */
void tl_axis_set(tl_axis *ax, const char *label, const char *unit);

/* Fix an axis range [min, max] (min < max; for a log axis min > 0). */
void tl_axis_range(tl_axis *ax, double min, double max);

/*
 * Append a series of n points per frame and nframes frames, copying
 * x[0 .. n*nframes-1] and y[...].  Style lines, colour = its index in the
 * panel, dash solid.  Returns the series or NULL (err: NOMEM, RANGE).
 */
tl_series *tl_panel_add_series(tl_panel *p, const char *label, const double *x,
			       const double *y, int n, int nframes, tl_error *err);

/*
 * The k-th line style of a panel (k = 0, 1, ...): dash k mod TL_FIG_NDASH,
 * and from the fifth series on a mark of its own as well (mark
 * 1 + (k - TL_FIG_NDASH) mod TL_FIG_NMARKS), so that every series of a
 * panel of up to TL_FIG_NDASH + 12 = 16 (12: the period of the pair) differs
 * without colour (NO_COLOR, a grey print).
 */
void tl_series_nth_style(tl_series *s, int k);

/*
 * Give the panel a map (replacing one it had): grid (x nx values, y ny
 * values, z nx ny) or points (nx of them: x, y, z nx values each; ny
 * unused), copied in; the scale is the
 * finite z's extent (widened around a single value).  Errors: TL_ERR_INVALID
 * for no finite z, a grid whose x or y is not ascending, fewer than 2
 * values of each; TL_ERR_NOMEM.
 */
tl_zmap *tl_panel_set_zmap(tl_panel *p, int grid, const double *x, int nx, const double *y,
			   int ny, const double *z, const char *label, const char *unit,
			   tl_error *err);

/* The digit level 0 .. TL_ZMAP_LEVELS-1 of z on the map's scale, or -1 for NaN. */
int tl_zmap_level(const tl_zmap *m, double z);

/* Append a marker line; returns it, or NULL (err: RANGE) when full. */
tl_marker *tl_panel_add_marker(tl_panel *p, int vertical, double value, const char *label,
			       tl_error *err);

/*
 * Frame titles: set nframes (>= 1) and, when titles is not NULL, copy
 * titles[0 .. nframes-1].  Errors: NOMEM.
 */
tl_status tl_figure_set_frames(tl_figure *fig, int nframes, const char *const *titles,
			       double delay, tl_error *err);

/*
 * Check a figure before rendering: at least one panel; every animated
 * series has fig->nframes frames; fixed ranges are ordered and positive on
 * log axes.  Errors: TL_ERR_INVALID with what is wrong.
 */
tl_status tl_figure_check(const tl_figure *fig, tl_error *err);

/*
 * The range a renderer uses for an axis of panel p in frame `frame`
 * (-1: over all frames, so an animation keeps still axes): the fixed range,
 * or the data's extent (and marker positions on that axis) widened by
 * TL_FIG_AUTOSCALE_PAD of the span on each side, over points with both
 * coordinates finite (and > 0 on a log axis).  An empty or zero-span range
 * is widened around its value.  Writes *lo < *hi; returns 0, or -1 when
 * there are no data at all (then [0, 1], or [1, 10] on a log axis).
 */
#define TL_FIG_AUTOSCALE_PAD 0.04
int tl_panel_range(const tl_panel *p, int yaxis, int frame, double *lo, double *hi);

/*
 * Nice tick positions for [lo, hi] (Heckbert 1990, "Nice numbers for graph
 * labels", Graphics Gems): on a linear axis the step is 1, 2 or 5 x 10^k
 * giving about `target` ticks; on a log axis, the decades (with 2 and 5
 * between them when the range spans fewer than three decades).  Writes at
 * most max ticks in ascending order inside [lo, hi]; returns the count.
 * *step gets the linear step (or 0 on a log axis), for label precision.
 */
int tl_axis_ticks(double lo, double hi, int log, int target, double *ticks, int max,
		  double *step);

/*
 * Format a tick value for a label: fixed decimals matching the step on a
 * linear axis (0.25 -> "0.25", 100 -> "100"), %g on a log axis; "-0" and
 * values within step*1e-9 of zero print as "0".
 */
void tl_axis_tick_label(double v, double step, int log, char *buf, size_t size);

/* "label [unit]", or "label" when the unit is empty. */
void tl_axis_title(const tl_axis *ax, char *buf, size_t size);

#endif
