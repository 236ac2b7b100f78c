/*
 * lesson_run.c - a lesson being worked through (lesson.h, lesson_int.h):
 * the run's states (the current one, the task's start, the lesson's origin,
 * scratch states for edits and what-ifs), beginning a task, applying edits
 * (@set, @lock, ...; @solve and @identify are in lesson_solve.c), the task's
 * change rule (@change) and the live check of its goals, with feedback
 * printed to enough digits that the numbers shown give the same verdict.
 */
#include "config.h"
#include "lesson_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Two parameter values differ when |a - b| > this * max(|a|, |b|) + TL_CHANGE_ABS. */
#define TL_CHANGE_REL 1e-9
#define TL_CHANGE_ABS 1e-12

double
lesson_param_get(const ptarget *t, const tl_model *m, const tl_seat *seat)
{
	return t->seat ? tl_expr_seat_value(seat, t->seg, t->p) : tl_expr_param_value(m, t->seg, t->p);
}

void
lesson_param_set(const ptarget *t, tl_model *m, tl_seat *seat, double v)
{
	if (t->seat)
		tl_expr_seat_set(seat, t->seg, t->p, v);
	else
		tl_expr_param_set(m, t->seg, t->p, v);
}

void
lesson_param_name(const ptarget *t, const tl_model *m, const tl_seat *seat, char *buf, size_t size)
{
	if (t->seat)
		tl_expr_seat_param_name(seat, t->seg, t->p, buf, size);
	else
		tl_expr_param_name(m, t->seg, t->p, buf, size);
}

/* The section a seat parameter belongs to ("" for [seat]), or its zone's name. */
static const char *
seat_section(const tl_seat *seat, int zone, const tl_param *p)
{
	if (zone >= 0)
		return seat->zone[zone].name;
	for (size_t i = 1; i + 1 < tl_seat_nsections; i++) {
		const tl_seat_section *ss = &tl_seat_sections[i];
		if (p >= ss->table && p < ss->table + *ss->n)
			return ss->type;
	}
	return "";
}

static int
pattern_allows(const pattern *pt, const tl_model *m, int seg, const tl_param *p)
{
	if (pt->seat)
		return 0;
	if (seg < 0)
		return strcmp(pt->name, "gravity") == 0;
	if (strcmp(pt->name, "gravity") == 0)
		return 0;
	if (strcmp(pt->key, "*") != 0 && strcmp(pt->key, p->key) != 0)
		return 0;
	return strcmp(pt->name, "*") == 0 || strcmp(pt->name, m->seg[seg].joint) == 0 ||
	       strcmp(pt->name, m->seg[seg].name) == 0;
}

int
lesson_task_allows(const ltask *t, const tl_model *m, int seg, const tl_param *p)
{
	if (!t->has_change)
		return 1;
	for (int i = 0; i < t->npat; i++)
		if (pattern_allows(&t->pat[i], m, seg, p))
			return 1;
	return 0;
}

/* Does task t allow the seat parameter (zone, p) of seat to change? */
static int
task_allows_seat(const ltask *t, const tl_seat *seat, int zone, const tl_param *p)
{
	const char *sec = seat_section(seat, zone, p);

	if (!t->has_change)
		return 1;
	for (int i = 0; i < t->npat; i++) {
		const pattern *pt = &t->pat[i];
		if (!pt->seat)
			continue;
		if (strcmp(pt->key, "*") != 0 && strcmp(pt->key, p->key) != 0)
			continue;
		if (strcmp(pt->name, "*") == 0 || strcmp(pt->name, sec) == 0)
			return 1;
	}
	return 0;
}

int
tl_lesson_task_allows_seat(const tl_lesson *l, int task, int zone, const tl_param *p)
{
	if (task < 0 || task >= l->ntasks || !l->have_seat)
		return 1;
	return task_allows_seat(&l->task[task], &l->seat0, zone, p);
}

int
tl_lesson_task_allows(const tl_lesson *l, int task, int seg, const tl_param *p)
{
	if (task < 0 || task >= l->ntasks)
		return 1;
	return lesson_task_allows(&l->task[task], &l->model0, seg, p);
}

/* ------------------------------------------------------------------ */
/* Runs                                                                */
/* ------------------------------------------------------------------ */

