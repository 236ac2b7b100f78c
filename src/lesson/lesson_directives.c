/*
 * lesson_directives.c - the directives that take expressions and parameter
 * names (lesson_int.h): the edits (@set, @lock, @unlock, @gravity,
 * @gravity-stiffness, @solve, @identify), a task's @goal and its @change rule.
 *
 * Edits act where they stand: before the first task they prepare the
 * lesson's model, inside a task before @solution they prepare that task,
 * after @solution they are its reference solution (current_edits).  A
 * parameter is named JOINT.KEY, SEGMENT.KEY, gravity, or, with a @seat,
 * seat.KEY and seat.SECTION.KEY; @change's list may use * for a name or key.
 */
#include "config.h"
#include "lesson_int.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* NAME[.KEY] or seat[.SECTION].KEY at *s (a parameter reference), advancing *s. */
static tl_status
parse_param_ref(lparser *p, const char **s, ptarget *t)
{
	char name[TL_NAME_MAX] = "", key[TL_NAME_MAX] = "", key2[TL_NAME_MAX] = "";
	size_t n = 0;
	const char *q = *s;
	const tl_model *m = &p->l->model_file;

	memset(t, 0, sizeof *t);
	while (*q == ' ' || *q == '\t')
		q++;
	while ((isalnum((unsigned char)*q) || *q == '_') && n + 1 < sizeof name)
		name[n++] = *q++;
	name[n] = '\0';
	if (n == 0)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "expected a parameter (JOINT.KEY, SEGMENT.KEY, gravity or "
			    "seat.SECTION.KEY)");
	if (*q == '.') {
		n = 0;
		q++;
		while ((isalnum((unsigned char)*q) || *q == '_') && n + 1 < sizeof key)
			key[n++] = *q++;
		key[n] = '\0';
	}
	if (strcmp(name, "seat") == 0 && p->l->have_seat && tl_model_find_joint(m, name) < 0 &&
	    tl_model_find_segment(m, name) < 0) {
		char sec[TL_NAME_MAX] = "";
		if (*q == '.') {
			n = 0;
			q++;
			while ((isalnum((unsigned char)*q) || *q == '_') && n + 1 < sizeof key2)
				key2[n++] = *q++;
			key2[n] = '\0';
			snprintf(sec, sizeof sec, "%s", key);
			snprintf(key, sizeof key, "%s", key2);
		}
		switch (tl_expr_find_seat_param(&p->l->seat, sec, key, &t->seg, &t->p)) {
		case -1:
			return lesson_parse_error(p, TL_ERR_NOTFOUND, "the seat has no section or zone '%s'", sec);
		case -2:
			return lesson_parse_error(p, TL_ERR_NOTFOUND, "the seat's [%s] has no numeric key '%s'",
				    sec[0] ? sec : "seat", key);
		}
		t->seat = 1;
		*s = q;
		return TL_OK;
	}
	switch (tl_expr_find_param(m, name, key, &t->seg, &t->p)) {
	case -1:
		if (key[0] == '\0')
			return lesson_parse_error(p, TL_ERR_NOTFOUND,
				    "'%s' is not a parameter (write JOINT.KEY, SEGMENT.KEY or gravity)",
				    name);
		return lesson_parse_error(p, TL_ERR_NOTFOUND, "no joint or segment '%s' in the model", name);
	case -2:
		return tl_error_at(p->err, TL_ERR_NOTFOUND, p->file, p->line,
				   "'%s.%s': '%s' is not a numeric key of a segment", name, key, key);
	}
	*s = q;
	return TL_OK;
}

tl_status
lesson_expect_end(lparser *p, const char *s, const char *what)
{
	while (*s == ' ' || *s == '\t')
		s++;
	if (*s == '\0')
		return TL_OK;
	return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, p->line, "unexpected '%.20s' after %s",
			   s, what);
}

static edits *
current_edits(lparser *p)
{
	ltask *t;

	if (p->l->ntasks == 0)
		return &p->l->prep;
	t = &p->l->task[p->l->ntasks - 1];
	return p->at == W_SOLUTION ? &t->sol : &t->setup;
}

static tl_status
add_edit(lparser *p, const edit *e)
{
	edits *es = current_edits(p);

	if (lesson_grow((void **)&es->e, &es->cap, es->n, sizeof *es->e) != 0)
		return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
	es->e[es->n++] = *e;
	return TL_OK;
}

