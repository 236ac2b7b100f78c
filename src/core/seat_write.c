/*
 * seat_write.c - a seat written back to its file (seat_write.h): the
 * template's lines kept, the changed numbers rewritten, missing optional
 * keys added, the text read back before it is accepted.
 */
#include "config.h"
#include "seat_write.h"
#include "fileio.h"
#include "ini.h"
#include "strbuf.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The sections of a seat file other than the zones: seat.h's one table. */
#define fixed tl_seat_sections
#define NFIXED ((size_t)TL_SEAT_NFIXED)

/* A REAL value as the writer spells it, in file units. */
static void
format_real(const tl_param *p, const void *obj, char *out, size_t size)
{
	snprintf(out, size, "%.*g", TL_SEAT_WRITE_DIGITS, tl_param_get(p, obj) / p->to_si);
}

/* The table and the object of section sec of a template (zone: the next of s's zones). */
static const tl_param *
section_of(const tl_ini_section *sec, const tl_seat *s, int *zone, const void **obj, size_t *n)
{
	if (strcmp(sec->type, "zone") == 0) {
		if (*zone >= s->nzones)
			return NULL;
		*obj = &s->zone[*zone];
		(*zone)++;
		*n = tl_zone_nparams;
		return tl_zone_params;
	}
	for (size_t k = 0; k < NFIXED; k++)
		if (strcmp(sec->type, fixed[k].type) == 0) {
			*obj = s;
			*n = *fixed[k].n;
			return fixed[k].table;
		}
	return NULL;
}

/* One "key = value    ; unit" line. */
static void
add_key_line(tl_strbuf *b, const tl_param *p, const void *obj)
{
	char v[64];

	format_real(p, obj, v, sizeof v);
	tl_strbuf_addf(b, "%s = %s", p->key, v);
	if (p->unit[0])
		tl_strbuf_addf(b, "    ; %s", p->unit);
	tl_strbuf_addstr(b, "\n");
}

static void
fresh_section(tl_strbuf *b, const char *header, const tl_param *table, size_t n, const void *obj)
{
	tl_strbuf_addf(b, "\n%s\n", header);
	for (size_t i = 0; i < n; i++)
		if (table[i].type == TL_PT_REAL)
			add_key_line(b, &table[i], obj);
}

static char *
format_fresh(const tl_seat *s)
{
	tl_strbuf b;
	char name[2 * TL_TITLE_MAX + 8];

	tl_strbuf_init(&b);
	tl_strbuf_addstr(&b, "; torsolab seat file (torsolab-model(5), SEAT FILES)\n");
	tl_ini_quote(name, sizeof name, s->name);
	tl_strbuf_addf(&b, "\n[seat]\nname = %s\n", name);
	for (size_t i = 0; i < tl_seat_nparams; i++)
		if (tl_seat_params[i].type == TL_PT_REAL)
			add_key_line(&b, &tl_seat_params[i], s);
	fresh_section(&b, "[backrest]", tl_backrest_params, tl_backrest_nparams, s);
	for (int z = 0; z < s->nzones; z++) {
		char header[TL_NAME_MAX + 16];
		snprintf(header, sizeof header, "[zone %s]", s->zone[z].name);
		fresh_section(&b, header, tl_zone_params, tl_zone_nparams, &s->zone[z]);
	}
	for (size_t k = 2; k < NFIXED; k++)
		fresh_section(&b, k == 2 ? "[cushion]" : k == 3 ? "[head_restraint]" : "[contact]",
			      fixed[k].table, *fixed[k].n, s);
	return tl_strbuf_take(&b);
}

/*
 * Line ln (text, len bytes, no newline) of the template with its value
 * replaced by v: the blanks around the value kept where they fit, the
 * comment replaced by the unit and "edited (the file had OLD)".
 */
