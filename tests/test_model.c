/*
 * test_model.c - the model file: values read in SI, every error class with
 * its FILE:LINE, formatting over a template and atomic saving.
 */
#include "config.h"
#include "check.h"
#include "core/fileio.h"
#include "core/model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Line numbers below refer to this text. */
static const char base_text[] =
	"; two segments\n"                  /* 1 */
	"[model]\n"                         /* 2 */
	"name = test chain\n"               /* 3 */
	"gravity = 9.81\n"                  /* 4 */
	"\n"                                /* 5 */
	"[segment lower]\n"                 /* 6 */
	"joint = base\n"                    /* 7 */
	"stiffness = 800   ; N m/rad\n"     /* 8 */
	"damping = 5.5\n"                   /* 9 */
	"locked = no\n"                     /* 10 */
	"mass = 10\n"                       /* 11 */
	"inertia = 0.1\n"                   /* 12 */
	"length = 0.4\n"                    /* 13 */
	"angle = 30\n"                      /* 14 */
	"cg_axial = 0.2\n"                  /* 15 */
	"cg_anterior = 0.05\n"              /* 16 */
	"\n"                                /* 17 */
	"[segment upper]\n"                 /* 18 */
	"joint = mid\n"                     /* 19 */
	"stiffness = 300\n"                 /* 20 */
	"damping = 2\n"                     /* 21 */
	"locked = yes\n"                    /* 22 */
	"mass = 5\n"                        /* 23 */
	"inertia = 0.05\n"                  /* 24 */
	"length = 0.3\n"                    /* 25 */
	"angle = -10\n"                     /* 26 */
	"cg_axial = 0.15\n"                 /* 27 */
	"cg_anterior = 0\n";                /* 28 */

static tl_status
parse(const char *text, tl_model *m, tl_error *err)
{
	tl_ini *doc;
	tl_status st = tl_ini_parse_buffer(text, strlen(text), "m.ini", &doc, err);

	if (st != TL_OK)
		return st;
	st = tl_model_from_ini(doc, m, err);
	tl_ini_free(doc);
	return st;
}

/* base_text with line `line` replaced by `repl` (NULL deletes it; "+X" inserts X before). */
static char *
edit_line(int line, const char *repl)
{
	static char out[4096];
	const char *p = base_text;
	size_t o = 0;

	for (int l = 1; *p; l++) {
		const char *nl = strchr(p, '\n');
		size_t n = (size_t)(nl - p) + 1;
		if (l == line && repl && repl[0] == '+') {
			o += (size_t)snprintf(out + o, sizeof out - o, "%s\n", repl + 1);
			memcpy(out + o, p, n);
			o += n;
		} else if (l == line) {
			if (repl)
				o += (size_t)snprintf(out + o, sizeof out - o, "%s\n", repl);
		} else {
			memcpy(out + o, p, n);
			o += n;
		}
		p += n;
	}
	out[o] = '\0';
	return out;
}

static void
expect(int line, const char *repl, const char *want)
{
	tl_model m;
	tl_error err;
	tl_status st;

	tl_error_clear(&err);
	st = parse(edit_line(line, repl), &m, &err);
	CHECK(st != TL_OK, "accepted line %d = '%s'", line, repl ? repl : "(deleted)");
	CHECK(strstr(err.text, want) != NULL, "line %d = '%s': error '%s' lacks '%s'", line,
	      repl ? repl : "(deleted)", err.text, want);
	CHECK(strchr(err.text, '\n') == NULL, "error has a line break: '%s'", err.text);
}

