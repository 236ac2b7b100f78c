/*
 * pulse_read.c - the pulse files: the CSV of a tabulated pulse and the [pulse] INI
 * reader (the shapes and tabulated pulses themselves: pulse.c; conventions in
 * pulse.h).
 */
#include "config.h"
#include "pulse.h"
#include "pulse_int.h"
#include "datapath.h"
#include "csv.h"
#include "fileio.h"
#include "strbuf.h"

#include <ctype.h>
#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ------------------------------------------------------------------ */
/* CSV                                                                 */
/* ------------------------------------------------------------------ */

/* strtod the whole field; 0 on success (finite or not: *v is set either way). */
static int
parse_number(const char *s, double *v)
{
	char *end;

	if (*s == '\0')
		return -1;
	*v = strtod(s, &end);
	return *end == '\0' ? 0 : -1;
}

/* The header's two fields f0, f1 (nf of them) at lineno: the time in s, *scale of the acceleration. */
static tl_status
check_header(const char *filename, int lineno, int nf, const char *f0, const char *f1,
	     double *scale, tl_error *err)
{
	tl_status st;

	if (nf != 2) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "the header must name two columns, time and "
				 "acceleration (e.g. time_s,accel_g); got %d field%s",
				 nf, nf == 1 ? "" : "s");
		return st;
	}
	if (tl_csv_unit(f0, NULL, TL_Q_TIME, TL_CSV_ANYCASE) != 1.0) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "the first column's name must end in _s (time in "
				 "seconds), got '%s'",
				 f0);
		return st;
	}
	*scale = tl_csv_unit(f1, NULL, TL_Q_ACCELERATION, TL_CSV_ANYCASE);
	if (*scale == 0.0) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "the second column's name must end in _g or _m_s2 "
				 "(its unit), got '%s'",
				 f1);
		return st;
	}
	return TL_OK;
}

/*
 * A sample's two fields f0, f1 (nf of them) at lineno into *tv (s), *av (the
 * file's unit), checked against the n samples before it (t, their lines).
 */
static tl_status
check_sample(const char *filename, int lineno, int nf, const char *f0, const char *f1,
	     double scale, int n, const double *t, const int *lines, double *tv, double *av,
	     tl_error *err)
{
	tl_status st;

	if (nf != 2) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "expected 2 fields (time, acceleration), got %d", nf);
		return st;
	}
	if (parse_number(f0, tv) != 0) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "time '%s' is not a number", f0);
		return st;
	}
	if (parse_number(f1, av) != 0) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "acceleration '%s' is not a number", f1);
		return st;
	}
	if (!isfinite(*tv) || !isfinite(*av)) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "non-finite value ('%s')", isfinite(*tv) ? f1 : f0);
		return st;
	}
	if (n == 0 && *tv < 0.0) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "time %g s is negative: the pulse starts at t = 0 (shift "
				 "the record so its T-zero is 0)",
				 *tv);
		return st;
	}
	if (n > 0 && !(*tv > t[n - 1])) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "time %.9g s does not increase (line %d has %.9g s)", *tv,
				 lines[n - 1], t[n - 1]);
		return st;
	}
	if (*tv > TL_PULSE_MAX_DURATION) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "time %g s is past the %g s a pulse may last", *tv,
				 TL_PULSE_MAX_DURATION);
		return st;
	}
	if (fabs(*av * scale) > TL_PULSE_MAX_SAMPLE_G * TL_G0) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "acceleration '%s' (%g m/s^2) is beyond +-%g g", f1,
				 *av * scale, TL_PULSE_MAX_SAMPLE_G);
		return st;
	}
	if (n == TL_PULSE_MAX_SAMPLES) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
				 "more than %d samples", TL_PULSE_MAX_SAMPLES);
		return st;
	}
	return TL_OK;
}

