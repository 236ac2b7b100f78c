/*
 * ranges.c - the ranges file and setting seat or model parameters by
 * section and key (ranges.h).  Every parameter is reached through its
 * reference (paramref.h: the one map of sections to parameter tables), so
 * units, bounds and names are those of the seat and model files.
 */
#include "config.h"
#include "ranges.h"
#include "ini.h"
#include "paramref.h"
#include "params.h"
#include "suggest.h"

#include <stddef.h>
#include <stdio.h>
#include <math.h>
#include <string.h>

const char *
tl_range_file_name(tl_range_file f)
{
	return tl_paramref_file_name((tl_pref_file)f);
}

/*
 * The TL_PULSE_KEY_* bit of a [pulse] key a shape may read (0 for the
 * others): a value the shape does not read cannot be varied.
 */
static unsigned
pulse_key_bit(const char *key)
{
	static const char *const names[] = { "delta_v", "peak", "rise", "fall", "apex" };
	static const unsigned bits[] = { TL_PULSE_KEY_DELTA_V, TL_PULSE_KEY_PEAK,
					 TL_PULSE_KEY_RISE, TL_PULSE_KEY_FALL, TL_PULSE_KEY_APEX };

	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (strcmp(names[i], key) == 0)
			return bits[i];
	return 0;
}

/*
 * The reference (paramref.h) of section `which` of r in s, m or p, checked
 * as a range must be: a number, a place that exists, a pulse key the
 * pulse's shape reads.
 */
static tl_status
locate(const tl_range *r, int which, const tl_seat *s, const tl_model *m, const tl_pulse *pu,
       tl_paramref *ref, tl_error *err)
{
	const char *sec = r->section[which], *key = r->key[which];
	tl_error why;

	if (tl_paramref_from_section((tl_pref_file)r->file, sec, key, m, s, ref, &why) != TL_OK)
		return tl_error_set(err, TL_ERR_INVALID, "range '%s': %s", r->name, why.text);
	if (ref->p->type != TL_PT_REAL)
		return tl_error_set(err, TL_ERR_INVALID, "range '%s': [%s] has no numeric key '%s'",
				    r->name, sec, key);
	if (r->file == TL_RANGE_PULSE) {
		if (pu == NULL)
			return tl_error_set(err, TL_ERR_INVALID, "range '%s': no pulse", r->name);
		if (pu->type == NULL || !(pu->type->keys & pulse_key_bit(key)) ||
		    strcmp(pu->shape, "table") == 0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "range '%s': a %s pulse does not read '%s'", r->name,
					    pu->shape, key);
	} else if (r->file == TL_RANGE_SEAT && s == NULL) {
		return tl_error_set(err, TL_ERR_INVALID, "range '%s': no seat", r->name);
	} else if (r->file == TL_RANGE_MODEL && m == NULL) {
		return tl_error_set(err, TL_ERR_INVALID, "range '%s': no model", r->name);
	}
	if (!tl_paramref_exists(ref, m, s))
		return tl_error_set(err, TL_ERR_INVALID, "range '%s': the %s has no [%s]", r->name,
				    tl_range_file_name(r->file), sec);
	return TL_OK;
}

tl_status
tl_range_get(const tl_range *r, const tl_seat *s, const tl_model *m, double *value,
	     tl_error *err)
{
	return tl_range_get_in(r, s, m, NULL, value, err);
}

tl_status
tl_range_get_in(const tl_range *r, const tl_seat *s, const tl_model *m, const tl_pulse *pu,
		double *value, tl_error *err)
{
	tl_paramref ref;
	tl_status st = locate(r, 0, s, m, pu, &ref, err);

	if (st != TL_OK)
		return st;
	*value = tl_paramref_get(&ref, m, s, pu) / ref.p->to_si;
	return TL_OK;
}

const char *
tl_range_unit(const tl_range *r)
{
	tl_paramref ref;

	if (tl_paramref_from_section((tl_pref_file)r->file, r->section[0], r->key[0], NULL, NULL,
				     &ref, NULL) != TL_OK)
		return "";
	return tl_paramref_unit(&ref);
}

tl_status
tl_range_set(const tl_range *r, tl_seat *s, tl_model *m, double value, tl_error *err)
{
	return tl_range_set_in(r, s, m, NULL, value, err);
}

