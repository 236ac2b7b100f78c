/*
 * lesson_parse.c - reading a lesson file (lesson.h; the format is documented
 * in man/torsolab-lessons.7): the line loop, the directive dispatch, the
 * header's directives and the files they name, the lesson object's life
 * cycle and accessors.
 *
 * A file is read line by line.  '#' in column 1 starts a comment; '@WORD'
 * in column 1 is a directive; any other line is text: a paragraph (lines
 * run together), a list item ("- " starts one) or, when it starts with a
 * blank, a preformatted line kept as written (equations, tables).  Text
 * belongs to the part being written: the lesson's introduction, a task's
 * text (after @task) or what the task says once it is met (after @done).
 * The directives with arguments (edits, @goal, @change) are parsed in
 * lesson_directives.c, the text's fill-ins in lesson_text.c.
 */
#include "config.h"
#include "lesson_int.h"
#include "../core/datapath.h"
#include "../core/fileio.h"

#include <ctype.h>
#include <libgen.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
lesson_grow(void **p, int *cap, int n, size_t size)
{
	if (n < *cap)
		return 0;
	int nc = *cap ? 2 * *cap : 8;
	void *q = realloc(*p, (size_t)nc * size);
	if (q == NULL)
		return -1;
	*p = q;
	*cap = nc;
	return 0;
}

void
tl_lesson_free(tl_lesson *l)
{
	if (l == NULL)
		return;
	lesson_text_done(&l->intro);
	free(l->intro_claims.c);
	free(l->prep.e);
	for (int i = 0; i < l->ntasks; i++) {
		ltask *t = &l->task[i];
		free(t->title.src);
		free(t->title.ph);
		lesson_text_done(&t->body);
		lesson_text_done(&t->done);
		for (int h = 0; h < t->nhints; h++)
			lesson_text_done(&t->hints[h]);
		free(t->hints);
		free(t->setup.e);
		free(t->sol.e);
		free(t->body_claims.c);
		free(t->done_claims.c);
	}
	tl_expr_pool_done(&l->pool);
	if (l->have_pulse)
		tl_pulse_done(&l->pulse);
	free(l->pulse_a);
	free(l->pulse_spec.v);
	free(l);
}

tl_status
lesson_parse_error(lparser *p, tl_status st, const char *fmt, ...)
{
	char buf[TL_ERROR_MAX];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	return tl_error_at(p->err, st, p->file, p->line, "%s", buf);
}

/*
 * The error of a file the lesson names (directive "@model", "@seat", ...):
 * the file's own status, 66 when it is missing as for any input file.
 */
static tl_status
file_error(lparser *p, tl_status st, const char *directive, const char *why)
{
	p->file_failed = 1;
	return tl_error_at(p->err, st, p->file, p->line, "%s: %s", directive, why);
}

static tl_status
load_model(lparser *p, const char *name)
{
	tl_lesson *l = p->l;
	tl_error e2;
	tl_status st;

	if (p->have_model)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @model");
	st = tl_data_find("models", name, l->dir, l->model_path, sizeof l->model_path, &e2);
	if (st == TL_ERR_NOTFOUND && strchr(name, '/') == NULL) {
		/* a bare name may also be one of the course's own models (lessons/models/),
		 * so a lesson written anywhere can use them: @model head-on-t1 */
		char course[TL_PATH_MAX], own[TL_PATH_MAX + 8];
		tl_error e3;
		if (tl_data_kind_dir("lessons", course, sizeof course, &e3) == TL_OK &&
		    (size_t)snprintf(own, sizeof own, "%s/models", course) < sizeof own) {
			if (tl_data_find("models", name, own, l->model_path, sizeof l->model_path, &e3) ==
			    TL_OK)
				st = TL_OK;
			else {
				char why[sizeof e2.text];
				snprintf(why, sizeof why, "%s", e2.text);
				tl_error_set(&e2, TL_ERR_NOTFOUND, "%.700s; nor in the course's %.200s",
					     why, own);
			}
		}
	}
	if (st == TL_OK)
		st = tl_model_read(l->model_path, &l->model_file, &e2);
	if (st != TL_OK)
		return file_error(p, st, "@model", e2.text);
	p->have_model = 1;
	l->model_line = p->line;
	return TL_OK;
}

