/*
 * edit.c - editable columns, checked edits and the undo ring (edit.h).
 */
#include "config.h"
#include "edit.h"
#include "../core/paramref.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/*
 * Which sensitivity of the modal module belongs to each editable key, in
 * the order the columns come first.  A column's head is the key's label
 * (paramref.h tl_paramref_symbol: "k", "J"), its owner the joint for a
 * joint's key (TL_PF_JOINT); a key missing here still gets a column,
 * headed by its name, without a sensitivity.
 */
static const struct {
	const char *key;
	int sens;
} known[] = {
	{ "stiffness", TL_SENS_STIFFNESS },
	{ "damping", TL_SENS_DAMPING },
	{ "locked", -1 },
	{ "mass", TL_SENS_MASS },
	{ "inertia", TL_SENS_INERTIA },
};

int
tui_columns(tui_column *cols, int max)
{
	int n = 0;

	/* the known ones first, in the order of known[] */
	for (size_t k = 0; k < sizeof known / sizeof known[0] && n < max; k++) {
		const tl_param *p = tl_params_find(tl_segment_params, tl_segment_nparams, known[k].key);
		if (p == NULL || !(p->flags & TL_PF_EDITABLE) ||
		    (p->type != TL_PT_REAL && p->type != TL_PT_BOOL))
			continue;
		cols[n].p = p;
		cols[n].sym = tl_paramref_symbol(p) ? tl_paramref_symbol(p) : p->key;
		cols[n].joint = (p->flags & TL_PF_JOINT) != 0;
		cols[n].sens = p->type == TL_PT_REAL ? known[k].sens : -1;
		n++;
	}
	/* then any other editable parameter, headed by its key */
	for (size_t i = 0; i < tl_segment_nparams && n < max; i++) {
		const tl_param *p = &tl_segment_params[i];
		int seen = 0;
		if (!(p->flags & TL_PF_EDITABLE) || (p->type != TL_PT_REAL && p->type != TL_PT_BOOL))
			continue;
		for (int c = 0; c < n; c++)
			seen |= cols[c].p == p;
		if (seen)
			continue;
		cols[n].p = p;
		cols[n].sym = tl_paramref_symbol(p) ? tl_paramref_symbol(p) : p->key;
		cols[n].joint = (p->flags & TL_PF_JOINT) != 0;
		cols[n].sens = -1;
		n++;
	}
	return n;
}

double
tui_column_value(const tui_column *col, const tl_segment *s)
{
	return tl_param_get_number(col->p, s) / (col->p->type == TL_PT_BOOL ? 1.0 : col->p->to_si);
}

tl_status
tui_edit_set(tl_model *m, int s, const tui_column *col, double v_file, tl_error *err)
{
	tl_status st;

	if (s < 0 || s >= m->nseg)
		return tl_error_set(err, TL_ERR_RANGE, "no segment %d", s);
	if (col->p->type == TL_PT_BOOL) {
		tl_param_set_number(col->p, &m->seg[s], v_file);
		return TL_OK;
	}
	st = tl_param_check(col->p, v_file * col->p->to_si, err);
	if (st != TL_OK)
		return st;
	tl_param_set(col->p, &m->seg[s], v_file * col->p->to_si);
	return TL_OK;
}

double
tui_nudge_factor(double step)
{
	return step >= 0.0 ? 1.0 + step : 1.0 / (1.0 - step);
}

tl_status
tui_edit_nudge(tl_model *m, int s, const tui_column *col, double step, tl_error *err)
{
	if (col->p->type != TL_PT_REAL)
		return tl_error_set(err, TL_ERR_INVALID, "%s is a switch: space toggles it",
				    col->p->key);
	return tui_edit_set(m, s, col, tui_column_value(col, &m->seg[s]) * tui_nudge_factor(step),
			    err);
}

int
tui_gravity_stiffness_on(const tl_model *m)
{
	return m->gravity_stiffness && m->gravity > 0.0;
}

void
tui_edit_gravity(tl_model *m, const tl_model *file, int on)
{
	/* the impact keeps the model's real gravity: only the linear model's
	 * reading changes, unless there was no gravity to have a stiffness */
	m->gravity_stiffness = on;
	if (on && !(m->gravity > 0.0))
		m->gravity = file->gravity > 0.0 ? file->gravity : TUI_STANDARD_GRAVITY;
}

tl_status
tui_edit_gravity_value(tl_model *m, double v, tl_error *err)
{
	const tl_param *p = tl_params_find(tl_model_params, tl_model_nparams, "gravity");
	tl_status st;

	if (p == NULL)
		return tl_error_set(err, TL_ERR_INVALID, "no gravity key in the model table");
	st = tl_param_check(p, v * p->to_si, err);
	if (st != TL_OK)
		return st;
	tl_param_set(p, m, v * p->to_si);
	return TL_OK;
}

void
tui_state_get(tui_state *st, const tl_model *m)
{
	st->gravity = m->gravity;
	st->gravity_stiffness = m->gravity_stiffness;
	st->nseg = m->nseg;
	memcpy(st->seg, m->seg, (size_t)m->nseg * sizeof m->seg[0]);
	st->nseat = 0;
}