tl_status
tl_range_set_in(const tl_range *r, tl_seat *s, tl_model *m, tl_pulse *pu, double value,
		tl_error *err)
{
	for (int i = 0; i < r->nsections; i++) {
		tl_paramref ref;
		tl_error why;
		tl_status st = locate(r, i, s, m, pu, &ref, err);
		if (st != TL_OK)
			return st;
		if (tl_paramref_set_checked(&ref, m, s, pu, value * ref.p->to_si, &why) != TL_OK)
			return tl_error_set(err, TL_ERR_INVALID, "range '%s': [%s] %s", r->name,
					    r->section[i], why.text);
	}
	return TL_OK;
}

/* ---- the file -------------------------------------------------------- */

typedef struct raw_range {
	char file[TL_NAME_MAX];
	char section[TL_RANGE_TEXT_MAX];
	char key[TL_RANGE_TEXT_MAX];
	double low, high;
	char scale[TL_NAME_MAX];
	char source[TL_RANGE_TEXT_MAX];
} raw_range;

#define R(f) offsetof(raw_range, f)
static const tl_param range_params[] = {
	{ "file", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, R(file), TL_NAME_MAX,
	  "seat or model: the file holding the parameter" },
	{ "section", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, R(section), TL_RANGE_TEXT_MAX,
	  "its section(s), as headed in that file, separated by commas" },
	{ "key", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, R(key), TL_RANGE_TEXT_MAX,
	  "its key in each section (one for all, or one per section)" },
	{ "low", TL_PT_REAL, "", 1, -1e15, 1e15, 0, TL_PF_REQUIRED, R(low), 0,
	  "lower end of the documented range, in the file's unit" },
	{ "high", TL_PT_REAL, "", 1, -1e15, 1e15, 0, TL_PF_REQUIRED, R(high), 0,
	  "upper end of the documented range" },
	{ "scale", TL_PT_NAME, "", 1, 0, 0, 0, 0, R(scale), TL_NAME_MAX,
	  "linear (default) or log: how a study samples the range (log-uniform, low > 0)" },
	{ "source", TL_PT_TEXT, "", 1, 0, 0, 0, TL_PF_REQUIRED, R(source), TL_RANGE_TEXT_MAX,
	  "where the range comes from" },
};
#undef R

const char *
tl_scale_name(tl_scale sc)
{
	return sc == TL_SCALE_LOG ? "log" : "linear";
}

int
tl_scale_parse(const char *name, tl_scale *sc)
{
	if (strcmp(name, "linear") == 0)
		*sc = TL_SCALE_LINEAR;
	else if (strcmp(name, "log") == 0)
		*sc = TL_SCALE_LOG;
	else
		return -1;
	return 0;
}

double
tl_scale_at(tl_scale sc, double low, double high, double u)
{
	if (u >= 1.0)
		return high;
	if (sc == TL_SCALE_LOG)
		return exp(log(low) + u * (log(high) - log(low)));
	return low + u * (high - low);
}

double
tl_scale_unit(tl_scale sc, double low, double high, double x)
{
	if (sc == TL_SCALE_LOG)
		return (log(x) - log(low)) / (log(high) - log(low));
	return (x - low) / (high - low);
}

/*
 * Long on purpose: one pass over the file's sections, each key checked with
 * its line as every name of a parameter is.
 */