static tl_status
load_targets(lparser *p, const char *name, const char *base)
{
	char path[TL_PATH_MAX];
	tl_error e2;
	tl_status st = tl_data_find("targets", name, base, path, sizeof path, &e2);

	if (st == TL_OK)
		st = tl_targets_read(path, &p->l->targets, &e2);
	if (st != TL_OK)
		return file_error(p, st, "@targets", e2.text);
	p->l->have_targets = 1;
	return TL_OK;
}

static tl_status
load_seat(lparser *p, const char *name)
{
	tl_lesson *l = p->l;
	char path[TL_PATH_MAX];
	tl_error e2;
	tl_status st;

	if (l->have_seat)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @seat");
	st = tl_data_find("seats", name, l->dir, path, sizeof path, &e2);
	if (st == TL_OK)
		st = tl_seat_read(path, &l->seat, &e2);
	if (st != TL_OK)
		return file_error(p, st, "@seat", e2.text);
	l->have_seat = 1;
	l->pool.seat = &l->seat;
	return TL_OK;
}

static tl_status
load_pulse(lparser *p, const char *name)
{
	tl_lesson *l = p->l;
	char path[TL_PATH_MAX];
	tl_error e2;
	tl_status st;
	int n = TL_EXPR_PULSE_SAMPLES;

	if (l->have_pulse)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @pulse");
	st = tl_data_find("pulses", name, l->dir, path, sizeof path, &e2);
	if (st == TL_OK)
		st = tl_pulse_read(path, &l->pulse, &e2);
	if (st != TL_OK)
		return file_error(p, st, "@pulse", e2.text);
	l->have_pulse = 1;
	if (!(l->pulse.duration > 0) || !(l->pulse.delta_v > 0))
		return lesson_parse_error(p, TL_ERR_INVALID, "@pulse: '%s' has no duration or no velocity change",
			    name);
	l->pulse_a = malloc(sizeof(double) * (size_t)n);
	if (l->pulse_a == NULL)
		return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
	l->xpulse.p = &l->pulse;
	l->xpulse.n = n;
	l->xpulse.dt = l->pulse.duration / (n - 1);
	l->xpulse.a = l->pulse_a;
	l->xpulse.spec = &l->pulse_spec;
	tl_pulse_sample(&l->pulse, 0.0, l->xpulse.dt, (size_t)n, l->pulse_a);
	st = tl_crit_rise(l->pulse_a, (size_t)n, l->xpulse.dt, &l->xpulse.rise, &e2);
	if (st != TL_OK)
		return tl_error_at(p->err, st, p->file, p->line, "@pulse: its rise: %s", e2.text);
	return TL_OK;
}

/* A header directive (@summary, @objective, @model, @targets, @pulse, @seat, @excitation, @frequencies). */
static int
is_header_directive(const char *word)
{
	static const char *const header[] = { "summary", "objective", "model", "targets", "excitation",
					      "frequencies", "pulse", "seat" };

	for (size_t i = 0; i < sizeof header / sizeof header[0]; i++)
		if (strcmp(word, header[i]) == 0)
			return 1;
	return 0;
}

static tl_status
header_directive(lparser *p, const char *word, const char *rest)
{
	tl_lesson *l = p->l;

	if (p->at != W_HEADER)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "@%s belongs to the lesson's header (before its text and tasks)",
					  word);
	if (strcmp(word, "summary") == 0)
		return TL_OK;	/* one line about the lesson, for its reader: not shown */
	if (strcmp(word, "objective") == 0) {
		/* plain text: the header may come before @model, so no fill-ins */
		if (*rest == '\0')
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@objective needs its text");
		if (strchr(rest, '{') || strchr(rest, '}'))
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@objective is plain text, without fill-ins");
		if (l->nobjectives == TL_LESSON_MAX_OBJECTIVES)
			return lesson_parse_error(p, TL_ERR_RANGE, "more than %d @objective lines",
						  TL_LESSON_MAX_OBJECTIVES);
		if (strlen(rest) >= TL_OBJECTIVE_MAX)
			return lesson_parse_error(p, TL_ERR_RANGE,
						  "@objective is longer than %d bytes",
						  TL_OBJECTIVE_MAX - 1);
		snprintf(l->objective[l->nobjectives++], TL_OBJECTIVE_MAX, "%s", rest);
		return TL_OK;
	}
	if (strcmp(word, "model") == 0)
		return load_model(p, rest);
	if (strcmp(word, "targets") == 0)
		return load_targets(p, rest, l->dir);
	if (strcmp(word, "pulse") == 0)
		return load_pulse(p, rest);
	if (strcmp(word, "seat") == 0)
		return load_seat(p, rest);
	if (strcmp(word, "excitation") == 0) {
		if (strcmp(rest, "z") == 0)
			l->exc = TL_EXCITE_Z;
		else if (strcmp(rest, "x") == 0)
			l->exc = TL_EXCITE_X;
		else
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@excitation is z (vertical) or x (fore-aft), not '%s'",
						  rest);
		return TL_OK;
	}
	/* @frequencies FROM TO STEP */
	tl_frf_grid g;
	char extra;
	if (sscanf(rest, "%lf %lf %lf %c", &g.f0, &g.f1, &g.df, &extra) != 3)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "@frequencies takes FROM TO STEP in Hz, not '%s'", rest);
	int npts = tl_frf_grid_count(&g);
	if (npts < 3 || npts > TL_EXPR_MAX_GRID)
		return lesson_parse_error(p, TL_ERR_RANGE,
					  "@frequencies %s: need 0 < FROM < TO and 3 to 20000 points",
					  rest);
	l->grid = g;
	return TL_OK;
}