static void
rewrite_line(tl_strbuf *b, const char *text, size_t len, const tl_param *p, const char *v,
	     const char *old)
{
	const char *eq = memchr(text, '=', len), *vs, *ve, *end = text + len;
	size_t width;
	int has_comment = 0;

	if (eq == NULL) {   /* cannot happen for a parsed entry: write it fresh */
		tl_strbuf_addf(b, "%s = %s", p->key, v);
		return;
	}
	vs = eq + 1;
	while (vs < end && (*vs == ' ' || *vs == '\t'))
		vs++;
	/* the value ends where a comment starts after blanks, or at the end */
	for (ve = vs; ve < end; ve++)
		if ((*ve == ';' || *ve == '#') && ve > vs && (ve[-1] == ' ' || ve[-1] == '\t')) {
			has_comment = 1;
			break;
		}
	width = (size_t)(ve - vs);   /* the value and the blanks before its comment */
	tl_strbuf_add(b, text, (size_t)(vs - text));
	tl_strbuf_addstr(b, v);
	if (has_comment || p->unit[0]) {
		size_t vl = strlen(v);
		for (size_t i = vl; i < width; i++)
			tl_strbuf_addstr(b, " ");
		if (vl >= width)
			tl_strbuf_addstr(b, " ");
		tl_strbuf_addstr(b, "; ");
		if (p->unit[0])
			tl_strbuf_addf(b, "%s  ", p->unit);
		tl_strbuf_addf(b, "edited (the file had %s)", old);
	}
}

/* 1 when the seat text reads back as s, every number as the writer spells it. */
static int
reads_back(const char *text, const tl_seat *s)
{
	tl_ini *doc;
	tl_seat *r = malloc(sizeof *r);
	tl_error err;
	int ok = 0;

	if (r == NULL)
		return 0;
	if (tl_ini_parse_buffer(text, strlen(text), "(seat text)", &doc, &err) != TL_OK) {
		free(r);
		return 0;
	}
	if (tl_seat_from_ini(doc, r, &err) == TL_OK && r->nzones == s->nzones &&
	    strcmp(r->name, s->name) == 0) {
		ok = 1;
		for (size_t k = 0; k < NFIXED && ok; k++)
			for (size_t i = 0; i < *fixed[k].n && ok; i++) {
				const tl_param *p = &fixed[k].table[i];
				char a[64], c[64];
				if (p->type != TL_PT_REAL)
					continue;
				format_real(p, s, a, sizeof a);
				format_real(p, r, c, sizeof c);
				ok = strcmp(a, c) == 0;
			}
		for (int z = 0; z < s->nzones && ok; z++) {
			ok = strcmp(r->zone[z].name, s->zone[z].name) == 0;
			for (size_t i = 0; i < tl_zone_nparams && ok; i++) {
				char a[64], c[64];
				format_real(&tl_zone_params[i], &s->zone[z], a, sizeof a);
				format_real(&tl_zone_params[i], &r->zone[z], c, sizeof c);
				ok = strcmp(a, c) == 0;
			}
		}
	}
	tl_ini_free(doc);
	free(r);
	return ok;
}