tl_status
tl_pulse_parse_csv(const char *buf, size_t len, const char *filename, tl_pulse *p,
		   tl_error *err)
{
	char *text, *line, *next;
	double *t = NULL, *a = NULL;
	double scale = 0.0;
	int n = 0, cap = 0, lineno = 0, header_line = 0;
	int *lines = NULL;
	tl_status st = TL_OK;
	tl_error why;

	if ((st = tl_text_check_nul(buf, len, filename, err)) != TL_OK)
		return st;
	text = malloc(len + 1);
	if (text == NULL)
		return tl_error_at(err, TL_ERR_NOMEM, filename, 0, "out of memory");
	memcpy(text, buf, len);
	text[len] = '\0';

	for (line = text; line != NULL; line = next) {
		char *f[2], *f0, *f1, *s;
		int nf;
		double tv = 0.0, av = 0.0;   /* set by check_sample */

		next = strchr(line, '\n');
		if (next)
			*next++ = '\0';
		else if (*line == '\0')
			break;   /* after the final newline: not a line */
		lineno++;
		s = tl_str_trim(line);
		if (*s == '\0' || *s == '#')
			continue;
		/* quoted fields ("time_s","accel_g", as spreadsheets and data
		 * recorders export them) are read unquoted */
		nf = tl_csv_split(s, NULL, 0, TL_CSV_TRIM | TL_CSV_QUOTES);
		if (nf < 0) {
			st = tl_error_at(err, TL_ERR_INVALID, filename, lineno,
					 "a quoted field is not closed, or text follows its "
					 "closing quote");
			goto out;
		}
		if (nf == 2)
			tl_csv_split(s, f, 2, TL_CSV_TRIM | TL_CSV_QUOTES);
		else
			f[0] = s, f[1] = NULL;
		f0 = f[0];
		f1 = f[1];
		if (!header_line) {
			header_line = lineno;
			if ((st = check_header(filename, lineno, nf, f0, f1, &scale, err)) != TL_OK)
				goto out;
			continue;
		}
		if ((st = check_sample(filename, lineno, nf, f0, f1, scale, n, t, lines, &tv, &av,
				       err)) != TL_OK)
			goto out;
		if (n == cap) {
			int ncap = cap ? 2 * cap : 256;
			double *nt, *na;
			int *nl;
			if (ncap > TL_PULSE_MAX_SAMPLES)
				ncap = TL_PULSE_MAX_SAMPLES;
			nt = realloc(t, (size_t)ncap * sizeof *t);
			if (nt)
				t = nt;
			na = realloc(a, (size_t)ncap * sizeof *a);
			if (na)
				a = na;
			nl = realloc(lines, (size_t)ncap * sizeof *lines);
			if (nl)
				lines = nl;
			if (!nt || !na || !nl) {
				st = tl_error_at(err, TL_ERR_NOMEM, filename, lineno,
						 "out of memory");
				goto out;
			}
			cap = ncap;
		}
		t[n] = tv;
		a[n] = av * scale;
		lines[n] = lineno;
		n++;
	}
	if (!header_line) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, lineno > 0 ? lineno : 1,
				 "no header line (expected e.g. time_s,accel_g) and no samples");
		goto out;
	}
	if (n < TL_PULSE_MIN_SAMPLES) {
		st = tl_error_at(err, TL_ERR_INVALID, filename, n ? lines[n - 1] : header_line,
				 "too few samples: %d (a measured pulse needs at least %d)", n,
				 TL_PULSE_MIN_SAMPLES);
		goto out;
	}
	if (tl_pulse_set_table(p, n, t, a, &why) != TL_OK) {
		st = tl_error_at(err, why.status, filename, 0, "%s", why.text);
		goto out;
	}
out:
	free(text);
	free(t);
	free(a);
	free(lines);
	return st;
}

static tl_status
read_csv(const char *path, tl_pulse *p, tl_error *err)
{
	char *buf;
	size_t len;
	tl_status st = tl_file_read(path, &buf, &len, err);

	if (st != TL_OK)
		return st;
	st = tl_pulse_parse_csv(buf, len, path, p, err);
	free(buf);
	return st;
}