/* @let NAME = EXPRESSION */
static tl_status
parse_let(lparser *p, const char *rest)
{
	tl_lesson *l = p->l;
	char name[TL_NAME_MAX];
	const char *s = rest;
	size_t n = 0;
	int root;
	tl_status st;

	while ((isalnum((unsigned char)*s) || *s == '_') && n + 1 < sizeof name)
		name[n++] = *s++;
	name[n] = '\0';
	while (*s == ' ' || *s == '\t')
		s++;
	if (n == 0 || *s != '=')
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@let NAME = EXPRESSION");
	if ((st = tl_expr_parse(&l->pool, s + 1, &l->model_file, p->file, p->line, &root, &s,
				p->err)) != TL_OK ||
	    (st = lesson_expect_end(p, s, "the expression")) != TL_OK)
		return st;
	return tl_expr_define(&l->pool, name, root, &l->model_file, p->file, p->line, p->err);
}

static int
is_edit_directive(const char *word)
{
	static const char *const words[] = { "set", "lock", "unlock", "gravity", "gravity-stiffness",
					    "solve", "identify" };

	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		if (strcmp(word, words[i]) == 0)
			return 1;
	return 0;
}

/* @task TITLE: the task before it complete, a new one begun. */
static tl_status
begin_task(lparser *p, const ltask *prev, const char *rest)
{
	tl_lesson *l = p->l;
	ltask *t;

	if (prev && prev->nconds == 0)
		return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, prev->line,
				   "task '%s' has no @goal", prev->title.src);
	if (prev && prev->solution_line == 0)
		return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, prev->line,
				   "task '%s' has no @solution", prev->title.src);
	if (l->ntasks == TL_LESSON_MAX_TASKS)
		return lesson_parse_error(p, TL_ERR_RANGE, "more than %s tasks", "32");
	if (*rest == '\0')
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@task needs a title");
	t = &l->task[l->ntasks++];
	memset(t, 0, sizeof *t);
	t->line = p->line;
	p->at = W_TASK;
	return lesson_parse_fill_ins(p, rest, &t->title);
}

static int
is_task_directive(const char *word)
{
	return strcmp(word, "goal") == 0 || strcmp(word, "change") == 0 ||
	       strcmp(word, "predict") == 0 || strcmp(word, "budget") == 0 ||
	       strcmp(word, "hint") == 0 || strcmp(word, "done") == 0 ||
	       strcmp(word, "solution") == 0;
}

/* @goal, @change, @hint, @done, @solution of task t. */
static tl_status
task_directive(lparser *p, ltask *t, const char *word, const char *rest)
{
	tl_status st;

	if (strcmp(word, "goal") == 0)
		return lesson_parse_goal(p, t, rest);
	if (strcmp(word, "change") == 0)
		return lesson_parse_change(p, t, rest);
	if (strcmp(word, "predict") == 0)
		return lesson_parse_predict(p, t, rest);
	if (strcmp(word, "budget") == 0)
		return lesson_parse_budget(p, t, rest);
	if (strcmp(word, "hint") == 0) {
		text *h;
		if (*rest == '\0')
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@hint needs its text on the same line");
		if (lesson_grow((void **)&t->hints, &t->hintcap, t->nhints, sizeof *t->hints) != 0)
			return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
		h = &t->hints[t->nhints++];
		memset(h, 0, sizeof *h);
		if ((st = lesson_text_add(p, h, rest)) != TL_OK)
			return st;
		p->hint_open = h;
		return TL_OK;
	}
	if (strcmp(word, "done") == 0) {
		if (t->done.nblocks)
			return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @done in one task");
		if (*rest)
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@done takes no argument: its text follows on the next "
						  "lines");
		p->at = W_DONE;
		return TL_OK;
	}
	/* @solution */
	if (t->solution_line)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @solution in one task");
	if (*rest)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "@solution takes no argument: its edits follow on the next lines");
	t->solution_line = p->line;
	p->at = W_SOLUTION;
	return TL_OK;
}

