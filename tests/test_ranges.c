/*
 * test_ranges.c - the ranges file and parameter setting by section and key
 * (ranges.h): the shipped ranges fit the shipped seat and model, and every
 * value those files give (estimates and calibrated values alike) lies in its
 * documented range; setting a range changes every section it names, in file
 * units, and respects the parameter's own bounds; bad files fail with
 * FILE:LINE.
 */
#include "config.h"
#include "check.h"
#include "../src/core/ranges.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void
test_shipped_file(tl_ranges *rg, tl_seat *s, tl_model *m, const char *ranges)
{
	tl_error err;

	CHECK(tl_ranges_read(srcpath(ranges), rg, &err) == TL_OK,
	      "shipped ranges %s read: %s", ranges, err.text);
	CHECK(rg->n >= 10, "a range for every uncertain value (%d)", rg->n);
	for (int i = 0; i < rg->n; i++) {
		const tl_range *r = &rg->r[i];
		double v = NAN;
		CHECK(tl_range_get(r, s, m, &v, &err) == TL_OK, "range %s resolves: %s", r->name,
		      err.text);
		/* never outside the documented range (relative slack for rounding) */
		CHECK(v >= r->low * (1 - 1e-12 * (r->low > 0 ? 1 : -1)) &&
			      v <= r->high * (1 + 1e-12 * (r->high > 0 ? 1 : -1)),
		      "%s = %g lies in its documented range [%g, %g]", r->name, v, r->low, r->high);
		CHECK(r->source[0] == '[', "range %s says its source label: %s", r->name, r->source);
		/* a range over more than two decades is sampled log-uniform: uniform, its
		 * lowest decade would get under 1 % of a study's runs */
		CHECK(!(r->low > 0 && r->high / r->low > 100) || r->scale == TL_SCALE_LOG,
		      "range %s spans %.3g decades on a linear scale", r->name,
		      log10(r->high / r->low));
	}
}

static void
test_shipped(tl_ranges *rg, tl_seat *s, tl_model *m)
{
	test_shipped_file(rg, s, m, "data/ranges/paper-seat.ini");
}

static const tl_range *
find(const tl_ranges *rg, const char *name)
{
	for (int i = 0; i < rg->n; i++)
		if (strcmp(rg->r[i].name, name) == 0)
			return &rg->r[i];
	return NULL;
}

static void
test_set(const tl_ranges *rg, const tl_seat *s0, const tl_model *m0)
{
	tl_seat s = *s0;
	tl_model *m = malloc(sizeof *m);
	const tl_range *r;
	tl_error err;
	double v;

	*m = *m0;
	/* one key in three zones */
	r = find(rg, "suspension");
	CHECK(r && r->nsections == 3, "suspension names three zones");
	if (r && tl_range_set(r, &s, m, 4.2e5, &err) == TL_OK) {
		for (int z = 1; z < s.nzones; z++)
			CHECK_REL("suspension set in every suspended zone", s.zone[z].foam.support, 4.2e5,
				  0);
		CHECK(s.zone[0].foam.support == s0->zone[0].foam.support,
		      "the base-frame foam keeps its backing");
	}
	/* two keys in two sections: the boundary between two zones moves */
	r = find(rg, "base_frame_top");
	if (r && tl_range_set(r, &s, m, 0.115, &err) == TL_OK) {
		CHECK_REL("top of the first zone", s.zone[0].s_max, 0.115, 0);
		CHECK_REL("bottom of the next", s.zone[1].s_min, 0.115, 0);
		CHECK(tl_seat_validate(&s, &err) == TL_OK, "still a valid seat: %s", err.text);
	}
	/* file units: degrees in, radians stored, degrees out */
	r = find(rg, "backrest_angle");
	if (r && tl_range_set(r, &s, m, 27.5, &err) == TL_OK) {
		CHECK_REL("angle stored in rad", s.back_angle, 27.5 * M_PI / 180, 1e-15);
		CHECK(tl_range_get(r, &s, m, &v, &err) == TL_OK && fabs(v - 27.5) < 1e-12,
		      "angle read back in deg (%g)", v);
		CHECK(strcmp(tl_range_unit(r), "deg") == 0, "unit deg: %s", tl_range_unit(r));
	}
	/* a model value */
	r = find(rg, "C0_stiffness");
	if (r && tl_range_set(r, &s, m, 100, &err) == TL_OK) {
		int h = tl_model_find_segment(m, "head");
		CHECK(h >= 0 && m->seg[h].k == 100, "C0 stiffness set in the model");
	}
	/* the parameter's own bounds still hold */
	r = find(rg, "friction");
	CHECK(r && tl_range_set(r, &s, m, -1, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "friction must be >= 0"),
	      "out of the table's bounds: %s", err.text);
	free(m);
}

