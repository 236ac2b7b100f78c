/*
 * paramref.c - a parameter's name parsed into a reference, and the value,
 * name, unit and bounds behind it (paramref.h).
 */
#include "config.h"
#include "paramref.h"
#include "suggest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The model's and the pulse's sections; the seat's are seat.h's tl_seat_sections. */
static const tl_pref_section other_sections[] = {
	{ TL_PREF_FILE_MODEL, "model", TL_PREF_MODEL, tl_model_params, &tl_model_nparams, 0, -1 },
	{ TL_PREF_FILE_MODEL, "segment", TL_PREF_SEGMENT, tl_segment_params, &tl_segment_nparams, 1,
	  -1 },
	{ TL_PREF_FILE_MODEL, "pelvis", TL_PREF_PELVIS, tl_pelvis_params, &tl_pelvis_nparams, 0, -1 },
	{ TL_PREF_FILE_MODEL, "limb", TL_PREF_LIMB, tl_limb_params, &tl_limb_nparams, 1, -1 },
	{ TL_PREF_FILE_PULSE, "pulse", TL_PREF_PULSE, tl_pulse_params, &tl_pulse_nparams, 0, -1 },
};
#define NOTHER (sizeof other_sections / sizeof other_sections[0])

/*
 * The application's column labels of segment keys: what the parameter
 * table heads them with and what "k(S2)" reads.
 */
static const struct {
	const char *key, *sym;
} symbols[] = {
	{ "stiffness", "k" }, { "damping", "c" }, { "locked", "lock" },
	{ "mass", "m" }, { "inertia", "J" },
};

static int
numeric(const tl_param *p)
{
	return p != NULL && (p->type == TL_PT_REAL || p->type == TL_PT_BOOL);
}

const char *
tl_paramref_file_name(tl_pref_file file)
{
	switch (file) {
	case TL_PREF_FILE_SEAT: return "seat";
	case TL_PREF_FILE_MODEL: return "model";
	case TL_PREF_FILE_PULSE: return "pulse";
	}
	return "?";
}

tl_pref_file
tl_paramref_file(const tl_paramref *r)
{
	switch (r->kind) {
	case TL_PREF_SEAT:
	case TL_PREF_ZONE:
		return TL_PREF_FILE_SEAT;
	case TL_PREF_PULSE:
		return TL_PREF_FILE_PULSE;
	default:
		return TL_PREF_FILE_MODEL;
	}
}

static void
seat_section(size_t row, tl_pref_section *buf)
{
	const tl_seat_section *ss = &tl_seat_sections[row];

	*buf = (tl_pref_section){ TL_PREF_FILE_SEAT, ss->type ? ss->type : "zone",
				  ss->type ? TL_PREF_SEAT : TL_PREF_ZONE, ss->table, ss->n,
				  ss->type == NULL, (int)row };
}

const tl_pref_section *
tl_paramref_section_type(tl_pref_file file, const char *type, tl_pref_section *buf)
{
	if (file == TL_PREF_FILE_SEAT) {
		for (size_t i = 0; i < tl_seat_nsections; i++) {
			seat_section(i, buf);
			if (strcmp(buf->type, type) == 0)
				return buf;
		}
		return NULL;
	}
	for (size_t i = 0; i < NOTHER; i++)
		if (other_sections[i].file == file && strcmp(other_sections[i].type, type) == 0) {
			*buf = other_sections[i];
			return buf;
		}
	return NULL;
}

/* The table of a kind (a seat section's: its row's). */
static void
kind_section(const tl_paramref *r, tl_pref_section *buf)
{
	if (r->kind == TL_PREF_SEAT) {
		seat_section((size_t)(r->index >= 0 ? r->index : 0), buf);
		return;
	}
	if (r->kind == TL_PREF_ZONE) {
		seat_section(TL_SEAT_NFIXED, buf);
		return;
	}
	for (size_t i = 0; i < NOTHER; i++)
		if (other_sections[i].kind == r->kind)
			*buf = other_sections[i];
}