/* ------------------------------------------------------------------ */
/* INI                                                                 */
/* ------------------------------------------------------------------ */

#define MS 1e-3
#define PU(f) offsetof(tl_pulse, f)
const tl_param tl_pulse_params[] = {
	{ "name", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, PU(name), TL_TITLE_MAX,
	  "title of the pulse" },
	{ "shape", TL_PT_NAME, "", 1, 0, 0, 0, 0, PU(shape), TL_NAME_MAX,
	  "haversine, triangle, trapezoid, halfsine, table (measured) or none" },
	{ "delta_v", TL_PT_REAL, "km/h", TL_KMH, 0, 200, 0, TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  PU(delta_v), 0, "velocity change of the sled over the pulse" },
	{ "peak", TL_PT_REAL, "g", TL_G0, 0, TL_PULSE_MAX_PEAK_G, 0,
	  TL_PF_MIN_OPEN | TL_PF_EDITABLE, PU(peak), 0, "peak sled acceleration" },
	{ "rise", TL_PT_REAL, "ms", MS, 0, 1000, 0, TL_PF_EDITABLE, PU(rise), 0,
	  "trapezoid: ramp time from 0 to the peak" },
	{ "fall", TL_PT_REAL, "ms", MS, 0, 1000, 0, TL_PF_EDITABLE, PU(fall), 0,
	  "trapezoid: ramp time from the peak back to 0 (default: rise)" },
	{ "apex", TL_PT_REAL, "", 1, 0, 1, 0.5, TL_PF_EDITABLE, PU(apex), 0,
	  "triangle: time of the peak as a fraction of the duration" },
	{ "source", TL_PT_TEXT, "", 1, 0, 0, 0, 0, PU(source), TL_TITLE_MAX,
	  "where the numbers come from" },
	{ "file", TL_PT_TEXT, "", 1, 0, 0, 0, 0, PU(file), TL_PATH_MAX,
	  "measured pulse: CSV of time_s and accel_g (or accel_m_s2), relative to this file" },
};
const size_t tl_pulse_nparams = sizeof tl_pulse_params / sizeof tl_pulse_params[0];
#undef PU

/* The [pulse] key for each TL_PULSE_KEY_* bit, in bit order. */
static const char *const key_names[] = { "delta_v", "peak", "rise", "fall", "apex", "file" };
#define NKEYS (sizeof key_names / sizeof key_names[0])