static void
expect_error(const char *text, const char *want)
{
	const char *path = "test-ranges.ini";
	FILE *fp = fopen(path, "w");
	tl_ranges *rg = malloc(sizeof *rg);
	tl_error err;
	tl_status st;

	fputs(text, fp);
	fclose(fp);
	st = tl_ranges_read(path, rg, &err);
	CHECK(st == TL_ERR_INVALID && strstr(err.text, want), "expected '%s', got %d: %s", want, st,
	      err.text);
	unlink(path);
	free(rg);
}

static void
test_errors(void)
{
	static const char head[] = "[range x]\nfile = seat\n";
	char t[1024];

	snprintf(t, sizeof t, "%ssection = backrest\nkey = frame_stiffness\nlow = 2\nhigh = 1\n"
		 "source = [E]\n", head);
	expect_error(t, "test-ranges.ini:6: range 'x': high must be above low");
	snprintf(t, sizeof t, "%ssection = backrest\nkey = stiffnes\nlow = 1\nhigh = 2\n"
		 "source = [E]\n", head);
	expect_error(t, "test-ranges.ini:3: range 'x': [backrest] has no numeric key 'stiffnes'");
	snprintf(t, sizeof t, "%ssection = zone\nkey = support\nlow = 1\nhigh = 2\nsource = [E]\n",
		 head);
	expect_error(t, ":3: range 'x': [zone] needs a label");
	snprintf(t, sizeof t, "%ssection = segment head\nkey = stiffness\nlow = 1\nhigh = 2\n"
		 "source = [E]\n", head);
	expect_error(t, ":3: range 'x': a seat file has no [segment] section");
	expect_error("[range y]\nfile = sofa\nsection = seat\nkey = pivot_x\nlow = 1\nhigh = 2\n"
		     "source = [E]\n",
		     ":2: range 'y': file must be 'seat', 'model' or 'pulse', not 'sofa'");
	expect_error("[range z]\nfile = seat\nsection = zone a, zone b, zone c\nkey = s_max, s_min\n"
		     "low = 1\nhigh = 2\nsource = [E]\n",
		     "range 'z': [zone] has no numeric key ''");
	snprintf(t, sizeof t, "%ssection = backrest\nkey = frame_stiffness\nlow = 1\nhigh = 2\n"
		 "scale = logarithmic\nsource = [E]\n", head);
	expect_error(t, "test-ranges.ini:7: range 'x': scale must be 'linear' or 'log', not "
		     "'logarithmic'");
	snprintf(t, sizeof t, "%ssection = seat\nkey = pivot_x\nlow = -0.1\nhigh = 0.1\n"
		 "scale = log\nsource = [E]\n", head);
	expect_error(t, "test-ranges.ini:7: range 'x': a log scale needs low > 0 (low is -0.1)");
	expect_error("[ranges]\n", ":1: expected [range NAME], not [ranges]");
	expect_error("[range a]\nfile = seat\nsection = seat\nkey = pivot_x\nlow = 1\nhigh = 2\n",
		     ":1: range 'a': missing key 'source'");
}