void
tui_state_put(const tui_state *st, tl_model *m)
{
	m->gravity = st->gravity;
	m->gravity_stiffness = st->gravity_stiffness;
	m->nseg = st->nseg;
	memcpy(m->seg, st->seg, (size_t)st->nseg * sizeof m->seg[0]);
}

/* Every number of the segments (the core table's REAL and BOOL entries). */
static int
segments_same(const tl_segment *a, const tl_segment *b, int nseg)
{
	for (int s = 0; s < nseg; s++)
		for (size_t i = 0; i < tl_segment_nparams; i++) {
			const tl_param *p = &tl_segment_params[i];
			if ((p->type == TL_PT_REAL || p->type == TL_PT_BOOL) &&
			    tl_param_get_number(p, &a[s]) != tl_param_get_number(p, &b[s]))
				return 0;
		}
	return 1;
}

/* Same gravity and reading of it, segment count and every number of the segments. */
static int
same_values(double ga, int ka, int na, const tl_segment *sa, double gb, int kb, int nb,
	    const tl_segment *sb)
{
	return ga == gb && !ka == !kb && na == nb && segments_same(sa, sb, na);
}

int
tui_state_matches(const tui_state *st, const tl_model *m)
{
	return same_values(st->gravity, st->gravity_stiffness, st->nseg, st->seg, m->gravity,
			   m->gravity_stiffness, m->nseg, m->seg);
}

int
tui_state_same(const tl_model *a, const tl_model *b)
{
	return same_values(a->gravity, a->gravity_stiffness, a->nseg, a->seg, b->gravity,
			   b->gravity_stiffness, b->nseg, b->seg);
}

/* ---- the ring --------------------------------------------------------------- */

static int
ring(const tui_history *h, int i)
{
	return (h->first + i) % TUI_UNDO_DEPTH;
}

/* Snapshot the model (and the seat) into ring slot i. */
static void
snapshot(tui_history *h, int i, const tl_model *m)
{
	tui_state_get(&h->st[i], m);
	if (h->seat)
		h->st[i].nseat = tui_seat_values_get(h->seat, h->st[i].seat, TUI_SEAT_MAX_ROWS);
}

/* Put ring slot i back into the model (and the seat). */
static void
restore(tui_history *h, int i, tl_model *m)
{
	tui_state_put(&h->st[i], m);
	if (h->seat && h->st[i].nseat > 0)
		tui_seat_values_put(h->seat, h->st[i].seat, h->st[i].nseat);
}

void
tui_history_reset(tui_history *h, const tl_model *m, tl_seat *seat)
{
	h->first = 0;
	h->count = 1;
	h->pos = 0;
	h->seat = seat;
	snapshot(h, 0, m);
	snprintf(h->what[0], TUI_WHAT_MAX, "opened");
}

void
tui_history_attach_seat(tui_history *h, tl_seat *seat)
{
	h->seat = seat;
	for (int i = 0; i < h->count; i++) {
		tui_state *st = &h->st[ring(h, i)];
		st->nseat = tui_seat_values_get(seat, st->seat, TUI_SEAT_MAX_ROWS);
	}
}

void
tui_history_record(tui_history *h, const tl_model *m, const char *what)
{
	if (h->pos + 1 == TUI_UNDO_DEPTH) {
		/* full: forget the oldest state */
		h->first = ring(h, 1);
		h->pos--;
	}
	h->pos++;
	h->count = h->pos + 1;
	snapshot(h, ring(h, h->pos), m);
	snprintf(h->what[ring(h, h->pos)], TUI_WHAT_MAX, "%s", what);
}

int
tui_history_undo(tui_history *h, tl_model *m, char *what, size_t size)
{
	if (h->pos == 0)
		return -1;
	snprintf(what, size, "%s", h->what[ring(h, h->pos)]);
	h->pos--;
	restore(h, ring(h, h->pos), m);
	return 0;
}

int
tui_history_redo(tui_history *h, tl_model *m, char *what, size_t size)
{
	if (h->pos + 1 >= h->count)
		return -1;
	h->pos++;
	restore(h, ring(h, h->pos), m);
	snprintf(what, size, "%s", h->what[ring(h, h->pos)]);
	return 0;
}

int
tui_history_undo_steps(const tui_history *h)
{
	return h->pos;
}

void
tui_edit_describe_param(char *buf, size_t size, const tl_model *m, int s, const tl_param *p,
			double before, double after)
{
	char name[3 * TL_NAME_MAX];
	tl_paramref ref = tl_paramref_of_model(s, p);

	/* the parameter's canonical name (paramref.h), as a lesson or sweep --vary writes it */
	tl_paramref_name(&ref, m, NULL, name, sizeof name);
	if (p->type == TL_PT_BOOL)
		snprintf(buf, size, "%s = %s", name, after != 0.0 ? "yes" : "no");
	else
		snprintf(buf, size, "%s %.4g -> %.4g%s%s", name, before, after, p->unit[0] ? " " : "",
			 p->unit);
}

void
tui_edit_describe(char *buf, size_t size, const tl_model *m, int s, const tui_column *col,
		  double before, double after)
{
	tui_edit_describe_param(buf, size, m, s, col->p, before, after);
}