tl_status
tl_ranges_read(const char *path, tl_ranges *out, tl_error *err)
{
	tl_ini *doc;
	tl_status st;

	memset(out, 0, sizeof *out);
	st = tl_ini_parse_file(path, &doc, err);
	if (st != TL_OK)
		return st;
	for (size_t i = 0; i < doc->nsections && st == TL_OK; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		tl_range *r;
		raw_range raw;
		char what[TL_NAME_MAX + 16];
		const char *p;
		int nkeys = 0;

		if (strcmp(sec->type, "range") != 0 || sec->label[0] == '\0' ||
		    strlen(sec->label) >= TL_NAME_MAX) {
			st = tl_error_at(err, TL_ERR_INVALID, path, sec->line,
					 "expected [range NAME], not [%s%s%s]", sec->type,
					 sec->label[0] ? " " : "", sec->label);
			break;
		}
		if (out->n == TL_RANGES_MAX) {
			st = tl_error_at(err, TL_ERR_INVALID, path, sec->line, "more than %d ranges",
					 TL_RANGES_MAX);
			break;
		}
		for (int j = 0; j < out->n; j++)
			if (strcmp(out->r[j].name, sec->label) == 0)
				st = tl_error_at(err, TL_ERR_INVALID, path, sec->line,
						 "duplicate range '%s'", sec->label);
		if (st != TL_OK)
			break;
		snprintf(what, sizeof what, "range '%s'", sec->label);
		memset(&raw, 0, sizeof raw);
		st = tl_params_apply(range_params, sizeof range_params / sizeof range_params[0], sec,
				     path, what, &raw, err);
		if (st != TL_OK)
			break;
		r = &out->r[out->n];
		memset(r, 0, sizeof *r);
		snprintf(r->name, sizeof r->name, "%s", sec->label);
		r->line = sec->line;
		if (strcmp(raw.file, "seat") == 0)
			r->file = TL_RANGE_SEAT;
		else if (strcmp(raw.file, "model") == 0)
			r->file = TL_RANGE_MODEL;
		else if (strcmp(raw.file, "pulse") == 0)
			r->file = TL_RANGE_PULSE;
		else {
			st = tl_error_at(err, TL_ERR_INVALID, path, tl_ini_find(sec, "file")->line,
					 "%s: file must be 'seat', 'model' or 'pulse', not '%s'", what,
					 raw.file);
			break;
		}
		snprintf(r->source, sizeof r->source, "%s", raw.source);
		r->low = raw.low;
		r->high = raw.high;
		if (!(r->low < r->high)) {
			st = tl_error_at(err, TL_ERR_INVALID, path, tl_ini_find(sec, "high")->line,
					 "%s: high must be above low", what);
			break;
		}
		if (raw.scale[0] && tl_scale_parse(raw.scale, &r->scale) != 0) {
			st = tl_error_at(err, TL_ERR_INVALID, path, tl_ini_find(sec, "scale")->line,
					 "%s: scale must be 'linear' or 'log', not '%s'", what,
					 raw.scale);
			break;
		}
		if (r->scale == TL_SCALE_LOG && !(r->low > 0.0)) {
			st = tl_error_at(err, TL_ERR_INVALID, path, tl_ini_find(sec, "scale")->line,
					 "%s: a log scale needs low > 0 (low is %g)", what, r->low);
			break;
		}
		/* the keys, then the sections, comma separated; each section a
		 * known type with its key */
		{
			int nk = 0;
			for (p = raw.key; *p && nk < TL_RANGE_MAX_SECTIONS;) {
				const char *e = strchr(p, ',');
				size_t len = e ? (size_t)(e - p) : strlen(p), b = 0;
				while (b < len && p[b] == ' ')
					b++;
				while (len > b && p[len - 1] == ' ')
					len--;
				if (len - b >= TL_NAME_MAX)
					len = b + TL_NAME_MAX - 1;
				memcpy(r->key[nk], p + b, len - b);
				r->key[nk++][len - b] = '\0';
				p = e ? e + 1 : p + strlen(p);
			}
			nkeys = nk;
		}
		for (p = raw.section; st == TL_OK && *p;) {
			const char *e = strchr(p, ',');
			size_t len = e ? (size_t)(e - p) : strlen(p);
			char one[2 * TL_NAME_MAX], type[2 * TL_NAME_MAX], label[2 * TL_NAME_MAX];
			tl_paramref ref;
			tl_error why;
			int line = tl_ini_find(sec, "section")->line;
			if (r->nsections == TL_RANGE_MAX_SECTIONS || len >= sizeof one) {
				st = tl_error_at(err, TL_ERR_INVALID, path, line,
						 "%s: too many or too long sections", what);
				break;
			}
			memcpy(one, p, len);
			one[len] = '\0';
			tl_paramref_split_heading(one, type, label, sizeof type);
			if (nkeys == 1 && r->nsections > 0)
				memcpy(r->key[r->nsections], r->key[0], sizeof r->key[0]);
			/* the section and key checked as every name of a parameter is (paramref.h) */
			if (tl_paramref_from_section((tl_pref_file)r->file, one, r->key[r->nsections],
						     NULL, NULL, &ref, &why) != TL_OK)
				st = tl_error_at(err, TL_ERR_INVALID, path, line, "%s: %s", what,
						 why.text);
			else if (ref.p->type != TL_PT_REAL)
				st = tl_error_at(err, TL_ERR_INVALID, path, line,
						 "%s: [%s] has no numeric key '%s'", what, type,
						 r->key[r->nsections]);
			else
				snprintf(r->section[r->nsections++], sizeof r->section[0], "%s%s%s",
					 type, label[0] ? " " : "", label);
			p = e ? e + 1 : p + len;
		}
		if (st == TL_OK && r->nsections == 0)
			st = tl_error_at(err, TL_ERR_INVALID, path, sec->line, "%s: no section", what);
		if (st == TL_OK && nkeys != 1 && nkeys != r->nsections)
			st = tl_error_at(err, TL_ERR_INVALID, path, tl_ini_find(sec, "key")->line,
					 "%s: %d keys for %d sections (one key, or one per section)",
					 what, nkeys, r->nsections);
		if (st == TL_OK)
			out->n++;
	}
	if (st == TL_OK && out->n == 0)
		st = tl_error_at(err, TL_ERR_INVALID, path, 1, "no [range NAME] sections");
	if (st == TL_OK)
		snprintf(out->path, sizeof out->path, "%s", path);
	tl_ini_free(doc);
	return st;
}

