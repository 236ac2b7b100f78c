/*
 * test_paramref.c - one way to name a parameter (core/paramref.h): every
 * numeric parameter of every table of the shipped model, seat and pulse
 * round-trips (ref -> canonical name -> the same ref), a value set through
 * a reference is the one read back and no other value moves (so each row's
 * place and offset are the right ones), the aliases (the ranges' address,
 * SEGMENT.KEY for a joint's key, the application's labels) are the same
 * references, and a misspelt name is refused with the nearest real name.
 */
#include "config.h"
#include "check.h"
#include "../src/core/paramref.h"
#include "../src/core/ranges.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXREFS 1024

/* A value inside the row's bounds and not the current one (SI). */
static double
other_value(const tl_paramref *r, double now)
{
	double lo, hi, v;

	if (r->p->type == TL_PT_BOOL)
		return now != 0.0 ? 0.0 : 1.0;
	tl_paramref_bounds(r, &lo, &hi);
	v = (lo + 0.37 * (hi - lo)) * r->p->to_si;
	return v == now ? (lo + 0.61 * (hi - lo)) * r->p->to_si : v;
}

static void
test_round_trip(tl_model *m, tl_seat *s, tl_pulse *pu)
{
	static tl_paramref refs[MAXREFS];
	static double before[MAXREFS];
	int n = tl_paramref_list(m, s, NULL, 0), kinds = 0;
	unsigned seen = 0;
	tl_error err;

	CHECK(n > 100 && n <= MAXREFS, "every table's numeric rows listed (%d)", n);
	if (n > MAXREFS)
		n = MAXREFS;
	CHECK(tl_paramref_list(m, s, refs, n) == n, "the list fills what it counts");
	for (int i = 0; i < n; i++)
		before[i] = tl_paramref_get(&refs[i], m, s, pu);
	for (int i = 0; i < n; i++) {
		char name[256], again[256];
		tl_paramref back;
		double v, w;
		seen |= 1u << refs[i].kind;
		CHECK(tl_paramref_exists(&refs[i], m, s), "listed ref %d exists", i);
		tl_paramref_name(&refs[i], m, s, name, sizeof name);
		CHECK(name[0] != '\0', "ref %d (%s) has a name", i, refs[i].p->key);
		CHECK(tl_paramref_parse(name, m, s, &back, &err) == TL_OK, "'%s' parses: %s", name,
		      err.text);
		CHECK(tl_paramref_same(&back, &refs[i]), "'%s' parses to its own ref", name);
		tl_paramref_name(&back, m, s, again, sizeof again);
		CHECK(strcmp(again, name) == 0, "'%s' named again '%s'", name, again);
		/* the file's own section heading and key give the same ref */
		{
			char heading[256];
			tl_paramref h;
			tl_paramref_heading(&refs[i], m, s, heading, sizeof heading);
			CHECK(tl_paramref_from_section(tl_paramref_file(&refs[i]), heading,
						       refs[i].p->key, m, s, &h, &err) == TL_OK &&
				      tl_paramref_same(&h, &refs[i]),
			      "'%s' is [%s] %s of its file", name, heading, refs[i].p->key);
		}
		/* get after set, and nothing else moves */
		v = other_value(&refs[i], before[i]);
		tl_paramref_set(&refs[i], m, s, pu, v);
		w = tl_paramref_get(&refs[i], m, s, pu);
		CHECK(w == v, "%s: set %.17g, got %.17g", name, v, w);
		for (int k = 0; k < n; k++)
			if (k != i && !tl_paramref_same(&refs[k], &refs[i]))
				CHECK(tl_paramref_get(&refs[k], m, s, pu) == before[k] ||
					      (isnan(before[k]) &&
					       isnan(tl_paramref_get(&refs[k], m, s, pu))),
				      "setting %s leaves ref %d (%s) alone", name, k, refs[k].p->key);
		tl_paramref_set(&refs[i], m, s, pu, before[i]);
		CHECK(tl_paramref_get(&refs[i], m, s, pu) == before[i], "%s put back", name);
	}
	for (int k = 0; k <= TL_PREF_PULSE; k++)
		kinds += (seen >> k) & 1u;
	CHECK(kinds == TL_PREF_PULSE + 1, "every kind of place met (%d of %d)", kinds,
	      TL_PREF_PULSE + 1);
}

/* name a and name b parse to one reference, whose canonical name is want. */
static void
same(const tl_model *m, const tl_seat *s, const char *a, const char *b, const char *want)
{
	tl_paramref ra, rb;
	tl_error err;
	char name[256] = "";

	CHECK(tl_paramref_parse(a, m, s, &ra, &err) == TL_OK, "'%s' parses: %s", a, err.text);
	CHECK(tl_paramref_parse(b, m, s, &rb, &err) == TL_OK, "'%s' parses: %s", b, err.text);
	CHECK(tl_paramref_same(&ra, &rb), "'%s' and '%s' are one parameter", a, b);
	tl_paramref_name(&ra, m, s, name, sizeof name);
	CHECK(strcmp(name, want) == 0, "'%s' is named '%s' (want '%s')", a, name, want);
}