tl_status
tl_lesson_run_alloc(const tl_lesson *l, tl_lesson_run **out, tl_error *err)
{
	tl_lesson_run *r = calloc(1, sizeof *r);
	tl_status st;

	*out = NULL;
	if (r == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	r->l = l;
	r->task = -1;
	if ((st = tl_expr_state_alloc(&l->grid, l->exc, &r->cur, err)) != TL_OK ||
	    (st = tl_expr_state_alloc(&l->grid, l->exc, &r->base, err)) != TL_OK ||
	    (st = tl_expr_state_alloc(&l->grid, l->exc, &r->scratch, err)) != TL_OK ||
	    (st = tl_expr_state_alloc(&l->grid, l->exc, &r->alt, err)) != TL_OK ||
	    (st = tl_expr_state_alloc(&l->grid, l->exc, &r->origin, err)) != TL_OK) {
		tl_lesson_run_free(r);
		return st;
	}
	r->seat = l->seat0;
	tl_expr_state_seat(r->cur, l->have_seat ? &r->seat : NULL);
	tl_expr_state_seat(r->base, l->have_seat ? &r->seat : NULL);
	tl_expr_state_seat(r->scratch, l->have_seat ? &r->seat : NULL);
	tl_expr_state_set(r->cur, &l->model0, TL_GRAVITY_MODEL);
	tl_expr_state_copy(r->base, r->cur);
	tl_expr_state_copy(r->origin, r->cur);
	*out = r;
	return TL_OK;
}

void
tl_lesson_run_free(tl_lesson_run *run)
{
	if (run == NULL)
		return;
	tl_expr_state_free(run->cur);
	tl_expr_state_free(run->base);
	tl_expr_state_free(run->scratch);
	tl_expr_state_free(run->alt);
	tl_expr_state_free(run->origin);
	free(run);
}

tl_expr_ctx
lesson_expr_ctx(const tl_lesson_run *run, tl_expr_state *cur, int with_base)
{
	tl_expr_ctx c;

	c.pool = &run->l->pool;
	c.cur = cur;
	c.base = with_base ? run->base : NULL;
	c.alt = run->alt;
	c.origin = run->origin;
	c.targets = run->l->have_targets ? &run->l->targets : NULL;
	c.pulse = run->l->have_pulse ? &run->l->xpulse : NULL;
	return c;
}

/* State st becomes model m with the run's working seat. */
tl_status
lesson_set_state(tl_lesson_run *run, tl_expr_state *st, const tl_model *m, tl_gravity_mode g)
{
	if (run->l->have_seat)
		tl_expr_state_seat(st, &run->seat);
	return tl_expr_state_set(st, m, g);
}

static double effective_gravity(const tl_expr_state *s);
static int first_change(const ltask *t, const tl_model *b, double gb, const tl_seat *sb,
			const tl_model *c, double gc, const tl_seat *sc, tl_task_result *res);
static int forbidden_change(const tl_lesson *l, const ltask *t, const tl_expr_state *base,
			    const tl_expr_state *cur, tl_task_result *res);

/*
 * The live state; an update that changes a value counts as an edit of the
 * current task (@budget), one back at the task's start resets the count
 * (undoing to the start is starting again).
 */
tl_status
tl_lesson_update(tl_lesson_run *run, const tl_model *m, tl_gravity_mode g)
{
	static const ltask nothing = { .has_change = 1 };   /* a rule that allows no change */
	tl_task_result res;
	int edited = 0;
	tl_status st;

	/* what the update changes: the live state's values against the new ones
	 * (the seat: tl_lesson_set_seat has put the new one in run->seat) */
	if (run->task >= 0) {
		memset(&res, 0, sizeof res);
		edited = first_change(&nothing, &run->cur->model, effective_gravity(run->cur),
				      run->cur->have_seat ? &run->cur->seat : NULL, m,
				      tl_linear_gravity(m, g), run->l->have_seat ? &run->seat : NULL,
				      &res);
	}
	st = lesson_set_state(run, run->cur, m, g);
	if (run->task >= 0) {
		memset(&res, 0, sizeof res);
		if (!forbidden_change(run->l, &nothing, run->base, run->cur, &res))
			run->edits[run->task] = 0;
		else if (edited)
			run->edits[run->task]++;
	}
	return st;
}

const tl_seat *
tl_lesson_seat(const tl_lesson_run *run)
{
	return run->l->have_seat ? &run->seat : NULL;
}

void
tl_lesson_set_seat(tl_lesson_run *run, const tl_seat *seat)
{
	if (run->l->have_seat && seat != NULL)
		run->seat = *seat;
}

int
tl_lesson_current_task(const tl_lesson_run *run)
{
	return run->task;
}

tl_status
tl_lesson_begin_task(tl_lesson_run *run, int t, tl_model *m, tl_gravity_mode g, tl_error *err)
{
	tl_status st;

	if (t < 0 || t >= run->l->ntasks)
		return tl_error_set(err, TL_ERR_RANGE, "no task %d (the lesson has %d)", t + 1,
				    run->l->ntasks);
	run->task = t;
	lesson_set_state(run, run->base, m, g);
	st = lesson_apply_edits(run, &run->l->task[t].setup, m, g, err);
	if (st != TL_OK)
		return st;
	lesson_set_state(run, run->base, m, g);
	tl_expr_state_copy(run->cur, run->base);
	run->tries[t] = 0;
	run->edits[t] = 0;
	run->predicted[t] = 0;
	return TL_OK;
}

tl_status
lesson_apply_edits(tl_lesson_run *run, const edits *es, tl_model *m, tl_gravity_mode g,
		   tl_error *err)
{
	const tl_lesson *l = run->l;
	tl_status st;

	for (int i = 0; i < es->n; i++) {
		const edit *e = &es->e[i];
		switch (e->kind) {
		case E_LOCK:
		case E_UNLOCK:
			m->seg[e->seg].locked = e->kind == E_LOCK;
			break;
		case E_GRAVITY:
			m->gravity = e->value;
			break;
		case E_GRAVITY_STIFFNESS:
			m->gravity_stiffness = e->value != 0.0;
			break;
		case E_SET: {
			double v;
			tl_error e2;
			tl_expr_ctx c = lesson_expr_ctx(run, run->scratch, 1);
			char pname[2 * TL_NAME_MAX];
			lesson_set_state(run, run->scratch, m, g);
			if ((st = tl_expr_eval(&c, e->root, &v, &e2)) != TL_OK)
				return tl_error_at(err, st, l->path, e->line, "@set: %s", e2.text);
			lesson_param_name(&e->t, m, &run->seat, pname, sizeof pname);
			if (e->t.p->type == TL_PT_REAL && tl_param_check(e->t.p, v, &e2) != TL_OK)
				return tl_error_at(err, TL_ERR_INVALID, l->path, e->line,
						   "@set %s = %g: %s", pname, v, e2.text);
			lesson_param_set(&e->t, m, &run->seat, v);
			break;
		}
		case E_SOLVE:
			if ((st = lesson_solve(run, e, m, g, err)) != TL_OK)
				return st;
			break;
		case E_IDENTIFY:
			if ((st = lesson_identify(run, e, m, g, err)) != TL_OK)
				return st;
			break;
		}
	}
	return TL_OK;
}

tl_status
tl_lesson_apply_solution(tl_lesson_run *run, int t, tl_model *m, tl_gravity_mode g,
			 tl_error *err)
{
	if (t < 0 || t >= run->l->ntasks)
		return tl_error_set(err, TL_ERR_RANGE, "no task %d (the lesson has %d)", t + 1,
				    run->l->ntasks);
	return lesson_apply_edits(run, &run->l->task[t].sol, m, g, err);
}

/* ------------------------------------------------------------------ */
/* Checking                                                            */
/* ------------------------------------------------------------------ */

static int
differs(double a, double b)
{
	return fabs(a - b) > TL_CHANGE_REL * fmax(fabs(a), fabs(b)) + TL_CHANGE_ABS;
}

static double
effective_gravity(const tl_expr_state *s)
{
	/* the gravity the linear model feels: switching its stiffness off counts */
	return tl_linear_gravity(&s->model, s->gravity);
}

/*
 * The first parameter that differs between the values (b, gb, sb) and
 * (c, gc, sc) -- a model, its effective gravity, its seat or NULL -- and
 * that task t does not allow; 0 if none.
 */
static int
first_change(const ltask *t, const tl_model *b, double gb, const tl_seat *sb,
	     const tl_model *c, double gc, const tl_seat *sc, tl_task_result *res)
{
	if (!t->has_change)
		return 0;
	if (differs(gb, gc) && !lesson_task_allows(t, b, -1, NULL)) {
		snprintf(res->changed, sizeof res->changed, "gravity");
		res->changed_from = gb;
		res->changed_to = gc;
		return 1;
	}
	if (sb && sc) {
		for (size_t k = 0; k < tl_seat_nsections; k++) {
			const tl_seat_section *ss = &tl_seat_sections[k];
			int zones = ss->type == NULL ? sb->nzones : 1;
			for (int z = 0; z < zones; z++)
				for (size_t i = 0; i < *ss->n; i++) {
					const tl_param *p = &ss->table[i];
					int zone = ss->type == NULL ? z : -1;
					double vb, vc;
					if (p->type != TL_PT_REAL && p->type != TL_PT_BOOL)
						continue;
					vb = tl_expr_seat_value(sb, zone, p);
					vc = tl_expr_seat_value(sc, zone, p);
					if (differs(vb, vc) && !task_allows_seat(t, sb, zone, p)) {
						tl_expr_seat_param_name(sb, zone, p, res->changed,
									sizeof res->changed);
						res->changed_from = vb;
						res->changed_to = vc;
						return 1;
					}
				}
		}
	}
	for (int s = 0; s < b->nseg && s < c->nseg; s++)
		for (size_t i = 0; i < tl_segment_nparams; i++) {
			const tl_param *p = &tl_segment_params[i];
			double vb, vc;
			if (p->type != TL_PT_REAL && p->type != TL_PT_BOOL)
				continue;
			vb = tl_expr_param_value(b, s, p);
			vc = tl_expr_param_value(c, s, p);
			if (differs(vb, vc) && !lesson_task_allows(t, b, s, p)) {
				tl_expr_param_name(b, s, p, res->changed, sizeof res->changed);
				res->changed_from = vb;
				res->changed_to = vc;
				return 1;
			}
		}
	return 0;
}

/* first_change between two states (their models, effective gravities, seats). */
static int
forbidden_change(const tl_lesson *l, const ltask *t, const tl_expr_state *base,
		 const tl_expr_state *cur, tl_task_result *res)
{
	(void)l;
	return first_change(t, &base->model, effective_gravity(base),
			    base->have_seat ? &base->seat : NULL, &cur->model,
			    effective_gravity(cur), cur->have_seat ? &cur->seat : NULL, res);
}

static const char *const op_text[] = { [OP_EQ] = "", [OP_LT] = "< ", [OP_GT] = "> ",
				       [OP_LE] = "<= ", [OP_GE] = ">= " };

/* Does `a OP b` hold (for OP_EQ: lo <= a <= hi)? */
static int
verdict(int op, double a, double b, double lo, double hi)
{
	switch (op) {
	case OP_EQ: return a >= lo && a <= hi;
	case OP_LT: return a < b;
	case OP_GT: return a > b;
	case OP_LE: return a <= b;
	case OP_GE: return a >= b;
	}
	return 0;
}

int
lesson_eval_cond(tl_expr_ctx *c, const cond *cd, char *line, size_t size)
{
	double a, b, tol = 0, lo = 0, hi = 0;
	int holds;
	tl_error e2;
	char va[40], vb[40], vlo[40], vhi[40];
	int prec0 = 4;

	if (tl_expr_eval(c, cd->lhs, &a, &e2) != TL_OK ||
	    tl_expr_eval(c, cd->rhs, &b, &e2) != TL_OK ||
	    (cd->tol >= 0 && tl_expr_eval(c, cd->tol, &tol, &e2) != TL_OK)) {
		snprintf(line, size, "%s: %s", cd->src, e2.text);
		return -1;
	}
	if (cd->op == OP_EQ && tol < 0) {
		/* a computed tolerance (a written one cannot be negative) */
		snprintf(line, size, "%s: the tolerance is %.4g, below 0", cd->src, tol);
		return -1;
	}
	if (cd->op == OP_EQ) {
		tol = cd->relative ? tol * fabs(b) / 100 : tol;
		lo = b - tol;
		hi = b + tol;
	}
	holds = verdict(cd->op, a, b, lo, hi);
	/* a zero has no sign on screen ("zeta(1) is 0", not "-0") */
	if (a == 0)
		a = 0.0;
	if (b == 0)
		b = 0.0;
	/* enough digits that the printed numbers give the same verdict */
	/* a short goal value (0.999999) is printed in full */
	for (int p = 4; p <= 6; p++) {
		snprintf(vb, sizeof vb, "%.*g", p, b);
		if (!differs(strtod(vb, NULL), b)) {
			prec0 = p;
			break;
		}
	}
	for (int prec = prec0; prec <= 15; prec++) {
		snprintf(va, sizeof va, "%.*g", prec, a);
		snprintf(vb, sizeof vb, "%.*g", prec, b);
		snprintf(vlo, sizeof vlo, "%.*g", prec, lo);
		snprintf(vhi, sizeof vhi, "%.*g", prec, hi);
		if (verdict(cd->op, strtod(va, NULL), strtod(vb, NULL), strtod(vlo, NULL),
			    strtod(vhi, NULL)) == holds)
			break;
	}
	if (cd->op == OP_EQ)
		snprintf(line, size, "%s is %s, wanted %s (%s to %s)", cd->src, va, vb, vlo, vhi);
	else
		snprintf(line, size, "%s is %s, wanted %s%s", cd->src, va, op_text[cd->op], vb);
	return holds;
}

int
lesson_edited(const tl_lesson_run *run)
{
	static const ltask nothing = { .has_change = 1 };   /* a rule that allows no change */
	tl_task_result res;

	memset(&res, 0, sizeof res);
	return forbidden_change(run->l, &nothing, run->base, run->cur, &res);
}

/* The line about task t's prediction, judged on the current state once the task is met. */
static void
judge_prediction(tl_lesson_run *run, int ti, tl_expr_ctx *c, tl_task_result *res)
{
	const predict *pr = &run->l->task[ti].pred;
	char why[TL_ERROR_MAX];

	res->predicted = run->predicted[ti];
	res->prediction_right = -1;
	if (pr->kind == P_NONE)
		return;
	if (!run->predicted[ti]) {
		snprintf(res->prediction, sizeof res->prediction, "predict first: %s", pr->question);
		return;
	}
	if (pr->kind == P_CHOICE) {
		const char *said = pr->choice[run->pchoice[ti]];
		if (res->state != TL_TASK_MET) {
			snprintf(res->prediction, sizeof res->prediction,
				 "you predicted %s (judged when the task is met)", said);
			return;
		}
		int h = lesson_eval_cond(c, &pr->when, why, sizeof why);
		if (h < 0) {
			snprintf(res->prediction, sizeof res->prediction,
				 "you predicted %s; the model cannot say (%.300s)", said, why);
			return;
		}
		int model = h ? pr->answer : 1 - pr->answer;
		res->prediction_right = model == run->pchoice[ti];
		snprintf(res->prediction, sizeof res->prediction, "you predicted %s; the model: %s (%.300s): %s",
			 said, pr->choice[model], why, res->prediction_right ? "right" : "wrong");
		return;
	}
	if (res->state != TL_TASK_MET) {
		snprintf(res->prediction, sizeof res->prediction,
			 "you predicted %.6g (judged when the task is met)", run->pvalue[ti]);
		return;
	}
	{
		double v, tol = 0;
		tl_error e2;
		if (tl_expr_eval(c, pr->value, &v, &e2) != TL_OK ||
		    tl_expr_eval(c, pr->tol, &tol, &e2) != TL_OK) {
			snprintf(res->prediction, sizeof res->prediction,
				 "you predicted %.6g; the model cannot say (%.300s)", run->pvalue[ti],
				 e2.text);
			return;
		}
		if (pr->relative)
			tol = tol * fabs(v) / 100;
		res->prediction_right = fabs(run->pvalue[ti] - v) <= tol;
		snprintf(res->prediction, sizeof res->prediction,
			 "you predicted %.6g; the model: %.4g (within %.3g: %s)", run->pvalue[ti], v, tol,
			 res->prediction_right ? "right" : "wrong");
	}
}

/*
 * A goal's line with its wanted side withheld: "f(1) is 1.362, wanted: hidden
 * until you predict".  The value wanted, and the comparison's direction,
 * would answer a faster/slower question before the student commits
 * (torsolab-lessons(7), @predict).
 */
static void
withhold_goal(char *line, size_t size)
{
	char *w = strstr(line, ", wanted ");

	if (w != NULL)
		snprintf(w, size - (size_t)(w - line), ", wanted: hidden until you predict");
}

void
lesson_check_task(tl_lesson_run *run, int ti, tl_task_result *res, int student)
{
	const tl_lesson *l = run->l;
	const ltask *t = &l->task[ti];
	tl_expr_ctx c = lesson_expr_ctx(run, run->cur, 1);
	tl_strbuf fb = { 0 };
	int undefined = 0;
	char lines[TL_MAX_CONDS][TL_ERROR_MAX + TL_SRC_MAX + 16];
	int held[TL_MAX_CONDS];

	memset(res, 0, sizeof *res);
	res->hint = -1;
	res->tries = run->tries[ti];
	res->nconds = t->nconds;
	if (forbidden_change(l, t, run->base, run->cur, res)) {
		char line[TL_ERROR_MAX];
		snprintf(line, sizeof line,
			 "%s was changed (from %.4g to %.4g), but this task allows changing only %s\n",
			 res->changed, res->changed_from, res->changed_to, t->change_src);
		tl_strbuf_addstr(&fb, line);
	}
	for (int k = 0; k < t->nconds; k++) {
		held[k] = lesson_eval_cond(&c, &t->conds[k], lines[k], sizeof lines[k]);
		if (held[k] < 0)
			undefined = 1;
		else
			res->nheld += held[k];
	}
	if (res->changed[0])
		res->state = TL_TASK_BROKEN;
	else if (undefined)
		res->state = TL_TASK_UNDEFINED;
	else
		res->state = res->nheld == res->nconds ? TL_TASK_MET : TL_TASK_OPEN;
	/*
	 * A student's check (not the self-check's) keeps the goals' wanted
	 * values back while the task's question waits for an answer; once the
	 * task is met the lines are whole again.
	 */
	int hide = student && t->pred.kind != P_NONE && !run->predicted[ti] &&
		   res->state != TL_TASK_MET;
	for (int k = 0; k < t->nconds; k++) {
		if (hide && held[k] >= 0)
			withhold_goal(lines[k], sizeof lines[k]);
		tl_strbuf_addstr(&fb, held[k] < 0 ? "?? " : held[k] ? "ok: " : "no: ");
		tl_strbuf_addstr(&fb, lines[k]);
		tl_strbuf_addstr(&fb, "\n");
	}
	res->edits = run->edits[ti];
	res->budget = t->budget;
	if (t->budget > 0) {
		/* a goal reached by trial and error past the budget is not met */
		char line[160];
		if (run->edits[ti] > t->budget && res->state == TL_TASK_MET) {
			res->state = TL_TASK_OPEN;
			res->over_budget = 1;
			snprintf(line, sizeof line,
				 "the goals hold, but after %d edits: the budget is %d; undo to the "
				 "task's start and work it out first\n", run->edits[ti], t->budget);
		} else {
			snprintf(line, sizeof line, "edits: %d of %d%s\n", run->edits[ti], t->budget,
				 run->edits[ti] > t->budget ? " (over: undo to the start to try again)"
							    : "");
		}
		tl_strbuf_addstr(&fb, line);
	}
	{
		/* the lines without the last one's newline (on a failure, those made before it) */
		size_t n = fb.len;
		if (n > 0 && fb.s[n - 1] == '\n')
			n--;
		snprintf(res->feedback, sizeof res->feedback, "%.*s", (int)n, tl_strbuf_str(&fb));
	}
	tl_strbuf_done(&fb);
	judge_prediction(run, ti, &c, res);
}

void
tl_lesson_check(tl_lesson_run *run, tl_task_result *res)
{
	if (run->task < 0) {
		memset(res, 0, sizeof *res);
		res->hint = -1;
		res->state = TL_TASK_UNDEFINED;
		snprintf(res->feedback, sizeof res->feedback, "no task begun");
		return;
	}
	lesson_check_task(run, run->task, res, 1);
}

void
tl_lesson_attempt(tl_lesson_run *run, tl_task_result *res)
{
	tl_lesson_check(run, res);
	if (run->task < 0 || res->state == TL_TASK_MET)
		return;
	res->tries = ++run->tries[run->task];
	{
		int nh = run->l->task[run->task].nhints;
		res->hint = nh ? (res->tries < nh ? res->tries : nh) - 1 : -1;
	}
}

tl_status
tl_lesson_eval_string(tl_lesson *l, tl_lesson_run *run, const char *expr, double *out,
		      tl_error *err)
{
	int root;
	const char *end;
	tl_expr_ctx c;
	tl_status st = tl_expr_parse(&l->pool, expr, &l->model_file, "expression", 0, &root, &end,
				     err);

	if (st != TL_OK)
		return st;
	if (*end != '\0')
		return tl_error_set(err, TL_ERR_SYNTAX, "unexpected '%.20s' after the expression", end);
	c = lesson_expr_ctx(run, run->cur, run->task >= 0);
	return tl_expr_eval(&c, root, out, err);
}

/* ------------------------------------------------------------------ */
/* Predictions                                                         */
/* ------------------------------------------------------------------ */

void
tl_lesson_task_prediction(const tl_lesson *l, int task, tl_lesson_prediction *out)
{
	const predict *pr;

	memset(out, 0, sizeof *out);
	if (task < 0 || task >= l->ntasks || l->task[task].pred.kind == P_NONE)
		return;
	pr = &l->task[task].pred;
	out->kind = pr->kind == P_CHOICE ? TL_PREDICT_CHOICE : TL_PREDICT_NUMBER;
	out->question = pr->question;
	out->choice[0] = pr->choice[0];
	out->choice[1] = pr->choice[1];
	out->answer = pr->answer;
}

tl_status
tl_lesson_model_answer(tl_lesson_run *run, char *buf, size_t size, tl_error *err)
{
	const predict *pr;
	tl_expr_ctx c;

	if (run->task < 0 || run->l->task[run->task].pred.kind == P_NONE)
		return tl_error_set(err, TL_ERR_INVALID, "the task asks for no prediction");
	pr = &run->l->task[run->task].pred;
	c = lesson_expr_ctx(run, run->cur, 1);
	if (pr->kind == P_CHOICE) {
		char line[TL_ERROR_MAX];
		int h = lesson_eval_cond(&c, &pr->when, line, sizeof line);
		if (h < 0)
			return tl_error_set(err, TL_ERR_RANGE, "%s", line);
		snprintf(buf, size, "%s", pr->choice[h ? pr->answer : 1 - pr->answer]);
	} else {
		double v;
		tl_status st = tl_expr_eval(&c, pr->value, &v, err);
		if (st != TL_OK)
			return st;
		snprintf(buf, size, "%.4g", v);
	}
	return TL_OK;
}

tl_status
tl_lesson_predict(tl_lesson_run *run, const char *answer, tl_error *err)
{
	int t = run->task;
	const predict *pr;
	char buf[64];
	size_t n;

	if (t < 0)
		return tl_error_set(err, TL_ERR_RANGE, "no task begun");
	pr = &run->l->task[t].pred;
	if (pr->kind == P_NONE)
		return tl_error_set(err, TL_ERR_INVALID, "task %d asks for no prediction", t + 1);
	if (run->predicted[t])
		return tl_error_set(err, TL_ERR_INVALID,
				    "the prediction is given: it is judged when the task is met");
	if (lesson_edited(run))
		return tl_error_set(err, TL_ERR_INVALID,
				    "predict before editing: undo back to the task's start first");
	while (*answer == ' ' || *answer == '\t')
		answer++;
	snprintf(buf, sizeof buf, "%s", answer);
	n = strlen(buf);
	while (n > 0 && (buf[n - 1] == ' ' || buf[n - 1] == '\t'))
		buf[--n] = '\0';
	if (pr->kind == P_CHOICE) {
		for (int k = 0; k < 2; k++)
			if (n > 0 && (strcasecmp(buf, pr->choice[k]) == 0 ||
				      (buf[0] == '1' + k && buf[1] == '\0'))) {
				run->predicted[t] = 1;
				run->pchoice[t] = k;
				return TL_OK;
			}
		return tl_error_set(err, TL_ERR_INVALID, "answer %s or %s (or 1 or 2), not '%.40s'",
				    pr->choice[0], pr->choice[1], buf);
	}
	{
		char *end;
		double v = strtod(buf, &end);
		if (n == 0 || *end != '\0' || !isfinite(v))
			return tl_error_set(err, TL_ERR_INVALID, "'%.40s' is not a number", buf);
		run->predicted[t] = 1;
		run->pvalue[t] = v;
	}
	return TL_OK;
}
