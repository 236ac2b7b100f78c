/*
 * model_write.c - a model formatted and saved (model.h): a fresh file from the
 * parameter tables, or the values written over the file it was read from
 * (comments, order and untouched lines kept; the reader: model.c).
 */
#include "config.h"
#include "model.h"
#include "fileio.h"
#include "strbuf.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- formatting ------------------------------------------------------ */

/* The value of parameter p of obj as it is written in a file. */
static void
format_value(const tl_param *p, const void *obj, char *out, size_t size)
{
	const char *field = (const char *)obj + p->offset;
	int b;

	switch (p->type) {
	case TL_PT_REAL:
		snprintf(out, size, "%.10g", tl_param_get(p, obj) / p->to_si);
		break;
	case TL_PT_BOOL:
		memcpy(&b, field, sizeof b);
		snprintf(out, size, "%s", b ? "yes" : "no");
		break;
	case TL_PT_NAME:
	case TL_PT_TEXT:
		tl_ini_quote(out, size, field);
		break;
	}
}

/*
 * 1 when text[0..len-1], a value as written in a file, reads as the value
 * obj holds for p (formatted: that value as format_value writes it).
 */
static int
same_value(const tl_param *p, const void *obj, const char *text, size_t len, const char *formatted)
{
	char raw[2 * TL_PATH_MAX + 8];
	double v;
	int b, have;

	if (len >= sizeof raw)
		return 0;
	memcpy(raw, text, len);
	raw[len] = '\0';
	switch (p->type) {
	case TL_PT_REAL:
		return tl_parse_real(raw, &v) == 0 && v * p->to_si == tl_param_get(p, obj);
	case TL_PT_BOOL:
		memcpy(&have, (const char *)obj + p->offset, sizeof have);
		return tl_parse_bool(raw, &b) == 0 && !b == !have;
	case TL_PT_NAME:
	case TL_PT_TEXT:
		break;
	}
	return strcmp(raw, formatted) == 0;
}

/*
 * 1 when parameter p of obj holds what a file that does not spell p would
 * give it (its default; an empty text), so leaving the key out loses nothing.
 */
static int
at_default(const tl_param *p, const void *obj)
{
	const char *field = (const char *)obj + p->offset;
	int b;

	switch (p->type) {
	case TL_PT_REAL:
		return tl_param_get(p, obj) == p->def * p->to_si;
	case TL_PT_BOOL:
		memcpy(&b, field, sizeof b);
		return !b == !(p->def != 0.0);
	case TL_PT_NAME:
	case TL_PT_TEXT:
		return field[0] == '\0';
	}
	return 0;
}

/* One "key = value    ; unit" line, the way a fresh file spells it. */
static void
add_key_line(tl_strbuf *b, const tl_param *p, const void *obj)
{
	char value[2 * TL_PATH_MAX + 8];

	format_value(p, obj, value, sizeof value);
	tl_strbuf_addstr(b, p->key);
	tl_strbuf_addstr(b, " = ");
	tl_strbuf_addstr(b, value);
	if (p->unit[0]) {
		tl_strbuf_addstr(b, "    ; ");
		tl_strbuf_addstr(b, p->unit);
	}
	tl_strbuf_addstr(b, "\n");
}

static void
fresh_section(tl_strbuf *b, const tl_param *table, size_t n, const void *obj, const char *header)
{
	tl_strbuf_addstr(b, header);
	for (size_t i = 0; i < n; i++) {
		const tl_param *p = &table[i];
		/* empty texts and optional numbers at their default are left out */
		if (p->type == TL_PT_TEXT && at_default(p, obj))
			continue;
		if (p->type == TL_PT_REAL && !(p->flags & TL_PF_REQUIRED) && at_default(p, obj))
			continue;
		add_key_line(b, p, obj);
	}
}

static void
format_fresh(const tl_model *m, tl_strbuf *b)
{
	char header[TL_NAME_MAX + 16];

	tl_strbuf_addstr(b, "; torsolab model file (see torsolab-model(5))\n");
	fresh_section(b, tl_model_params, tl_model_nparams, m, "[model]\n");
	for (int i = 0; i < m->nseg; i++) {
		snprintf(header, sizeof header, "\n[segment %s]\n", m->seg[i].name);
		fresh_section(b, tl_segment_params, tl_segment_nparams, &m->seg[i], header);
	}
	if (m->has_pelvis)
		fresh_section(b, tl_pelvis_params, tl_pelvis_nparams, &m->pelvis, "\n[pelvis]\n");
	for (int i = 0; i < m->nlimbs; i++) {
		snprintf(header, sizeof header, "\n[limb %s]\n", m->limb[i].name);
		fresh_section(b, tl_limb_params, tl_limb_nparams, &m->limb[i], header);
	}
}