static tl_status
pulse_from_section(const tl_ini_section *sec, const char *file, tl_pulse *p, tl_error *err)
{
	const tl_ini_entry *shape_e, *file_e;
	const tl_pulse_shape *s;
	tl_status st;
	tl_error why;

	st = tl_params_apply(tl_pulse_params, tl_pulse_nparams, sec, file, "[pulse]", p, err);
	if (st != TL_OK)
		return st;
	shape_e = tl_ini_find(sec, "shape");
	file_e = tl_ini_find(sec, "file");
	if (shape_e == NULL && file_e == NULL)
		return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
				   "[pulse]: missing key 'shape' (or 'file' for a measured pulse)");
	if (shape_e == NULL)
		snprintf(p->shape, sizeof p->shape, "%s", tl_pulse_table.name);
	s = tl_pulse_shape_find(p->shape);
	if (s == NULL) {
		char known[256];
		tl_pulse_shape_list(known, sizeof known);
		return tl_error_at(err, TL_ERR_INVALID, file, shape_e->line,
				   "[pulse]: no shape '%s' (shapes: %s)", p->shape, known);
	}
	/* the shape's keys: required ones present, foreign ones absent */
	for (size_t k = 0; k < NKEYS; k++) {
		unsigned bit = 1u << k;
		const tl_ini_entry *e = tl_ini_find(sec, key_names[k]);
		if ((s->keys & bit) && !(s->optional_keys & bit) && e == NULL)
			return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
					   "[pulse]: missing key '%s' (shape %s needs it)",
					   key_names[k], s->name);
		if (!(s->keys & bit) && e != NULL)
			return tl_error_at(err, TL_ERR_INVALID, file, e->line,
					   "[pulse]: shape %s does not use '%s'%s", s->name,
					   key_names[k],
					   bit == TL_PULSE_KEY_FILE ? " (measured pulses: shape = table)"
					   : s == &tl_pulse_table ? " (it is derived from the samples)"
								  : "");
	}
	if ((s->keys & TL_PULSE_KEY_FALL) && tl_ini_find(sec, "fall") == NULL)
		p->fall = p->rise;
	if (s == &tl_pulse_table) {
		char dir[TL_PATH_MAX], csv[TL_PATH_MAX];
		tl_pulse samples;

		if (p->file[0] == '\0')
			return tl_error_at(err, TL_ERR_INVALID, file, file_e->line,
					   "[pulse]: file is empty");
		snprintf(dir, sizeof dir, "%s", file);
		st = tl_data_find("pulses", p->file, dirname(dir), csv, sizeof csv, &why);
		if (st != TL_OK)
			return tl_error_at(err, st, file, file_e->line, "[pulse]: %s", why.text);
		tl_pulse_init(&samples);
		st = read_csv(csv, &samples, err);
		if (st != TL_OK)
			return st;
		p->t = samples.t;
		p->a = samples.a;
		p->v = samples.v;
		p->nsamples = samples.nsamples;
		p->delta_v = samples.delta_v;
		p->peak = samples.peak;
		p->rise = samples.rise;
		p->duration = samples.duration;
		p->type = &tl_pulse_table;
		return TL_OK;
	}
	st = tl_pulse_setup(p, &why);
	if (st != TL_OK)
		return tl_error_at(err, st, file, sec->line, "%s", why.text);
	return TL_OK;
}

static tl_status
read_ini(const char *path, tl_pulse *p, tl_error *err)
{
	tl_ini *doc;
	const tl_ini_section *found = NULL;
	tl_status st = tl_ini_parse_file(path, &doc, err);

	if (st != TL_OK)
		return st;
	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		if (strcmp(sec->type, "pulse") != 0) {
			st = tl_error_at(err, TL_ERR_INVALID, path, sec->line,
					 "unknown section [%s] (a pulse file has one [pulse])",
					 sec->type);
			goto out;
		}
		if (found) {
			st = tl_error_at(err, TL_ERR_INVALID, path, sec->line,
					 "duplicate [pulse] section (first on line %d)",
					 found->line);
			goto out;
		}
		found = sec;
	}
	if (found == NULL) {
		st = tl_error_at(err, TL_ERR_INVALID, path, 1, "missing [pulse] section");
		goto out;
	}
	st = pulse_from_section(found, path, p, err);
out:
	tl_ini_free(doc);
	return st;
}

tl_status
tl_pulse_read(const char *path, tl_pulse *p, tl_error *err)
{
	tl_status st;
	size_t n = strlen(path);

	tl_pulse_init(p);
	if (n >= sizeof p->path)
		return tl_error_set(err, TL_ERR_RANGE, "%s: path too long", path);
	if (n > 4 && strcasecmp(path + n - 4, ".csv") == 0) {
		st = read_csv(path, p, err);
		if (st == TL_OK) {
			snprintf(p->name, sizeof p->name, "%s", tl_file_base_name(path));
			snprintf(p->file, sizeof p->file, "%s", path);
		}
	} else {
		st = read_ini(path, p, err);
	}
	if (st != TL_OK) {
		tl_pulse_done(p);
		tl_pulse_init(p);
		return st;
	}
	memcpy(p->path, path, n + 1);
	return TL_OK;
}