/* The row of tl_seat_sections whose table holds p (a zone's: TL_SEAT_NFIXED), or -1. */
static int
seat_row_of(const tl_param *p)
{
	for (size_t i = 0; i < tl_seat_nsections; i++) {
		const tl_seat_section *ss = &tl_seat_sections[i];
		if (p >= ss->table && p < ss->table + *ss->n)
			return (int)i;
	}
	return -1;
}

static int
find_zone(const tl_seat *s, const char *name)
{
	for (int z = 0; s != NULL && z < s->nzones; z++)
		if (strcmp(s->zone[z].name, name) == 0)
			return z;
	return -1;
}

static int
find_limb(const tl_model *m, const char *name)
{
	for (int i = 0; m != NULL && i < m->nlimbs; i++)
		if (strcmp(m->limb[i].name, name) == 0)
			return i;
	return -1;
}

void
tl_paramref_split_heading(const char *sec, char *type, char *label, size_t size)
{
	size_t i = 0, k = 0;

	while (sec[i] == ' ')
		i++;
	while (sec[i] && sec[i] != ' ' && sec[i] != '/' && k + 1 < size)
		type[k++] = sec[i++];
	type[k] = '\0';
	while (sec[i] == ' ' || sec[i] == '/')
		i++;
	snprintf(label, size, "%s", sec + i);
	k = strlen(label);
	while (k > 0 && label[k - 1] == ' ')
		label[--k] = '\0';
}

tl_status
tl_paramref_from_section(tl_pref_file file, const char *section, const char *key,
			 const tl_model *m, const tl_seat *s, tl_paramref *ref, tl_error *err)
{
	char type[2 * TL_NAME_MAX], label[2 * TL_NAME_MAX];
	tl_pref_section buf;
	const tl_pref_section *sec;

	tl_paramref_split_heading(section, type, label, sizeof type);
	sec = tl_paramref_section_type(file, type, &buf);
	if (sec == NULL)
		return tl_error_set(err, TL_ERR_INVALID, "a %s file has no [%s] section",
				    tl_paramref_file_name(file), type);
	ref->kind = sec->kind;
	ref->p = tl_params_find(sec->table, *sec->n, key);
	if (!numeric(ref->p))
		return tl_error_set(err, TL_ERR_INVALID, "[%s] has no numeric key '%s'", type, key);
	if (sec->labelled != (label[0] != '\0'))
		return tl_error_set(err, TL_ERR_INVALID, "[%s] %s", type,
				    sec->labelled ? "needs a label (which one?)" : "takes no label");
	switch (sec->kind) {
	case TL_PREF_SEAT:
		ref->index = sec->seat_row;
		break;
	case TL_PREF_ZONE:
		ref->index = find_zone(s, label);
		break;
	case TL_PREF_SEGMENT:
		ref->index = m ? tl_model_find_segment(m, label) : -1;
		break;
	case TL_PREF_LIMB:
		ref->index = find_limb(m, label);
		break;
	default:
		ref->index = -1;
		break;
	}
	return TL_OK;
}

int
tl_paramref_exists(const tl_paramref *r, const tl_model *m, const tl_seat *s)
{
	switch (r->kind) {
	case TL_PREF_MODEL:
		return m != NULL;
	case TL_PREF_SEGMENT:
		return m != NULL && r->index >= 0 && r->index < m->nseg;
	case TL_PREF_PELVIS:
		return m != NULL && m->has_pelvis;
	case TL_PREF_LIMB:
		return m != NULL && r->index >= 0 && r->index < m->nlimbs;
	case TL_PREF_SEAT:
		return s != NULL && r->index >= 0 && r->index < TL_SEAT_NFIXED;
	case TL_PREF_ZONE:
		return s != NULL && r->index >= 0 && r->index < s->nzones;
	case TL_PREF_PULSE:
		return 1;
	}
	return 0;
}

/* The struct holding the value. */
static const void *
place(const tl_paramref *r, const tl_model *m, const tl_seat *s, const tl_pulse *pu)
{
	switch (r->kind) {
	case TL_PREF_MODEL: return m;
	case TL_PREF_SEGMENT: return &m->seg[r->index];
	case TL_PREF_PELVIS: return &m->pelvis;
	case TL_PREF_LIMB: return &m->limb[r->index];
	case TL_PREF_SEAT: return s;   /* every unlabelled seat section is a part of tl_seat */
	case TL_PREF_ZONE: return &s->zone[r->index];
	case TL_PREF_PULSE: return pu;
	}
	return NULL;
}