static int
word_at(const char *s, const char *w)
{
	size_t n = strlen(w);

	return strncmp(s, w, n) == 0 && !(isalnum((unsigned char)s[n]) || s[n] == '_');
}

tl_status
lesson_parse_edit(lparser *p, const char *word, const char *rest)
{
	edit e;
	const char *s = rest;
	tl_status st;

	memset(&e, 0, sizeof e);
	e.line = p->line;
	e.root = e.rhs = -1;
	if (strcmp(word, "set") == 0) {
		e.kind = E_SET;
		if ((st = parse_param_ref(p, &s, &e.t)) != TL_OK)
			return st;
		while (*s == ' ' || *s == '\t')
			s++;
		if (*s != '=')
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@set needs '= VALUE' after the parameter");
		if ((st = tl_expr_parse(&p->l->pool, s + 1, &p->l->model_file, p->file, p->line,
					&e.root, &s, p->err)) != TL_OK ||
		    (st = lesson_expect_end(p, s, "the value")) != TL_OK)
			return st;
		return add_edit(p, &e);
	}
	if (strcmp(word, "lock") == 0 || strcmp(word, "unlock") == 0) {
		char buf[512], *tok, *save;
		snprintf(buf, sizeof buf, "%s", rest);
		e.kind = word[0] == 'l' ? E_LOCK : E_UNLOCK;
		if ((tok = strtok_r(buf, ", \t", &save)) == NULL)
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@%s needs a list of joints", word);
		for (; tok; tok = strtok_r(NULL, ", \t", &save)) {
			e.seg = tl_model_find_joint(&p->l->model_file, tok);
			if (e.seg < 0)
				return lesson_parse_error(p, TL_ERR_NOTFOUND, "no joint '%s' in the model", tok);
			if ((st = add_edit(p, &e)) != TL_OK)
				return st;
		}
		return TL_OK;
	}
	if (strcmp(word, "identify") == 0) {
		char buf[512], *tok, *save;
		e.kind = E_IDENTIFY;
		snprintf(buf, sizeof buf, "%s", rest);
		if ((tok = strtok_r(buf, ", \t", &save)) == NULL)
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@identify needs the list of joints to fit");
		for (; tok; tok = strtok_r(NULL, ", \t", &save)) {
			if (tl_model_find_joint(&p->l->model_file, tok) < 0)
				return lesson_parse_error(p, TL_ERR_NOTFOUND, "@identify: no joint '%s' in the model", tok);
			if (e.nfree == TL_MAX_SEGMENTS)
				return lesson_parse_error(p, TL_ERR_RANGE, "@identify: too many joints");
			snprintf(e.free[e.nfree++], TL_NAME_MAX, "%s", tok);
		}
		return add_edit(p, &e);
	}
	if (strcmp(word, "gravity") == 0) {
		e.kind = E_GRAVITY;
		if (strcmp(rest, "on") == 0)
			e.value = TL_STANDARD_GRAVITY;
		else if (strcmp(rest, "off") == 0)
			e.value = 0.0;
		else
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@gravity takes on or off, not '%s'", rest);
		return add_edit(p, &e);
	}
	if (strcmp(word, "gravity-stiffness") == 0) {
		/* the linearisation: gravity's geometric stiffness in or out */
		e.kind = E_GRAVITY_STIFFNESS;
		if (strcmp(rest, "on") == 0 || strcmp(rest, "off") == 0)
			e.value = strcmp(rest, "on") == 0;
		else
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@gravity-stiffness takes on or off, not '%s'",
				    rest);
		return add_edit(p, &e);
	}
	/* solve P so that EXPR = EXPR */
	e.kind = E_SOLVE;
	if ((st = parse_param_ref(p, &s, &e.t)) != TL_OK)
		return st;
	if (e.t.p->type != TL_PT_REAL)
		return lesson_parse_error(p, TL_ERR_INVALID, "@solve needs a numeric parameter, not the yes/no '%s'",
			    e.t.p->key);
	while (*s == ' ' || *s == '\t')
		s++;
	if (!word_at(s, "so"))
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@solve PARAM so that EXPR = EXPR: expected 'so that'");
	s += 2;
	while (*s == ' ' || *s == '\t')
		s++;
	if (!word_at(s, "that"))
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@solve PARAM so that EXPR = EXPR: expected 'that'");
	s += 4;
	if ((st = tl_expr_parse(&p->l->pool, s, &p->l->model_file, p->file, p->line, &e.root, &s,
				p->err)) != TL_OK)
		return st;
	if (*s != '=' || s[1] == '=')
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@solve: expected '=' between the two sides");
	if ((st = tl_expr_parse(&p->l->pool, s + 1, &p->l->model_file, p->file, p->line, &e.rhs,
				&s, p->err)) != TL_OK ||
	    (st = lesson_expect_end(p, s, "the equation")) != TL_OK)
		return st;
	return add_edit(p, &e);
}

