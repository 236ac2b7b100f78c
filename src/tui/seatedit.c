/*
 * seatedit.c - the seat's editable parameters (seatedit.h).
 */
#include "config.h"
#include "seatedit.h"
#include "../core/paramref.h"

#include <stdio.h>
#include <string.h>

/* A row's value in SI through its reference (paramref.h) / written back. */
static double
seat_get(const tl_seat *s, int zone, const tl_param *p)
{
	tl_paramref ref = tl_paramref_of_seat(zone, p);

	return tl_paramref_get(&ref, NULL, s, NULL);
}

static void
seat_put(tl_seat *s, int zone, const tl_param *p, double si)
{
	tl_paramref ref = tl_paramref_of_seat(zone, p);

	tl_paramref_set(&ref, NULL, s, NULL, si);
}

static int
editable(const tl_param *p)
{
	return (p->flags & TL_PF_EDITABLE) && (p->type == TL_PT_REAL || p->type == TL_PT_BOOL);
}

int
tui_seat_rows(const tl_seat *s, tui_seat_row *rows, int max)
{
	int n = 0;

	for (size_t k = 0; k < tl_seat_nsections; k++) {
		const tl_seat_section *sec = &tl_seat_sections[k];
		int zones = sec->type == NULL ? s->nzones : 1;
		for (int z = 0; z < zones; z++)
			for (size_t i = 0; i < *sec->n && n < max; i++) {
				if (!editable(&sec->table[i]))
					continue;
				rows[n].p = &sec->table[i];
				rows[n].zone = sec->type == NULL ? z : -1;
				rows[n].section = sec->type;
				n++;
			}
	}
	return n;
}

double
tui_seat_value(const tl_seat *s, const tui_seat_row *r)
{
	double si = seat_get(s, r->zone, r->p);

	return r->p->type == TL_PT_REAL ? si / r->p->to_si : si;
}

tl_status
tui_seat_set(tl_seat *s, const tui_seat_row *r, double v_file, tl_error *err)
{
	double before = seat_get(s, r->zone, r->p);
	double si = r->p->type == TL_PT_REAL ? v_file * r->p->to_si : (v_file != 0.0);
	tl_status st;

	if (r->p->type == TL_PT_REAL) {
		st = tl_param_check(r->p, si, err);
		if (st != TL_OK)
			return st;
	}
	seat_put(s, r->zone, r->p, si);
	st = tl_seat_validate(s, err);
	if (st != TL_OK)
		seat_put(s, r->zone, r->p, before);
	return st;
}

void
tui_seat_row_name(const tl_seat *s, const tui_seat_row *r, char *buf, size_t size)
{
	tl_paramref ref = tl_paramref_of_seat(r->zone, r->p);

	tl_paramref_name(&ref, NULL, s, buf, size);
}

const char *
tui_seat_row_section(const tl_seat *s, const tui_seat_row *r)
{
	if (r->zone >= 0)
		return s->zone[r->zone].name;
	return r->section ? r->section : "seat";
}

int
tui_seat_values_get(const tl_seat *s, double *v, int max)
{
	tui_seat_row rows[TUI_SEAT_MAX_ROWS];
	int n = tui_seat_rows(s, rows, TUI_SEAT_MAX_ROWS);

	if (n > max)
		n = max;
	for (int i = 0; i < n; i++)
		v[i] = seat_get(s, rows[i].zone, rows[i].p);
	return n;
}

void
tui_seat_values_put(tl_seat *s, const double *v, int n)
{
	tui_seat_row rows[TUI_SEAT_MAX_ROWS];
	int nr = tui_seat_rows(s, rows, TUI_SEAT_MAX_ROWS);

	for (int i = 0; i < n && i < nr; i++)
		seat_put(s, rows[i].zone, rows[i].p, v[i]);
}

int
tui_seat_same(const tl_seat *a, const tl_seat *b)
{
	tui_seat_row rows[TUI_SEAT_MAX_ROWS];
	int n;

	if (a->nzones != b->nzones)
		return 0;
	n = tui_seat_rows(a, rows, TUI_SEAT_MAX_ROWS);
	for (int i = 0; i < n; i++)
		if (seat_get(a, rows[i].zone, rows[i].p) !=
		    seat_get(b, rows[i].zone, rows[i].p))
			return 0;
	return 1;
}
