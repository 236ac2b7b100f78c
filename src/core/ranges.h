/*
 * ranges.h - documented physical ranges of the uncertain parameters of a
 * seat and an occupant model, read from a ranges file, and the setting of
 * such a parameter by file, section and key.
 *
 * What it is for: the paper gives no value for most of the lumped seat
 * (frame bending, suspension, friction, foam damping, head-restraint
 * position, ...) and the data files carry estimates [E] or recollections
 * [R] of them; each such value has a documented range.  One-at-a-time
 * sensitivities (`torsolab compare --sensitivity`) move each parameter to
 * the two ends of its range with the others as the files give them, and a
 * calibrated value [C] must lie in its range (tests check the shipped files
 * against the shipped ranges).
 *
 * File (torsolab-model(5), RANGES FILES), one section per parameter:
 *     [range NAME]
 *     file = seat | model
 *     section = TYPE [LABEL][, TYPE [LABEL] ...]   the section(s) holding it, as
 *                                                  headed in that file
 *                                                  ("backrest", "zone upper",
 *                                                  "segment head", "limb arms")
 *     key = KEY[, KEY ...]                         its key there (one for
 *                                                  every section, or one
 *                                                  key for all)
 *     low = VALUE, high = VALUE                    the range, in the file's unit
 *     scale = linear | log                         how a study samples it
 *                                                  (optional, default linear;
 *                                                  log: log-uniform, low > 0)
 *     source = TEXT                                where the range comes from
 * A list of sections sets the same value in each (the three suspended foam
 * zones, say, or the top of one zone and the bottom of the next, with the
 * keys s_max, s_min); the value read is the first section's.  Values are in the
 * units the seat or model file uses (degrees for angles), converted by the
 * parameter tables (params.h), whose own bounds still apply.
 *
 * A pulse value is reached the same way: file = pulse, section = pulse, key
 * one of the [pulse] keys its shape reads (delta_v in km/h, peak in g,
 * rise and fall in ms, apex), so a study can vary the crash as it varies
 * the seat.  The address of one value on a command line is the same three
 * parts, "FILE:SECTION.KEY" (tl_range_parse_address): "seat:backrest.mass",
 * "seat:zone upper.support" (or "zone/upper": no blank to quote),
 * "model:segment head.stiffness", "pulse:delta_v" (the section may be left
 * out for the pulse, which has one).  That address is one of the aliases
 * of a parameter's name (paramref.h); tl_range_parse_name reads them all.
 */
#ifndef TL_RANGES_H
#define TL_RANGES_H

#include "model.h"
#include "paramref.h"
#include "pulse.h"
#include "seat.h"
#include "status.h"

#define TL_RANGES_MAX 48
#define TL_RANGE_MAX_SECTIONS 8
#define TL_RANGE_TEXT_MAX 256

/*
 * How a study spreads its points over a range: linear, uniform in the value;
 * log, uniform in its logarithm (log-uniform: each decade of a range that
 * spans decades gets the same share; the recliner's 3.3e3-3.3e6, where a
 * uniform draw falls below 3.3e4 once in a hundred).
 */
typedef enum tl_scale { TL_SCALE_LINEAR, TL_SCALE_LOG } tl_scale;

/* "linear", "log"; parse: 0, or -1 for another name. */
const char *tl_scale_name(tl_scale sc);
int tl_scale_parse(const char *name, tl_scale *sc);
/*
 * The value at unit coordinate u (0..1) of [low, high] on scale sc: low + u
 * (high - low), or low (high/low)^u (low > 0); u = 1 gives high exactly.
 * tl_scale_unit is its inverse (x in [low, high] to u).
 */
double tl_scale_at(tl_scale sc, double low, double high, double u);
double tl_scale_unit(tl_scale sc, double low, double high, double x);

/* The files, numbered as paramref.h numbers them. */
typedef enum tl_range_file {
	TL_RANGE_SEAT = TL_PREF_FILE_SEAT,
	TL_RANGE_MODEL = TL_PREF_FILE_MODEL,
	TL_RANGE_PULSE = TL_PREF_FILE_PULSE
} tl_range_file;

