/*
 * csv.h - the one CSV field splitter and the one table of unit suffixes,
 * shared by the pulse reader (pulse.c), the history reader (plot/impactfig.c)
 * and the study file (study.c, sweep).
 *
 * The splitter's rules, for one line without its newline:
 *   - commas separate fields; n commas give n + 1 fields ("" gives one
 *     empty field);
 *   - TL_CSV_TRIM: blanks (space, tab) before a field and blanks or a
 *     carriage return after it are dropped (the rule of tl_str_trim);
 *   - TL_CSV_QUOTES: a field that starts with '"' (after the blanks, when
 *     trimmed) runs to the next lone '"'; "" inside it is one '"'; commas
 *     inside it are text.  After the closing quote only blanks (when
 *     trimmed) may come before the comma or the end of the line.  Without
 *     the flag a '"' is an ordinary character;
 *   - errors: TL_CSV_EQUOTE for a quote not closed (or text after a closing
 *     quote), TL_CSV_ETOOMANY for more than max fields.
 * The flags differ per reader only where the files differ: a pulse file's
 * fields are trimmed and may be quoted (a spreadsheet's export); a study's
 * fields are kept verbatim (no trimming: blanks in a quoted text value are
 * data, and the writer adds none).
 */
#ifndef TL_CSV_H
#define TL_CSV_H

#include <stddef.h>
#include <stdio.h>

enum {
	TL_CSV_TRIM = 1u << 0,    /* drop blanks around fields */
	TL_CSV_QUOTES = 1u << 1,  /* "..." fields with "" escapes */
	TL_CSV_ANYCASE = 1u << 2  /* tl_csv_unit: names compared ignoring case */
};

enum { TL_CSV_EQUOTE = -1, TL_CSV_ETOOMANY = -2 };

/*
 * Split line in place into at most max fields (field[i] points into line,
 * unquoted and, with TL_CSV_TRIM, trimmed).  Returns the field count or a
 * TL_CSV_E* code (< 0).  With field == NULL the fields are only counted:
 * line is left as it was and max is not a limit.
 */
int tl_csv_split(char *line, char **field, int max, unsigned flags);

/* What a column measures; its unit is the name's suffix (tl_csv_unit). */
typedef enum tl_quantity {
	TL_Q_ACCELERATION,   /* m/s^2: _m_s2, _g */
	TL_Q_LENGTH,         /* m: _m, _mm */
	TL_Q_VELOCITY,       /* m/s: _m_s, _mm_s */
	TL_Q_ANGLE,          /* rad: _rad, _deg */
	TL_Q_TIME,           /* s: _s, _ms */
	TL_Q_NQUANTITIES
} tl_quantity;

/*
 * The factor to SI of a column name's unit suffix for quantity q, else 0.
 * With base, name must be base "_" SUFFIX exactly; with base == NULL, name
 * must end in "_" SUFFIX after at least one character.  TL_CSV_ANYCASE
 * compares ignoring case (the pulse reader's rule).
 */
double tl_csv_unit(const char *name, const char *base, tl_quantity q, unsigned flags);

/*
 * The writer's two rules, the splitter's inverse (every CSV torsolab writes
 * with text or exact values: sweep rows, compare --csv, the application's
 * sweep export):
 *   tl_csv_put_text  a text field as it is, or quoted ("...", "" for a
 *                    quote) when it holds a comma, a quote or a line end;
 *   tl_csv_real_exact  the shortest %.Ng, N = 15 to 17, that reads back as
 *                    v exactly (0.04 stays "0.04"; a value is the run's).
 */
void tl_csv_put_text(FILE *fp, const char *s);
void tl_csv_real_exact(double v, char *buf, size_t size);

#endif
