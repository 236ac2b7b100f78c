/*
 * expr_params.c - naming a parameter (expr.h): a model's (JOINT.KEY,
 * SEGMENT.KEY, gravity) and a seat's (seat.KEY, seat.SECTION.KEY with
 * SECTION a section of the seat file or one of its zones); their values in
 * SI, set and named for messages.  Every name goes through the core's one
 * parser of parameter names (core/paramref.h), so a lesson's T6.stiffness
 * is the parameter `sweep --vary T6.stiffness` varies.
 */
#include "config.h"
#include "expr_int.h"
#include "../core/paramref.h"

#include <stdio.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* Seat parameters                                                     */
/* ------------------------------------------------------------------ */

int
tl_expr_find_seat_param(const tl_seat *seat, const char *section, const char *key, int *zone,
			const tl_param **p)
{
	char name[4 * TL_NAME_MAX];
	tl_paramref ref;
	tl_status st;

	*zone = -1;
	if (section && *section)
		snprintf(name, sizeof name, "seat.%s.%s", section, key);
	else
		snprintf(name, sizeof name, "seat.%s", key);
	st = tl_paramref_parse(name, NULL, seat, &ref, NULL);
	if (st == TL_ERR_NOTFOUND)
		return -1;
	if (st != TL_OK)
		return -2;
	*zone = ref.kind == TL_PREF_ZONE ? ref.index : -1;
	*p = ref.p;
	return 0;
}

double
tl_expr_seat_value(const tl_seat *seat, int zone, const tl_param *p)
{
	tl_paramref ref = tl_paramref_of_seat(zone, p);

	return tl_paramref_get(&ref, NULL, seat, NULL);
}

void
tl_expr_seat_set(tl_seat *seat, int zone, const tl_param *p, double value)
{
	tl_paramref ref = tl_paramref_of_seat(zone, p);

	tl_paramref_set(&ref, NULL, seat, NULL, value);
}

void
tl_expr_seat_param_name(const tl_seat *seat, int zone, const tl_param *p, char *buf,
			size_t size)
{
	tl_paramref ref = tl_paramref_of_seat(zone, p);

	tl_paramref_name(&ref, NULL, seat, buf, size);
}

/* ------------------------------------------------------------------ */
/* Parameters                                                          */
/* ------------------------------------------------------------------ */

void
expr_param_suggest(const tl_model *m, const tl_seat *seat, const char *name, char *buf,
		   size_t size)
{
	tl_paramref ref;
	tl_error e;
	const char *d;

	char near[4 * TL_NAME_MAX];
	size_t n;

	buf[0] = '\0';
	if (tl_paramref_parse(name, m, seat, &ref, &e) == TL_OK ||
	    (d = strstr(e.text, "; did you mean '")) == NULL)
		return;
	/* only a name an expression can read: a segment's, gravity, the seat's */
	snprintf(near, sizeof near, "%s", d + strlen("; did you mean '"));
	n = strlen(near);
	if (n < 2 || strcmp(near + n - 2, "'?") != 0)
		return;
	near[n - 2] = '\0';
	if (tl_paramref_parse(near, m, seat, &ref, NULL) != TL_OK ||
	    ref.kind == TL_PREF_PULSE || ref.kind == TL_PREF_PELVIS || ref.kind == TL_PREF_LIMB ||
	    (ref.kind == TL_PREF_MODEL && strcmp(ref.p->key, "gravity") != 0))
		return;
	snprintf(buf, size, "%s", d);
}

const tl_param *
expr_gravity_param(void)
{
	return tl_params_find(tl_model_params, tl_model_nparams, "gravity");
}

double
tl_expr_param_value(const tl_model *m, int seg, const tl_param *p)
{
	tl_paramref ref = tl_paramref_of_model(seg, p);

	return tl_paramref_get(&ref, m, NULL, NULL);
}

void
tl_expr_param_set(tl_model *m, int seg, const tl_param *p, double value)
{
	tl_paramref ref = tl_paramref_of_model(seg, p);

	tl_paramref_set(&ref, m, NULL, NULL, value);
}

/*
 * The lessons' expressions reach the model's segments and gravity (their
 * analysis is the segment chain's); the other names paramref.h reads
 * (limbs, the pelvis, the pulse) are refused here as unknown.
 */
int
tl_expr_find_param(const tl_model *m, const char *name, const char *key, int *seg,
		   const tl_param **p)
{
	char full[4 * TL_NAME_MAX];
	tl_paramref ref;
	tl_status st;

	if (key == NULL || *key == '\0') {
		if (strcmp(name, "gravity") != 0)
			return -1;
		*seg = -1;
		*p = expr_gravity_param();
		return 0;
	}
	if (strcmp(name, "seat") == 0 || strcmp(name, "pulse") == 0 || strchr(name, ':'))
		return -1;
	snprintf(full, sizeof full, "%s.%s", name, key);
	st = tl_paramref_parse(full, m, NULL, &ref, NULL);
	if (st == TL_OK && ref.kind == TL_PREF_SEGMENT) {
		*seg = ref.index;
		*p = ref.p;
		return 0;
	}
	if (st == TL_ERR_INVALID && (tl_model_find_joint(m, name) >= 0 ||
				     tl_model_find_segment(m, name) >= 0))
		return -2;
	return -1;
}

void
tl_expr_param_name(const tl_model *m, int seg, const tl_param *p, char *buf, size_t size)
{
	tl_paramref ref = tl_paramref_of_model(seg, p);

	tl_paramref_name(&ref, m, NULL, buf, size);
}
