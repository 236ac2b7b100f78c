/*
 * paramref.h - one way to name a parameter of a model, a seat or a pulse.
 *
 * A name is parsed once into a reference: which place holds the value
 * (the model, one of its segments, its pelvis, one of its limbs, a seat
 * section, one of the seat's foam zones, the pulse) and the key's row of
 * that section's parameter table (params.h).  Through the reference the
 * value is read and written (in SI), named back (the canonical spelling),
 * and its unit, bounds and help line are the table row's.  The ranges
 * files, `sweep --vary`, the lessons' expressions, the application's
 * editor and its undo history all name parameters through here, so one
 * string names one parameter everywhere (torsolab-model(5), PARAMETER
 * NAMES, documents the scheme).
 *
 * The canonical spelling (what tl_paramref_name writes):
 *     JOINT.KEY         a key of a joint (flagged TL_PF_JOINT in the
 *                       segment table: stiffness, damping, locked, its
 *                       bounds and end stops): T6.stiffness
 *     SEGMENT.KEY       another key of a segment: head.mass
 *     KEY               a [model] key: gravity
 *     pelvis.KEY        the pelvis: pelvis.mass
 *     LIMB.KEY          a limb: arms.mass
 *     seat.KEY          the [seat] section's own keys: seat.mass
 *     seat.SECTION.KEY  another seat section or a zone by its name:
 *                       seat.backrest.mass, seat.upper.support
 *     pulse.KEY         the pulse: pulse.delta_v
 * and the aliases read as the same reference:
 *     SEGMENT.KEY for a joint key and JOINT.KEY for a segment key
 *                       (head.stiffness is C0.stiffness);
 *     FILE:SECTION.KEY  the ranges' address, the file's own section
 *                       heading with '/' or a blank before the label:
 *                       seat:backrest.mass, seat:zone/upper.support,
 *                       model:segment/head.stiffness, model:model.gravity,
 *                       pulse:delta_v (pulse:pulse.delta_v);
 *     SYM(OWNER)        the application's column labels: k(S2),
 *                       c(T6), lock(T1), m(head), J(neck).
 * Names are compared exactly (the files' keys are case-sensitive).  A
 * joint's name is looked for before a segment's, a segment's before a
 * limb's; "seat", "pulse" and "pelvis" are read as those places first.
 */
#ifndef TL_PARAMREF_H
#define TL_PARAMREF_H

#include <stddef.h>
#include "model.h"
#include "params.h"
#include "pulse.h"
#include "seat.h"
#include "status.h"

/* The file a parameter is kept in. */
typedef enum tl_pref_file {
	TL_PREF_FILE_SEAT,
	TL_PREF_FILE_MODEL,
	TL_PREF_FILE_PULSE
} tl_pref_file;

typedef enum tl_pref_kind {
	TL_PREF_MODEL,     /* a [model] key; index -1 */
	TL_PREF_SEGMENT,   /* [segment NAME]; index: the segment */
	TL_PREF_PELVIS,    /* [pelvis]; index -1 */
	TL_PREF_LIMB,      /* [limb NAME]; index: the limb */
	TL_PREF_SEAT,      /* an unlabelled seat section; index: its row of tl_seat_sections */
	TL_PREF_ZONE,      /* [zone NAME]; index: the zone */
	TL_PREF_PULSE      /* [pulse]; index -1 */
} tl_pref_kind;

typedef struct tl_paramref {
	tl_pref_kind kind;
	int index;            /* as above; -1 where a file's section is not yet resolved */
	const tl_param *p;    /* the key's row of its section's table */
} tl_paramref;

/*
 * A section type of a file: its table, and whether it is labelled (one of
 * several, "segment head", "zone upper").  The one map of section types to
 * tables for the model and the pulse; the seat's rows come from seat.h
 * tl_seat_sections (the zones' type is "zone").
 */
typedef struct tl_pref_section {
	tl_pref_file file;
	const char *type;          /* "segment", "backrest", "zone", "pulse" */
	tl_pref_kind kind;
	const tl_param *table;
	const size_t *n;           /* rows of table */
	int labelled;
	int seat_row;              /* row of tl_seat_sections, or -1 */
} tl_pref_section;

/* The section type `type` of a file, written into *buf, or NULL. */
const tl_pref_section *tl_paramref_section_type(tl_pref_file file, const char *type,
						tl_pref_section *buf);

/*
 * Split a section heading "zone upper" (or "zone/upper") into its type and
 * label ("" when it has none), blanks trimmed; each buffer holds size bytes.
 */
void tl_paramref_split_heading(const char *heading, char *type, char *label, size_t size);