/* What a template section fills: its parameter table and object in m. */
typedef struct section_target {
	const tl_param *table;   /* NULL: a section the writer copies as it is */
	size_t ntable;
	const void *obj;
} section_target;

/*
 * The targets of the template's sections, by the section types the reader
 * parsed (so "[ segment lower ]" is a segment as it is for the reader).
 * Returns 0, or -1 when the template does not name exactly the model's
 * segments and limbs in order, and its pelvis when the model has one.
 */
static int
template_targets(const tl_model *m, const tl_ini *doc, section_target *tgt)
{
	int nseg = 0, nlimb = 0, pelvis = 0;

	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		section_target *t = &tgt[i];

		t->table = NULL;
		if (strcmp(sec->type, "model") == 0) {
			*t = (section_target){ tl_model_params, tl_model_nparams, m };
		} else if (strcmp(sec->type, "segment") == 0) {
			if (nseg >= m->nseg || strcmp(sec->label, m->seg[nseg].name) != 0)
				return -1;
			*t = (section_target){ tl_segment_params, tl_segment_nparams, &m->seg[nseg++] };
		} else if (strcmp(sec->type, "limb") == 0) {
			if (nlimb >= m->nlimbs || strcmp(sec->label, m->limb[nlimb].name) != 0)
				return -1;
			*t = (section_target){ tl_limb_params, tl_limb_nparams, &m->limb[nlimb++] };
		} else if (strcmp(sec->type, "pelvis") == 0) {
			pelvis++;
			*t = (section_target){ tl_pelvis_params, tl_pelvis_nparams, &m->pelvis };
		}
	}
	return nseg == m->nseg && nlimb == m->nlimbs && pelvis == m->has_pelvis ? 0 : -1;
}

/*
 * One key line of the template with the model's value put in: an unchanged
 * value keeps its spelling ("0.30"); a changed one keeps the text before it,
 * and its comment, at its column when the new value is no longer, becomes
 * "; UNIT  edited (the file had OLD)" (a line without a comment gets one when
 * the key has a unit).
 */
static void
rewrite_key_line(tl_strbuf *b, const tl_param *par, const void *obj, const char *p, size_t n)
{
	const char *e = p + n, *eq = memchr(p, '=', n), *rest, *comment = NULL;
	char value[2 * TL_PATH_MAX + 8];

	if (eq == NULL) {	/* the reader parsed a key here: it has an '=' */
		tl_strbuf_add(b, p, n);
		return;
	}
	rest = eq + 1;
	while (rest < e && (*rest == ' ' || *rest == '\t'))
		rest++;
	format_value(par, obj, value, sizeof value);
	if (*rest != '"') {
		for (const char *q = rest; q < e; q++)
			if ((*q == ';' || *q == '#') && (q == rest || q[-1] == ' ' || q[-1] == '\t')) {
				comment = q;
				break;
			}
	} else {
		const char *q = rest + 1;
		while (q < e && *q != '"') {
			if (*q == '\\')
				q++;
			q++;
		}
		for (; q < e; q++)
			if (*q == ';' || *q == '#') {
				comment = q;
				break;
			}
	}
	/* the old value: rest .. vend; gap .. comment the blanks before it */
	const char *gap = comment ? comment : e, *vend;
	while (gap > rest &&
	       (gap[-1] == ' ' || gap[-1] == '\t' || gap[-1] == '\n' || gap[-1] == '\r'))
		gap--;
	vend = gap;
	if (same_value(par, obj, rest, (size_t)(vend - rest), value)) {
		tl_strbuf_add(b, p, n);
		return;
	}
	/*
	 * The old comment said where the old value came from ("[E] identified"),
	 * which is no longer true: it becomes the unit and "edited (the file had
	 * OLD)", as the seat writer marks its edits (seat_write.c).
	 */
	size_t oldw = (size_t)(vend - rest), neww = strlen(value);
	size_t width = (size_t)((comment ? comment : vend) - rest);   /* value and its gap */
	tl_strbuf_add(b, p, (size_t)(rest - p));
	tl_strbuf_addstr(b, value);
	if (comment != NULL || par->unit[0]) {
		for (size_t k = neww; k < width; k++)	/* the comment keeps its column */
			tl_strbuf_addstr(b, " ");
		if (neww >= width)
			tl_strbuf_addstr(b, "   ");
		tl_strbuf_addstr(b, "; ");
		if (par->unit[0])
			tl_strbuf_addf(b, "%s  ", par->unit);
		tl_strbuf_addf(b, "edited (the file had %.*s)", (int)oldw, rest);
	}
	{
		const char *eol = e;   /* the line's own ending ("\n", "\r\n", none at the end) */
		while (eol > rest && (eol[-1] == '\n' || eol[-1] == '\r'))
			eol--;
		if (eol < e)
			tl_strbuf_add(b, eol, (size_t)(e - eol));
		else
			tl_strbuf_addstr(b, "\n");
	}
}