/*
 * One condition at *s: EXPR OP EXPR [within TOL[%]] (what: the directive,
 * for errors), advancing *s past it.
 */
static tl_status
parse_cond(lparser *p, const char **sp, cond *c, const char *what)
{
	const char *s = *sp, *l0;
	size_t n;
	tl_status st;

	memset(c, 0, sizeof *c);
	c->line = p->line;
	c->tol = -1;
	while (*s == ' ' || *s == '\t')
		s++;
	l0 = s;
	if ((st = tl_expr_parse(&p->l->pool, s, &p->l->model_file, p->file, p->line, &c->lhs, &s,
				p->err)) != TL_OK)
		return st;
	n = (size_t)(s - l0);
	while (n > 0 && (l0[n - 1] == ' ' || l0[n - 1] == '\t'))
		n--;
	if (n >= sizeof c->src)
		n = sizeof c->src - 1;
	memcpy(c->src, l0, n);
	c->src[n] = '\0';
	if (s[0] == '<' && s[1] == '=') {
		c->op = OP_LE;
		s += 2;
	} else if (s[0] == '>' && s[1] == '=') {
		c->op = OP_GE;
		s += 2;
	} else if (s[0] == '=' && s[1] == '=') {
		c->op = OP_EQ;
		s += 2;
	} else if (s[0] == '<' || s[0] == '>' || s[0] == '=') {
		c->op = s[0] == '<' ? OP_LT : s[0] == '>' ? OP_GT : OP_EQ;
		s++;
	} else {
		return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, p->line,
				   "%s: expected =, <, >, <= or >= after '%s'", what, c->src);
	}
	if ((st = tl_expr_parse(&p->l->pool, s, &p->l->model_file, p->file, p->line, &c->rhs, &s,
				p->err)) != TL_OK)
		return st;
	if (word_at(s, "within")) {
		const char *tol = s + 6;
		if (c->op != OP_EQ)
			return lesson_parse_error(p, TL_ERR_SYNTAX, "%s: 'within' goes with '=' only", what);
		while (*tol == ' ' || *tol == '\t')
			tol++;
		if (*tol == '-')
			return lesson_parse_error(p, TL_ERR_INVALID,
						  "%s: 'within %.16s': a tolerance is a size, 0 or more",
						  what, tol);
		if ((st = tl_expr_parse(&p->l->pool, s + 6, &p->l->model_file, p->file, p->line,
					&c->tol, &s, p->err)) != TL_OK)
			return st;
		if (*s == '%') {
			c->relative = 1;
			s++;
			while (*s == ' ' || *s == '\t')
				s++;
		}
	} else if (c->op == OP_EQ) {
		return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, p->line,
				   "%s: '%s = ...' needs a tolerance: '= VALUE within TOL' "
				   "or 'within TOL%%'",
				   what, c->src);
	}
	*sp = s;
	return TL_OK;
}

tl_status
lesson_parse_goal(lparser *p, ltask *t, const char *rest)
{
	const char *s = rest;
	tl_status st;

	for (;;) {
		cond c;
		if (t->nconds == TL_MAX_CONDS)
			return lesson_parse_error(p, TL_ERR_RANGE, "more than %s conditions in one task", "16");
		if ((st = parse_cond(p, &s, &c, "@goal")) != TL_OK)
			return st;
		t->conds[t->nconds++] = c;
		if (*s == '\0')
			return TL_OK;
		if (!word_at(s, "and"))
			return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, p->line,
					   "@goal: expected 'and' or the end of the line, found '%.16s'",
					   s);
		s += 3;
	}
}