static void
test_read(void)
{
	tl_model m;
	tl_error err;
	tl_status st = parse(base_text, &m, &err);

	CHECK(st == TL_OK, "parse: %s", err.text);
	CHECK(m.nseg == 2, "nseg %d", m.nseg);
	CHECK(strcmp(m.name, "test chain") == 0, "name");
	CHECK_REL("gravity", m.gravity, 9.81, 1e-15);
	CHECK(strcmp(m.seg[0].name, "lower") == 0 && strcmp(m.seg[0].joint, "base") == 0, "names");
	CHECK_REL("stiffness", m.seg[0].k, 800, 1e-15);
	CHECK_REL("damping", m.seg[0].c, 5.5, 1e-15);
	CHECK(m.seg[0].locked == 0 && m.seg[1].locked == 1, "locked flags");
	CHECK_REL("angle in radians", m.seg[0].angle, 30 * M_PI / 180, 1e-15);
	CHECK_REL("negative angle", m.seg[1].angle, -10 * M_PI / 180, 1e-15);
	CHECK_REL("cg_anterior", m.seg[0].cg_anterior, 0.05, 1e-15);
	CHECK(m.seg[1].line == 18, "segment line %d", m.seg[1].line);
	CHECK_REL("total mass", tl_model_mass(&m), 15, 1e-15);
	CHECK(tl_model_ndof(&m) == 1, "ndof %d", tl_model_ndof(&m));
	CHECK(tl_model_find_joint(&m, "mid") == 1, "find joint");
	CHECK(tl_model_find_joint(&m, "nope") == -1, "find missing joint");
	CHECK(tl_model_validate(&m, &err) == TL_OK, "validate: %s", err.text);
	/* values edited in memory are checked against the same table as files */
	m.seg[1].m = -2.5;
	CHECK(tl_model_validate(&m, &err) == TL_ERR_INVALID, "validate a negative mass");
	CHECK(strcmp(err.text, "segment 'upper': mass must be >= 1e-06 kg (got -2.5)") == 0,
	      "negative mass message '%s'", err.text);
	m.seg[1].m = 5;
	m.gravity = 150;
	CHECK(tl_model_validate(&m, &err) == TL_ERR_INVALID, "validate gravity 150");
	CHECK(strcmp(err.text, "[model]: gravity must be <= 100 m/s^2 (got 150)") == 0,
	      "gravity message '%s'", err.text);
	m.gravity = 9.81;
	snprintf(m.seg[1].joint, sizeof m.seg[1].joint, "mid joint");
	CHECK(tl_model_validate(&m, &err) == TL_ERR_INVALID, "validate a joint name with a blank");
	snprintf(m.seg[1].joint, sizeof m.seg[1].joint, "mid");
	CHECK(tl_model_validate(&m, &err) == TL_OK, "validate again: %s", err.text);
}

/* Saving over the file the model came from changes only what was edited. */
static void
test_format_keeps_layout(void)
{
	static const char tpl[] =
		"[model]\n"
		"name = layout\n"
		"gravity = 9.80665            ; m/s^2\n"
		"\n"
		"[segment a]\n"
		"joint = S2\n"
		"stiffness = 2528.747064      ; N m/rad   [E] identified\n"
		"damping = 4.0\n"
		"locked = no\n"
		"mass = 3.60                  ; kg\n"
		"inertia = 0.01\n"
		"length = 0.115\n"
		"angle = -12                  ; deg\n"
		"cg_axial = 0.0575\n"
		"cg_anterior = 0.030          ; m\n";
	tl_model m;
	tl_error err;
	char *text = NULL;

	CHECK(parse(tpl, &m, &err) == TL_OK, "parse: %s", err.text);
	CHECK(tl_model_format(&m, tpl, &text, &err) == TL_OK, "format: %s", err.text);
	if (text) {
		CHECK(strcmp(text, tpl) == 0, "an unedited model is written as it was read:\n%s", text);
		free(text);
	}
	m.seg[0].k = 660.5;
	m.seg[0].cg_anterior = 0.0312345678901;
	CHECK(tl_model_format(&m, tpl, &text, &err) == TL_OK, "format: %s", err.text);
	if (text) {
		CHECK(strstr(text, "\nstiffness = 660.5            ; N m/rad  edited (the file had "
				   "2528.747064)\n") != NULL,
		      "a shorter value keeps the comment's column; the old source ('[E] "
		      "identified') is no longer said:\n%s", text);
		CHECK(strstr(text, "[E] identified") == NULL,
		      "the edited value's old comment is gone:\n%s", text);
		CHECK(strstr(text, "\ncg_anterior = 0.03123456789  ; m  edited (the file had 0.030)\n") !=
			      NULL,
		      "a longer value that fits the gap: the comment keeps its column:\n%s", text);
		CHECK(strstr(text, "\nangle = -12                  ; deg\n") != NULL,
		      "a comment of a value not edited is kept:\n%s", text);
		CHECK(strstr(text, "\nmass = 3.60                  ; kg\n") != NULL,
		      "values not edited keep their spelling:\n%s", text);
		free(text);
	}
}