/*
 * 1 when parameter p reads differently in obj and in back (the same
 * parameter of the model as a reader of the written text gets it).
 */
static int
reads_differently(const tl_param *p, const void *obj, const void *back)
{
	char a[2 * TL_PATH_MAX + 8], b[2 * TL_PATH_MAX + 8];

	format_value(p, obj, a, sizeof a);
	format_value(p, back, b, sizeof b);
	return strcmp(a, b) != 0;
}

/*
 * The keys of a section's object that the template does not spell and that a
 * reader of the text without them gets wrong (back: the model read back from
 * that text; an optional key edited away from its default, say), each on a
 * line of its own.  No keys when back is NULL.
 */
static void
add_missing_keys(tl_strbuf *b, const section_target *t, const tl_ini_section *sec,
		 const tl_model *m, const tl_model *back)
{
	const void *back_obj;

	if (back == NULL)
		return;
	/* the object's place in the read-back model: every object lives inside tl_model */
	back_obj = (const char *)back + ((const char *)t->obj - (const char *)m);
	for (size_t k = 0; k < t->ntable; k++) {
		const tl_param *par = &t->table[k];
		if (tl_ini_find(sec, par->key) == NULL && reads_differently(par, t->obj, back_obj))
			add_key_line(b, par, t->obj);
	}
}

/*
 * Rewrite the template's values from the model, keeping comments and layout.
 * The lines are matched to the model by the reader's own parse of the
 * template (its section of every header, its line of every key), never by a
 * second reading of the text, so whatever the reader accepts the writer
 * places where the reader will find it.  A value the template does not spell
 * is added after the last key of its section when back (the model read back
 * from an earlier pass) shows a reader would miss it.  Returns 0, or -1 when the
 * template does not describe the same sections (the caller writes fresh).
 */
static int
format_over_template(const tl_model *m, const char *tpl, const tl_model *back, tl_strbuf *b)
{
	tl_ini *doc;
	tl_error err;
	section_target *tgt;
	const char *p = tpl;
	const tl_ini_section *sec = NULL;
	const section_target *t = NULL;
	size_t si = 0, ei = 0;
	int line = 0;

	if (tl_ini_parse_buffer(tpl, strlen(tpl), "template", &doc, &err) != TL_OK)
		return -1;
	tgt = calloc(doc->nsections ? doc->nsections : 1, sizeof *tgt);
	if (tgt == NULL || template_targets(m, doc, tgt) != 0) {
		free(tgt);
		tl_ini_free(doc);
		return -1;
	}
	while (*p) {
		const char *nl = strchr(p, '\n');
		size_t n = nl ? (size_t)(nl - p) + 1 : strlen(p);
		int last_of_section;

		line++;
		if (si < doc->nsections && doc->sections[si].line == line) {
			sec = &doc->sections[si];
			t = &tgt[si++];
			ei = 0;
			tl_strbuf_add(b, p, n);
		} else if (sec != NULL && ei < sec->nentries && sec->entries[ei].line == line) {
			const tl_param *par =
				t->table ? tl_params_find(t->table, t->ntable, sec->entries[ei].key) : NULL;
			if (par != NULL)
				rewrite_key_line(b, par, t->obj, p, n);
			else
				tl_strbuf_add(b, p, n);
			ei++;
		} else {
			tl_strbuf_add(b, p, n);
		}
		/* after the section's last key (or its header when it has none) */
		last_of_section = sec != NULL && t->table != NULL &&
				  (sec->nentries ? sec->entries[sec->nentries - 1].line
						 : sec->line) == line;
		if (last_of_section) {
			if (b->len > 0 && b->s[b->len - 1] != '\n')
				tl_strbuf_addstr(b, "\n");
			add_missing_keys(b, t, sec, m, back);
		}
		p += n;
	}
	if (b->len > 0 && b->s[b->len - 1] != '\n')
		tl_strbuf_addstr(b, "\n");
	free(tgt);
	tl_ini_free(doc);
	return 0;
}

