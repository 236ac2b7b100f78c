/*
 * canvas_int.h - private to canvas.c and canvas_draw.c: the grid's cells and
 * the primitives that write them.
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

int canvas_text_cells(const char *s);
void canvas_put_char(tl_canvas *c, int col, int row, uint32_t cp, int attr);
void canvas_put_weak(tl_canvas *c, int col, int row, uint32_t cp, int attr);
int canvas_put_text(tl_canvas *c, int col, int row, const char *s, int attr, int maxcells);
void canvas_put_centred(tl_canvas *c, int col, int row, int width, const char *s, int attr);
int canvas_put_note(tl_canvas *c, int width, int bottom, int room, const char *s, int attr);
void canvas_put_dot(tl_canvas *c, int U, int V, int attr, char glyph);

#endif