double
tl_paramref_get(const tl_paramref *r, const tl_model *m, const tl_seat *s, const tl_pulse *pu)
{
	return tl_param_get_number(r->p, place(r, m, s, pu));
}

void
tl_paramref_set(const tl_paramref *r, tl_model *m, tl_seat *s, tl_pulse *pu, double si)
{
	tl_param_set_number(r->p, (void *)place(r, m, s, pu), si);
}

tl_status
tl_paramref_set_checked(const tl_paramref *r, tl_model *m, tl_seat *s, tl_pulse *pu, double si,
			tl_error *err)
{
	if (r->p->type == TL_PT_REAL) {
		tl_status st = tl_param_check(r->p, si, err);
		if (st != TL_OK)
			return st;
	}
	tl_paramref_set(r, m, s, pu, si);
	return TL_OK;
}

const char *
tl_paramref_unit(const tl_paramref *r)
{
	return r->p->unit;
}

void
tl_paramref_bounds(const tl_paramref *r, double *min, double *max)
{
	*min = r->p->min;
	*max = r->p->max;
}

const char *
tl_paramref_help(const tl_paramref *r)
{
	return r->p->help;
}

tl_paramref
tl_paramref_of_seat(int zone, const tl_param *p)
{
	if (zone >= 0)
		return (tl_paramref){ TL_PREF_ZONE, zone, p };
	return (tl_paramref){ TL_PREF_SEAT, seat_row_of(p), p };
}

tl_paramref
tl_paramref_of_model(int seg, const tl_param *p)
{
	if (seg >= 0)
		return (tl_paramref){ TL_PREF_SEGMENT, seg, p };
	return (tl_paramref){ TL_PREF_MODEL, -1, p };
}

int
tl_paramref_same(const tl_paramref *a, const tl_paramref *b)
{
	return a->kind == b->kind && a->index == b->index && a->p == b->p;
}

const char *
tl_paramref_symbol(const tl_param *p)
{
	if (p < tl_segment_params || p >= tl_segment_params + tl_segment_nparams)
		return NULL;
	for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++)
		if (strcmp(symbols[i].key, p->key) == 0)
			return symbols[i].sym;
	return NULL;
}

void
tl_paramref_name(const tl_paramref *r, const tl_model *m, const tl_seat *s, char *buf,
		 size_t size)
{
	buf[0] = '\0';
	/* only a segment, a limb or a zone needs its file for its name */
	if ((r->kind == TL_PREF_SEGMENT || r->kind == TL_PREF_LIMB || r->kind == TL_PREF_ZONE) &&
	    !tl_paramref_exists(r, m, s))
		return;
	if (r->kind == TL_PREF_SEAT && (r->index < 0 || r->index >= TL_SEAT_NFIXED))
		return;
	switch (r->kind) {
	case TL_PREF_MODEL:
		snprintf(buf, size, "%s", r->p->key);
		break;
	case TL_PREF_SEGMENT: {
		const tl_segment *g = &m->seg[r->index];
		snprintf(buf, size, "%s.%s", (r->p->flags & TL_PF_JOINT) ? g->joint : g->name,
			 r->p->key);
		break;
	}
	case TL_PREF_PELVIS:
		snprintf(buf, size, "pelvis.%s", r->p->key);
		break;
	case TL_PREF_LIMB:
		snprintf(buf, size, "%s.%s", m->limb[r->index].name, r->p->key);
		break;
	case TL_PREF_SEAT:
		if (r->index == 0)
			snprintf(buf, size, "seat.%s", r->p->key);
		else
			snprintf(buf, size, "seat.%s.%s", tl_seat_sections[r->index].type, r->p->key);
		break;
	case TL_PREF_ZONE:
		snprintf(buf, size, "seat.%s.%s", s->zone[r->index].name, r->p->key);
		break;
	case TL_PREF_PULSE:
		snprintf(buf, size, "pulse.%s", r->p->key);
		break;
	}
}