/* addresses FILE:SECTION.KEY reach the same values as a ranges file's sections */
static void
test_address(const tl_ranges *rg, const tl_seat *s0, const tl_model *m0)
{
	tl_seat s = *s0;
	tl_model *m = malloc(sizeof *m);
	tl_pulse p;
	tl_range a;
	tl_error err;
	double v = 0, w = 1;

	*m = *m0;
	tl_pulse_init(&p);
	CHECK(tl_range_parse_address("seat:head_restraint.backset", &a, &err) == TL_OK,
	      "seat address: %s", err.text);
	CHECK(tl_range_get(&a, &s, m, &v, &err) == TL_OK &&
		      tl_range_get(find(rg, "backset"), &s, m, &w, &err) == TL_OK && v == w,
	      "the address reads what the range 'backset' reads (%g, %g)", v, w);
	CHECK(tl_range_parse_address("seat:zone/upper.support", &a, &err) == TL_OK &&
		      strcmp(a.section[0], "zone upper") == 0,
	      "zone/upper is [zone upper]: %s", a.section[0]);
	CHECK(tl_range_set(&a, &s, m, 3e5, &err) == TL_OK &&
		      s.zone[s.nzones - 1].foam.support == 3e5,
	      "set through the address: %s", err.text);
	CHECK(tl_range_parse_address("model:segment head.stiffness", &a, &err) == TL_OK &&
		      tl_range_get(&a, &s, m, &v, &err) == TL_OK,
	      "model address: %s", err.text);
	/* a pulse value in file units (km/h), re-derived by tl_pulse_setup */
	snprintf(p.name, sizeof p.name, "test");
	snprintf(p.shape, sizeof p.shape, "haversine");
	p.delta_v = 16 / 3.6;
	p.peak = 10 * 9.80665;
	CHECK(tl_pulse_setup(&p, &err) == TL_OK, "pulse: %s", err.text);
	CHECK(tl_range_parse_address("pulse:delta_v", &a, &err) == TL_OK &&
		      tl_range_set_in(&a, &s, m, &p, 20, &err) == TL_OK &&
		      tl_pulse_setup(&p, &err) == TL_OK,
	      "pulse address: %s", err.text);
	CHECK_REL("delta_v set in km/h", p.delta_v, 20 / 3.6, 1e-15);
	CHECK_REL("its duration follows (haversine: 2 dv / peak)", p.duration,
		  2 * (20 / 3.6) / (10 * 9.80665), 1e-12);
	CHECK(tl_range_parse_address("pulse:rise", &a, &err) == TL_OK &&
		      tl_range_set_in(&a, &s, m, &p, 20, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "a haversine pulse does not read 'rise'"),
	      "a key the shape does not read: %s", err.text);
	CHECK(tl_range_parse_address("sofa:seat.x", &a, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "seat, model or pulse, not 'sofa'"),
	      "unknown file: %s", err.text);
	CHECK(tl_range_parse_address("seat:backrest.stiff", &a, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "[backrest] has no numeric key 'stiff'"),
	      "unknown key: %s", err.text);
	CHECK(tl_range_parse_address("seat:zone.support", &a, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "needs a label"),
	      "zone without its label: %s", err.text);
	CHECK(tl_range_parse_address("backset", &a, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "FILE:SECTION.KEY"),
	      "not an address: %s", err.text);
	free(m);
}

int
main(void)
{
	tl_ranges *rg = malloc(sizeof *rg);
	tl_model *m = malloc(sizeof *m);
	tl_seat s;
	tl_error err;

	if (tl_model_read(srcpath("data/models/seated-torso.ini"), m, &err) != TL_OK ||
	    tl_seat_read(srcpath("data/seats/paper-seat.ini"), &s, &err) != TL_OK) {
		printf("FAIL %s\n", err.text);
		return 1;
	}
	test_shipped(rg, &s, m);
	test_set(rg, &s, m);
	test_errors();
	test_address(rg, &s, m);
	/* the two-body seat and its ranges: every value in its range, and the
	 * top of the base frame moves the upper frame's hinge with the zones */
	if (tl_seat_read(srcpath("data/seats/paper-seat-2frame.ini"), &s, &err) != TL_OK) {
		CHECK(0, "two-body seat: %s", err.text);
	} else {
		const tl_range *r;
		test_shipped_file(rg, &s, m, "data/ranges/paper-seat-2frame.ini");
		r = find(rg, "base_frame_top");
		CHECK(r != NULL && r->nsections == 3, "base_frame_top: two zones and the hinge");
		if (r != NULL && tl_range_set(r, &s, m, 0.085, &err) == TL_OK) {
			CHECK(s.base_top == 0.085 && s.zone[0].s_max == 0.085 && s.zone[1].s_min == 0.085,
			      "base_frame_top 0.085: hinge %g, sacral top %g, lower bottom %g",
			      s.base_top, s.zone[0].s_max, s.zone[1].s_min);
			CHECK(tl_seat_validate(&s, &err) == TL_OK, "the moved seat validates: %s",
			      err.text);
		} else {
			CHECK(0, "base_frame_top set: %s", r ? err.text : "no range");
		}
	}
	free(rg);
	free(m);
	return check_done("test_ranges");
}