/* A line starting with '@': "@WORD REST". */
static tl_status
directive(lparser *p, char *line)
{
	tl_lesson *l = p->l;
	char *word = line + 1, *rest;
	ltask *t = l->ntasks ? &l->task[l->ntasks - 1] : NULL;

	rest = word;
	while (*rest && !isspace((unsigned char)*rest))
		rest++;
	if (*rest)
		*rest++ = '\0';
	rest = tl_str_trim(rest);
	if (l->title[0] == '\0' && strcmp(word, "lesson") != 0)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "the first directive must be @lesson TITLE, not @%s", word);
	if (strcmp(word, "lesson") == 0) {
		if (l->title[0])
			return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @lesson");
		if (*rest == '\0')
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@lesson needs a title");
		snprintf(l->title, sizeof l->title, "%s", rest);
		return TL_OK;
	}
	if (is_header_directive(word))
		return header_directive(p, word, rest);
	if (!p->have_model)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@model must come before @%s", word);
	if (p->at == W_HEADER)
		p->at = W_INTRO;
	if (strcmp(word, "let") == 0)
		return parse_let(p, rest);
	if (strcmp(word, "vary") == 0) {
		const char *end;
		tl_status st;

		if (t != NULL)
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@vary belongs before the first @task");
		if ((st = tl_expr_add_vary(&l->pool, rest, &l->model_file, p->file, p->line,
					   &end, p->err)) != TL_OK)
			return st;
		return lesson_expect_end(p, end, "@vary PARAM from LOW to HIGH");
	}
	if (strcmp(word, "claim") == 0) {
		/* checked where the text it stands in is true (lesson_check.c) */
		switch (p->at) {
		case W_TASK: return lesson_parse_claim(p, &t->body_claims, rest);
		case W_DONE: return lesson_parse_claim(p, &t->done_claims, rest);
		case W_SOLUTION:
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@claim after @solution (a claim belongs to the text: "
						  "the task's, or its @done's)");
		default: return lesson_parse_claim(p, &l->intro_claims, rest);
		}
	}
	if (is_edit_directive(word))
		return lesson_parse_edit(p, word, rest);
	if (strcmp(word, "task") == 0)
		return begin_task(p, t, rest);
	if (is_task_directive(word)) {
		if (t == NULL)
			return lesson_parse_error(p, TL_ERR_SYNTAX,
						  "@%s belongs inside a task (after @task)", word);
		return task_directive(p, t, word, rest);
	}
	return lesson_parse_error(p, TL_ERR_SYNTAX,
		    "unknown directive @%s (see torsolab-lessons(7): lesson, summary, objective, model, "
		    "targets, pulse, seat, excitation, frequencies, let, vary, claim, set, lock, unlock, gravity, "
		    "solve, identify, task, goal, change, predict, hint, done, solution)",
		    word);
}

static tl_status
text_line(lparser *p, const char *line)
{
	tl_lesson *l = p->l;
	ltask *t = l->ntasks ? &l->task[l->ntasks - 1] : NULL;

	if (p->hint_open && line[0] != ' ' && line[0] != '\t')
		return lesson_text_add(p, p->hint_open, line);
	if (!p->have_model)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "text before @model (the header comes first: @lesson, "
			    "@model)");
	switch (p->at) {
	case W_HEADER:
		p->at = W_INTRO;
		/* fall through */
	case W_INTRO:
		return lesson_text_add(p, &l->intro, line);
	case W_TASK:
		return lesson_text_add(p, &t->body, line);
	case W_DONE:
		return lesson_text_add(p, &t->done, line);
	case W_SOLUTION:
		break;
	}
	return lesson_parse_error(p, TL_ERR_SYNTAX,
		    "text after @solution (the solution holds only edits; put what the student "
		    "should read once the task is met after @done)");
}