void
tl_paramref_heading(const tl_paramref *r, const tl_model *m, const tl_seat *s, char *buf,
		    size_t size)
{
	tl_pref_section sec;
	const char *label = "";

	kind_section(r, &sec);
	if (sec.labelled && tl_paramref_exists(r, m, s))
		label = r->kind == TL_PREF_SEGMENT ? m->seg[r->index].name
			: r->kind == TL_PREF_LIMB  ? m->limb[r->index].name
						   : s->zone[r->index].name;
	snprintf(buf, size, "%s%s%s", sec.type, label[0] ? " " : "", label);
}

/* ---- every parameter ----------------------------------------------------- */

static int
add_table(tl_paramref *refs, int max, int n, tl_pref_kind kind, int index, const tl_param *t,
	  size_t nt)
{
	for (size_t i = 0; i < nt; i++) {
		if (!numeric(&t[i]))
			continue;
		if (refs != NULL && n < max)
			refs[n] = (tl_paramref){ kind, index, &t[i] };
		n++;
	}
	return n;
}

int
tl_paramref_list(const tl_model *m, const tl_seat *s, tl_paramref *refs, int max)
{
	int n = 0;

	if (m != NULL) {
		n = add_table(refs, max, n, TL_PREF_MODEL, -1, tl_model_params, tl_model_nparams);
		for (int i = 0; i < m->nseg; i++)
			n = add_table(refs, max, n, TL_PREF_SEGMENT, i, tl_segment_params,
				      tl_segment_nparams);
		if (m->has_pelvis)
			n = add_table(refs, max, n, TL_PREF_PELVIS, -1, tl_pelvis_params,
				      tl_pelvis_nparams);
		for (int i = 0; i < m->nlimbs; i++)
			n = add_table(refs, max, n, TL_PREF_LIMB, i, tl_limb_params, tl_limb_nparams);
	}
	if (s != NULL) {
		for (int k = 0; k < TL_SEAT_NFIXED; k++)
			n = add_table(refs, max, n, TL_PREF_SEAT, k, tl_seat_sections[k].table,
				      *tl_seat_sections[k].n);
		for (int z = 0; z < s->nzones; z++)
			n = add_table(refs, max, n, TL_PREF_ZONE, z, tl_zone_params, tl_zone_nparams);
	}
	return add_table(refs, max, n, TL_PREF_PULSE, -1, tl_pulse_params, tl_pulse_nparams);
}

/* ---- parsing ------------------------------------------------------------- */

#define NAME_BUF (4 * TL_NAME_MAX)

/*
 * The error for a name not found: what is wrong, then the nearest canonical
 * name of m, s and the pulse when one is near.
 */
static tl_status
refuse(const char *name, const tl_model *m, const tl_seat *s, tl_status st, const char *why,
       tl_error *err)
{
	tl_suggest near;
	char cand[NAME_BUF];
	int n = tl_paramref_list(m, s, NULL, 0);
	char (*names)[NAME_BUF];

	if (err == NULL)
		return st;
	tl_suggest_init(&near, name);
	/* names outlive the loop: tl_suggest keeps a pointer to the best */
	names = n > 0 ? calloc((size_t)n, sizeof *names) : NULL;
	if (names != NULL) {
		tl_paramref *refs = calloc((size_t)n, sizeof *refs);
		if (refs != NULL) {
			tl_paramref_list(m, s, refs, n);
			for (int i = 0; i < n; i++) {
				tl_paramref_name(&refs[i], m, s, names[i], sizeof names[i]);
				tl_suggest_offer(&near, names[i]);
			}
			free(refs);
		}
	}
	if (tl_suggest_best(&near)) {
		snprintf(cand, sizeof cand, "%s", tl_suggest_best(&near));
		free(names);
		return tl_error_set(err, st, "'%s': %s; did you mean '%s'?", name, why, cand);
	}
	free(names);
	return tl_error_set(err, st, "'%s': %s", name, why);
}

/* KEY of the section `sec` (NULL: none of its keys is numeric). */
static const tl_param *
numeric_key(const tl_param *table, size_t n, const char *key)
{
	const tl_param *p = tl_params_find(table, n, key);

	return numeric(p) ? p : NULL;
}