static void
test_aliases(const tl_model *m, const tl_seat *s)
{
	same(m, s, "T6.stiffness", "model:segment/upper_torso.stiffness", "T6.stiffness");
	same(m, s, "T6.stiffness", "model:segment upper_torso.stiffness", "T6.stiffness");
	same(m, s, "upper_torso.stiffness", "k(T6)", "T6.stiffness");
	same(m, s, "k(upper_torso)", "T6.stiffness", "T6.stiffness");
	same(m, s, "c(S2)", "lower_lumbar.damping", "S2.damping");
	same(m, s, "lock(T1)", "neck.locked", "T1.locked");
	same(m, s, "m(head)", "C0.mass", "head.mass");
	same(m, s, "J(neck)", "model:segment/neck.inertia", "neck.inertia");
	same(m, s, "gravity", "model:model.gravity", "gravity");
	same(m, s, "pelvis.mass", "model:pelvis.mass", "pelvis.mass");
	same(m, s, "arms.mass", "model:limb/arms.mass", "arms.mass");
	same(m, s, "seat.backrest.mass", "seat:backrest.mass", "seat.backrest.mass");
	same(m, s, "seat.upper.support", "seat:zone/upper.support", "seat.upper.support");
	same(m, s, "seat:zone upper.support", "seat.upper.support", "seat.upper.support");
	same(m, s, "seat.head_restraint.backset", "seat:head_restraint.backset",
	     "seat.head_restraint.backset");
	same(m, s, "seat.backrest_angle", "seat:seat.backrest_angle", "seat.backrest_angle");
	same(m, s, "seat.seat.backrest_angle", "seat.backrest_angle", "seat.backrest_angle");
	same(m, s, "pulse.delta_v", "pulse:delta_v", "pulse.delta_v");
	same(m, s, "pulse:pulse.delta_v", "pulse.delta_v", "pulse.delta_v");
	/* a pulse key needs no model or seat */
	{
		tl_paramref r;
		tl_error err;
		CHECK(tl_paramref_parse("pulse.peak", NULL, NULL, &r, &err) == TL_OK &&
			      r.kind == TL_PREF_PULSE && strcmp(tl_paramref_unit(&r), "g") == 0,
		      "pulse.peak alone, in g: %s", err.text);
	}
	/* unit, bounds, help are the table row's */
	{
		tl_paramref r;
		tl_error err;
		double lo, hi;
		char h[256];
		CHECK(tl_paramref_parse("T6.stiffness", m, s, &r, &err) == TL_OK, "T6.stiffness");
		tl_paramref_bounds(&r, &lo, &hi);
		CHECK(strcmp(tl_paramref_unit(&r), "N m/rad") == 0 && lo == 0 && hi == 1e9 &&
			      strstr(tl_paramref_help(&r), "stiffness") != NULL,
		      "T6.stiffness: %s %g..%g %s", tl_paramref_unit(&r), lo, hi,
		      tl_paramref_help(&r));
		tl_paramref_heading(&r, m, s, h, sizeof h);
		CHECK(strcmp(h, "segment upper_torso") == 0, "heading '%s'", h);
		CHECK(tl_paramref_parse("seat.upper.support", m, s, &r, &err) == TL_OK, "zone");
		tl_paramref_heading(&r, m, s, h, sizeof h);
		CHECK(strcmp(h, "zone upper") == 0, "heading '%s'", h);
		CHECK(strcmp(tl_paramref_symbol(tl_params_find(tl_segment_params,
							       tl_segment_nparams, "inertia")),
			     "J") == 0 &&
			      tl_paramref_symbol(tl_params_find(tl_pulse_params, tl_pulse_nparams,
								"peak")) == NULL,
		      "symbols of segment keys only");
	}
	/* the ranges read the same names: a range by any spelling is one place */
	{
		tl_range a, b;
		tl_error err;
		char canon[256];
		CHECK(tl_range_parse_name("T6.stiffness", m, s, NULL, &a, &err) == TL_OK &&
			      tl_range_parse_address("model:segment/upper_torso.stiffness", &b,
						     &err) == TL_OK,
		      "range names: %s", err.text);
		CHECK(a.file == b.file && strcmp(a.section[0], b.section[0]) == 0 &&
			      strcmp(a.key[0], b.key[0]) == 0,
		      "T6.stiffness is [%s] %s, the address [%s] %s", a.section[0], a.key[0],
		      b.section[0], b.key[0]);
		{
			tl_paramref r;
			CHECK(tl_paramref_from_section((tl_pref_file)b.file, b.section[0], b.key[0], m,
						       s, &r, &err) == TL_OK,
			      "the address's section: %s", err.text);
			tl_paramref_name(&r, m, s, canon, sizeof canon);
			CHECK(strcmp(canon, "T6.stiffness") == 0, "the address named '%s'", canon);
		}
		CHECK(tl_range_parse_name("T6.locked", m, s, NULL, &a, &err) == TL_ERR_INVALID,
		      "a yes/no is no range");
	}
}

