/*
 * canvas_int.h - private to canvas.c, canvas_lines.c and canvas_draw.c: the
 * grid's cells, the primitives that write them, a panel's plot area.
 */
#ifndef TL_CANVAS_INT_H
#define TL_CANVAS_INT_H

#include "canvas.h"

#include <stdint.h>

enum { K_BLANK, K_TEXT, K_WEAK, K_DOTS };

typedef struct tl_cell {
	char s[5];            /* UTF-8 of one character, NUL-terminated */
	unsigned char attr;
	unsigned char kind;
	unsigned char bits;   /* dots set (braille / quadrant bit pattern) */
} tl_cell;

struct tl_canvas {
	int w, h;
	tl_cell *cell;
	tl_text_mode mode;
	int dx, dy;                           /* dots per cell of the last draw */
	int nareas;
	int drawn[TL_FIG_MAX_PANELS];
	tl_canvas_area area[TL_FIG_MAX_PANELS];
	int legend_below;                     /* panel whose legend has the figure's bottom row, -1 */
};

/* A panel's plot area: cells, dots, ranges (canvas_lines.c draws into it). */
typedef struct plot_area {
	int col, row, width, height;   /* cells */
	int W, H;                      /* dots */
	double xlo, xhi, ylo, yhi;     /* in X = x or log10 x units */
	int xlog, ylog;
} plot_area;

/* ASCII glyph of each colour (the last: muted). */
extern const char canvas_ascii_glyph[TL_FIG_NCOLORS + 1];

int canvas_text_cells(const char *s);
void canvas_put_char(tl_canvas *c, int col, int row, uint32_t cp, int attr);
void canvas_put_weak(tl_canvas *c, int col, int row, uint32_t cp, int attr);
int canvas_put_text(tl_canvas *c, int col, int row, const char *s, int attr, int maxcells);
void canvas_put_centred(tl_canvas *c, int col, int row, int width, const char *s, int attr);
int canvas_put_note(tl_canvas *c, int width, int bottom, int room, const char *s, int attr);
void canvas_put_dot(tl_canvas *c, int U, int V, int attr, char glyph);
/* Continuous dot coordinates of a data point; 0, or -1 when it cannot be drawn. */
int canvas_to_dots(const plot_area *a, double x, double y, double *fu, double *fv);
/* Series s (its frame) into the plot area: clipped dashed lines and point marks. */
void canvas_draw_series(tl_canvas *c, const plot_area *a, const tl_series *s, int frame);

/* Series s's mark glyphs (tl_series.mark) along its curve; nothing for mark 0 or in ASCII. */
void canvas_draw_marks(tl_canvas *c, const plot_area *a, const tl_series *s, int frame);

#endif