tl_status
lesson_parse_claim(lparser *p, claims *cs, const char *rest)
{
	const char *s = rest;
	tl_status st;

	for (;;) {
		cond c;
		if ((st = parse_cond(p, &s, &c, "@claim")) != TL_OK)
			return st;
		if (lesson_grow((void **)&cs->c, &cs->cap, cs->n, sizeof *cs->c) != 0)
			return tl_error_set(p->err, TL_ERR_NOMEM, "out of memory");
		cs->c[cs->n++] = c;
		if (*s == '\0')
			return TL_OK;
		if (!word_at(s, "and"))
			return tl_error_at(p->err, TL_ERR_SYNTAX, p->file, p->line,
					   "@claim: expected 'and' or the end of the line, found '%.16s'",
					   s);
		s += 3;
	}
}

/* A word of letters, digits, '_' or '-' at *s into buf: its length (0: none). */
static size_t
choice_word(const char **s, char *buf, size_t size)
{
	size_t n = 0;
	const char *q = *s;

	while (*q == ' ' || *q == '\t')
		q++;
	while ((isalnum((unsigned char)*q) || *q == '_' || *q == '-') && n + 1 < size)
		buf[n++] = *q++;
	buf[n] = '\0';
	while (*q == ' ' || *q == '\t')
		q++;
	*s = q;
	return n;
}

tl_status
lesson_parse_predict(lparser *p, ltask *t, const char *rest)
{
	predict *pr = &t->pred;
	const char *s = rest, *q;
	char w[TL_CHOICE_MAX];
	tl_status st;
	static const char usage[] =
		"@predict \"QUESTION\" A|B: A if CONDITION, or @predict \"QUESTION\" number: EXPR "
		"within TOL[%]";

	if (p->at != W_TASK)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "@predict belongs in a task's text (before @done and @solution)");
	if (pr->kind != P_NONE)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @predict in one task");
	memset(pr, 0, sizeof *pr);
	pr->line = p->line;
	if (*s != '"' || (q = strchr(s + 1, '"')) == NULL || q == s + 1)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "%s: the question goes in double quotes",
					  usage);
	if ((size_t)(q - s - 1) >= sizeof pr->question)
		return lesson_parse_error(p, TL_ERR_RANGE, "@predict: the question is longer than %d bytes",
					  TL_QUESTION_MAX - 1);
	memcpy(pr->question, s + 1, (size_t)(q - s - 1));
	s = q + 1;
	if (choice_word(&s, w, sizeof w) == 0)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "%s", usage);
	if (strcmp(w, "number") == 0 && *s == ':') {
		pr->kind = P_NUMBER;
		s++;
		if ((st = tl_expr_parse(&p->l->pool, s, &p->l->model_file, p->file, p->line,
					&pr->value, &s, p->err)) != TL_OK)
			return st;
		if (!word_at(s, "within"))
			return lesson_parse_error(p, TL_ERR_SYNTAX, "@predict number: EXPR needs 'within TOL'");
		if ((st = tl_expr_parse(&p->l->pool, s + 6, &p->l->model_file, p->file, p->line,
					&pr->tol, &s, p->err)) != TL_OK)
			return st;
		if (*s == '%') {
			pr->relative = 1;
			s++;
		}
		return lesson_expect_end(p, s, "@predict's tolerance");
	}
	pr->kind = P_CHOICE;
	snprintf(pr->choice[0], sizeof pr->choice[0], "%s", w);
	if (*s != '|' || (s++, choice_word(&s, pr->choice[1], sizeof pr->choice[1])) == 0 ||
	    *s != ':')
		return lesson_parse_error(p, TL_ERR_SYNTAX, "%s", usage);
	if (strcasecmp(pr->choice[0], pr->choice[1]) == 0)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@predict: the two answers are the same");
	s++;
	if (choice_word(&s, w, sizeof w) == 0 || !word_at(s, "if"))
		return lesson_parse_error(p, TL_ERR_SYNTAX, "%s", usage);
	if (strcmp(w, pr->choice[0]) == 0)
		pr->answer = 0;
	else if (strcmp(w, pr->choice[1]) == 0)
		pr->answer = 1;
	else
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@predict: the answer '%s' is neither %s nor %s",
					  w, pr->choice[0], pr->choice[1]);
	s += 2;
	if ((st = parse_cond(p, &s, &pr->when, "@predict")) != TL_OK)
		return st;
	return lesson_expect_end(p, s, "@predict's condition");
}