/* Close open paragraphs at a blank line or directive. */
static void
close_blocks(lparser *p)
{
	tl_lesson *l = p->l;

	l->intro.open = 0;
	if (l->ntasks) {
		l->task[l->ntasks - 1].body.open = 0;
		l->task[l->ntasks - 1].done.open = 0;
	}
	if (p->hint_open)
		p->hint_open->open = 0;
	p->hint_open = NULL;
}

/* Every line of buf, in order, until the first error. */
static tl_status
parse_lines(lparser *p, const char *buf, size_t len)
{
	tl_status st = TL_OK;
	size_t pos = 0;
	char *line = NULL;
	size_t linecap = 0;

	while (st == TL_OK && pos < len) {
		size_t e = pos, n;
		while (e < len && buf[e] != '\n')
			e++;
		n = e - pos;
		if (n + 1 > linecap) {
			char *q = realloc(line, n + 1);
			if (q == NULL) {
				st = tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
				break;
			}
			line = q;
			linecap = n + 1;
		}
		memcpy(line, buf + pos, n);
		line[n] = '\0';
		if (n > 0 && line[n - 1] == '\r')
			line[--n] = '\0';
		pos = e + 1;
		p->line++;
		if (memchr(line, '\0', n) != NULL || strlen(line) != n) {
			st = lesson_parse_error(p, TL_ERR_SYNTAX, "a NUL byte in the text");
			break;
		}
		if (line[0] == '#')
			continue;
		if (*tl_str_trim(line) == '\0' && (line[0] == '\0' || line[0] == ' ' || line[0] == '\t' ||
					    line[0] == '\r')) {
			close_blocks(p);
			continue;
		}
		if (line[0] == '@') {
			/* a claim stands inside the text it checks: the paragraph goes on */
			if (strncmp(line, "@claim", 6) != 0 || !isspace((unsigned char)line[6]))
				close_blocks(p);
			st = directive(p, line);
			continue;
		}
		{
			/* keep leading blanks (preformatted), drop trailing ones */
			char *e2 = line + strlen(line);
			while (e2 > line && (e2[-1] == ' ' || e2[-1] == '\t'))
				*--e2 = '\0';
		}
		st = text_line(p, line);
	}
	free(line);
	return st;
}

/* What the whole file must have: a title, a model, complete tasks. */
static tl_status
check_complete(lparser *p)
{
	tl_lesson *l = p->l;
	tl_error *err = p->err;

	if (l->title[0] == '\0')
		return tl_error_at(err, TL_ERR_SYNTAX, l->path, 1, "no @lesson TITLE line");
	if (!p->have_model)
		return tl_error_at(err, TL_ERR_SYNTAX, l->path, 1, "no @model line");
	if (l->ntasks > 0) {
		ltask *t = &l->task[l->ntasks - 1];
		if (t->nconds == 0)
			return tl_error_at(err, TL_ERR_SYNTAX, l->path, t->line, "task '%s' has no @goal",
					   t->title.src);
		else if (t->solution_line == 0)
			return tl_error_at(err, TL_ERR_SYNTAX, l->path, t->line,
					   "task '%s' has no @solution", t->title.src);
	}
	for (int i = 0; i < l->ntasks; i++)
		if (l->task[i].sol.n == 0)
			return tl_error_at(err, TL_ERR_SYNTAX, l->path, l->task[i].solution_line,
					   "task '%s': @solution has no edits", l->task[i].title.src);
	return TL_OK;
}

/*
 * What follows from the whole file: the model's own targets when the lesson
 * names none, and the
 * lesson's model and seat with its edits applied.
 */
static tl_status
finish_lesson(lparser *p)
{
	tl_lesson *l = p->l;
	tl_error *err = p->err;
	tl_lesson_run *run;
	tl_status st;

	if (!l->have_targets && l->model_file.targets[0]) {
		char mdir[TL_PATH_MAX];
		snprintf(mdir, sizeof mdir, "%s", l->model_path);
		p->line = l->model_line;
		if ((st = load_targets(p, l->model_file.targets, dirname(mdir))) != TL_OK)
			return st;
	}
	l->model0 = l->model_file;
	l->seat0 = l->seat;
	/* a run is five expression states of about 1 MB each: only for edits to apply */
	if (l->prep.n == 0)
		return TL_OK;
	if ((st = tl_lesson_run_alloc(l, &run, err)) != TL_OK)
		return st;
	st = lesson_apply_edits(run, &l->prep, &l->model0, TL_GRAVITY_MODEL, err);
	l->seat0 = run->seat;
	tl_lesson_run_free(run);
	return st;
}