/* "model", "seat", "pulse". */
const char *tl_paramref_file_name(tl_pref_file file);

/* The file a reference's value is kept in. */
tl_pref_file tl_paramref_file(const tl_paramref *r);

/*
 * Parse any spelling above into *ref.  The model m resolves joint, segment
 * and limb names, the seat s its zones; either may be NULL when the name
 * does not need it (a pulse key needs neither).  Only keys holding a number
 * or yes/no are names of parameters.  Errors: TL_ERR_NOTFOUND when the
 * place (joint, segment, section, zone) is not there, TL_ERR_INVALID when
 * the place has no such numeric key; the message names what is wrong and,
 * when a name is near, ends "did you mean 'T6.stiffness'?" (suggest.h,
 * over every canonical name of m and s and the pulse's keys).
 */
tl_status tl_paramref_parse(const char *name, const tl_model *m, const tl_seat *s,
			    tl_paramref *ref, tl_error *err);

/*
 * A file's section heading and key into *ref ("segment head", "stiffness"):
 * what a ranges file's file, section and key fields say.  A labelled
 * section's label is looked up in m or s; index is -1 when that is NULL or
 * has no such label (tl_paramref_exists says so; the table, the key and
 * the label's presence are checked here).  Errors TL_ERR_INVALID.
 */
tl_status tl_paramref_from_section(tl_pref_file file, const char *section, const char *key,
				   const tl_model *m, const tl_seat *s, tl_paramref *ref,
				   tl_error *err);

/*
 * Split an alias "FILE:SECTION.KEY" into its file, the section heading
 * ('/' read as a blank: "zone upper") and the key; "pulse:KEY" has the
 * section "pulse".  Nothing is looked up.  Errors TL_ERR_INVALID (no ':',
 * an unknown file, no .KEY, too long a part).
 */
tl_status tl_paramref_split_address(const char *address, tl_pref_file *file, char *section,
				    size_t ssize, char *key, size_t ksize, tl_error *err);

/*
 * The canonical name (buf gets "" if the reference's segment, limb or zone
 * is not in m or s; the other places need neither).  The application and
 * the lessons show this one.
 */
void tl_paramref_name(const tl_paramref *r, const tl_model *m, const tl_seat *s, char *buf,
		      size_t size);

/* The reference's section as its file heads it: "segment upper_torso", "zone upper". */
void tl_paramref_heading(const tl_paramref *r, const tl_model *m, const tl_seat *s, char *buf,
			 size_t size);

/*
 * 1 when the place the reference names exists in m, s (the index is within
 * them, the model has a pelvis); a pulse always exists.
 */
int tl_paramref_exists(const tl_paramref *r, const tl_model *m, const tl_seat *s);

/*
 * The value in SI (a yes/no as 1 or 0) / write it (no check).  The place
 * must exist (tl_paramref_exists).
 */
double tl_paramref_get(const tl_paramref *r, const tl_model *m, const tl_seat *s,
		       const tl_pulse *pu);
void tl_paramref_set(const tl_paramref *r, tl_model *m, tl_seat *s, tl_pulse *pu, double si);

/* Set after tl_param_check against the row's bounds (TL_ERR_INVALID, nothing changed). */
tl_status tl_paramref_set_checked(const tl_paramref *r, tl_model *m, tl_seat *s, tl_pulse *pu,
				  double si, tl_error *err);

/* The row's unit in files, bounds (file units) and help line. */
const char *tl_paramref_unit(const tl_paramref *r);
void tl_paramref_bounds(const tl_paramref *r, double *min, double *max);
const char *tl_paramref_help(const tl_paramref *r);

/*
 * The reference of a value held as the lessons and the application hold
 * one: a seat's by zone (-1: not a zone) and table row p, a model's by
 * segment (-1: a [model] key) and p.
 */
tl_paramref tl_paramref_of_seat(int zone, const tl_param *p);
tl_paramref tl_paramref_of_model(int seg, const tl_param *p);

/* 1 when a and b name the same value. */
int tl_paramref_same(const tl_paramref *a, const tl_paramref *b);

/*
 * The short label of a segment key in the application's table ("k" for
 * stiffness, "J" for inertia), or NULL when it has none.
 */
const char *tl_paramref_symbol(const tl_param *p);

/*
 * Every parameter of m, s and the pulse's table, in file order (the
 * model's keys, its segments, pelvis, limbs; the seat's sections and
 * zones; the pulse), at most max into refs (NULL: count only); returns how
 * many there are.  m or s may be NULL (their parameters left out).
 */
int tl_paramref_list(const tl_model *m, const tl_seat *s, tl_paramref *refs, int max);

#endif