static tl_status
format_over(const tl_seat *s, const char *tpl, char **out, tl_error *err)
{
	tl_ini *doc;
	tl_strbuf b, *after = NULL;
	const tl_param **edit = NULL;
	const void **edit_obj = NULL;
	const char **edit_old = NULL;
	size_t nlines = 1;
	int zone = 0, nz = 0, same_zones = 1;
	tl_status st;

	st = tl_ini_parse_buffer(tpl, strlen(tpl), s->path[0] ? s->path : "(seat template)", &doc,
				 err);
	if (st != TL_OK)
		return st;
	for (size_t i = 0; i < doc->nsections; i++)
		if (strcmp(doc->sections[i].type, "zone") == 0) {
			if (nz >= s->nzones || strcmp(doc->sections[i].label, s->zone[nz].name) != 0)
				same_zones = 0;
			nz++;
		}
	if (!same_zones || nz != s->nzones) {
		tl_ini_free(doc);
		return tl_error_set(err, TL_ERR_INVALID, "the seat's zones are not the file's");
	}
	for (const char *p = tpl; *p; p++)
		nlines += *p == '\n';
	after = calloc(nlines + 1, sizeof *after);
	edit = calloc(nlines + 1, sizeof *edit);
	edit_obj = calloc(nlines + 1, sizeof *edit_obj);
	edit_old = calloc(nlines + 1, sizeof *edit_old);
	if (after == NULL || edit == NULL || edit_obj == NULL || edit_old == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory formatting the seat");
		goto done;
	}
	for (size_t i = 0; i <= nlines; i++)
		tl_strbuf_init(&after[i]);
	/* which lines change, and what is added after which line */
	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		const void *obj;
		size_t n, last = (size_t)sec->line;
		const tl_param *table = section_of(sec, s, &zone, &obj, &n);
		if (table == NULL)
			continue;   /* tl_seat_from_ini refuses it: the read-back check says so */
		for (size_t e = 0; e < sec->nentries; e++) {
			const tl_ini_entry *en = &sec->entries[e];
			const tl_param *p = tl_params_find(table, n, en->key);
			double v;
			if ((size_t)en->line > last)
				last = (size_t)en->line;
			if (p == NULL || p->type != TL_PT_REAL || (size_t)en->line > nlines)
				continue;
			if (tl_parse_real(en->value, &v) == 0 && v * p->to_si == tl_param_get(p, obj))
				continue;   /* unchanged: the line as it was */
			edit[en->line] = p;
			edit_obj[en->line] = obj;
			edit_old[en->line] = en->value;
		}
		for (size_t k = 0; k < n && last <= nlines; k++) {
			const tl_param *p = &table[k];
			if (p->type != TL_PT_REAL || tl_ini_find(sec, p->key) != NULL ||
			    tl_param_get(p, obj) == p->def * p->to_si)
				continue;
			add_key_line(&after[last], p, obj);
		}
	}
	/* the text: line by line */
	tl_strbuf_init(&b);
	{
		const char *line = tpl;
		for (size_t ln = 1; *line; ln++) {
			const char *nl = strchr(line, '\n');
			size_t len = nl ? (size_t)(nl - line) : strlen(line);
			if (ln <= nlines && edit[ln]) {
				char v[64];
				format_real(edit[ln], edit_obj[ln], v, sizeof v);
				rewrite_line(&b, line, len, edit[ln], v, edit_old[ln]);
			} else {
				tl_strbuf_add(&b, line, len);
			}
			tl_strbuf_addstr(&b, "\n");
			if (ln <= nlines)
				tl_strbuf_addstr(&b, tl_strbuf_str(&after[ln]));
			line = nl ? nl + 1 : line + len;
		}
	}
	*out = tl_strbuf_take(&b);
	st = TL_OK;
done:
	if (after)
		for (size_t i = 0; i <= nlines; i++)
			tl_strbuf_done(&after[i]);
	free(after);
	free(edit);
	free(edit_obj);
	free(edit_old);
	tl_ini_free(doc);
	return st;
}

tl_status
tl_seat_format(const tl_seat *s, const char *template_text, char **out, tl_error *err)
{
	char *text = NULL;
	tl_status st;

	*out = NULL;
	if (template_text) {
		st = format_over(s, template_text, &text, err);
		if (st != TL_OK)
			return st;
	} else {
		text = format_fresh(s);
		if (text == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory formatting the seat");
	}
	if (!reads_back(text, s)) {
		free(text);
		return tl_error_set(err, TL_ERR_INVALID,
				    "the seat file written would not read back as this seat "
				    "(nothing written)");
	}
	*out = text;
	return TL_OK;
}

static tl_status
format_seat(const void *s, const char *template_text, char **out, tl_error *err)
{
	return tl_seat_format(s, template_text, out, err);
}

tl_status
tl_seat_save(const tl_seat *s, const char *path, int overwrite, tl_error *err)
{
	return tl_file_save_formatted(s, format_seat, s->path, path, overwrite, err);
}