tl_status
tl_paramref_split_address(const char *address, tl_pref_file *file, char *section, size_t ssize,
			  char *key, size_t ksize, tl_error *err)
{
	const char *colon = strchr(address, ':'), *dot;
	char f[TL_NAME_MAX];
	size_t len;

	if (colon == NULL || (size_t)(colon - address) >= sizeof f)
		return tl_error_set(err, TL_ERR_INVALID, "'%s': not an address FILE:SECTION.KEY",
				    address);
	memcpy(f, address, (size_t)(colon - address));
	f[colon - address] = '\0';
	if (strcmp(f, "seat") == 0)
		*file = TL_PREF_FILE_SEAT;
	else if (strcmp(f, "model") == 0)
		*file = TL_PREF_FILE_MODEL;
	else if (strcmp(f, "pulse") == 0)
		*file = TL_PREF_FILE_PULSE;
	else
		return tl_error_set(err, TL_ERR_INVALID,
				    "'%s': the file must be seat, model or pulse, not '%s'", address,
				    f);
	dot = strrchr(colon + 1, '.');
	if (dot == NULL && *file == TL_PREF_FILE_PULSE) {
		snprintf(section, ssize, "pulse");
		dot = colon;
	} else if (dot == NULL) {
		return tl_error_set(err, TL_ERR_INVALID, "'%s': no .KEY after the section", address);
	} else {
		len = (size_t)(dot - colon - 1);
		if (len >= ssize)
			return tl_error_set(err, TL_ERR_INVALID, "'%s': section too long", address);
		memcpy(section, colon + 1, len);
		section[len] = '\0';
		for (char *q = section; *q; q++)
			if (*q == '/')
				*q = ' ';
	}
	if (strlen(dot + 1) >= ksize)
		return tl_error_set(err, TL_ERR_INVALID, "'%s': key too long", address);
	snprintf(key, ksize, "%s", dot + 1);
	return TL_OK;
}

/* FILE:SECTION.KEY */
static tl_status
parse_address(const char *name, const tl_model *m, const tl_seat *s, tl_paramref *ref,
	      tl_error *err)
{
	char sec[NAME_BUF], key[TL_NAME_MAX], why[TL_ERROR_MAX];
	tl_pref_file f;
	tl_error e;
	tl_status st = tl_paramref_split_address(name, &f, sec, sizeof sec, key, sizeof key, err);

	if (st != TL_OK)
		return st;
	if (tl_paramref_from_section(f, sec, key, m, s, ref, &e) != TL_OK) {
		snprintf(why, sizeof why, "%s", e.text);
		return refuse(name, m, s, TL_ERR_INVALID, why, err);
	}
	if (!tl_paramref_exists(ref, m, s)) {
		snprintf(why, sizeof why, "the %s has no [%s]", tl_paramref_file_name(f), sec);
		return refuse(name, m, s, TL_ERR_NOTFOUND, why, err);
	}
	return TL_OK;
}

/* SYM(OWNER): the application's label of a joint's or a segment's key. */
static int
parse_label(const char *name, const tl_model *m, tl_paramref *ref)
{
	const char *open = strchr(name, '(');
	size_t n = strlen(name);
	char sym[TL_NAME_MAX], owner[TL_NAME_MAX];

	if (m == NULL || open == NULL || n < 3 || name[n - 1] != ')' ||
	    (size_t)(open - name) >= sizeof sym || n - (size_t)(open - name) - 2 >= sizeof owner)
		return 0;
	memcpy(sym, name, (size_t)(open - name));
	sym[open - name] = '\0';
	memcpy(owner, open + 1, n - (size_t)(open - name) - 2);
	owner[n - (size_t)(open - name) - 2] = '\0';
	for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++) {
		int k;
		if (strcmp(symbols[i].sym, sym) != 0)
			continue;
		k = tl_model_find_joint(m, owner);
		if (k < 0)
			k = tl_model_find_segment(m, owner);
		if (k < 0)
			return 0;
		*ref = (tl_paramref){ TL_PREF_SEGMENT, k,
				      tl_params_find(tl_segment_params, tl_segment_nparams,
						     symbols[i].key) };
		return ref->p != NULL;
	}
	return 0;
}