static void
test_errors(void)
{
	expect(18, "[segmant upper]", "m.ini:18: unknown section [segmant]");
	expect(9, "dampin = 5", "m.ini:9: segment 'lower': unknown key 'dampin'");
	expect(9, NULL, "m.ini:6: segment 'lower': missing key 'damping'");
	expect(4, NULL, "m.ini:2: [model]: missing key 'gravity'");
	expect(11, "mass = heavy", "m.ini:11: segment 'lower': mass = 'heavy' is not a finite number");
	expect(11, "mass = nan", "m.ini:11: segment 'lower': mass = 'nan' is not a finite number");
	expect(11, "mass = inf", "m.ini:11: segment 'lower': mass = 'inf' is not a finite number");
	expect(11, "mass = 1e999", "m.ini:11: segment 'lower': mass = '1e999' is not a finite number");
	expect(11, "mass = 10 kg", "m.ini:11: segment 'lower': mass = '10 kg' is not a finite number");
	expect(11, "mass = 0", "m.ini:11: segment 'lower': mass must be >= 1e-06 kg (got 0)");
	expect(23, "mass = -5", "m.ini:23: segment 'upper': mass must be >= 1e-06 kg");
	expect(12, "inertia = 0", "m.ini:12: segment 'lower': inertia must be >= 1e-10 kg m^2");
	expect(11, "mass = 5e-7", "m.ini:11: segment 'lower': mass must be >= 1e-06 kg (got 5e-07)");
	expect(12, "inertia = 1e-300", "m.ini:12: segment 'lower': inertia must be >= 1e-10 kg m^2");
	expect(13, "length = -0.4", "m.ini:13: segment 'lower': length must be > 0 m");
	expect(8, "stiffness = -1", "m.ini:8: segment 'lower': stiffness must be >= 0 N m/rad");
	expect(21, "damping = -0.1", "m.ini:21: segment 'upper': damping must be >= 0");
	expect(14, "angle = 270", "m.ini:14: segment 'lower': angle must be <= 180 deg");
	expect(10, "locked = maybe", "m.ini:10: segment 'lower': locked = 'maybe' is not yes or no");
	expect(18, "[segment lower]", "m.ini:18: duplicate segment name 'lower' (first on line 6)");
	expect(19, "joint = base", "m.ini:18: duplicate joint name 'base'");
	expect(18, "[segment]", "m.ini:18: segment needs a name");
	expect(18, "[segment up per]", "m.ini:18: segment needs a name");
	expect(2, "[model extra]", "m.ini:2: [model] takes no label");
	expect(18, "+[model]", "m.ini:18: duplicate [model] section (first on line 2)");
	expect(2, "[notmodel]", "m.ini:2: unknown section [notmodel]");
	expect(7, "joint = ", "m.ini:7: segment 'lower': joint is empty");
	expect(7, "joint = a b", "m.ini:6: segment 'lower': joint name 'a b' may only use");
	/* end stops: a range needs its law and a law its range */
	expect(17, "rom_flexion = 40",
	       "m.ini:6: segment 'lower': rom_extension or rom_flexion needs stop_stiffness");
	expect(17, "stop_stiffness = 300",
	       "m.ini:6: segment 'lower': stop_stiffness and stop_damping need rom_extension");
	expect(17, "rom_extension = 200", "m.ini:17: segment 'lower': rom_extension must be <= 180");
	expect(17, "stop_damping = -1", "m.ini:17: segment 'lower': stop_damping must be >= 0");
	{
		tl_model m;
		tl_error err;
		CHECK(parse("[model]\nname = x\ngravity = 1\n", &m, &err) != TL_OK, "no segments");
		CHECK(strstr(err.text, "m.ini:1: no [segment NAME] sections") != NULL, "'%s'",
		      err.text);
		CHECK(parse("; empty\n", &m, &err) != TL_OK, "empty file");
		CHECK(strstr(err.text, "m.ini:1: missing [model] section") != NULL, "'%s'", err.text);
	}
}