typedef struct tl_range {
	char name[TL_NAME_MAX];
	tl_range_file file;
	int nsections;
	char section[TL_RANGE_MAX_SECTIONS][4 * TL_NAME_MAX + 2];  /* "zone upper" */
	char key[TL_RANGE_MAX_SECTIONS][TL_NAME_MAX];          /* the key in each */
	double low, high;             /* file units */
	tl_scale scale;               /* how a study samples it (low > 0 for log) */
	char source[TL_RANGE_TEXT_MAX];
	int line;
} tl_range;

typedef struct tl_ranges {
	int n;
	tl_range r[TL_RANGES_MAX];
	char path[TL_PATH_MAX];
} tl_ranges;

/* The shipped ranges of the shipped seat and model, under ranges/. */
#define TL_DEFAULT_RANGES "paper-seat.ini"

/*
 * Read a ranges file; every section is checked for its keys, low < high,
 * and that its parameter exists and is a number (errors "FILE:LINE: ...",
 * TL_ERR_INVALID / TL_ERR_SYNTAX / TL_ERR_IO).
 */
tl_status tl_ranges_read(const char *path, tl_ranges *out, tl_error *err);

/*
 * The parameter's current value in file units (its first section), from
 * the seat s or the model m (the one the range names; the other may be
 * NULL).  TL_ERR_INVALID when the section or key does not exist there.
 */
tl_status tl_range_get(const tl_range *r, const tl_seat *s, const tl_model *m, double *value,
		       tl_error *err);

/*
 * The same with a pulse p as a third place (the range names which one is
 * used; the others may be NULL).  A pulse key its shape does not read (rise
 * of a haversine, anything of a measured pulse) is TL_ERR_INVALID: setting
 * it would change nothing.  After tl_range_set_in on a pulse, call
 * tl_pulse_setup(p) to derive its duration again.
 */
tl_status tl_range_get_in(const tl_range *r, const tl_seat *s, const tl_model *m,
			  const tl_pulse *p, double *value, tl_error *err);
tl_status tl_range_set_in(const tl_range *r, tl_seat *s, tl_model *m, tl_pulse *p,
			  double value, tl_error *err);

/*
 * Parse an address "FILE:SECTION.KEY" (above) into *out: name = the address
 * as written, one section, low = high = 0, no source.  The file, section
 * type and key are checked against the parameter tables as a ranges file's
 * are (TL_ERR_INVALID, a message naming what is wrong); whether the section
 * exists in the files read is known only when the value is got or set.
 */
tl_status tl_range_parse_address(const char *address, tl_range *out, tl_error *err);

/*
 * Any name of one value (paramref.h: the canonical T6.stiffness,
 * seat.backrest.mass, pulse.delta_v, or an alias, the address above among
 * them) into *out as tl_range_parse_address does, the section and key
 * those of its file ("segment upper_torso", "stiffness"), so that two
 * spellings of one value give the same range but for its name (as
 * written).  The model m and seat s resolve joints, segments and zones.
 * Errors as tl_paramref_parse (with "did you mean"); a bare word that is
 * no parameter is said to be neither one nor a range's name, and the
 * ranges of known (NULL: none) are offered as what was meant.  It does not
 * look the name up in known: a caller looks for its ranges first.
 */
tl_status tl_range_parse_name(const char *name, const tl_model *m, const tl_seat *s,
			      const tl_ranges *known, tl_range *out, tl_error *err);

/* The name of a range's file kind: "seat", "model" or "pulse". */
const char *tl_range_file_name(tl_range_file f);

/* Its unit in the file ("N m/rad"; "" for none or an unknown section). */
const char *tl_range_unit(const tl_range *r);

/*
 * Set the parameter to value (file units) in every section it names,
 * checked against the parameter table's bounds (TL_ERR_INVALID).
 */
tl_status tl_range_set(const tl_range *r, tl_seat *s, tl_model *m, double value,
		       tl_error *err);

#endif