/*
 * The first parameter of the model's objects that reads differently in back,
 * as "segment 'lower': car_angle", or NULL when every value reads the same.
 */
static const char *
first_difference(const tl_model *m, const tl_model *back, char *what, size_t size)
{
	typedef struct {
		const tl_param *table;
		size_t n;
		const void *a, *b;
		const char *kind, *name;
	} object_pair;
	object_pair obj[1 + TL_MAX_SEGMENTS + 1 + TL_MAX_LIMBS];
	int nobj = 0;

	if (m->nseg != back->nseg || m->nlimbs != back->nlimbs || !m->has_pelvis != !back->has_pelvis) {
		snprintf(what, size, "its sections");
		return what;
	}
	obj[nobj++] = (object_pair){ tl_model_params, tl_model_nparams, m, back, "[model]", NULL };
	for (int i = 0; i < m->nseg; i++)
		obj[nobj++] = (object_pair){ tl_segment_params, tl_segment_nparams, &m->seg[i],
						&back->seg[i], "segment", m->seg[i].name };
	if (m->has_pelvis)
		obj[nobj++] = (object_pair){ tl_pelvis_params, tl_pelvis_nparams, &m->pelvis,
						&back->pelvis, "[pelvis]", NULL };
	for (int i = 0; i < m->nlimbs; i++)
		obj[nobj++] = (object_pair){ tl_limb_params, tl_limb_nparams, &m->limb[i],
						&back->limb[i], "limb", m->limb[i].name };
	for (int o = 0; o < nobj; o++)
		for (size_t k = 0; k < obj[o].n; k++)
			if (reads_differently(&obj[o].table[k], obj[o].a, obj[o].b)) {
				if (obj[o].name)
					snprintf(what, size, "%s '%s': %s", obj[o].kind, obj[o].name,
						 obj[o].table[k].key);
				else
					snprintf(what, size, "%s: %s", obj[o].kind, obj[o].table[k].key);
				return what;
			}
	return NULL;
}

/*
 * Render the model as file text, and prove it: the text is read back and
 * every value compared with the model's, as the file would give it.  The
 * first pass rewrites the template (or writes fresh); keys that a reader of
 * it gets wrong (not spelt, and not at what the reader would assume) are
 * added in a second pass; a text that still reads back differently is an
 * error, never a file that silently holds another model.
 */
tl_status
tl_model_format(const tl_model *m, const char *template_text, char **out, tl_error *err)
{
	tl_strbuf b = { 0 };
	tl_model *back = malloc(sizeof *back);
	char *first = NULL, what[TL_NAME_MAX * 2 + 32] = "its sections";
	tl_error perr;
	tl_status st = TL_OK;

	*out = NULL;
	if (back == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory formatting the model");
	if (template_text == NULL || format_over_template(m, template_text, NULL, &b) != 0) {
		tl_strbuf_done(&b);
		format_fresh(m, &b);
	}
	first = tl_strbuf_take(&b);
	if (first == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory formatting the model");
		goto done;
	}
	if (tl_model_parse(first, strlen(first), "model text", back, &perr) != TL_OK) {
		st = tl_error_set(err, TL_ERR_INVALID, "the model does not format as a file that "
				  "reads back: %s", perr.text);
		goto done;
	}
	if (first_difference(m, back, what, sizeof what) == NULL) {
		*out = first;
		first = NULL;
		goto done;
	}
	if (format_over_template(m, first, back, &b) != 0 || (*out = tl_strbuf_take(&b)) == NULL ||
	    tl_model_parse(*out, strlen(*out), "model text", back, &perr) != TL_OK ||
	    first_difference(m, back, what, sizeof what) != NULL) {
		free(*out);
		*out = NULL;
		st = tl_error_set(err, TL_ERR_INVALID,
				  "the model's file text would not read back as the model (%s)", what);
	}
done:
	tl_strbuf_done(&b);
	free(first);
	free(back);
	return st;
}

static tl_status
format_model(const void *m, const char *template_text, char **out, tl_error *err)
{
	return tl_model_format(m, template_text, out, err);
}

tl_status
tl_model_save(const tl_model *m, const char *path, int overwrite, tl_error *err)
{
	tl_status st = tl_model_validate(m, err);

	if (st != TL_OK)
		return st;
	return tl_file_save_formatted(m, format_model, m->path, path, overwrite, err);
}