tl_status
tl_paramref_parse(const char *name, const tl_model *m, const tl_seat *s, tl_paramref *ref,
		  tl_error *err)
{
	char head[NAME_BUF], mid[NAME_BUF];
	const char *colon = strchr(name, ':'), *dot = strchr(name, '.'), *key;
	size_t len;

	if (strlen(name) >= NAME_BUF)
		return tl_error_set(err, TL_ERR_INVALID, "'%.40s...': too long a name", name);
	if (colon != NULL)
		return parse_address(name, m, s, ref, err);
	if (parse_label(name, m, ref))
		return TL_OK;
	if (dot == NULL) {
		ref->kind = TL_PREF_MODEL;
		ref->index = -1;
		ref->p = numeric_key(tl_model_params, tl_model_nparams, name);
		if (ref->p != NULL)
			return TL_OK;
		return refuse(name, m, s, TL_ERR_NOTFOUND,
			      "not a parameter's name (JOINT.KEY, SEGMENT.KEY, seat.SECTION.KEY, "
			      "pulse.KEY, a model key such as gravity, or FILE:SECTION.KEY)",
			      err);
	}
	len = (size_t)(dot - name);
	memcpy(head, name, len);
	head[len] = '\0';
	key = dot + 1;
	if (strcmp(head, "pulse") == 0) {
		*ref = (tl_paramref){ TL_PREF_PULSE, -1,
				      numeric_key(tl_pulse_params, tl_pulse_nparams, key) };
		return ref->p ? TL_OK
			      : refuse(name, m, s, TL_ERR_INVALID, "the pulse has no such numeric key",
				       err);
	}
	if (strcmp(head, "seat") == 0) {
		const char *dot2 = strchr(key, '.');
		int row = 0, z = -1;
		if (dot2 != NULL) {
			len = (size_t)(dot2 - key);
			memcpy(mid, key, len);
			mid[len] = '\0';
			key = dot2 + 1;
			for (row = 0; row < TL_SEAT_NFIXED; row++)
				if (strcmp(tl_seat_sections[row].type, mid) == 0)
					break;
			if (row == TL_SEAT_NFIXED && (z = find_zone(s, mid)) < 0)
				return refuse(name, m, s, TL_ERR_NOTFOUND,
					      s ? "the seat has no such section or zone"
						: "no seat to find the zone in",
					      err);
		}
		if (z >= 0)
			*ref = (tl_paramref){ TL_PREF_ZONE, z,
					      numeric_key(tl_zone_params, tl_zone_nparams, key) };
		else
			*ref = (tl_paramref){ TL_PREF_SEAT, row,
					      numeric_key(tl_seat_sections[row].table,
							  *tl_seat_sections[row].n, key) };
		return ref->p ? TL_OK
			      : refuse(name, m, s, TL_ERR_INVALID,
				       "that section of the seat has no such numeric key", err);
	}
	if (m == NULL)
		return refuse(name, m, s, TL_ERR_NOTFOUND, "no model to find it in", err);
	if (strcmp(head, "pelvis") == 0 && m->has_pelvis) {
		*ref = (tl_paramref){ TL_PREF_PELVIS, -1,
				      numeric_key(tl_pelvis_params, tl_pelvis_nparams, key) };
		return ref->p ? TL_OK
			      : refuse(name, m, s, TL_ERR_INVALID, "the pelvis has no such numeric key",
				       err);
	}
	{
		int k = tl_model_find_joint(m, head);
		if (k < 0)
			k = tl_model_find_segment(m, head);
		if (k >= 0) {
			*ref = (tl_paramref){ TL_PREF_SEGMENT, k,
					      numeric_key(tl_segment_params, tl_segment_nparams,
							  key) };
			return ref->p ? TL_OK
				      : refuse(name, m, s, TL_ERR_INVALID,
					       "a segment has no such numeric key", err);
		}
		k = find_limb(m, head);
		if (k >= 0) {
			*ref = (tl_paramref){ TL_PREF_LIMB, k,
					      numeric_key(tl_limb_params, tl_limb_nparams, key) };
			return ref->p ? TL_OK
				      : refuse(name, m, s, TL_ERR_INVALID,
					       "a limb has no such numeric key", err);
		}
	}
	return refuse(name, m, s, TL_ERR_NOTFOUND, "no joint, segment or limb of that name",
		      err);
}
