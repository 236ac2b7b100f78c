/*
 * lesson_check.c - `torsolab lesson --check` (tl_lesson_verify): the
 * self-check of a lesson.  Every part of its text is rendered before and
 * after each task's solution (a fill-in that fails is a problem), each goal
 * must not hold before the solution and must hold after it, and a change
 * the task's @change rule forbids, made on purpose, must be caught.  The
 * text's @claim conditions must hold where the text stands (the lesson's
 * model, a task's start, after its solution), and a @predict's reference
 * answer must be what the model does after the solution.
 */
#include "config.h"
#include "lesson_int.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The --check perturbation of a forbidden parameter (relative) */
#define TL_VERIFY_NUDGE 0.1

static void
problem(tl_lesson_report *rep, int task, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static void
problem(tl_lesson_report *rep, int task, const char *fmt, ...)
{
	va_list ap;

	if (rep->nproblems == TL_LESSON_MAX_PROBLEMS) {
		rep->truncated = 1;
		return;
	}
	rep->problem[rep->nproblems].task = task;
	va_start(ap, fmt);
	vsnprintf(rep->problem[rep->nproblems].text, TL_ERROR_MAX, fmt, ap);
	va_end(ap);
	rep->nproblems++;
}

/* Render every part of task t (or the intro when t < 0); report fill-in failures. */
static void
verify_text(tl_lesson_run *run, int t, tl_lesson_report *rep, int include_done)
{
	char *out;
	tl_error e2;

	if (t < 0) {
		if (tl_lesson_render(run, TL_PART_INTRO, 0, 0, &out, &e2) != TL_OK)
			problem(rep, -1, "%s", e2.text);
		free(out);
		return;
	}
	if (tl_lesson_render(run, TL_PART_TITLE, t, 0, &out, &e2) != TL_OK)
		problem(rep, t, "%s", e2.text);
	free(out);
	if (tl_lesson_render(run, TL_PART_TASK, t, 0, &out, &e2) != TL_OK)
		problem(rep, t, "%s", e2.text);
	free(out);
	for (int h = 0; h < run->l->task[t].nhints; h++) {
		if (tl_lesson_render_hint(run, t, h, 0, &out, &e2) != TL_OK)
			problem(rep, t, "%s", e2.text);
		free(out);
	}
	if (include_done) {
		if (tl_lesson_render(run, TL_PART_DONE, t, 0, &out, &e2) != TL_OK)
			problem(rep, t, "%s", e2.text);
		free(out);
	}
}

/*
 * The claims cs, on the run's current state (with_base: start(...) is the
 * task's start): each one that does not hold, or cannot be evaluated, is a
 * problem "FILE:LINE: [task N 'TITLE': ]claim ...: SRC is A, wanted OP B".
 */
static void
verify_claims(tl_lesson_run *run, int t, const claims *cs, int with_base, const char *when,
	      tl_lesson_report *rep)
{
	const tl_lesson *l = run->l;
	tl_expr_ctx c = lesson_expr_ctx(run, run->cur, with_base);

	for (int i = 0; i < cs->n; i++) {
		char line[TL_ERROR_MAX], task[TL_TITLE_MAX + 32] = "";
		int h = lesson_eval_cond(&c, &cs->c[i], line, sizeof line);
		if (h == 1)
			continue;
		if (t >= 0)
			snprintf(task, sizeof task, "task %d '%.*s': ", t + 1, TL_TITLE_MAX,
				 l->task[t].title.src);
		problem(rep, t, "%s:%d: %sclaim %s %s: %s", l->path, cs->c[i].line, task,
			h < 0 ? "cannot be checked" : "does not hold", when, line);
	}
}

/* Task t's prediction after its reference solution: the model must give the reference answer. */
static void
verify_prediction(tl_lesson_run *run, int t, tl_lesson_report *rep)
{
	const predict *pr = &run->l->task[t].pred;
	tl_expr_ctx c = lesson_expr_ctx(run, run->cur, 1);
	char line[TL_ERROR_MAX];

	if (pr->kind == P_CHOICE) {
		int h = lesson_eval_cond(&c, &pr->when, line, sizeof line);
		if (h < 0)
			problem(rep, t, "%s:%d: @predict cannot be judged after the solution: %s",
				run->l->path, pr->line, line);
		else if (h == 0)
			problem(rep, t,
				"%s:%d: @predict: the reference answer is '%s' but after the solution "
				"the model says '%s' (%s)",
				run->l->path, pr->line, pr->choice[pr->answer],
				pr->choice[1 - pr->answer], line);
	} else if (pr->kind == P_NUMBER) {
		double v, tol;
		tl_error e2;
		if (tl_expr_eval(&c, pr->value, &v, &e2) != TL_OK ||
		    tl_expr_eval(&c, pr->tol, &tol, &e2) != TL_OK)
			problem(rep, t, "%s:%d: @predict cannot be judged after the solution: %s",
				run->l->path, pr->line, e2.text);
		else if (!(tol > 0))
			problem(rep, t, "%s:%d: @predict: its tolerance is %g, not above 0",
				run->l->path, pr->line, tol);
	}
}

/* A parameter task t forbids, with a nonzero value, to nudge; 0 if there is none. */
static int
forbidden_param(const ltask *t, const tl_model *m, int *seg, const tl_param **p)
{
	static const char *const keys[] = { "stiffness", "mass", "damping", "inertia" };

	for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
		const tl_param *q = tl_params_find(tl_segment_params, tl_segment_nparams, keys[k]);
		for (int s = 0; s < m->nseg; s++)
			if (!lesson_task_allows(t, m, s, q) && tl_expr_param_value(m, s, q) > 0) {
				*seg = s;
				*p = q;
				return 1;
			}
	}
	return 0;
}

