/*
 * params.h - one table per kind of section: key, type, unit, bounds, help.
 *
 * The same table validates a data file, drives the TUI's edit screen (unit,
 * bounds, help line) and is what man/torsolab-model.5 documents, so the three
 * cannot disagree (the tmux options-table habit).  Values in files are in the
 * table's file unit (degrees for angles); `to_si` converts them once on read.
 */
#ifndef TL_PARAMS_H
#define TL_PARAMS_H

#include <stddef.h>
#include "ini.h"
#include "status.h"

typedef enum tl_ptype {
	TL_PT_REAL,    /* double, stored in SI (file value * to_si) */
	TL_PT_BOOL,    /* int 0/1: yes/no, true/false, on/off, 1/0 */
	TL_PT_NAME,    /* char[size]: non-empty text */
	TL_PT_TEXT     /* char[size]: any text, may be empty */
} tl_ptype;

enum {
	TL_PF_REQUIRED = 1u << 0,  /* missing key is an error */
	TL_PF_MIN_OPEN = 1u << 1,  /* value must be > min (not >=) */
	TL_PF_EDITABLE = 1u << 2,  /* offered for editing in the TUI */
	TL_PF_JOINT = 1u << 3      /* a segment's key that belongs to its lower joint: named
				      after the joint (T6.stiffness; paramref.h) */
};

typedef struct tl_param {
	const char *key;
	tl_ptype type;
	const char *unit;      /* unit as written in files ("deg", "N m/rad", "" ) */
	double to_si;          /* SI value = file value * to_si (REAL only) */
	double min, max;       /* bounds in file units (REAL only) */
	double def;            /* default in file units when not required (REAL/BOOL) */
	unsigned flags;
	size_t offset;         /* offsetof the field in the target struct */
	size_t size;           /* sizeof the field (NAME/TEXT) */
	const char *help;      /* one line for the TUI and the man page */
} tl_param;

/*
 * Fill the struct at obj from section sec using table[0..n-1]:
 * unknown keys, missing required keys, unparsable, non-finite or
 * out-of-bounds values are errors "FILE:LINE: ..." (the key's line, or the
 * section's line for a missing key).  Optional keys absent from the file get
 * their default.  `what` names the section in messages ("segment 'head'").
 */
tl_status tl_params_apply(const tl_param *table, size_t n, const tl_ini_section *sec,
			  const char *file, const char *what, void *obj, tl_error *err);

/* The table entry for `key`, or NULL. */
const tl_param *tl_params_find(const tl_param *table, size_t n, const char *key);

/*
 * Check one SI value against an entry's bounds; on failure fill err with
 * "KEY must be ..." (no file prefix) and return TL_ERR_INVALID.
 */
tl_status tl_param_check(const tl_param *p, double si_value, tl_error *err);

/*
 * Check every REAL field of obj against its entry of table[0..n-1] (an
 * object edited in memory, before it is used or saved); on failure fill
 * err with "WHAT: KEY must be ..." and return TL_ERR_INVALID.
 */
tl_status tl_params_check(const tl_param *table, size_t n, const void *obj, const char *what,
			  tl_error *err);

/* Read a REAL field of obj in SI / write it (no check). */
double tl_param_get(const tl_param *p, const void *obj);
void tl_param_set(const tl_param *p, void *obj, double si_value);

/*
 * A numeric field as a number: REAL in SI, BOOL as 1.0 or 0.0 (what the
 * lessons' expressions and the application's table read and write).
 * tl_param_set_number stores a BOOL as value != 0.  No check of bounds.
 */
double tl_param_get_number(const tl_param *p, const void *obj);
void tl_param_set_number(const tl_param *p, void *obj, double value);

/* Parse a whole string as a finite double; returns 0 on success. */
int tl_parse_real(const char *s, double *out);

/* Parse yes/no, true/false, on/off, 1/0; returns 0 on success. */
int tl_parse_bool(const char *s, int *out);

#endif