tl_status
tl_lesson_parse(const char *buf, size_t len, const char *filename, const char *dir,
		tl_lesson **out, tl_error *err)
{
	tl_lesson *l;
	lparser p;
	tl_status st;

	*out = NULL;
	l = calloc(1, sizeof *l);
	if (l == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	snprintf(l->path, sizeof l->path, "%s", filename);
	snprintf(l->dir, sizeof l->dir, "%s", dir && *dir ? dir : ".");
	l->exc = TL_EXCITE_Z;
	l->grid.f0 = TL_FRF_DEFAULT_F0;
	l->grid.f1 = TL_FRF_DEFAULT_F1;
	l->grid.df = TL_FRF_DEFAULT_DF;
	tl_expr_pool_init(&l->pool);
	memset(&p, 0, sizeof p);
	p.l = l;
	p.file = l->path;
	p.err = err;
	p.at = W_HEADER;

	st = parse_lines(&p, buf, len);
	if (st == TL_OK)
		st = check_complete(&p);
	if (st == TL_OK)
		st = finish_lesson(&p);
	if (st != TL_OK) {
		tl_lesson_free(l);
		/*
		 * A name the lesson uses that does not exist (a function, a joint,
		 * a key) is an error of the lesson's content, exit 65 in
		 * torsolab-lessons(7); "not found" (66) is for files: the lesson
		 * itself, or one it names.
		 */
		if (st == TL_ERR_NOTFOUND && !p.file_failed) {
			st = TL_ERR_INVALID;
			if (err)
				err->status = st;
		}
		return st;
	}
	*out = l;
	return TL_OK;
}

tl_status
tl_lesson_read(const char *path, tl_lesson **out, tl_error *err)
{
	char *buf, dir[TL_PATH_MAX];
	size_t len;
	tl_status st;

	*out = NULL;
	st = tl_file_read(path, &buf, &len, err);
	if (st != TL_OK)
		return st;
	if (len > TL_LESSON_MAX_BYTES) {
		free(buf);
		return tl_error_set(err, TL_ERR_RANGE, "%s: larger than %u bytes", path,
				    TL_LESSON_MAX_BYTES);
	}
	snprintf(dir, sizeof dir, "%s", path);
	st = tl_lesson_parse(buf, len, path, dirname(dir), out, err);
	free(buf);
	return st;
}

/* ------------------------------------------------------------------ */
/* Accessors                                                           */
/* ------------------------------------------------------------------ */

const char *tl_lesson_title(const tl_lesson *l) { return l->title; }
const char *tl_lesson_path(const tl_lesson *l) { return l->path; }
const char *tl_lesson_model_path(const tl_lesson *l) { return l->model_path; }
int tl_lesson_ntasks(const tl_lesson *l) { return l->ntasks; }
int tl_lesson_nobjectives(const tl_lesson *l) { return l->nobjectives; }

const char *
tl_lesson_objective(const tl_lesson *l, int i)
{
	return i >= 0 && i < l->nobjectives ? l->objective[i] : NULL;
}

int
tl_lesson_task_nhints(const tl_lesson *l, int task)
{
	return task >= 0 && task < l->ntasks ? l->task[task].nhints : 0;
}

const char *
tl_lesson_task_change(const tl_lesson *l, int task)
{
	return task >= 0 && task < l->ntasks && l->task[task].has_change ? l->task[task].change_src
									 : "";
}

void
tl_lesson_start_model(const tl_lesson *l, tl_model *m)
{
	*m = l->model0;
}

const tl_targets *
tl_lesson_targets(const tl_lesson *l)
{
	return l->have_targets ? &l->targets : NULL;
}

tl_excitation
tl_lesson_excitation(const tl_lesson *l)
{
	return l->exc;
}

void
tl_lesson_grid(const tl_lesson *l, tl_frf_grid *grid)
{
	*grid = l->grid;
}

const tl_pulse *
tl_lesson_pulse(const tl_lesson *l)
{
	return l->have_pulse ? &l->pulse : NULL;
}