/* name is refused with status st, and the message suggests want (NULL: nothing) */
static void
refused(const tl_model *m, const tl_seat *s, const char *name, tl_status st, const char *want)
{
	tl_paramref r;
	tl_error err;
	char expect[256];

	err.text[0] = '\0';
	CHECK(tl_paramref_parse(name, m, s, &r, &err) == st, "'%s' refused with status %d: %s",
	      name, (int)st, err.text);
	CHECK(strstr(err.text, name) != NULL, "the message names '%s': %s", name, err.text);
	if (want) {
		snprintf(expect, sizeof expect, "did you mean '%s'?", want);
		CHECK(strstr(err.text, expect) != NULL, "'%s' suggests '%s': %s", name, want,
		      err.text);
	} else {
		CHECK(strstr(err.text, "did you mean") == NULL, "'%s' suggests nothing: %s", name,
		      err.text);
	}
}

static void
test_errors(const tl_model *m, const tl_seat *s)
{
	refused(m, s, "T6.stifness", TL_ERR_INVALID, "T6.stiffness");
	refused(m, s, "T66.stiffness", TL_ERR_NOTFOUND, "T6.stiffness");
	refused(m, s, "gravty", TL_ERR_NOTFOUND, "gravity");
	refused(m, s, "seat.backrest.mas", TL_ERR_INVALID, "seat.backrest.mass");
	refused(m, s, "seat.uper.support", TL_ERR_NOTFOUND, "seat.upper.support");
	refused(m, s, "pulse.delta_w", TL_ERR_INVALID, "pulse.delta_v");
	refused(m, s, "seat:backrest.mas", TL_ERR_INVALID, "seat.backrest.mass");
	refused(m, s, "model:segment/nek.mass", TL_ERR_NOTFOUND, NULL);
	refused(m, s, "sofa:seat.mass", TL_ERR_INVALID, NULL);
	refused(m, s, "completely_unknown", TL_ERR_NOTFOUND, NULL);
	refused(m, s, "T6.joint", TL_ERR_INVALID, NULL);   /* text, not a number */
	refused(NULL, s, "T6.stiffness", TL_ERR_NOTFOUND, NULL);
	refused(m, NULL, "seat.upper.support", TL_ERR_NOTFOUND, NULL);
	/* malformed names: refused, never a crash or a reference */
	{
		static const char *const bad[] = {
			"", ".", "..", "T6.", ".stiffness", "seat.", "seat..mass", "seat.upper.",
			"pulse.", "pulse:", ":", "seat:", "model:", "model:segment.", "model:.mass",
			"seat:zone.support", "model:segment/.stiffness", "k()", "(T6)", "k(T6",
			"k(nosuch)", "x(T6)", "T6.stiffness.x", "seat.backrest.mass.x",
		};
		char longname[600];
		tl_paramref r;
		tl_error err;
		for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
			CHECK(tl_paramref_parse(bad[i], m, s, &r, &err) != TL_OK,
			      "'%s' is refused", bad[i]);
		memset(longname, 'a', sizeof longname - 1);
		longname[sizeof longname - 1] = '\0';
		longname[3] = '.';
		CHECK(tl_paramref_parse(longname, m, s, &r, &err) == TL_ERR_INVALID,
		      "a very long name is refused: %.60s", err.text);
	}
	/* a fixed section of the seat, a model key and the pulse are named without their files */
	{
		tl_paramref r;
		char name[128];
		tl_error err;
		CHECK(tl_paramref_parse("seat.backrest.mass", NULL, NULL, &r, &err) == TL_OK,
		      "seat.backrest.mass without a seat: %s", err.text);
		tl_paramref_name(&r, NULL, NULL, name, sizeof name);
		CHECK(strcmp(name, "seat.backrest.mass") == 0, "named '%s' without a seat", name);
		CHECK(!tl_paramref_exists(&r, NULL, NULL), "but it has no place to get from");
	}
}

int
main(void)
{
	tl_model *m = malloc(sizeof *m);
	tl_seat *s = malloc(sizeof *s);
	tl_pulse pu;
	tl_error err;

	tl_pulse_init(&pu);
	if (m == NULL || s == NULL ||
	    tl_model_read(srcpath("data/models/seated-torso.ini"), m, &err) != TL_OK ||
	    tl_seat_read(srcpath("data/seats/paper-seat.ini"), s, &err) != TL_OK ||
	    tl_pulse_read(srcpath("data/pulses/euroncap-medium.ini"), &pu, &err) != TL_OK) {
		printf("FAIL %s\n", err.text);
		return 1;
	}
	CHECK(m->has_pelvis && m->nlimbs > 0 && s->nzones > 0,
	      "the shipped files have every kind of place");
	test_round_trip(m, s, &pu);
	test_aliases(m, s);
	test_errors(m, s);
	tl_pulse_done(&pu);
	free(m);
	free(s);
	return check_done("test_paramref");
}
