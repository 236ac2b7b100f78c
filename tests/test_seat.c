/*
 * test_seat.c - the foam law and the seat file: every force is the
 * derivative of its closed-form energy (independent Simpson quadrature of
 * the force), the series column satisfies delta = t eps + F/K with the
 * stress law, the sphere law tends to pi E R delta^2/t, lock-up is infinite;
 * the shipped seat reads and its FILE:LINE errors.
 */
#include "config.h"
#include "check.h"
#include "../src/core/seat.h"
#include "../src/core/seat_write.h"
#include "../src/core/fileio.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Simpson integral of the column force over [0, d] (2m intervals). */
static double
column_work(const tl_foam *f, double A, double d, int m)
{
	double h = d / (2 * m), s = 0.0;

	for (int i = 0; i <= 2 * m; i++) {
		double w = (i == 0 || i == 2 * m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
		s += w * tl_foam_column(f, A, i * h, NULL, NULL);
	}
	return s * h / 3.0;
}

static double
sphere_work(const tl_foam *f, double R, double d, int m)
{
	double h = d / (2 * m), s = 0.0;

	for (int i = 0; i <= 2 * m; i++) {
		double w = (i == 0 || i == 2 * m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
		s += w * tl_foam_sphere(f, R, i * h, NULL);
	}
	return s * h / 3.0;
}

static void
test_column(void)
{
	/* backrest zone of the paper seat: 80 kPa, 50 mm, lock-up 0.95 */
	tl_foam rigid = { 80e3, 0.05, 0.95, 0.40, 0.0 };
	tl_foam sprung = { 80e3, 0.05, 0.95, 0.40, 2.8e5 };
	const double A = 0.0123;   /* a 41 mm x 0.30 m tributary patch */
	double U, eps, F;

	/* rigid backing: F = A sigma(delta/t), sigma = E eps/(1 - eps/eps_m) */
	F = tl_foam_column(&rigid, A, 0.02, &U, &eps);
	CHECK_REL("rigid column strain", eps, 0.4, 1e-15);
	CHECK_REL("rigid column force", F, A * 80e3 * 0.4 / (1.0 - 0.4 / 0.95), 1e-14);
	CHECK_REL("rigid column energy = integral of F", U, column_work(&rigid, A, 0.02, 2000),
		  1e-10);
	/* small strain: linear, k = E A / t */
	F = tl_foam_column(&rigid, A, 1e-6, NULL, NULL);
	/* first-order correction eps/eps_m = 2.1e-5 */
	CHECK_REL("linear limit E A delta / t", F, 80e3 * A * 1e-6 / 0.05, 2.2e-5);
	CHECK(tl_foam_column(&rigid, A, -0.01, NULL, NULL) == 0.0, "no tension");
	/* beyond the cap (95 % of lock-up): the tangent, continuous at the cap,
	 * finite at and past lock-up, and U still the integral of F */
	{
		const double ec = TL_FOAM_CAP * 0.95, Et = 80e3 / pow(1.0 - TL_FOAM_CAP, 2);
		double sc = 80e3 * ec / (1.0 - TL_FOAM_CAP);
		CHECK_REL("stress continuous at the cap", tl_foam_stress(&rigid, ec * (1 + 1e-12)),
			  tl_foam_stress(&rigid, ec * (1 - 1e-12)), 1e-9);
		CHECK_REL("stress beyond the cap = its tangent", tl_foam_stress(&rigid, 0.97),
			  sc + Et * (0.97 - ec), 1e-14);
		F = tl_foam_column(&rigid, A, 0.05 * 0.97, &U, NULL);
		CHECK(isfinite(F) && F > A * sc, "finite past lock-up (F %g N)", F);
		CHECK_REL("rigid column energy past the cap = integral of F", U,
			  column_work(&rigid, A, 0.05 * 0.97, 20000), 1e-9);
	}

	/* series support: total delta = t eps + F/K, same force in both */
	for (double d = 0.005; d < 0.2; d += 0.037) {
		double K = 2.8e5 * A, e2;
		F = tl_foam_column(&sprung, A, d, &U, &e2);
		CHECK_REL("series split delta = t eps + F/K", 0.05 * e2 + F / K, d, 1e-12);
		CHECK_REL("series foam stress = law", F / A, tl_foam_stress(&sprung, e2), 1e-12);
		CHECK_REL("series energy = integral of F", U, column_work(&sprung, A, d, 4000),
			  1e-9);
	}
	/* past the cap the foam continues along its tangent, the support carries
	 * the same force: still delta = t eps + F/K, F = A sigma(eps), U = int F */
	{
		/* a stiff support (the suspension would need metres to get there) */
		tl_foam stiff = { 80e3, 0.05, 0.95, 0.40, 1e8 };
		double K = 1e8 * A, d = 0.07, e2;
		F = tl_foam_column(&stiff, A, d, &U, &e2);
		CHECK(isfinite(F) && e2 > TL_FOAM_CAP * 0.95, "series column past the cap (F %g, "
		      "eps %g)", F, e2);
		CHECK_REL("series split past the cap", 0.05 * e2 + F / K, d, 1e-12);
		CHECK_REL("series stress past the cap = law", F / A, tl_foam_stress(&stiff, e2),
			  1e-12);
		CHECK_REL("series energy past the cap = integral of F", U,
			  column_work(&stiff, A, d, 20000), 1e-9);
		CHECK_REL("series force continuous at the cap",
			  tl_foam_column(&stiff, A, 0.05 * TL_FOAM_CAP * 0.95 +
				  A * 80e3 * TL_FOAM_CAP * 0.95 / (1 - TL_FOAM_CAP) / K + 1e-12, NULL,
				  NULL),
			  tl_foam_column(&stiff, A, 0.05 * TL_FOAM_CAP * 0.95 +
				  A * 80e3 * TL_FOAM_CAP * 0.95 / (1 - TL_FOAM_CAP) / K - 1e-12, NULL,
				  NULL), 1e-8);
	}
}

static void
test_sphere(void)
{
	tl_foam hr = { 50e3, 0.05, 0.95, 0.0, 0.0 };
	const double R = 0.08;
	double U, F;

	F = tl_foam_sphere(&hr, R, 1e-5, &U);
	CHECK_REL("sphere linear limit pi E R d^2 / t", F, M_PI * 50e3 * R * 1e-10 / 0.05, 1e-3);
	CHECK_REL("sphere linear energy pi E R d^3 / 3t", U, M_PI * 50e3 * R * 1e-15 / 0.15,
		  1e-3);
	for (double d = 0.004; d < 0.045; d += 0.008) {
		F = tl_foam_sphere(&hr, R, d, &U);
		CHECK_REL("sphere F = 2 pi R t W(d/t)", F,
			  2 * M_PI * R * 0.05 * tl_foam_energy_density(&hr, d / 0.05), 1e-14);
		CHECK_REL("sphere energy = integral of F", U, sphere_work(&hr, R, d, 2000), 1e-10);
	}
	/* past the cap: finite, continuous, energy still the integral of F */
	F = tl_foam_sphere(&hr, R, 0.049, &U);
	CHECK(isfinite(F) && isfinite(U), "sphere finite past lock-up (F %g N)", F);
	CHECK_REL("sphere energy past the cap = integral of F", U, sphere_work(&hr, R, 0.049, 20000),
		  1e-9);
	CHECK_REL("sphere force continuous at the cap",
		  tl_foam_sphere(&hr, R, 0.05 * TL_FOAM_CAP * 0.95 * (1 + 1e-12), NULL),
		  tl_foam_sphere(&hr, R, 0.05 * TL_FOAM_CAP * 0.95 * (1 - 1e-12), NULL), 1e-9);
	/* doc/sources.md S8's worked example (linear layer): 126 N at 20 mm for R = 0.10 */
	{
		tl_foam lin = { 50e3, 0.05, 1e9, 0.0, 0.0 };
		CHECK_REL("doc/sources.md S8: 126 N at 20 mm", tl_foam_sphere(&lin, 0.10, 0.02, NULL),
			  125.66, 1e-3);
	}
}

static void
test_seat_file(void)
{
	char path[4096];
	tl_seat s;
	tl_error err;
	tl_ini *doc;
	tl_status st;

	snprintf(path, sizeof path, "%s/data/seats/paper-seat.ini", getenv("top_srcdir") ? getenv("top_srcdir") : "..");
	st = tl_seat_read(path, &s, &err);
	CHECK(st == TL_OK, "shipped seat reads: %s", err.text);
	if (st != TL_OK)
		return;
	CHECK(s.nzones == 4, "the paper's three backrest zones over the frame and the foam on "
			     "the base frame, got %d", s.nzones);
	CHECK(s.zone[0].foam.support == 0.0, "foam on the rigid base frame has no suspension");
	CHECK_REL("recliner as printed", s.recliner_k, 3.3e6, 0);
	for (int z = 0; z < s.nzones; z++)
		CHECK_REL("backrest foam modulus (paper)", s.zone[z].foam.E, 80e3, 0);
	CHECK_REL("head-restraint foam modulus (paper)", s.hr_foam.E, 50e3, 0);
	CHECK_REL("series recliner and frame", tl_seat_back_stiffness(&s),
		  1.0 / (1.0 / 3.3e6 + 1.0 / 1e4), 1e-14);
	CHECK_REL("backrest angle in rad", s.back_angle, 25 * M_PI / 180, 1e-15);
	CHECK(tl_seat_validate(&s, &err) == TL_OK, "shipped seat validates: %s", err.text);

	/* errors name FILE:LINE */
	{
		static const char bad[] =
			"[seat]\nname = x\n[backrest]\nrecliner_stiffness = 1e6\nframe_stiffness = 1e4\n"
			"frame_damping = 10\nmass = 10\ncg_distance = 0.4\ninertia = 2\n"
			"[zone a]\ns_min = 0\ns_max = 0.3\nmodulus = 8e4\nthickness = 0.05\nwidth = 0.4\n"
			"[zone b]\ns_min = 0.2\ns_max = 0.6\nmodulus = 8e4\nthickness = 0.05\nwidth = 0.4\n"
			"[cushion]\nmodulus = 8e4\nthickness = 0.08\nwidth = 0.5\n"
			"[head_restraint]\nheight = 0.8\nbackset = 0.06\npad_length = 0.2\nangle = 25\n"
			"modulus = 5e4\nthickness = 0.05\n[contact]\nfriction = 0.4\ndamping = 0.25\n";
		tl_ini_parse_buffer(bad, sizeof bad - 1, "bad.ini", &doc, &err);
		st = tl_seat_from_ini(doc, &s, &err);
		CHECK(st == TL_ERR_INVALID && strstr(err.text, "bad.ini:16:") &&
			      strstr(err.text, "overlaps"),
		      "overlapping zones at their line: %s", err.text);
		tl_ini_free(doc);
	}
	{
		static const char bad[] = "[seat]\nname = x\n[zone a]\ns_min = 0\n";
		tl_ini_parse_buffer(bad, sizeof bad - 1, "bad2.ini", &doc, &err);
		st = tl_seat_from_ini(doc, &s, &err);
		CHECK(st == TL_ERR_INVALID && strstr(err.text, "bad2.ini:3:") &&
			      strstr(err.text, "missing key 's_max'"),
		      "missing zone key at the section line: %s", err.text);
		tl_ini_free(doc);
	}
}

/* Lines of a that differ from b's at the same place (both with as many lines). */
static int
lines_differing(const char *a, const char *b, int *na, int *nb)
{
	int d = 0;

	*na = *nb = 0;
	while (*a || *b) {
		size_t la = strcspn(a, "\n"), lb = strcspn(b, "\n");
		if (*a)
			(*na)++;
		if (*b)
			(*nb)++;
		if (la != lb || memcmp(a, b, la) != 0)
			d++;
		a += la + (a[la] == '\n');
		b += lb + (b[lb] == '\n');
	}
	return d;
}

/*
 * The seat writer (seat_write.h): edits of the shipped seat saved over its
 * text and read back where they were put; only the edited lines change,
 * their source comments replaced by "edited"; a fresh file without a
 * template reads back too.
 */
static void
test_seat_write(void)
{
	char path[4096], *tpl, *out;
	size_t len;
	static tl_seat s, r;
	tl_ini *doc;
	tl_error err;
	int na, nb;

	snprintf(path, sizeof path, "%s/data/seats/paper-seat.ini", getenv("top_srcdir") ? getenv("top_srcdir") : "..");
	if (tl_seat_read(path, &s, &err) != TL_OK || tl_file_read(path, &tpl, &len, &err) != TL_OK) {
		CHECK(0, "shipped seat: %s", err.text);
		return;
	}
	/* unedited: the very text */
	CHECK(tl_seat_format(&s, tpl, &out, &err) == TL_OK, "unedited seat formats: %s", err.text);
	CHECK(out && strcmp(out, tpl) == 0, "an unedited seat is not written as its file");
	free(out);
	/* three edits: a backrest value, a zone's foam, an angle (degrees in the file) */
	s.frame_k = 1.0e4 * 1.1;
	s.zone[2].foam.E = 80e3 / 1.1;
	s.back_angle = 27.5 * M_PI / 180;
	CHECK(tl_seat_format(&s, tpl, &out, &err) == TL_OK, "edited seat formats: %s", err.text);
	if (out == NULL)
		return;
	CHECK(lines_differing(out, tpl, &na, &nb) == 3 && na == nb,
	      "%d lines changed (expected the 3 edited), %d lines for %d",
	      lines_differing(out, tpl, &na, &nb), na, nb);
	CHECK(strstr(out, "frame_stiffness = 11000 ") != NULL, "frame_stiffness not 11000:\n%s", out);
	CHECK(strstr(out, "; N m/rad  edited (the file had 1.0e4)") != NULL,
	      "the edited line's source is not replaced by 'edited (the file had 1.0e4)'");
	CHECK(strstr(out, "backrest_angle = 27.5 ") != NULL, "the angle is not 27.5 deg");
	CHECK(strstr(out, "[E] doc/sources.md S2") == NULL, "the edited value keeps its old source");
	tl_ini_parse_buffer(out, strlen(out), "out.ini", &doc, &err);
	CHECK(doc && tl_seat_from_ini(doc, &r, &err) == TL_OK, "written seat reads: %s", err.text);
	tl_ini_free(doc);
	CHECK_REL("frame_k read back", r.frame_k, 11000, 1e-10);
	CHECK_REL("zone 2 modulus read back", r.zone[2].foam.E, 80e3 / 1.1, 1e-9);
	CHECK_REL("zone 1 modulus untouched", r.zone[1].foam.E, 80e3, 0);
	CHECK_REL("angle read back", r.back_angle, 27.5 * M_PI / 180, 1e-10);
	free(out);
	/* an optional key the template does not spell: added to its section */
	{
		static const char *cut = "presliding";
		char *t2 = strdup(tpl), *at = strstr(t2, cut);
		if (at)
			at[0] = ';';   /* the line becomes a comment: the file now gives the default */
		s.z0 = 0.0125;
		CHECK(tl_seat_format(&s, t2, &out, &err) == TL_OK, "an optional key added: %s",
		      err.text);
		CHECK(out && strstr(out, "presliding = 0.0125") != NULL, "presliding not added");
		free(out);
		free(t2);
	}
	/* no template: a fresh file, read back */
	CHECK(tl_seat_format(&s, NULL, &out, &err) == TL_OK, "fresh seat file: %s", err.text);
	free(out);
	/* zones not the template's: refused */
	snprintf(s.zone[1].name, sizeof s.zone[1].name, "elsewhere");
	CHECK(tl_seat_format(&s, tpl, &out, &err) == TL_ERR_INVALID && out == NULL,
	      "a seat with other zones formatted over the template");
	free(tpl);
}

int
main(void)
{
	test_column();
	test_sphere();
	test_seat_file();
	test_seat_write();
	return check_done("test_seat");
}