tl_status
lesson_parse_change(lparser *p, ltask *t, const char *rest)
{
	char buf[512], *tok, *save;
	const tl_model *m = &p->l->model_file;

	if (t->has_change)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @change in one task (list them on one line)");
	t->has_change = 1;
	snprintf(t->change_src, sizeof t->change_src, "%s", rest);
	snprintf(buf, sizeof buf, "%s", rest);
	if ((tok = strtok_r(buf, ", \t", &save)) == NULL)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "@change needs a list of parameters");
	for (; tok; tok = strtok_r(NULL, ", \t", &save)) {
		pattern pt;
		char *dot = strrchr(tok, '.');
		if (t->npat == TL_MAX_PATTERNS)
			return lesson_parse_error(p, TL_ERR_RANGE, "@change: more than %s parameters", "32");
		memset(&pt, 0, sizeof pt);
		if (strncmp(tok, "seat.", 5) == 0 && p->l->have_seat) {
			char *sp = tok + 5, *d2 = strrchr(sp, '.');
			int zone;
			const tl_param *q;
			pt.seat = 1;
			if (d2) {
				*d2 = '\0';
				snprintf(pt.name, sizeof pt.name, "%s", sp);
				snprintf(pt.key, sizeof pt.key, "%s", d2 + 1);
			} else {
				snprintf(pt.key, sizeof pt.key, "%s", sp);
				snprintf(pt.name, sizeof pt.name, "%s", strcmp(sp, "*") == 0 ? "*" : "");
			}
			if (strcmp(pt.name, "*") != 0 && strcmp(pt.key, "*") != 0 &&
			    tl_expr_find_seat_param(&p->l->seat, pt.name, pt.key, &zone, &q) != 0)
				return lesson_parse_error(p, TL_ERR_NOTFOUND, "@change: the seat has no parameter '%s%s%s'",
					    pt.name, pt.name[0] ? "." : "", pt.key);
			t->pat[t->npat++] = pt;
			continue;
		}
		if (dot == NULL) {
			if (strcmp(tok, "gravity") != 0)
				return lesson_parse_error(p, TL_ERR_SYNTAX,
					    "@change: '%s' is not JOINT.KEY, SEGMENT.KEY (either may be "
					    "*) or gravity",
					    tok);
			snprintf(pt.name, sizeof pt.name, "gravity");
		} else {
			*dot = '\0';
			if (snprintf(pt.name, sizeof pt.name, "%s", tok) >= (int)sizeof pt.name ||
			    snprintf(pt.key, sizeof pt.key, "%s", dot + 1) >= (int)sizeof pt.key)
				return lesson_parse_error(p, TL_ERR_SYNTAX, "@change: '%s' is too long", tok);
			if (strcmp(pt.name, "*") != 0 && tl_model_find_joint(m, pt.name) < 0 &&
			    tl_model_find_segment(m, pt.name) < 0)
				return lesson_parse_error(p, TL_ERR_NOTFOUND, "@change: no joint or segment '%s'",
					    pt.name);
			if (strcmp(pt.key, "*") != 0) {
				const tl_param *q = tl_params_find(tl_segment_params, tl_segment_nparams,
								   pt.key);
				if (q == NULL || (q->type != TL_PT_REAL && q->type != TL_PT_BOOL))
					return lesson_parse_error(p, TL_ERR_NOTFOUND,
						    "@change: '%s' is not a numeric key of a segment",
						    pt.key);
			}
		}
		t->pat[t->npat++] = pt;
	}
	return TL_OK;
}

/* @budget N: the edits task t allows before its goals no longer count (1 to 99). */
tl_status
lesson_parse_budget(lparser *p, ltask *t, const char *rest)
{
	char *end;
	long n;

	if (t->budget)
		return lesson_parse_error(p, TL_ERR_SYNTAX, "a second @budget in one task");
	if (p->at != W_TASK)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "@budget belongs in a task's text (before @done and "
					  "@solution)");
	errno = 0;
	n = strtol(rest, &end, 10);
	while (*end == ' ' || *end == '\t')
		end++;
	if (end == rest || *end != '\0' || errno || n < 1 || n > 99)
		return lesson_parse_error(p, TL_ERR_SYNTAX,
					  "@budget N: a whole number of edits from 1 to 99, not "
					  "'%.40s'", rest);
	t->budget = (int)n;
	t->budget_line = p->line;
	return TL_OK;
}
