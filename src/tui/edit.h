/*
 * edit.h - what can be edited on screen, how an edit is checked, and the
 * undo history.
 *
 * The columns of the parameter table are the entries of the core's segment
 * parameter table (model.h tl_segment_params) flagged TL_PF_EDITABLE, in
 * the table's order: their unit, bounds and help line come from there, and
 * a typed value is checked with tl_param_check, the same bounds a model
 * file is held to.  A column's value is kept in SI; it is shown and typed
 * in the table's file unit (SI value = file value * to_si).
 *
 * The history is a ring of TUI_UNDO_DEPTH snapshots of the editable state
 * (gravity and the segments), allocated once with the application: an edit
 * records the state after it, undo and redo move a cursor.  Opening a model
 * starts a new history.
 */
#ifndef TL_TUI_EDIT_H
#define TL_TUI_EDIT_H

#include "../core/modal.h"
#include "../core/model.h"
#include "../core/params.h"
#include "../core/seat.h"
#include "../core/status.h"
#include "seatedit.h"

#define TUI_MAX_COLUMNS 16
#define TUI_UNDO_DEPTH 200
#define TUI_WHAT_MAX 96

/* Standard gravity (CGPM 1901), used when gravity is switched on in a model that had none. */
#define TUI_STANDARD_GRAVITY TL_STANDARD_GRAVITY

/*
 * Nudge steps, small and large: 1 % and 10 %.  A step up multiplies by
 * (1 + step), a step down divides by it (tui_nudge_factor), so one of each
 * brings a value back where it was (x 1.1 then / 1.1, not x 0.9).
 */
#define TUI_NUDGE_SMALL 0.01
#define TUI_NUDGE_LARGE 0.10

/* The factor of a signed step: 1 + step up (step > 0), 1 / (1 - step) down. */
double tui_nudge_factor(double step);

typedef struct tui_column {
	const tl_param *p;   /* the core table entry */
	const char *sym;     /* column head: "k", "c", "lock", "m", "J" (tl_paramref_symbol) */
	int joint;           /* 1: a property of the segment's lower joint (TL_PF_JOINT) */
	int sens;            /* tl_sens_param for d f/d p, or -1 (none: a switch) */
} tui_column;

/*
 * Fill cols with the editable segment parameters: first the joint's k, c
 * and lock and the segment's m and J (what the screen always shows), then
 * any other editable ones in the core table's order (shown when the table
 * has room).  Returns their number.
 */
int tui_columns(tui_column *cols, int max);

/* Columns tui_columns puts first (shown at every width). */
#define TUI_MAIN_COLUMNS 5

/* A column's value of segment s in file units (a switch gives 0 or 1). */
double tui_column_value(const tui_column *col, const tl_segment *s);

/*
 * Set column col of segment s to v_file (file units), after tl_param_check;
 * on failure nothing changes and err says why ("stiffness must be >= 0 ...").
 * For a switch any nonzero value means yes.
 */
tl_status tui_edit_set(tl_model *m, int s, const tui_column *col, double v_file, tl_error *err);

/* Multiply a real column by tui_nudge_factor(step); errors as tui_edit_set (bounds). */
tl_status tui_edit_nudge(tl_model *m, int s, const tui_column *col, double step, tl_error *err);

/*
 * Switch gravity's stiffness in the linear model on (the full Hessian; with
 * the file's gravity, or standard gravity, if the model had none) or off (the
 * paper's eq. 1).  The model's gravity itself, which the impact uses, stays.
 */
void tui_edit_gravity(tl_model *m, const tl_model *file, int on);

/*
 * Set the model's gravitational acceleration to v (m/s^2), checked against
 * the [model] gravity key's bounds (model.h tl_model_params), as a model
 * file is; 0 switches gravity off, in the linear model and the impact alike.
 * On failure nothing changes and err says why.
 */
tl_status tui_edit_gravity_value(tl_model *m, double v, tl_error *err);

/* 1 when the linear model has gravity stiffness (the key is on and g > 0). */
int tui_gravity_stiffness_on(const tl_model *m);

/*
 * The editable state of a model: gravity and the segments (every number of
 * a segment counts, so values a lesson changes outside the table's columns,
 * such as a CG height, are compared and undone too), and in the history
 * the working seat's editable values (seatedit.h) when there is one.
 */
typedef struct tui_state {
	double gravity;
	int gravity_stiffness;
	int nseg;
	tl_segment seg[TL_MAX_SEGMENTS];
	int nseat;                            /* seat values held (0: none) */
	double seat[TUI_SEAT_MAX_ROWS];       /* SI, in seatedit.h row order */
} tui_state;

/* The model's state (nseat = 0: the seat is not part of it). */
void tui_state_get(tui_state *st, const tl_model *m);
void tui_state_put(const tui_state *st, tl_model *m);

/* 1 when m's editable state is st (the seat is not compared). */
int tui_state_matches(const tui_state *st, const tl_model *m);

/* 1 when the editable state of a and b is the same (the "modified" test). */
int tui_state_same(const tl_model *a, const tl_model *b);

typedef struct tui_history {
	tui_state st[TUI_UNDO_DEPTH];
	char what[TUI_UNDO_DEPTH][TUI_WHAT_MAX];   /* the edit that led to st[i] */
	int first;   /* ring index of the oldest snapshot */
	int count;   /* snapshots held (1 .. TUI_UNDO_DEPTH) */
	int pos;     /* 0 .. count-1: the current state, counted from first */
	tl_seat *seat;   /* the working seat snapshotted with the model, or NULL */
} tui_history;

/*
 * Start a history whose only state is m's (and *seat's, when seat is not
 * NULL: from then on every snapshot holds the seat's editable values too,
 * and undo and redo put them back into *seat).
 */
void tui_history_reset(tui_history *h, const tl_model *m, tl_seat *seat);

/*
 * Take a seat read after the history began into it: every snapshot so far
 * gets its values (it was not edited before), and later ones follow it.
 */
void tui_history_attach_seat(tui_history *h, tl_seat *seat);

/* Record m's state after an edit described by what (drops the redo states). */
void tui_history_record(tui_history *h, const tl_model *m, const char *what);

/*
 * Undo / redo into m: 0 on success with the edit undone or redone copied to
 * what; -1 when there is nothing to undo / redo.
 */
int tui_history_undo(tui_history *h, tl_model *m, char *what, size_t size);
int tui_history_redo(tui_history *h, tl_model *m, char *what, size_t size);

/*
 * Number of undo steps available.  Only the tests call it: it is how they
 * see the ring's depth (kept after an overflow, one step per edit) without
 * undoing.
 */
int tui_history_undo_steps(const tui_history *h);

/*
 * "T11.stiffness 700 -> 707 N m/rad", "T1.locked = yes": a short
 * description of an edit, the parameter by its canonical name (paramref.h).
 */
void tui_edit_describe(char *buf, size_t size, const tl_model *m, int s,
		       const tui_column *col, double before, double after);

/* The same for any key p of segment s's table row (a lock toggled by Space). */
void tui_edit_describe_param(char *buf, size_t size, const tl_model *m, int s, const tl_param *p,
			     double before, double after);

#endif