static void
test_format_and_save(void)
{
	tl_model m, back;
	tl_error err;
	char *text = NULL;
	char dir[] = "/tmp/tl_test_model_XXXXXX";
	char path[256], path2[256];

	CHECK(parse(base_text, &m, &err) == TL_OK, "parse: %s", err.text);
	m.seg[0].k = 1234.5678;
	m.seg[1].angle = -12.5 * M_PI / 180;
	snprintf(m.name, sizeof m.name, "renamed; with \"quotes\"\nand a newline");
	CHECK(tl_model_format(&m, base_text, &text, &err) == TL_OK, "format: %s", err.text);
	if (text) {
		CHECK(strstr(text, "; two segments\n") != NULL, "leading comment kept");
		CHECK(strstr(text, "stiffness = 1234.5678   ; N m/rad  edited (the file had 800)\n") !=
			      NULL,
		      "value replaced, the comment says it was edited:\n%s", text);
		CHECK(strstr(text, "angle = -12.5   ; deg  edited (the file had -10)\n") != NULL,
		      "degrees written, a line without a comment marked:\n%s", text);
		CHECK(strstr(text, "\ndamping = 2\n") != NULL, "a value not edited: no mark:\n%s", text);
		CHECK(parse(text, &back, &err) == TL_OK, "formatted text parses: %s", err.text);
		CHECK_REL("k round trip", back.seg[0].k, 1234.5678, 1e-12);
		CHECK_REL("angle round trip", back.seg[1].angle, m.seg[1].angle, 1e-12);
		CHECK(strcmp(back.name, m.name) == 0, "name round trip '%s'", back.name);
		free(text);
	}
	/* fresh format (no template) round-trips too */
	CHECK(tl_model_format(&m, NULL, &text, &err) == TL_OK, "fresh format");
	if (text) {
		CHECK(parse(text, &back, &err) == TL_OK, "fresh text parses: %s", err.text);
		CHECK_REL("fresh k", back.seg[0].k, m.seg[0].k, 1e-12);
		CHECK(back.seg[1].locked == 1, "fresh locked");
		free(text);
	}
	/* atomic save: refuses to overwrite unless asked */
	CHECK(mkdtemp(dir) != NULL, "mkdtemp");
	snprintf(path, sizeof path, "%s/model.ini", dir);
	snprintf(path2, sizeof path2, "%s/model.ini.tmp", dir);
	m.path[0] = '\0';
	CHECK(tl_model_save(&m, path, 0, &err) == TL_OK, "save: %s", err.text);
	CHECK(tl_model_save(&m, path, 0, &err) == TL_ERR_IO, "second save overwrote");
	CHECK(strstr(err.text, "exists (not overwritten)") != NULL, "'%s'", err.text);
	m.seg[0].m = 11.5;
	CHECK(tl_model_save(&m, path, 1, &err) == TL_OK, "overwrite save: %s", err.text);
	CHECK(tl_model_read(path, &back, &err) == TL_OK, "read back: %s", err.text);
	CHECK_REL("saved mass", back.seg[0].m, 11.5, 1e-12);
	/* invalid models are never written */
	m.seg[0].m = -1;
	CHECK(tl_model_save(&m, path, 1, &err) == TL_ERR_INVALID, "invalid model saved");
	CHECK(tl_model_read(path, &back, &err) == TL_OK && back.seg[0].m == 11.5,
	      "failed save damaged the file");
	CHECK(!tl_file_exists(path2), "temporary file left");
	/* the file the model was read from turned into a FIFO: the save takes
	 * no template from it (tl_file_save_formatted reads it as a regular
	 * file only), so it neither blocks nor fails, and writes a file that
	 * reads back as the model */
	{
		char fifo[sizeof dir + 16], out[sizeof dir + 16];
		snprintf(fifo, sizeof fifo, "%s/fifo.ini", dir);
		snprintf(out, sizeof out, "%s/out.ini", dir);
		CHECK(mkfifo(fifo, 0600) == 0, "mkfifo");
		m.seg[0].m = 11.5;
		snprintf(m.path, sizeof m.path, "%s", fifo);
		CHECK(tl_model_save(&m, out, 0, &err) == TL_OK, "save with a FIFO as template: %s",
		      err.text);
		CHECK(tl_model_read(out, &back, &err) == TL_OK && back.seg[0].m == 11.5 &&
		      back.nseg == m.nseg, "saved over a FIFO's path: does not read back");
		m.path[0] = '\0';
		unlink(fifo);
		unlink(out);
	}
	/* no temporaries left in the directory */
	{
		char cmd[300];
		snprintf(cmd, sizeof cmd, "test $(ls -A %s | wc -l) -eq 1", dir);
		CHECK(system(cmd) == 0, "stray files in %s", dir);
	}
	unlink(path);
	rmdir(dir);
}

