/*
 * seat_write.h - writing a seat back to a seat file (seat.h; the format is
 * torsolab-model(5), "SEAT FILES").
 *
 * A seat is saved over the file it was read from (its template): the
 * comments, order and layout are kept and only the numbers that changed are
 * rewritten, each in the table's file unit (degrees for angles) with ten
 * significant digits.  The comment of a rewritten line named the value's
 * source ("[E] doc/sources.md S2, range 5e3-2e4"), which is no longer true: it becomes
 *
 *     modulus = 88000            ; Pa  edited (the file had 80e3)
 *
 * the unit kept, the old text said.  An optional key the template does not
 * spell is added after the last entry of its section when its value is not
 * the default.  Without a template (none, or unreadable) a fresh file is
 * written, every key of every section.  The text is read back before it is
 * returned: a text that would not load as the same seat (every value as
 * written, to ten digits) is refused, never written.
 */
#ifndef TL_SEAT_WRITE_H
#define TL_SEAT_WRITE_H

#include "seat.h"
#include "status.h"

/* Significant digits of a number the writer spells. */
#define TL_SEAT_WRITE_DIGITS 10

/*
 * The text of a seat file holding s: over template_text (a seat file's
 * text, or NULL for a fresh file).  The template must have s's zones, by
 * name and in order (the application cannot add or remove one), else
 * TL_ERR_INVALID "the seat's zones are not the file's".  *out is malloc'ed.
 */
tl_status tl_seat_format(const tl_seat *s, const char *template_text, char **out,
			 tl_error *err);

/*
 * Save atomically to path (fileio.h); the seat's own file (s->path), when
 * readable, is the template.  Refuses to replace an existing file unless
 * overwrite is set.
 */
tl_status tl_seat_save(const tl_seat *s, const char *path, int overwrite, tl_error *err);

#endif
