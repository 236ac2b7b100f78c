/*
 * seatedit.h - the seat's editable parameters, for the seat screen and the
 * undo history.
 *
 * The rows are the entries of the core seat tables (seat.h: [seat],
 * [backrest], [cushion], [head_restraint], [contact] and one block per foam
 * zone, in the order of seat.h tl_seat_sections) flagged
 * TL_PF_EDITABLE that hold a number.  A value is shown and typed in the
 * table's file unit (SI = file value * to_si, so degrees for angles, as in
 * the seat file) and checked as a seat file is: the entry's bounds
 * (tl_param_check), then the whole seat (tl_seat_validate: zone order and
 * overlap); a refused value leaves the seat as it was.  A row is named by
 * its canonical name (core/paramref.h: "seat.backrest.frame_stiffness", as
 * lessons and sweep --vary name it).
 */
#ifndef TL_TUI_SEATEDIT_H
#define TL_TUI_SEATEDIT_H

#include <stddef.h>
#include "../core/params.h"
#include "../core/seat.h"
#include "../core/status.h"

/* Most rows a seat can have: every section's entries, TL_SEAT_MAX_ZONES zones. */
#define TUI_SEAT_MAX_ROWS 128

typedef struct tui_seat_row {
	const tl_param *p;     /* the core table entry */
	int zone;              /* zone index, -1 for the other sections */
	const char *section;   /* "backrest", ...; NULL for a zone (its name is in the seat) */
} tui_seat_row;

/* The editable rows of seat s, at most max; returns their number. */
int tui_seat_rows(const tl_seat *s, tui_seat_row *rows, int max);

/* The row's value in file units. */
double tui_seat_value(const tl_seat *s, const tui_seat_row *r);

/* Set it (file units), checked as above; on failure s is unchanged and err says why. */
tl_status tui_seat_set(tl_seat *s, const tui_seat_row *r, double v_file, tl_error *err);

/* "seat.backrest.frame_stiffness" */
void tui_seat_row_name(const tl_seat *s, const tui_seat_row *r, char *buf, size_t size);

/* The section shown for a row: "backrest", or the zone's name. */
const char *tui_seat_row_section(const tl_seat *s, const tui_seat_row *r);

/*
 * The editable values of s as SI numbers in row order (the undo history's
 * snapshot): returns how many were written (at most max).  _put writes
 * them back (n must come from _get on a seat with the same zones).
 */
int tui_seat_values_get(const tl_seat *s, double *v, int max);
void tui_seat_values_put(tl_seat *s, const double *v, int n);

/* 1 when the editable values of a and b are the same. */
int tui_seat_same(const tl_seat *a, const tl_seat *b);

#endif