/* ---- saving: every value where it was put --------------------------------- */

typedef struct obj_ref {
	const tl_param *table;
	size_t n;
	void *obj;
	char what[64];
} obj_ref;

/* The parameter objects of m: [model], segments, pelvis, limbs. */
static int
model_objects(tl_model *m, obj_ref *o)
{
	int k = 0;

	o[k++] = (obj_ref){ tl_model_params, tl_model_nparams, m, "[model]" };
	for (int i = 0; i < m->nseg; i++) {
		o[k] = (obj_ref){ tl_segment_params, tl_segment_nparams, &m->seg[i], "" };
		snprintf(o[k++].what, sizeof o[0].what, "segment %s", m->seg[i].name);
	}
	if (m->has_pelvis)
		o[k++] = (obj_ref){ tl_pelvis_params, tl_pelvis_nparams, &m->pelvis, "[pelvis]" };
	for (int i = 0; i < m->nlimbs; i++) {
		o[k] = (obj_ref){ tl_limb_params, tl_limb_nparams, &m->limb[i], "" };
		snprintf(o[k++].what, sizeof o[0].what, "limb %s", m->limb[i].name);
	}
	return k;
}

/* Another valid value for a number of the file (file units): inside its bounds. */
static double
other_value(const tl_param *p, double v)
{
	if (isfinite(p->min) && isfinite(p->max) && p->max > p->min) {
		double w = p->min + 0.37 * (p->max - p->min);
		return w != v ? w : p->min + 0.61 * (p->max - p->min);
	}
	if (isfinite(p->min) && v * 1.3 + 0.7 > p->min)
		return v * 1.3 + 0.7;
	return v - 0.9;
}

/* The whole text with blanks inside every section header's brackets. */
static char *
pad_headers(const char *text)
{
	size_t n = strlen(text);
	char *out = malloc(3 * n + 1), *o = out;

	for (const char *p = text; *p;) {
		const char *nl = strchr(p, '\n');
		size_t len = nl ? (size_t)(nl - p) + 1 : strlen(p);
		const char *close = memchr(p, ']', len);
		if (p[0] == '[' && close != NULL) {
			o += sprintf(o, "[ %.*s ]", (int)(close - p - 1), p + 1);
			memcpy(o, close + 1, len - (size_t)(close + 1 - p));
			o += len - (size_t)(close + 1 - p);
		} else {
			memcpy(o, p, len);
			o += len;
		}
		p += len;
	}
	*o = '\0';
	return out;
}