/* ---- an address on a command line ------------------------------------ */

tl_status
tl_range_parse_address(const char *address, tl_range *out, tl_error *err)
{
	char sec[2 * TL_NAME_MAX], key[TL_NAME_MAX], type[2 * TL_NAME_MAX],
		label[2 * TL_NAME_MAX];
	tl_pref_file file;
	tl_paramref ref;
	tl_error why;
	tl_status st;

	memset(out, 0, sizeof *out);
	if (strlen(address) >= TL_NAME_MAX)
		return tl_error_set(err, TL_ERR_INVALID, "'%s': longer than %d characters",
				    address, TL_NAME_MAX - 1);
	if (strchr(address, ':') == NULL)
		return tl_error_set(err, TL_ERR_INVALID,
				    "'%s' is neither a range of the ranges file nor an address "
				    "FILE:SECTION.KEY (seat:backrest.mass, pulse:delta_v)",
				    address);
	st = tl_paramref_split_address(address, &file, sec, sizeof sec, key, sizeof key, err);
	if (st != TL_OK)
		return st;
	/* the table and key are checked here, the label's section when got or set */
	if (tl_paramref_from_section(file, sec, key, NULL, NULL, &ref, &why) != TL_OK)
		return tl_error_set(err, TL_ERR_INVALID, "'%s': %s", address, why.text);
	tl_paramref_split_heading(sec, type, label, sizeof type);
	if (ref.p->type != TL_PT_REAL)
		return tl_error_set(err, TL_ERR_INVALID, "'%s': [%s] has no numeric key '%s'",
				    address, type, key);
	out->file = (tl_range_file)file;
	snprintf(out->name, sizeof out->name, "%s", address);
	out->nsections = 1;
	snprintf(out->section[0], sizeof out->section[0], "%s%s%s", type, label[0] ? " " : "",
		 label);
	snprintf(out->key[0], sizeof out->key[0], "%s", key);
	return TL_OK;
}

/* ---- any name of a value (paramref.h) ---------------------------------- */

tl_status
tl_range_parse_name(const char *name, const tl_model *m, const tl_seat *s,
		    const tl_ranges *known, tl_range *out, tl_error *err)
{
	tl_paramref ref;
	tl_status st;

	memset(out, 0, sizeof *out);
	if (strlen(name) >= TL_NAME_MAX)
		return tl_error_set(err, TL_ERR_INVALID, "'%s': longer than %d characters", name,
				    TL_NAME_MAX - 1);
	st = tl_paramref_parse(name, m, s, &ref, err);
	if (st == TL_ERR_NOTFOUND && strpbrk(name, ".:(") == NULL) {
		/* a bare word: a range's name misspelt, or a model key */
		tl_suggest near;
		tl_suggest_init(&near, name);
		for (int i = 0; known != NULL && i < known->n; i++)
			tl_suggest_offer(&near, known->r[i].name);
		if (tl_suggest_best(&near) != NULL)
			return tl_error_set(err, st,
					    "'%s' is neither a range of the ranges file nor a "
					    "parameter's name; did you mean '%s'?",
					    name, tl_suggest_best(&near));
		{
			/* paramref's own suggestion (a model key), if it made one */
			char mean[TL_ERROR_MAX] = "";
			const char *d = err ? strstr(err->text, "; did you mean") : NULL;
			if (d != NULL)
				snprintf(mean, sizeof mean, "%s", d);
			return tl_error_set(err, st,
					    "'%s' is neither a range of the ranges file nor a "
					    "parameter's name (T6.stiffness, seat.backrest.mass, "
					    "pulse.delta_v, seat:backrest.mass)%s",
					    name, mean);
		}
	}
	if (st != TL_OK)
		return st;
	if (ref.p->type != TL_PT_REAL)
		return tl_error_set(err, TL_ERR_INVALID, "'%s' is a yes/no, not a number to vary",
				    name);
	out->file = (tl_range_file)tl_paramref_file(&ref);
	snprintf(out->name, sizeof out->name, "%s", name);
	out->nsections = 1;
	tl_paramref_heading(&ref, m, s, out->section[0], sizeof out->section[0]);
	snprintf(out->key[0], sizeof out->key[0], "%s", ref.p->key);
	return TL_OK;
}