tl_status
tl_lesson_verify(const tl_lesson *l, tl_lesson_report *rep, tl_error *err)
{
	tl_lesson_run *run;
	tl_model m;
	tl_status st;

	memset(rep, 0, sizeof *rep);
	if ((st = tl_lesson_run_alloc(l, &run, err)) != TL_OK)
		return st;
	tl_lesson_start_model(l, &m);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	if (run->cur->status != TL_OK)
		problem(rep, -1, "%s:%d: the lesson's model cannot be analysed: %s", l->path,
			l->model_line, run->cur->err.text);
	verify_text(run, -1, rep, 0);
	verify_claims(run, -1, &l->intro_claims, 0, "on the lesson's model", rep);
	for (int t = 0; t < l->ntasks; t++) {
		const ltask *tk = &l->task[t];
		tl_task_result res;
		tl_error e2;
		char head[TL_PATH_MAX + TL_TITLE_MAX + 64];

		snprintf(head, sizeof head, "%s:%d: task %d '%s'", l->path, tk->line, t + 1,
			 tk->title.src);
		rep->ntasks++;
		if (tl_lesson_begin_task(run, t, &m, TL_GRAVITY_MODEL, &e2) != TL_OK) {
			problem(rep, t, "%s: its setup fails: %s", head, e2.text);
			break;
		}
		verify_text(run, t, rep, 0);
		verify_claims(run, t, &tk->body_claims, 1, "as the task begins", rep);
		lesson_check_task(run, t, &res, 0);
		if (res.state == TL_TASK_MET)
			problem(rep, t, "%s: the goal already holds before the solution (%s)", head,
				res.feedback);
		if (tl_lesson_apply_solution(run, t, &m, TL_GRAVITY_MODEL, &e2) != TL_OK) {
			problem(rep, t, "%s: the solution fails: %s", head, e2.text);
			break;
		}
		if (tl_model_validate(&m, &e2) != TL_OK) {
			problem(rep, t, "%s: the solution leaves an invalid model: %s", head, e2.text);
			break;
		}
		tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
		lesson_check_task(run, t, &res, 0);
		if (res.state != TL_TASK_MET) {
			char fb[TL_ERROR_MAX];
			snprintf(fb, sizeof fb, "%s", res.feedback);
			for (char *q = fb; *q; q++)
				if (*q == '\n')
					*q = ';';
			problem(rep, t, "%s: the goal does not hold after the solution (%s)", head, fb);
		}
		/* a student doing the solution makes one edit per line of it */
		if (tk->budget > 0 && tk->sol.n > tk->budget)
			problem(rep, t, "%s:%d: the solution takes %d edits, over the task's @budget of %d",
				l->path, tk->budget_line, tk->sol.n, tk->budget);
		verify_text(run, t, rep, 1);
		verify_claims(run, t, &tk->done_claims, 1, "after the solution", rep);
		verify_prediction(run, t, rep);
		if (tk->has_change) {
			int seg;
			const tl_param *p;
			if (forbidden_param(tk, &m, &seg, &p)) {
				tl_model m2 = m;
				char pname[2 * TL_NAME_MAX];
				tl_expr_param_set(&m2, seg, p,
						  tl_expr_param_value(&m, seg, p) * (1 + TL_VERIFY_NUDGE));
				tl_lesson_update(run, &m2, TL_GRAVITY_MODEL);
				lesson_check_task(run, t, &res, 0);
				tl_expr_param_name(&m, seg, p, pname, sizeof pname);
				if (res.state != TL_TASK_BROKEN)
					problem(rep, t,
						"%s: changing %s, which @change does not allow, is not "
						"caught",
						head, pname);
				tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
			}
		}
	}
	tl_lesson_run_free(run);
	return TL_OK;
}