/*
 * The round-trip property of every save path: parse, edit any one field,
 * format over the file it came from, parse: every value of every section is
 * where it was put.  Run over the shipped model as written and with blanks
 * inside its section headers ("[ segment lower ]", "[ limb arms]"), which
 * the reader accepts and the writer once misplaced.
 */
static void
roundtrip_every_field(const char *text, const char *label)
{
	static tl_model m, edited, back;
	obj_ref om[64], oe[64], ob[64];
	int nobj, tried = 0, marked = 0;
	tl_error err;

	CHECK(parse(text, &m, &err) == TL_OK, "%s: parse: %s", label, err.text);
	nobj = model_objects(&m, om);
	for (int o = 0; o < nobj; o++)
		for (size_t k = 0; k < om[o].n; k++) {
			const tl_param *p = &om[o].table[k];
			char *out = NULL;

			if (p->type != TL_PT_REAL && p->type != TL_PT_BOOL)
				continue;
			edited = m;
			model_objects(&edited, oe);
			if (p->type == TL_PT_REAL)
				tl_param_set(p, oe[o].obj,
					     other_value(p, tl_param_get(p, oe[o].obj) / p->to_si) *
						     p->to_si);
			else
				tl_param_set_number(p, oe[o].obj, !tl_param_get_number(p, oe[o].obj));
			if (tl_model_validate(&edited, &err) != TL_OK)
				continue;	/* an edit another rule refuses (min above max) */
			tried++;
			CHECK(tl_model_format(&edited, text, &out, &err) == TL_OK, "%s: %s %s: %s",
			      label, om[o].what, p->key, err.text);
			if (out == NULL)
				continue;
			if (parse(out, &back, &err) != TL_OK) {
				CHECK(0, "%s: %s %s edited: the saved text does not load: %s", label,
				      om[o].what, p->key, err.text);
				free(out);
				continue;
			}
			CHECK(model_objects(&back, ob) == nobj, "%s: sections kept", label);
			if (strstr(out, "edited (the file had ") != NULL)
				marked++;
			{
				/* saved again with no edit: the same text, the mark kept */
				char *again = NULL;
				CHECK(tl_model_format(&back, out, &again, &err) == TL_OK &&
					      strcmp(again, out) == 0,
				      "%s: %s %s edited, saved, saved again: the text changed", label,
				      om[o].what, p->key);
				free(again);
			}
			for (int q = 0; q < nobj; q++)
				for (size_t r = 0; r < oe[q].n; r++) {
					const tl_param *pr = &oe[q].table[r];
					double want, got;
					if (pr->type != TL_PT_REAL && pr->type != TL_PT_BOOL)
						continue;
					want = tl_param_get_number(pr, oe[q].obj);
					got = tl_param_get_number(pr, ob[q].obj);
					CHECK(fabs(got - want) <= 1e-9 * fmax(fabs(want), 1e-12),
					      "%s: after editing %s %s: %s %s = %.12g, put %.12g", label,
					      om[o].what, p->key, oe[q].what, pr->key, got, want);
				}
			free(out);
		}
	CHECK(tried > 100, "%s: %d single-field edits tried", label, tried);
	/* the edits of keys the file spells say so (keys it leaves out are added plain) */
	CHECK(marked > tried / 2, "%s: %d of %d edits marked 'edited (the file had ...)'", label,
	      marked, tried);
}

static void
test_save_roundtrip(void)
{
	char *text = NULL, *padded;
	size_t len;
	tl_error err;

	CHECK(tl_file_read(TL_SRCDATADIR "/models/seated-torso.ini", &text, &len, &err) == TL_OK,
	      "read the shipped model: %s", err.text);
	if (text == NULL)
		return;
	padded = pad_headers(text);
	CHECK(strstr(padded, "\n[ segment lower_lumbar ]") != NULL, "headers padded");
	roundtrip_every_field(text, "shipped model");
	roundtrip_every_field(padded, "padded headers");
	free(padded);
	free(text);
}

int
main(void)
{
	test_read();
	test_errors();
	test_format_and_save();
	test_format_keeps_layout();
	test_save_roundtrip();
	return check_done("test_model");
}
